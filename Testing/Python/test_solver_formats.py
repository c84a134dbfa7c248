"""The solver formats end to end: afm-mesh writes .inp and .msh from Data models, and the
programs that read them accept them as they are.

- CalculiX (ccx): a deck that *INCLUDEs afm-mesh's cube.inp (10- and 4-node), clamps the face
  x = 0 (node set FACE_k) and puts a pressure on the face x = 10 (surface S_FACE_k) finishes
  without error or Jacobian complaint, and its reaction force equals pressure x area. The
  surfaces' element faces, read with the CalculiX manual's face table (calculix.TET_FACES), are
  faces of their elements, all alike oriented, and cover each B-Rep face exactly; on two_boxes
  the shared face is listed for both solids.
- Gmsh: afm-mesh's two_boxes.msh (10- and 4-node) read and saved again by gmsh has the same
  physical groups and element counts, and gmsh's Jacobian check finds every element valid
  (which it does not when the 10-node order is VTK's).
- pvpython: SaveData("x.inp" / "x.msh") picks the plugin's writers.

Parts needing ccx or gmsh are skipped (exit 77) when the program is missing, after the rest ran.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

import afm_testing as T
import calculix

exe = os.environ["AFM_MESH_EXE"]
c = T.Checker()
tmp = tempfile.mkdtemp(prefix="afm_solverformats_")
skipped = []


def afm_mesh(model, out, *options):
    path = os.path.join(tmp, out)
    p = subprocess.run([exe, os.path.join(T.DATA_DIR, model + ".igs"), "-o", path] + list(options),
                       capture_output=True, text=True, timeout=600)
    print("afm-mesh %s -o %s %s: exit %d\n%s%s" % (model, out, " ".join(options), p.returncode,
                                                   p.stdout[-600:], p.stderr[-2000:]))
    c.check(p.returncode == 0 and os.path.exists(path), "afm-mesh %s -o %s failed" % (model, out))
    c.check(not [f for f in os.listdir(tmp) if ".partial" in f], "a partial file was left")
    return path


def triangle_area_normal(deck, corners):
    p = [deck.nodes[n] for n in corners]
    n = np.cross(p[1] - p[0], p[2] - p[0])
    return 0.5 * np.linalg.norm(n), n


# ---- CalculiX --------------------------------------------------------------------------------
def check_inp_faces(deck, name):
    """Every S_FACE_k lies on one plane of the box, faces out of its elements, and its area sums
    to the B-Rep face's (twice for a face between two solids)."""
    solid_of = {e: s for s, elements in deck.elsets.items() if s.startswith("SOLID_")
                for e in elements}
    for k in deck.face_ids():
        surface = "S_FACE_%d" % k
        c.check(surface in deck.surfaces, "%s: FACE_%d has no %s" % (name, k, surface))
        area, nodes_on_faces = 0.0, set()
        solids = set()
        for (eid, face), (corners, mids) in zip(deck.surfaces[surface],
                                                deck.face_triangles(surface)):
            a, normal = triangle_area_normal(deck, corners)
            area += a
            nodes_on_faces.update(corners + mids)
            solids.add(solid_of[eid])
            element = deck.elements[eid]
            opposite = [n for n in element[:4] if n not in corners]
            c.check(len(opposite) == 1, "%s: %s lists element %d face S%d, not a face of it"
                    % (name, surface, eid, face))
            if len(opposite) == 1:
                # The manual's corner order of each face (calculix.TET_FACES: 1-2-3, 1-4-2,
                # 2-4-3, 3-4-1) turns its normal into the element, for every face alike.
                inward = deck.nodes[opposite[0]] - deck.nodes[corners[0]]
                c.check(np.dot(normal, inward) > 0, "%s: %s: element %d face S%d is inverted"
                        % (name, surface, eid, face))
        c.check(nodes_on_faces == set(deck.nsets["FACE_%d" % k]),
                "%s: FACE_%d's nodes are not its surface's nodes" % (name, k))
        points = np.array([deck.nodes[n] for n in deck.nsets["FACE_%d" % k]])
        flat = np.ptp(points, axis=0)
        c.check(np.sum(flat < 1e-9) == 1, "%s: FACE_%d is not on one box plane (extent %s)"
                % (name, k, flat))
        expected = np.prod(sorted(flat)[1:]) * len(solids)
        c.check(abs(area - expected) < 1e-9 * expected, "%s: S_FACE_%d has area %.12g, expected "
                "%.12g (%d solid(s))" % (name, k, area, expected, len(solids)))
    return solid_of


def total_force(dat_path, set_name):
    with open(dat_path) as f:
        lines = f.read().splitlines()
    for i, line in enumerate(lines):
        if "total force" in line and set_name.upper() in line.upper():
            for following in lines[i + 1:]:
                if following.strip():
                    return np.array([float(v) for v in following.split()[:3]])
    return None


