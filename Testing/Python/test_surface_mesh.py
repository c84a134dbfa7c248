"""pvpython: B-Rep Surface Mesh specifics: 6-node triangles with every node on the exact
geometry (sphere, cylinder, torus), Order 1, a face shared by two solids meshed once and used
by both with opposite orientations, size properties, and a clean error on input without a B-Rep."""
import math
import os

import numpy as np
from paraview import simple
from paraview.vtk.util.numpy_support import vtk_to_numpy

import afm_testing as T

T.load_plugin(globals())
c = T.Checker()


def mesh(model, **props):
    reader = IGESBRepReader(FileName=os.path.join(T.DATA_DIR, model))  # noqa: F821
    surface = BRepSurfaceMesh(Input=reader, **props)  # noqa: F821
    msgs = T.Messages(surface)
    surface.UpdatePipeline()
    c.check(not msgs.errors, "%s: errors %s" % (model, msgs.errors))
    return simple.servermanager.Fetch(surface)


# Sphere of radius 5 at the origin: corners and mid-nodes on the sphere.
s = mesh("sphere.igs")
pts = vtk_to_numpy(s.GetPoints().GetData())
r = np.linalg.norm(pts, axis=1)
c.check(s.GetCellType(0) == 22, "sphere: cell type %d, expected quadratic triangle" % s.GetCellType(0))
c.check(abs(r - 5).max() < 1e-6, "sphere: nodes off the surface by %g" % abs(r - 5).max())

# Cylinder r 5, h 10 on the z axis: every node on the side, the top or the bottom.
cyl = mesh("cylinder.igs")
p = vtk_to_numpy(cyl.GetPoints().GetData())
rho = np.hypot(p[:, 0], p[:, 1])
off = np.minimum(np.minimum(abs(rho - 5), abs(p[:, 2])), abs(p[:, 2] - 10))
c.check(off.max() < 1e-6, "cylinder: nodes off the surface by %g" % off.max())
# Mid-nodes of side triangles bulge: some mid-node lies on the circle between two corners.
c.check((abs(rho - 5) < 1e-6).sum() > 0, "cylinder: no node on the side")

# Torus R 10, r 3.
tor = mesh("torus.igs")
p = vtk_to_numpy(tor.GetPoints().GetData())
d = np.hypot(np.hypot(p[:, 0], p[:, 1]) - 10, p[:, 2])
c.check(abs(d - 3).max() < 1e-6, "torus: nodes off the surface by %g" % abs(d - 3).max())

# Order 1 and a smaller ElementSize: linear triangles, more of them.
coarse = mesh("cube.igs", Order="Linear (3-node)", ElementSize=2.0)
fine = mesh("cube.igs", Order="Linear (3-node)", ElementSize=1.0)
c.check(coarse.GetCellType(0) == 5, "Order 1: cell type %d" % coarse.GetCellType(0))
ratio = fine.GetNumberOfCells() / max(1, coarse.GetNumberOfCells())
c.check(3.0 < ratio < 5.5, "halving ElementSize multiplied triangles by %.2f (expected ~4)" % ratio)
# On planar faces the median edge length is within 20% of ElementSize.
edge = []
for i in range(coarse.GetNumberOfCells()):
    cell = coarse.GetCell(i)
    p3 = [np.array(coarse.GetPoint(cell.GetPointId(k))) for k in range(3)]
    edge += [np.linalg.norm(p3[k] - p3[(k + 1) % 3]) for k in range(3)]
c.check(abs(np.median(edge) - 2.0) <= 0.4, "ElementSize 2: median edge %.3f" % np.median(edge))

# Order 1 and Order 2 of the same model have the same corner nodes.
def corners(data):
    found = set()
    for i in range(data.GetNumberOfCells()):
        cell = data.GetCell(i)
        found.update(tuple(np.round(data.GetPoint(cell.GetPointId(k)), 9)) for k in range(3))
    return found


quadratic = mesh("cube.igs", ElementSize=2.0)
c.check(corners(quadratic) == corners(coarse), "Order 1 and Order 2 corner nodes differ")
c.check(quadratic.GetNumberOfCells() == coarse.GetNumberOfCells(), "Order changes the triangle count")

# Curvature refinement: the hole of box_with_hole (radius 4) gets about CurvatureElements segments.
def hole_segments(curvature):
    m = mesh("box_with_hole.igs", Order="Linear (3-node)", ElementSize=20.0, CurvatureElements=curvature)
    p = vtk_to_numpy(m.GetPoints().GetData())
    on_circle = (abs(np.hypot(p[:, 0] - 10, p[:, 1] - 10) - 4) < 1e-6) & (abs(p[:, 2] - 10) < 1e-6)
    return int(on_circle.sum())


n12, n24 = hole_segments(12), hole_segments(24)
c.check(10 <= n12 <= 16 and 20 <= n24 <= 30, "hole segments %d (12/turn), %d (24/turn)" % (n12, n24))

# Two boxes sharing a face: the shared face's triangles appear once per solid, on the same
# nodes, with opposite orientations.
tb = mesh("two_boxes.igs", Order="Linear (3-node)")
sid = vtk_to_numpy(tb.GetCellData().GetArray("SolidId"))
fid = vtk_to_numpy(tb.GetCellData().GetArray("FaceId"))
tris = [tuple(tb.GetCell(i).GetPointId(k) for k in range(3)) for i in range(tb.GetNumberOfCells())]
shared = set(fid[sid == 0]) & set(fid[sid == 1])
c.check(len(shared) == 1, "two_boxes: faces in both solids: %s" % shared)
if len(shared) == 1:
    f = shared.pop()
    in0 = {frozenset(t): t for t, s_, f_ in zip(tris, sid, fid) if s_ == 0 and f_ == f}
    in1 = {frozenset(t): t for t, s_, f_ in zip(tris, sid, fid) if s_ == 1 and f_ == f}
    c.check(set(in0) == set(in1) and len(in0) > 0, "two_boxes: shared face not on the same nodes")
    def same_orientation(a, b):
        i = b.index(a[0])
        return (b[(i + 1) % 3], b[(i + 2) % 3]) == (a[1], a[2])
    flips = [not same_orientation(in0[k], in1[k]) for k in in0 if k in in1]
    c.check(flips and all(flips), "two_boxes: shared face not oppositely oriented")

# Input without a B-Rep: a clean error.
bad = BRepSurfaceMesh(Input=simple.Sphere())  # noqa: F821
msgs = T.Messages(bad)
bad.UpdatePipeline()
c.check(any("BRep" in e for e in msgs.errors), "no error for input without a B-Rep: %s" % msgs.errors)
c.close()
