"""CalculiX on our meshes and on gmsh's, same models, same sizes, same decks, in one run.

    /usr/bin/python3 Benchmarks/solver_accuracy.py [--sizes 5,2.5,1.25]

For each element size and order (4- and 10-node), both tools mesh the Data models
`quarter_tube` (Lame: internal pressure, plane strain, symmetry planes) and `cantilever_beam`
(Timoshenko: end clamped, uniform shear traction on the other end):
- ours: `afm-mesh MODEL.igs --order O --element-size H -o mesh.inp` (default settings otherwise);
- gmsh 4.8.4: the IGES merged, `Mesh.MeshSizeMax = H`, `Mesh.ElementOrder = O`, `Mesh 3`, saved as
  .inp (its Delaunay 3D, default optimization; for order 2 its mid-nodes on the geometry).
The decks are built the same way for both, from the elements alone: the boundary faces (faces of
one tet) classified by geometry into the planes and cylinders the loads and supports need, so no
tool's groups are used. Errors against the closed-form solutions as in `Testing/Python/
solver_case.py`. Writes results/solver_accuracy.md (and prints it)."""
import argparse
import datetime
import os
import subprocess
import sys
import tempfile

import numpy as np

import benchlib

sys.path.insert(0, os.path.join(benchlib.REPO, "Testing", "Python"))
import calculix  # noqa: E402

E, NU = 210000.0, 0.3


def mesh_ours(model, order, size, directory):
    path = os.path.join(directory, "mesh.inp")
    subprocess.run([os.path.join(benchlib.BUILD, "bin", "afm-mesh"),
                    os.path.join(benchlib.DATA, model + ".igs"), "--order", str(order),
                    "--element-size", str(size), "-o", path],
                   check=True, capture_output=True, text=True, timeout=900)
    return path


def mesh_gmsh(model, order, size, directory):
    path = os.path.join(directory, "mesh.inp")
    script = os.path.join(directory, "mesh.geo")
    with open(script, "w") as f:
        f.write('Merge "%s";\nPhysical Volume(1) = {1};\nMesh.MeshSizeMax = %g;\n'
                'Mesh.MeshSizeMin = 0;\nMesh.ElementOrder = %d;\nMesh 3;\nSave "%s";\n'
                % (os.path.join(benchlib.DATA, model + ".igs"), size, order, path))
    subprocess.run(["gmsh", script, "-0"], check=True, capture_output=True, text=True,
                   timeout=900)
    return path


def boundary_groups(deck, groups):
    """NSET / SURFACE lines for each name -> predicate(xyz) over the boundary faces."""
    count = {}
    for eid, nodes in deck.elements.items():
        for face, (corners, _) in calculix.TET_FACES.items():
            key = tuple(sorted(nodes[k - 1] for k in corners))
            count.setdefault(key, []).append((eid, face))
    lines = []
    deck.surfaces, deck.nsets = {}, {}
    for name, on in groups.items():
        faces = [uses[0] for key, uses in count.items() if len(uses) == 1
                 and all(on(deck.nodes[n]) for n in key)]
        deck.surfaces["S_" + name] = faces
        nodes = sorted({n for corners, mids in deck.face_triangles("S_" + name)
                        for n in corners + mids})
        deck.nsets[name] = nodes
        lines += ["*NSET, NSET=%s" % name] + ["%d," % n for n in nodes]
        lines += ["*SURFACE, NAME=S_%s, TYPE=ELEMENT" % name]
        lines += ["%d, S%d" % face for face in faces]
    return lines


def solve(directory, deck, lines):
    elsets = sorted(n for n in deck.elsets if n.upper().startswith(("SOLID_", "VOLUME")))
    head = ["*INCLUDE, INPUT=mesh.inp", "*MATERIAL, NAME=STEEL", "*ELASTIC", "%g, %g" % (E, NU)]
    head += ["*SOLID SECTION, ELSET=%s, MATERIAL=STEEL" % elsets[0]]
    with open(os.path.join(directory, "job.inp"), "w") as f:
        f.write("\n".join(head + lines) + "\n")
    ok, output = calculix.run(directory, "job")
    if not ok:
        raise RuntimeError("ccx failed: " + output[-1500:])
    return calculix.printed_displacements(os.path.join(directory, "job.dat"))


