"""pvpython: Advancing Front Tetrahedralize on surfaces built from ParaView sources (a sphere,
a box, a two-shell hollow sphere, an STL file, a quadratic sphere), each checked by the
independent meshcheck.py; solids touching along an edge or overlapping; the histogram port and
summary; empty, open and non-triangle input."""
import json
import math
import os
import tempfile

from paraview import simple
from paraview.vtk.vtkCommonCore import vtkPoints
from paraview.vtk.vtkCommonDataModel import vtkUnstructuredGrid, VTK_QUADRATIC_TRIANGLE
from paraview.vtk.vtkIOXML import vtkXMLUnstructuredGridWriter

import afm_testing as T

T.load_plugin(globals())
c = T.Checker()
tmp = tempfile.mkdtemp()
def mesh_and_check(name, surface_proxy, expect_order):
    surf_file = os.path.join(tmp, name + "_surface.vtu" if expect_order == 2 else name + "_surface.vtp")
    T.save(surf_file, surface_proxy)
    tets = AdvancingFrontTetrahedralize(Input=surface_proxy)  # noqa: F821
    msgs = T.Messages(tets)
    tets.UpdatePipeline()
    mesh_file = os.path.join(tmp, name + ".vtu")
    T.save(mesh_file, simple.OutputPort(tets, 0))
    data = simple.servermanager.Fetch(tets)
    c.check(not msgs.errors, "%s: errors %s" % (name, msgs.errors))
    n = data.GetNumberOfCells()
    c.check(n > 0, "%s: no tetrahedra" % name)
    for array in ("NormalizedRadiusRatio", "MinDihedralAngle", "MaxDihedralAngle", "Volume",
                  "Operator", "Optimized", "SolidId"):
        c.check(data.GetCellData().GetArray(array) is not None, "%s: no %s array" % (name, array))
    c.check(data.GetCellData().GetArray("ScaledJacobian") is not None, "%s: no ScaledJacobian" % name)
    c.check(data.GetCellType(0) == (24 if expect_order == 2 else 10), "%s: cell type %d" % (name, data.GetCellType(0)))
    c.check(T.field(data, "NumberOfElements") == n, "%s: summary count" % name)
    report = T.meshcheck(mesh_file, surf_file)
    if report is not None:
        c.check(report["ok"], "%s: meshcheck failed: %s" % (name, json.dumps(report)[:2000]))
        c.check(report.get("array_max_abs_diff", 1) < 1e-9, "%s: our S differs from meshcheck's" % name)
        print("%s: %d tets, mean S %.3f, min S %.3f, S>=0.8 %.1f%%, min dihedral %.1f" % (
            name, n, report["quality"]["S_mean"], report["quality"]["S_min"],
            100 * report["quality"]["S_frac_ge_0.8"], report["quality"]["dihedral_min_deg"]))
    return tets, data


# A sphere and a box, triangulated by ParaView.
sphere = simple.Clean(Input=simple.Triangulate(Input=simple.Sphere(ThetaResolution=24, PhiResolution=16)))
tets, data = mesh_and_check("sphere", sphere, 1)

# The histogram port: ten bins of 0.1 whose counts add up to the element count.
hist_port = simple.servermanager.Fetch(tets, idx=1)
c.check(hist_port.GetNumberOfRows() == 10, "histogram rows %d" % hist_port.GetNumberOfRows())
total = sum(hist_port.GetColumnByName("Count").GetValue(i) for i in range(10))
c.check(total == data.GetNumberOfCells(), "histogram counts %d != %d tets" % (total, data.GetNumberOfCells()))

box = simple.Clean(Input=simple.Triangulate(Input=simple.Box(XLength=2, YLength=1, ZLength=1)))
# A box with only its 12 corner triangles would give trivial tets: subdivide first.
box = simple.Clean(Input=simple.LoopSubdivision(Input=box, NumberofSubdivisions=3))
mesh_and_check("box", box, 1)

# Hollow sphere: two shells of one solid (the inner one reversed, so the material is between).
outer = simple.Clean(Input=simple.Triangulate(Input=simple.Sphere(Radius=1.0, ThetaResolution=24, PhiResolution=16)))
inner = simple.ReverseSense(Input=simple.Clean(Input=simple.Triangulate(
    Input=simple.Sphere(Radius=0.5, ThetaResolution=16, PhiResolution=10))))
hollow = simple.Clean(Input=simple.AppendGeometry(Input=[outer, inner]))
mesh_and_check("hollow_sphere", hollow, 1)

# An STL round trip (points repeated per triangle in the file; merged by the filter).
stl = os.path.join(tmp, "sphere.stl")
simple.SaveData(stl, proxy=sphere)
stl_reader = simple.STLReader(FileNames=[stl])
mesh_and_check("stl_sphere", stl_reader, 1)

