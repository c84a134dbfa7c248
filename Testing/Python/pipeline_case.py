"""pvpython: one CAD file through IGES B-Rep Reader -> B-Rep Surface Mesh -> Advancing Front
Tetrahedralize. The surface of every solid must be closed and outward oriented and of good
quality; the tetrahedra must pass the independent meshcheck.py (valid, conforming to the
surface, exact volume, our S equal to its S).

    pipeline_case.py FILE [--order 1|2] [--min-good-angle-fraction F] [--corpus DIR]
        [--reference-volume V] [--min-dihedral DEG]
FILE is a path, or a name in the corpus folder DIR (default ../shared/corpus; skipped when it
is absent). A corpus file listed in corpus_known_defects.txt is a defect we know of: its failed
checks are printed and the test reports a skip; a crash or hang still fails it, and so does a
pass (then the list is out of date)."""
import argparse
import json
import os
import re

import numpy as np
import sys
import tempfile
from collections import Counter

from paraview import simple
from paraview.vtk.util.numpy_support import vtk_to_numpy
from paraview.vtk.vtkCommonDataModel import vtkPolyData, vtkCellArray
from paraview.vtk.vtkIOXML import vtkXMLPolyDataWriter

import afm_testing as T


def element_nodes(grid, nodes):
    """The coordinates of every cell's nodes, (cells, nodes, 3), when all cells have `nodes`
    nodes; else None."""
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    cells = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).astype(np.int64)
    sizes = np.diff(vtk_to_numpy(grid.GetCells().GetOffsetsArray()))
    if len(sizes) == 0 or not (sizes == nodes).all():
        return None
    return points[cells.reshape(-1, nodes)]


def corner_dihedral_min(mesh):
    """Each tetrahedron's smallest dihedral angle (degrees) between the planes of its corners."""
    n = mesh.GetCell(0).GetNumberOfPoints() if mesh.GetNumberOfCells() else 4
    x = element_nodes(mesh, n)[:, :4]
    faces = [(1, 2, 3), (0, 2, 3), (0, 1, 3), (0, 1, 2)]
    normals = []
    for a, b, c in faces:
        v = np.cross(x[:, b] - x[:, a], x[:, c] - x[:, a])
        normals.append(v / np.linalg.norm(v, axis=1)[:, None])
    cosines = [-(normals[i] * normals[j]).sum(axis=1) for i in range(4) for j in range(i + 1, 4)]
    return np.degrees(np.arccos(np.clip(np.max(cosines, axis=0), -1, 1)))