def lame(deck, directory):
    a, b, p = 10.0, 20.0, 10.0
    radius = lambda x: np.hypot(x[0], x[1])  # noqa: E731
    lines = boundary_groups(deck, {
        "INNER": lambda x: abs(radius(x) - a) < 1e-3, "X0": lambda x: abs(x[0]) < 1e-6,
        "Y0": lambda x: abs(x[1]) < 1e-6, "Z0": lambda x: abs(x[2]) < 1e-6,
        "Z1": lambda x: abs(x[2] - 10) < 1e-6})
    lines += ["*NSET, NSET=ALLNODES"] + ["%d," % n for n in sorted(deck.nodes)]
    lines += ["*BOUNDARY", "X0, 1, 1", "Y0, 2, 2", "Z0, 3, 3", "Z1, 3, 3", "*STEP", "*STATIC",
              "*DSLOAD", "S_INNER, P, %g" % p, "*NODE PRINT, NSET=ALLNODES", "U", "*END STEP"]
    u = solve(directory, deck, lines)
    scale = (1 + NU) * p * a * a / (E * (b * b - a * a))
    errors = []
    for n, x in deck.nodes.items():
        r = radius(x)
        u_r = (u[n][0] * x[0] + u[n][1] * x[1]) / r
        errors.append(abs(u_r / (scale * ((1 - 2 * NU) * r + b * b / r)) - 1))
    return max(errors)


def cantilever(deck, directory):
    length, h, force = 200.0, 10.0, 1000.0
    lines = boundary_groups(deck, {"ROOT": lambda x: abs(x[0]) < 1e-6,
                                   "TIP": lambda x: abs(x[0] - length) < 1e-6})
    loads = deck.consistent_loads("S_TIP", (0.0, force / (h * h), 0.0))
    lines += ["*BOUNDARY", "ROOT, 1, 3", "*STEP", "*STATIC", "*CLOAD"]
    lines += ["%d, 2, %.15g" % (n, f[1]) for n, f in sorted(loads.items())]
    lines += ["*NODE PRINT, NSET=TIP", "U", "*END STEP"]
    u = solve(directory, deck, lines)
    inertia, area = h ** 4 / 12, h * h
    shear, kappa = E / (2 * (1 + NU)), 10 * (1 + NU) / (12 + 11 * NU)
    theory = force * length ** 3 / (3 * E * inertia) + force * length / (kappa * shear * area)
    return deck.face_mean("S_TIP", u)[1] / theory - 1


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--sizes", default="5,2.5,1.25")
    args = parser.parse_args()
    rows = []
    for problem, model, measure, what in (
            ("Lame", "quarter_tube", lame, "worst node |u_r| error"),
            ("cantilever", "cantilever_beam", cantilever, "mean tip deflection error")):
        for size in [float(s) for s in args.sizes.split(",")]:
            for order in (2, 1):
                row = [problem, "%g" % size, "%d-node" % (10 if order == 2 else 4)]
                for tool, mesher in (("ours", mesh_ours), ("gmsh", mesh_gmsh)):
                    directory = tempfile.mkdtemp(prefix="solver_%s_" % tool)
                    try:
                        deck = calculix.Deck(mesher(model, order, size, directory))
                        error = measure(deck, directory)
                        row += ["%d" % len(deck.nodes), "%+.3f%%" % (100 * error)]
                    except (RuntimeError, subprocess.SubprocessError, KeyError) as e:
                        row += ["-", "failed: %s" % str(e)[:80]]
                rows.append(row)
                print(" | ".join(row), flush=True)
    header = ["problem", "size (mm)", "elements", "ours: nodes", "ours: error", "gmsh: nodes",
              "gmsh: error"]
    table = "\n".join(["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] +
                      ["| " + " | ".join(r) + " |" for r in rows])
    text = ("# CalculiX on our meshes and gmsh's (%s)\n\n`Benchmarks/solver_accuracy.py`: Lame "
            "(quarter_tube: %s) and the cantilever (cantilever_beam: %s, Timoshenko), ccx %s, "
            "both tools' meshes through the same deck.\n\n%s\n"
            % (datetime.date.today().isoformat(), "worst node |u_r| error",
               "mean tip deflection error", "2.20", table))
    os.makedirs(benchlib.RESULTS, exist_ok=True)
    with open(os.path.join(benchlib.RESULTS, "solver_accuracy.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