def ccx_cube(order):
    inp = afm_mesh("cube", "cube%d.inp" % order, "--order", str(order))
    if not os.path.exists(inp):
        return
    deck = calculix.Deck(inp)
    kind = "C3D10" if order == 2 else "C3D4"
    c.check(set(deck.element_type.values()) == {kind}, "cube%d.inp: element types %s"
            % (order, set(deck.element_type.values())))
    c.check(sorted(deck.elsets) == ["EALL", "SOLID_0"], "cube%d.inp: element sets %s"
            % (order, sorted(deck.elsets)))
    c.check(deck.face_ids() == list(range(6)), "cube%d.inp: faces %s" % (order, deck.face_ids()))
    c.check(len(deck.nodes) == len({n for e in deck.elements.values() for n in e}),
            "cube%d.inp: nodes no element uses" % order)
    with open(inp) as f:
        c.check(not re.search(r"^\*\s*(STEP|MATERIAL)", f.read(), re.I | re.M),
                "cube%d.inp holds a *STEP or *MATERIAL" % order)
    check_inp_faces(deck, "cube%d.inp" % order)
    if not calculix.available():
        skipped.append("ccx (Debian package calculix-ccx)")
        return
    fixed = deck.face_where(lambda p: abs(p[0]) < 1e-9)
    loaded = deck.face_where(lambda p: abs(p[0] - 10) < 1e-9)
    pressure = 2.5
    job = os.path.join(tmp, "job%d.inp" % order)
    with open(job, "w") as f:
        f.write("\n".join([
            "*INCLUDE, INPUT=%s" % os.path.basename(inp),
            "*MATERIAL, NAME=STEEL", "*ELASTIC", "210000, 0.3",
            "*SOLID SECTION, ELSET=SOLID_0, MATERIAL=STEEL",
            "*BOUNDARY", "FACE_%d, 1, 3" % fixed,
            "*STEP", "*STATIC",
            "*DSLOAD", "S_FACE_%d, P, %g" % (loaded, pressure),
            "*NODE PRINT, NSET=FACE_%d, TOTALS=ONLY" % fixed, "RF",
            "*NODE PRINT, NSET=NALL", "U",
            "*EL PRINT, ELSET=EALL, TOTALS=ONLY", "EVOL",
            "*END STEP"]) + "\n")
    ok, output = calculix.run(tmp, "job%d" % order)
    print(output[-1500:])
    c.check(ok, "ccx failed on the deck including cube%d.inp" % order)
    c.check(not re.search(r"jacobian|negative|nonpositive", output, re.I),
            "ccx complains about element Jacobians (cube%d.inp)" % order)
    rf = total_force(os.path.join(tmp, "job%d.dat" % order), "FACE_%d" % fixed)
    c.check(rf is not None, "no total reaction force in job%d.dat" % order)
    if rf is not None:
        # A positive pressure pushes into the elements (-x on x = 10): the support pulls back.
        print("cube%d: reaction %s, pressure x area %g" % (order, rf, pressure * 100))
        c.check(abs(rf[0] - pressure * 100) < 1e-6 * pressure * 100 and
                abs(rf[1]) < 1e-6 and abs(rf[2]) < 1e-6,
                "cube%d: reaction %s, expected (%g, 0, 0)" % (order, rf, pressure * 100))


ccx_cube(2)
ccx_cube(1)

# two_boxes: two solids sharing a face; the shared face is listed for the tets on both sides.
inp = afm_mesh("two_boxes", "two_boxes.inp")
if os.path.exists(inp):
    deck = calculix.Deck(inp)
    c.check(sorted(deck.elsets) == ["EALL", "SOLID_0", "SOLID_1"], "two_boxes.inp: element sets %s"
            % sorted(deck.elsets))
    solid_of = check_inp_faces(deck, "two_boxes.inp")
    shared = [k for k in deck.face_ids()
              if len({solid_of[e] for e, _ in deck.surfaces["S_FACE_%d" % k]}) == 2]
    c.check(len(shared) == 1, "two_boxes.inp: faces listed for both solids: %s" % shared)


# ---- Gmsh ------------------------------------------------------------------------------------
def msh_sections(path):
    """$PhysicalNames as a set of (dim, tag, name), and the element count per type."""
    with open(path) as f:
        lines = f.read().splitlines()
    names = set()
    i = lines.index("$PhysicalNames") if "$PhysicalNames" in lines else len(lines) - 2
    for line in lines[i + 2:i + 2 + int(lines[i + 1])] if i < len(lines) - 2 else []:
        dim, tag, name = line.split(None, 2)
        names.add((int(dim), int(tag), name.strip('"')))
    i = lines.index("$Elements")
    blocks = int(lines[i + 1].split()[0])
    counts, j = {}, i + 2
    for _ in range(blocks):
        _, _, kind, n = map(int, lines[j].split())
        counts[kind] = counts.get(kind, 0) + n
        j += n + 1
    return names, counts