# Quadratic triangles: a sphere whose mid-nodes sit on the true sphere gives 10-node tets.
lin = simple.servermanager.Fetch(sphere)
pts = vtkPoints()
pts.DeepCopy(lin.GetPoints())
grid = vtkUnstructuredGrid()
mids = {}
grid.Allocate(lin.GetNumberOfCells())
for cid in range(lin.GetNumberOfCells()):
    ids = [lin.GetCell(cid).GetPointId(k) for k in range(3)]
    cell = list(ids)
    for e in range(3):
        a, b = sorted((ids[e], ids[(e + 1) % 3]))
        if (a, b) not in mids:
            pa, pb = lin.GetPoint(a), lin.GetPoint(b)
            m = [(pa[k] + pb[k]) / 2 for k in range(3)]
            r = math.sqrt(sum(x * x for x in m))
            mids[(a, b)] = pts.InsertNextPoint([0.5 * x / r for x in m])
        cell.append(mids[(a, b)])
    grid.InsertNextCell(VTK_QUADRATIC_TRIANGLE, 6, cell)
grid.SetPoints(pts)
quad_file = os.path.join(tmp, "quadratic_sphere_input.vtu")
T.write_xml(vtkXMLUnstructuredGridWriter(), quad_file, grid)
quad = simple.XMLUnstructuredGridReader(FileName=[quad_file])
tets, data = mesh_and_check("quadratic_sphere", quad, 2)
sj = data.GetCellData().GetArray("ScaledJacobian").GetRange()
c.check(sj[0] > 0, "inverted 10-node elements: min scaled Jacobian %g" % sj[0])

# Optimization (default on) raises the worst and the mean S of the sphere without touching
# its surface, against the same run with Optimize off.
plain = AdvancingFrontTetrahedralize(Input=sphere, Optimize=0)  # noqa: F821
plain.UpdatePipeline()
optimized = AdvancingFrontTetrahedralize(Input=sphere)  # noqa: F821
optimized.UpdatePipeline()
p_data, o_data = simple.servermanager.Fetch(plain), simple.servermanager.Fetch(optimized)
c.check(T.field(o_data, "MinNormalizedRadiusRatio") >= T.field(p_data, "MinNormalizedRadiusRatio"),
        "optimization lowered the worst S")
c.check(T.field(o_data, "MeanNormalizedRadiusRatio") > T.field(p_data, "MeanNormalizedRadiusRatio"),
        "optimization did not raise the mean S")
flags = o_data.GetCellData().GetArray("Optimized").GetRange()
# 1 where optimization moved a node of the tet or made it (on a small sphere that can be all).
c.check(flags[1] == 1.0 and flags[0] in (0.0, 1.0), "Optimized flags %s" % (flags,))
c.check(p_data.GetCellData().GetArray("Optimized").GetRange()[1] == 0, "flags set without optimization")

# Order = Linear on quadratic input gives 4-node tets.
lin_tets = AdvancingFrontTetrahedralize(Input=quad, Order="Linear (4-node)")  # noqa: F821
lin_tets.UpdatePipeline()
c.check(simple.servermanager.Fetch(lin_tets).GetCellType(0) == 10, "Order=Linear ignored")

# Bad input: an open surface and a non-triangle surface give clear errors, then a good run works.
open_surface = simple.Clean(Input=simple.Triangulate(Input=simple.Plane(XResolution=4, YResolution=4)))
bad = AdvancingFrontTetrahedralize(Input=open_surface)  # noqa: F821
msgs = T.Messages(bad)
bad.UpdatePipeline()
c.check(any("edge" in e.lower() for e in msgs.errors), "open surface: %s" % msgs.errors)
quads = simple.Plane(XResolution=2, YResolution=2)
bad2 = AdvancingFrontTetrahedralize(Input=quads)  # noqa: F821
msgs2 = T.Messages(bad2)
bad2.UpdatePipeline()
c.check(any("not a triangle" in e for e in msgs2.errors), "quad input: %s" % msgs2.errors)
bad2.Input = sphere
msgs2.clear()
bad2.UpdatePipeline()
c.check(not msgs2.errors and simple.servermanager.Fetch(bad2).GetNumberOfCells() > 0,
        "a good surface after a bad one failed")