def curved_volume(mesh):
    """The volume the 10-node tetrahedra fill: the integral of det J over each element (det J of a
    quadratic tetrahedron is cubic: the 5-point Stroud rule is exact); the corner tetrahedra's for
    linear meshes. meshcheck.py sums corner tetrahedra, which misses the curved boundary's bulge."""
    x = element_nodes(mesh, 10)  # (tets, 10, 3)
    if x is None:
        return None
    # VTK order: corners 0-3, mid-nodes on (0,1), (1,2), (2,0), (0,3), (1,3), (2,3).
    edges = [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)]
    rule = [((0.25, 0.25, 0.25), -4.0 / 5.0)] + [
        (p, 9.0 / 20.0) for p in ((0.5, 1 / 6, 1 / 6), (1 / 6, 0.5, 1 / 6), (1 / 6, 1 / 6, 0.5),
                                  (1 / 6, 1 / 6, 1 / 6))]
    total = 0.0
    for (r, s_, t), w in rule:
        lam = np.array([1 - r - s_ - t, r, s_, t])
        dlam = np.array([[-1, -1, -1], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
        grads = [(4 * lam[i] - 1) * dlam[i] for i in range(4)]
        grads += [4 * (lam[i] * dlam[j] + lam[j] * dlam[i]) for i, j in edges]
        J = np.einsum("tkc,kd->tcd", x, np.array(grads))  # (tets, 3, 3)
        total += w * np.linalg.det(J).sum() / 6.0
    return float(total)


def curved_enclosed_volume(surface, solid_ids):
    """The volume the 6-node triangles of the solids enclose: (1/3) of the integral of x . n over
    each curved triangle (x . (x_u x x_v) is of degree 4: the 6-point Dunavant rule is exact);
    None for linear triangles."""
    x = element_nodes(surface, 6)
    if x is None:
        return None
    x = x[solid_ids >= 0]  # (triangles, 6, 3), VTK quadratic order
    rule = []
    for a, w in ((0.445948490915965, 0.223381589678011), (0.091576213509771, 0.109951743655322)):
        for lam in ((a, a, 1 - 2 * a), (a, 1 - 2 * a, a), (1 - 2 * a, a, a)):
            rule.append((lam, w))
    total = 0.0
    for (l0, l1, l2), w in rule:
        # Shape functions and their derivatives along u = l1, v = l2 (l0 = 1 - u - v).
        n = np.array([l0 * (2 * l0 - 1), l1 * (2 * l1 - 1), l2 * (2 * l2 - 1),
                      4 * l0 * l1, 4 * l1 * l2, 4 * l2 * l0])
        du = np.array([1 - 4 * l0, 4 * l1 - 1, 0, 4 * (l0 - l1), 4 * l2, -4 * l2])
        dv = np.array([1 - 4 * l0, 0, 4 * l2 - 1, -4 * l1, 4 * l1, 4 * (l0 - l2)])
        p, pu, pv = (np.einsum("k,tkc->tc", f, x) for f in (n, du, dv))
        total += 0.5 * w * np.einsum("tc,tc->t", p, np.cross(pu, pv)).sum() / 3.0
    return float(total)


parser = argparse.ArgumentParser()
parser.add_argument("file")
parser.add_argument("--order", type=int, default=2)
parser.add_argument("--min-good-angle-fraction", type=float, default=0.97,
                    help="fraction of surface triangles whose smallest angle is >= 30 degrees")
parser.add_argument("--min-mean-radius-ratio", type=float, default=0.9,
                    help="least mean 2r/R of the surface triangles")
parser.add_argument("--max-volume-error", type=float, default=0.01,
                    help="largest relative difference between the volume the surface encloses "
                         "(its 6-node triangles when quadratic) and the exact B-Rep volume")
parser.add_argument("--corpus", default=T.CORPUS_DIR, help="folder of FILE when it is a name")
parser.add_argument("--reference-volume", type=float, default=None,
                    help="the volume the tetrahedra must fill, within 2%% (the corpus README's)")
parser.add_argument("--no-optimization-check", action="store_true",
                    help="skip the second run without optimization (its min and mean S)")
parser.add_argument("--min-dihedral", type=float, default=0.0,
                    help="smallest dihedral angle allowed in the tetrahedra (degrees)")
args = parser.parse_args()
path = args.file
known_defect = None
if not os.path.isabs(path):
    known_defect = T.known_corpus_defect("pipeline", path)
    path = os.path.join(args.corpus, path)
    if not os.path.exists(path):
        print("corpus file %s absent: skipped" % path)
        sys.exit(T.SKIP)
name = os.path.basename(path)

T.load_plugin(globals())
c = T.Checker()
tmp = tempfile.mkdtemp()
reader = IGESBRepReader(FileName=path)  # noqa: F821
surface = BRepSurfaceMesh(Input=reader, Order=args.order)  # noqa: F821
messages = T.Messages(surface)
surface.UpdatePipeline()
surf = simple.servermanager.Fetch(surface)
c.check(not messages.errors, "%s: surface errors %s" % (name, messages.errors))
solid_ids = vtk_to_numpy(surf.GetCellData().GetArray("SolidId"))
min_angle = vtk_to_numpy(surf.GetCellData().GetArray("MinAngle"))
ratio = vtk_to_numpy(surf.GetCellData().GetArray("NormalizedRadiusRatio"))
good = (min_angle >= 30).mean()
print("%s: %d surface triangles, min angle >= 30 deg: %.2f%%, smallest %.1f deg, mean 2r/R %.3f"
      % (name, surf.GetNumberOfCells(), 100 * good, min_angle.min(), ratio.mean()))
c.check(good >= args.min_good_angle_fraction, "%s: only %.2f%% of triangles have angles >= 30 deg"
        % (name, 100 * good))
c.check(ratio.mean() >= args.min_mean_radius_ratio, "%s: mean 2r/R %.3f < %.3f"
        % (name, ratio.mean(), args.min_mean_radius_ratio))

points = vtk_to_numpy(surf.GetPoints().GetData())
# Each solid's triangles: every edge once in each direction (closed and consistently oriented).
triangles = [[surf.GetCell(i).GetPointId(k) for k in range(3)] for i in range(surf.GetNumberOfCells())]
for sid in sorted(set(solid_ids.tolist()) - {-1}):
    directed = Counter()
    for t, s in zip(triangles, solid_ids):
        if s == sid:
            for k in range(3):
                directed[(t[k], t[(k + 1) % 3])] += 1
    bad = [e for e, n in directed.items() if n != 1 or directed.get((e[1], e[0]), 0) != 1]
    c.check(not bad, "%s: solid %d surface not closed/oriented at %d edges" % (name, sid, len(bad)))

# The linear surface of the solids encloses the exact B-Rep volume (divergence theorem).
enclosed = 0.0
for t, s_ in zip(triangles, solid_ids):
    if s_ >= 0:
        a, b, cc = points[t[0]], points[t[1]], points[t[2]]
        enclosed += a.dot(np.cross(b, cc)) / 6.0
exact = T.field(surf, "Volume")
curved = curved_enclosed_volume(surf, solid_ids)
print("%s: linear surface volume %.6g, curved %s, B-Rep volume %.6g (%+.2f%%)"
      % (name, enclosed, "%.6g" % curved if curved is not None else "-", exact or 0,
         100 * ((curved if curved is not None else enclosed) / exact - 1) if exact else 0))
# What the surface mesh is: the 6-node triangles, whose mid-nodes lie on the CAD surface.
enclosed = curved if curved is not None else enclosed
c.check(exact and abs(enclosed - exact) <= args.max_volume_error * abs(exact),
        "%s: the surface encloses %.6g, the B-Rep volume is %s" % (name, enclosed, exact))

# The boundary the tetrahedra must have: solid triangles, minus the faces two solids share
# from opposite sides (by position: the filter merges points with equal coordinates, so touching
# solids whose face meshes coincide are joined there too).
position = {}
node = [position.setdefault(tuple(p), i) for i, p in enumerate(points.tolist())]
solid_tris = [tuple(t) for t, s in zip(triangles, solid_ids) if s >= 0]
uses = {}
for t, s_ in zip(triangles, solid_ids):
    if s_ >= 0:
        a, b, cc = (node[v] for v in t)
        m = min(range(3), key=lambda k: (a, b, cc)[k])
        ring = (a, b, cc)[m:] + (a, b, cc)[:m]
        uses.setdefault((ring[0],) + tuple(sorted(ring[1:])), []).append((s_, ring[1] < ring[2]))
interface = {k for k, u in uses.items()
             if len(u) == 2 and u[0][0] != u[1][0] and u[0][1] != u[1][1]}
def key_of(t):
    ids = [node[v] for v in t]
    return (min(ids),) + tuple(sorted(ids)[1:])
boundary = [t for t in solid_tris if key_of(t) not in interface]
poly = vtkPolyData()
poly.SetPoints(surf.GetPoints())
cells = vtkCellArray()
for t in boundary:
    cells.InsertNextCell(3, t)
poly.SetPolys(cells)
surface_file = os.path.join(tmp, "surface.vtp")
T.write_xml(vtkXMLPolyDataWriter(), surface_file, poly)

tets = AdvancingFrontTetrahedralize(Input=surface)  # noqa: F821
tet_messages = T.Messages(tets)
tets.UpdatePipeline()
c.check(not tet_messages.errors, "%s: tetrahedralization errors %s" % (name, tet_messages.errors))
# Allowed warnings: faces of no solid are ignored; a curved edge straightened as the last resort;
# solids that overlap or touch along edges only are not joined there (their meshes share no nodes).
allowed = ("no solid", "straightened", " overlap (in brackets", "without a face they share")
c.check(all(any(a in w for a in allowed) for w in tet_messages.warnings),
        "%s: warnings %s" % (name, tet_messages.warnings))
for w in tet_messages.warnings:
    print("warning: " + w.strip().splitlines()[-1])
mesh_file = os.path.join(tmp, "mesh.vtu")
T.save(mesh_file, simple.OutputPort(tets, 0))
mesh = simple.servermanager.Fetch(tets)
c.check(mesh.GetNumberOfCells() > 0, "%s: no tetrahedra" % name)
# The Boundary port: every triangle of every solid once, with its CAD face (a shared face once
# for each of its solids).
boundary_port = simple.servermanager.Fetch(tets, idx=2)
face_ids = vtk_to_numpy(surf.GetCellData().GetArray("FaceId"))
wanted = Counter((int(s_), int(f)) for s_, f in zip(solid_ids, face_ids) if s_ >= 0)
got = Counter(zip(vtk_to_numpy(boundary_port.GetCellData().GetArray("SolidId")).tolist(),
                  vtk_to_numpy(boundary_port.GetCellData().GetArray("FaceId")).tolist()))
c.check(got == wanted, "%s: Boundary port has %d triangles (%d (solid, face) pairs differ), the "
        "solids' surfaces %d" % (name, boundary_port.GetNumberOfCells(),
                                 len(set(got.items()) ^ set(wanted.items())), sum(wanted.values())))
report = T.meshcheck(mesh_file, surface_file)
if report is not None and "quality" not in report:
    c.check(False, "%s: meshcheck could not measure the mesh: %s" % (name, report.get("error")))
elif report is not None:
    c.check(report["ok"], "%s: meshcheck: %s" % (name, json.dumps(report)[:3000]))
    c.check(report.get("array_max_abs_diff", 1.0) < 1e-9, "%s: S differs from meshcheck's" % name)
    q = report["quality"]
    # A solid with a wall the surface mesher warned about (thinner than two minimum-size
    # elements) is meshed across it by single elements: the angle bound is waived in that solid
    # only, as the issue allows; every other solid's tets are held to it.
    thin = sorted({int(m) for w in messages.warnings
                   for m in re.findall(r"solid (\d+) has a wall about", w)})
    dihedral = corner_dihedral_min(mesh)
    held = ~np.isin(vtk_to_numpy(mesh.GetCellData().GetArray("SolidId")), thin)
    if thin:
        print("%s: min dihedral not checked in solid(s) %s, warned of thin walls (%.2f deg there)"
              % (name, thin, dihedral[~held].min() if (~held).any() else 180))
    if held.any():
        c.check(dihedral[held].min() >= args.min_dihedral, "%s: min dihedral %.2f deg < %g"
                % (name, dihedral[held].min(), args.min_dihedral))
    if args.reference_volume:
        curved = curved_volume(mesh)
        filled = curved if curved is not None else report["volume_tets"]
        error = filled / args.reference_volume - 1
        print("%s: the tets fill %.6g (corner tets %.6g), reference volume %.6g (%+.2f%%)"
              % (name, filled, report["volume_tets"], args.reference_volume, 100 * error))
        c.check(abs(error) <= 0.02, "%s: the tets fill %.6g, the reference volume is %.6g"
                % (name, filled, args.reference_volume))
    print("%s: %d tets (order %d), mean S %.3f, min S %.3f, S>=0.8 %.1f%%, min dihedral %.2f, "
          "volume rel. diff %.2g" % (name, report["tets"], report["order"], q["S_mean"], q["S_min"],
                                     100 * q["S_frac_ge_0.8"], q["dihedral_min_deg"],
                                     report["volume_rel_diff"]))
if mesh.GetNumberOfCells() and mesh.GetCellType(0) == 24:  # 10-node: none inverted anywhere (exact det J bounds)
    c.check(T.field(mesh, "InvalidCurvedElements") == 0, "%s: inverted 10-node elements" % name)
    c.check(mesh.GetCellData().GetArray("ScaledJacobian").GetRange()[0] > 0,
            "%s: a 10-node element with scaled Jacobian <= 0" % name)

# Optimization (on by default) never lowers the worst S of the advancing front's mesh, and it
# raises the mean; the surface nodes staying put is the boundary = surface check above.
if args.no_optimization_check:
    c.close(known_defect=known_defect)
plain = AdvancingFrontTetrahedralize(Input=surface, Optimize=0)  # noqa: F821
plain.UpdatePipeline()
unoptimized = simple.servermanager.Fetch(plain)
for key in ("MinNormalizedRadiusRatio", "MeanNormalizedRadiusRatio"):
    print("%s: %s without optimization %.4f, with %.4f" % (name, key, T.field(unoptimized, key),
                                                          T.field(mesh, key)))
c.check(T.field(mesh, "MinNormalizedRadiusRatio") >= T.field(unoptimized, "MinNormalizedRadiusRatio"),
        "%s: optimization lowered the worst S" % name)
c.check(T.field(mesh, "MeanNormalizedRadiusRatio") > T.field(unoptimized, "MeanNormalizedRadiusRatio"),
        "%s: optimization did not raise the mean S" % name)
c.close(known_defect=known_defect)