gmsh = shutil.which("gmsh")
for order in (2, 1):
    msh = afm_mesh("two_boxes", "two_boxes%d.msh" % order, "--order", str(order))
    if not os.path.exists(msh):
        continue
    names, counts = msh_sections(msh)
    solids = sorted(n for d, _, n in names if d == 3)
    c.check(solids == ["SOLID_0", "SOLID_1"], "two_boxes%d.msh: volume groups %s" % (order, solids))
    c.check(all(tag == int(n.split("_")[1]) + 1 for _, tag, n in names),
            "two_boxes%d.msh: physical tags are not id + 1: %s" % (order, sorted(names)))
    if order == 2 and os.path.exists(inp):
        faces = sorted(int(n.split("_")[1]) for d, _, n in names if d == 2)
        c.check(faces == deck.face_ids(), "two_boxes.msh's faces %s are not the .inp's %s"
                % (faces, deck.face_ids()))
    tet, tri = (11, 9) if order == 2 else (4, 2)
    c.check(set(counts) == {tet, tri}, "two_boxes%d.msh: element types %s" % (order, counts))
    if not gmsh:
        skipped.append("gmsh (Debian package gmsh)")
        continue
    again = os.path.join(tmp, "again%d.msh" % order)
    p = subprocess.run([gmsh, msh, "-save", "-format", "msh41", "-o", again],
                       capture_output=True, text=True, timeout=300)
    c.check(p.returncode == 0 and "Error" not in p.stdout + p.stderr and os.path.exists(again),
            "gmsh could not read two_boxes%d.msh:\n%s" % (order, (p.stdout + p.stderr)[-2000:]))
    if os.path.exists(again):
        names2, counts2 = msh_sections(again)
        c.check(names2 == names, "gmsh's groups %s differ from ours %s"
                % (sorted(names2), sorted(names)))
        c.check(counts2 == counts, "gmsh's element counts %s differ from ours %s"
                % (counts2, counts))
    # Gmsh's own validity check of the elements in its node order.
    script = os.path.join(tmp, "quality%d.geo" % order)
    with open(script, "w") as f:
        f.write('Merge "%s";\n' % msh + "".join(
            "Plugin(AnalyseMeshQuality).%s = %s;\n" % kv for kv in
            (("JacobianDeterminant", 1), ("IGEMeasure", 0), ("ICNMeasure", 0),
             ("CreateView", 0), ("DimensionOfElements", 3))) + "Plugin(AnalyseMeshQuality).Run;\n")
    p = subprocess.run([gmsh, script, "-0"], capture_output=True, text=True, timeout=300)
    c.check(p.returncode == 0 and "Error" not in p.stdout + p.stderr,
            "gmsh's quality check of two_boxes%d.msh failed:\n%s" % (order, p.stdout[-1500:]))
    m = re.search(r"minJ\s*=\s*(\S+),", p.stdout)
    print("gmsh Jacobians, two_boxes%d.msh: %s" % (order, m.group(0) if m else p.stdout[-800:]))
    c.check(m is not None and float(m.group(1)) > 0,
            "gmsh finds invalid elements in two_boxes%d.msh" % order)

# ---- afm-mesh refuses what it cannot write, and leaves nothing behind ---------------------------
target = os.path.join(tmp, "no-such-dir", "cube.inp")
p = subprocess.run([exe, os.path.join(T.DATA_DIR, "cube.igs"), "--order", "1", "--element-size", "5",
                    "-o", target], capture_output=True, text=True, timeout=600)
c.check(p.returncode != 0 and "cannot write %s" % target in p.stderr,
        "afm-mesh -o %s: exit %d, %s" % (target, p.returncode, p.stderr[-500:]))
p = subprocess.run([exe, os.path.join(T.DATA_DIR, "cube.igs"), "-o", os.path.join(tmp, "x.med")],
                   capture_output=True, text=True, timeout=600)
c.check(p.returncode == 2 and ".inp, .msh" in p.stderr,
        "afm-mesh -o x.med: exit %d, %s" % (p.returncode, p.stderr[-500:]))

# ---- ParaView's writer factory ---------------------------------------------------------------
from paraview import simple  # noqa: E402

T.load_plugin(globals())
tets = AdvancingFrontTetrahedralize(  # noqa: F821
    Input=BRepSurfaceMesh(Input=IGESBRepReader(  # noqa: F821
        FileName=os.path.join(T.DATA_DIR, "cube.igs"), DisplayTessellation=0),
        ElementSize=5.0, Order=1))
for ext, name, head in ((".inp", "CalculiXInpWriter", "** CalculiX/Abaqus mesh"),
                        (".msh", "GmshMeshWriter", "$MeshFormat")):
    path = os.path.join(tmp, "savedata" + ext)
    writer = simple.CreateWriter(path, simple.OutputPort(tets, 0))
    c.check(writer.GetXMLName() == name, "%s: ParaView picks %s" % (ext, writer.GetXMLName()))
    simple.Delete(writer)
    simple.SaveData(path, proxy=simple.OutputPort(tets, 0))
    c.check(os.path.exists(path) and open(path).read().startswith(head),
            "SaveData(%s) did not write with %s" % (path, name))

if skipped:
    for failure in c.failures:
        print("FAIL: " + failure)
    if not c.failures:
        print("SKIPPED: not installed: %s (every other check passed)" % ", ".join(sorted(set(skipped))))
        shutil.rmtree(tmp, ignore_errors=True)
        sys.exit(T.SKIP)
if not c.failures:
    shutil.rmtree(tmp, ignore_errors=True)
c.close()