# Solids that touch along an edge only, or overlap, are not joined there: the tets' boundary
# stays edge-manifold (meshcheck) and a warning says so. Cubes with 4 x 4 squares per side.
# `solids` gives each cube's SolidId (default its index), FaceId = 6 * index + 2 * axis + side;
# the faces in `left_out` (FaceIds) are not written.
def cube_solids(offsets, solids=None, left_out=()):
    from paraview.vtk.vtkCommonCore import vtkIntArray
    from paraview.vtk.vtkCommonDataModel import vtkPolyData, vtkCellArray
    points, polys, solid_ids, face_ids = vtkPoints(), vtkCellArray(), vtkIntArray(), vtkIntArray()
    solid_ids.SetName("SolidId")
    face_ids.SetName("FaceId")
    n = 4
    for index, (ox, oy, oz) in enumerate(offsets):
        solid = solids[index] if solids else index
        for axis in range(3):
            for side in (0, 1):
                face = 6 * index + 2 * axis + side
                if face in left_out:
                    continue
                base = points.GetNumberOfPoints()
                for i in range(n + 1):
                    for j in range(n + 1):
                        p = [0.0, 0.0, 0.0]
                        p[axis], p[(axis + 1) % 3], p[(axis + 2) % 3] = side, i / n, j / n
                        points.InsertNextPoint(p[0] + ox, p[1] + oy, p[2] + oz)
                for i in range(n):
                    for j in range(n):
                        a, b = base + i * (n + 1) + j, base + (i + 1) * (n + 1) + j
                        quad = [(a, b, b + 1), (a, b + 1, a + 1)]
                        for t in quad:
                            polys.InsertNextCell(3, t if side else (t[0], t[2], t[1]))
                            solid_ids.InsertNextValue(solid)
                            face_ids.InsertNextValue(face)
    poly = vtkPolyData()
    poly.SetPoints(points)
    poly.SetPolys(polys)
    poly.GetCellData().AddArray(solid_ids)
    poly.GetCellData().AddArray(face_ids)
    producer = simple.TrivialProducer()
    producer.GetClientSideObject().SetOutput(poly)
    return producer


for name, offsets, words in (("edge_contact", [(0, 0, 0), (1, 1, 0)], "without a face they share"),
                             ("coincident", [(0, 0, 0), (0, 0, 0)], "overlap")):
    solids = cube_solids(offsets)
    contact = AdvancingFrontTetrahedralize(Input=solids)  # noqa: F821
    msgs4 = T.Messages(contact)
    contact.UpdatePipeline()
    c.check(any(words in w for w in msgs4.warnings), "%s: warnings %s" % (name, msgs4.warnings))
    mesh_file = os.path.join(tmp, name + ".vtu")
    T.save(mesh_file, simple.OutputPort(contact, 0))
    report = T.meshcheck(mesh_file)
    if report is not None:
        c.check(report["ok"], "%s: meshcheck failed: %s" % (name, json.dumps(report)[:2000]))
        c.check(abs(report["volume_tets"] - 2) < 1e-9, "%s: volume %s" % (name, report["volume_tets"]))

# Faces of no solid (SolidId < 0): with no solid at all, an error that says so and names the
# faces and where they are open (a cube without its face 5: the 16 segments around the hole);
# beside a solid, the solid is meshed and a warning names them.
for name, solids, left_out in (("open_only", [-1], (5,)), ("open_beside_a_solid", [0, -1], (11,))):
    faces = cube_solids([(0, 0, 0), (2, 0, 0)][:len(solids)], solids, left_out)
    tets = AdvancingFrontTetrahedralize(Input=faces)  # noqa: F821
    msgs5 = T.Messages(tets)
    tets.UpdatePipeline()
    messages = msgs5.errors if name == "open_only" else msgs5.warnings
    expected = ["faces 0, 1, 2, 3 and 4, open along 16 mesh edges (one near ("] \
        if name == "open_only" else ["faces 6, 7, 8, 9 and 10, open along 16 mesh edges"]
    if name == "open_only":
        expected.append("no closed solid to fill")
    c.check(len(messages) == 1 and all(e in messages[0] for e in expected),
            "%s: expected %s in one message, got errors %s warnings %s"
            % (name, expected, msgs5.errors, msgs5.warnings))
    cells = simple.servermanager.Fetch(tets).GetNumberOfCells()
    c.check((cells == 0) == (name == "open_only"), "%s: %d tets" % (name, cells))

# Empty input: empty output, no error.
empty = simple.Clip(Input=sphere, ClipType="Plane", Invert=0)
empty.ClipType.Origin = [10, 0, 0]
empty.ClipType.Normal = [1, 0, 0]
et = AdvancingFrontTetrahedralize(Input=empty)  # noqa: F821
msgs3 = T.Messages(et)
et.UpdatePipeline()
c.check(not msgs3.errors and simple.servermanager.Fetch(et).GetNumberOfCells() == 0,
        "empty input: errors %s" % msgs3.errors)
c.close()
