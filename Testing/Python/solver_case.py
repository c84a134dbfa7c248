"""A real solver on our meshes: afm-mesh writes the CalculiX deck of a Data model, ccx solves a
problem with a closed-form answer, and the displacements must match it.

  cantilever  Data/cantilever_beam.igs (200 x 10 x 10 along x): the end x = 0 clamped, a uniform
              shear traction (total P along y) on the end x = 200; the mean tip deflection
              against Timoshenko beam theory, PL^3/(3EI) + PL/(kappa G A), kappa of a square
              section by Cowper, 10(1 + nu)/(12 + 11 nu).
  lame        Data/quarter_tube.igs (radii a = 10, b = 20, 10 long): internal pressure p on the
              inner cylinder, symmetry planes x = 0 and y = 0, both ends held in z (plane
              strain); the radial displacement at every node against Lame's solution
              u(r) = (1 + nu) p a^2 / (E (b^2 - a^2)) ((1 - 2 nu) r + b^2 / r).

Usage: solver_case.py cantilever|lame --order 1|2 --element-size H --max-error E
Prints the error; fails when it exceeds --max-error (relative). Skips when ccx is missing.
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

import afm_testing as T
import calculix

E, NU = 210000.0, 0.3  # MPa (steel), mm


def mesh_deck(model, order, size, directory):
    deck = os.path.join(directory, "mesh.inp")
    p = subprocess.run([os.environ["AFM_MESH_EXE"], os.path.join(T.DATA_DIR, model + ".igs"),
                        "--order", str(order), "--element-size", str(size), "-o", deck],
                       capture_output=True, text=True, timeout=600)
    print(p.stdout[-1500:], p.stderr[-1500:])
    if p.returncode != 0 or not os.path.exists(deck):
        raise SystemExit("afm-mesh failed (exit %d)" % p.returncode)
    return calculix.Deck(deck)


def material(deck):
    lines = ["*INCLUDE, INPUT=mesh.inp", "*MATERIAL, NAME=STEEL", "*ELASTIC", "%g, %g" % (E, NU)]
    for elset in sorted(n for n in deck.elsets if n.upper().startswith("SOLID_")):
        lines.append("*SOLID SECTION, ELSET=%s, MATERIAL=STEEL" % elset)
    return lines


def solve(directory, lines):
    with open(os.path.join(directory, "job.inp"), "w") as f:
        f.write("\n".join(lines) + "\n")
    ok, output = calculix.run(directory, "job")
    if not ok:
        print(output[-3000:])
        raise SystemExit("ccx failed on the deck")
    return calculix.printed_displacements(os.path.join(directory, "job.dat"))


def cantilever(deck, directory):
    length, h, force = 200.0, 10.0, 1000.0
    root = deck.face_where(lambda p: abs(p[0]) < 1e-6)
    tip = deck.face_where(lambda p: abs(p[0] - length) < 1e-6)
    loads = deck.consistent_loads("S_FACE_%d" % tip, (0.0, force / (h * h), 0.0))
    lines = material(deck) + ["*BOUNDARY", "FACE_%d, 1, 3" % root, "*STEP", "*STATIC", "*CLOAD"]
    lines += ["%d, 2, %.17g" % (n, f[1]) for n, f in sorted(loads.items())]
    lines += ["*NODE PRINT, NSET=FACE_%d" % tip, "U", "*END STEP"]
    u = solve(directory, lines)
    deflection = deck.face_mean("S_FACE_%d" % tip, u)[1]
    inertia, area = h ** 4 / 12, h * h
    shear_modulus, kappa = E / (2 * (1 + NU)), 10 * (1 + NU) / (12 + 11 * NU)
    theory = force * length ** 3 / (3 * E * inertia) + force * length / (kappa * shear_modulus * area)
    print("tip deflection %.6g mm, Timoshenko %.6g mm (total load %.6g N on %d nodes)"
          % (deflection, theory, sum(f[1] for f in loads.values()), len(loads)))
    return deflection / theory - 1


def lame(deck, directory):
    a, b, pressure = 10.0, 20.0, 10.0
    radius = lambda p: np.hypot(p[0], p[1])  # noqa: E731
    inner = deck.face_where(lambda p: abs(radius(p) - a) < 1e-3)
    x0 = deck.face_where(lambda p: abs(p[0]) < 1e-6)
    y0 = deck.face_where(lambda p: abs(p[1]) < 1e-6)
    z0 = deck.face_where(lambda p: abs(p[2]) < 1e-6)
    z1 = deck.face_where(lambda p: abs(p[2] - 10.0) < 1e-6)
    lines = material(deck) + ["*BOUNDARY", "FACE_%d, 1, 1" % x0, "FACE_%d, 2, 2" % y0,
                              "FACE_%d, 3, 3" % z0, "FACE_%d, 3, 3" % z1,
                              "*STEP", "*STATIC", "*DSLOAD", "S_FACE_%d, P, %g" % (inner, pressure),
                              "*NODE PRINT, NSET=NALL", "U", "*END STEP"]
    u = solve(directory, lines)
    worst, at = 0.0, None
    scale = (1 + NU) * pressure * a * a / (E * (b * b - a * a))
    exact = lambda r: scale * ((1 - 2 * NU) * r + b * b / r)  # noqa: E731
    for n, p in deck.nodes.items():
        r = radius(p)
        u_r = (u[n][0] * p[0] + u[n][1] * p[1]) / r
        error = abs(u_r / exact(r) - 1)
        if error > worst:
            worst, at = error, (n, r, u_r, exact(r))
    print("radial displacement: inner %.6g mm (Lame %.6g), worst node %d at r = %.4g: %.6g vs %.6g"
          % (np.mean([(u[n][0] * p[0] + u[n][1] * p[1]) / radius(p) for n, p in deck.nodes.items()
                      if abs(radius(p) - a) < 1e-3]), exact(a), *at))
    return worst


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("case", choices=("cantilever", "lame"))
    parser.add_argument("--order", type=int, choices=(1, 2), default=2)
    parser.add_argument("--element-size", type=float, required=True)
    parser.add_argument("--max-error", type=float, required=True)
    args = parser.parse_args()
    if not calculix.available():
        print("ccx (Debian package calculix-ccx) is not installed: skipped")
        sys.exit(T.SKIP)
    model = {"cantilever": "cantilever_beam", "lame": "quarter_tube"}[args.case]
    directory = tempfile.mkdtemp()
    deck = mesh_deck(model, args.order, args.element_size, directory)
    print("%s: %d nodes, %d %s elements" % (model, len(deck.nodes), len(deck.elements),
                                             next(iter(deck.element_type.values()))))
    error = (cantilever if args.case == "cantilever" else lame)(deck, directory)
    print("%s, %d-node tets, element size %g: error %+.3f%% (allowed %.3g%%)"
          % (args.case, 10 if args.order == 2 else 4, args.element_size, 100 * error,
             100 * args.max_error))
    c = T.Checker()
    c.check(abs(error) <= args.max_error, "error %.3f%% exceeds %.3g%%"
            % (100 * abs(error), 100 * args.max_error))
    c.close()


if __name__ == "__main__":
    main()
