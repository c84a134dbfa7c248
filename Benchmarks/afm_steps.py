"""Our mesher's steps for the benchmarks, one step per pvpython process (so each run's peak
memory is its own). Prints one JSON line with the measurements.

    pvpython afm_steps.py surface MODEL.igs --element-size H --out PREFIX
        linear BRepSurfaceMesh of the model: PREFIX.vtu (for our tetrahedralizer and meshcheck),
        PREFIX.stl (for gmsh) and PREFIX.smesh (for TetGen), the same triangles in all three
    pvpython afm_steps.py volume SURFACE.vtu [--element-size H] --out MESH.vtu
        AdvancingFrontTetrahedralize on that surface; seconds are the filter's own
        SecondsVolumeMeshing, memory the process's peak RSS before and after the volume step
    pvpython afm_steps.py pipeline MODEL.igs --out MESH.vtu
        reader -> surface -> tetrahedralize at default settings except Order 1 (linear, as the
        peers' meshes), writing the tet mesh and its surface (MESH_surface.vtu)
    pvpython afm_steps.py cad FILE --out MESH.vtu
        what afm-mesh does at default settings (10-node): reader (no display tessellation) ->
        surface -> tetrahedralize, each stage timed, every error and warning kept
"""
import argparse
import json
import os
import resource
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib as bl  # noqa: E402


def peak_rss_kb():
    """This process's peak resident memory so far (KB, Linux)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


class Errors:
    """Collects the error messages a proxy's algorithm reports."""

    def __init__(self, proxy):
        from paraview.vtk.vtkCommonCore import vtkCommand, VTK_STRING
        from paraview.vtk.util.misc import calldata_type
        self.messages, self.warnings = [], []

        @calldata_type(VTK_STRING)
        def on_error(obj, event, text):
            self.messages.append(text.split("): ", 1)[-1].strip()[:300])

        @calldata_type(VTK_STRING)
        def on_warning(obj, event, text):
            self.warnings.append(text.split("): ", 1)[-1].strip()[:300])
        proxy.GetClientSideObject().AddObserver(vtkCommand.ErrorEvent, on_error)
        proxy.GetClientSideObject().AddObserver(vtkCommand.WarningEvent, on_warning)


def arrays(mesh, corners):
    """Points and the first `corners` node ids of every cell, as numpy arrays."""
    from paraview.vtk.util.numpy_support import vtk_to_numpy
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    offsets = vtk_to_numpy(mesh.GetCells().GetOffsetsArray())
    conn = vtk_to_numpy(mesh.GetCells().GetConnectivityArray())
    sizes = np.diff(offsets)
    keep = sizes >= corners
    return points, conn[offsets[:-1][keep, None] + np.arange(corners)]


def surface_forced(mesh, surface):
    """Tets whose shape the surface mesh forces (all four nodes on the fixed surface: no node of
    theirs may move), their count and worst S with the worst surface triangle among their faces
    (2r/R), and the worst S of all other tets."""
    from paraview.vtk.util.numpy_support import vtk_to_numpy
    _, tets = arrays(mesh, 4)
    s = vtk_to_numpy(mesh.GetCellData().GetArray("NormalizedRadiusRatio"))[:len(tets)]
    on_surface = vtk_to_numpy(mesh.GetPointData().GetArray("InputPointId")) >= 0
    forced = on_surface[tets].all(axis=1)
    out = {"forced_tets": int(forced.sum()),
           "min_s_unforced": float(s[~forced].min()) if (~forced).any() else None}
    if forced.any():
        worst = int(np.flatnonzero(forced)[np.argmin(s[forced])])
        out["min_s_forced"] = float(s[worst])
        # The worst input triangle among the worst forced tet's faces that lie on the surface.
        input_ids = vtk_to_numpy(mesh.GetPointData().GetArray("InputPointId"))
        ratio = vtk_to_numpy(surface.GetCellData().GetArray("NormalizedRadiusRatio"))
        _, triangles = arrays(surface, 3)
        index = {tuple(sorted(t)): k for k, t in enumerate(triangles.tolist())}
        corners = [int(input_ids[n]) for n in tets[worst]]
        faces = [tuple(sorted(corners[:i] + corners[i + 1:])) for i in range(4)]
        found = [ratio[index[f]] for f in faces if f in index]
        out["worst_forced_triangle"] = float(min(found)) if found else None
    return out


def write_surface_files(prefix, points, triangles):
    """The same triangles as ASCII STL in full precision (gmsh) and TetGen .smesh."""
    with open(prefix + ".stl", "w") as f:
        f.write("solid afm\n")
        for a, b, c in points[triangles]:
            f.write(" facet normal 0 0 0\n  outer loop\n"
                    "   vertex %.17g %.17g %.17g\n   vertex %.17g %.17g %.17g\n"
                    "   vertex %.17g %.17g %.17g\n  endloop\n endfacet\n" % (*a, *b, *c))
        f.write("endsolid afm\n")
    with open(prefix + ".smesh", "w") as f:
        f.write("%d 3 0 0\n" % len(points))
        np.savetxt(f, np.column_stack([np.arange(len(points)), points]), fmt="%d %.17g %.17g %.17g")
        f.write("%d 0\n" % len(triangles))
        np.savetxt(f, np.column_stack([np.full(len(triangles), 3), triangles]), fmt="%d")
        f.write("0\n0\n")


def save_vtu(simple, proxy, path):
    simple.SaveData(path, proxy=proxy, DataMode="Binary", CompressorType="None")


def surface(simple, args):
    reader = simple.IGESBRepReader(FileName=os.path.abspath(args.input))
    reader.UpdatePipeline()
    mesh = simple.BRepSurfaceMesh(Input=reader, Order=1, ElementSize=args.element_size)
    errors = Errors(mesh)
    start = time.time()
    mesh.UpdatePipeline()
    seconds = time.time() - start
    data = simple.servermanager.Fetch(mesh)
    if errors.messages or data.GetNumberOfCells() == 0:
        return {"error": "; ".join(errors.messages) or "no triangles"}
    save_vtu(simple, mesh, args.out + ".vtu")
    points, triangles = arrays(data, 3)
    write_surface_files(args.out, points, triangles)
    return {"triangles": len(triangles), "points": len(points), "seconds": seconds}


def volume(simple, args):
    reader = simple.XMLUnstructuredGridReader(FileName=[os.path.abspath(args.input)])
    reader.UpdatePipeline()
    tets = simple.AdvancingFrontTetrahedralize(Input=reader, ElementSize=args.element_size,
                                               NumberOfThreads=args.threads)
    errors = Errors(tets)
    before = peak_rss_kb()
    start = time.time()
    tets.UpdatePipeline()
    wall = time.time() - start
    after = peak_rss_kb()
    data = simple.servermanager.Fetch(tets)
    fd = data.GetFieldData()
    result = {"rss_before_kb": before, "rss_after_kb": after, "wall": wall,
              "tets": int(fd.GetArray("NumberOfElements").GetValue(0)) if fd.GetArray("NumberOfElements") else 0,
              "seconds": fd.GetArray("SecondsVolumeMeshing").GetValue(0) if fd.GetArray("SecondsVolumeMeshing") else wall}
    for key, name in (("front_seconds", "SecondsAdvancingFront"),
                      ("optimization_seconds", "SecondsOptimization")):
        if fd.GetArray(name):
            result[key] = fd.GetArray(name).GetValue(0)
    if errors.messages:
        result["error"] = "; ".join(errors.messages)
    elif args.out:
        save_vtu(simple, tets, args.out)
    return result


def pipeline(simple, args):
    reader = simple.IGESBRepReader(FileName=os.path.abspath(args.input))
    reader.UpdatePipeline()
    surf = simple.BRepSurfaceMesh(Input=reader, Order=1)
    surf_errors = Errors(surf)
    start = time.time()
    surf.UpdatePipeline()
    t_surface = time.time() - start
    surf_data = simple.servermanager.Fetch(surf)
    if surf_errors.messages:
        return {"error": "surface: " + "; ".join(surf_errors.messages)}
    base = os.path.splitext(args.out)[0]
    save_vtu(simple, surf, base + "_surface.vtu")
    tets = simple.AdvancingFrontTetrahedralize(Input=surf)
    errors = Errors(tets)
    start = time.time()
    tets.UpdatePipeline()
    t_volume = time.time() - start
    result = {"triangles": surf_data.GetNumberOfCells(), "surface_seconds": t_surface,
              "volume_seconds": t_volume,
              "element_size": surf_data.GetFieldData().GetArray("ElementSizeUsed").GetValue(0)}
    if errors.messages:
        result["error"] = "; ".join(errors.messages)
        return result
    data = simple.servermanager.Fetch(tets)
    result.update(surface_forced(data, surf_data))
    fd = data.GetFieldData()
    for key, name in (("front_seconds", "SecondsAdvancingFront"),
                      ("optimization_seconds", "SecondsOptimization")):
        if fd.GetArray(name):
            result[key] = fd.GetArray(name).GetValue(0)
    save_vtu(simple, tets, args.out)
    return result


def cad(simple, args):
    """Default settings, Order 2, each stage timed; errors and warnings of every stage."""
    result = {"errors": [], "warnings": []}
    stages = []
    reader = simple.IGESBRepReader(FileName=os.path.abspath(args.input), DisplayTessellation=0)
    stages.append(("read", reader))
    surf = simple.BRepSurfaceMesh(Input=reader)
    stages.append(("surface", surf))
    tets = simple.AdvancingFrontTetrahedralize(Input=surf)
    stages.append(("volume", tets))
    for name, proxy in stages:
        errors = Errors(proxy)
        start = time.time()
        proxy.UpdatePipeline()
        result[name + "_seconds"] = time.time() - start
        result["warnings"] += errors.warnings
        if errors.messages:
            result["errors"] += ["%s: %s" % (name, m) for m in errors.messages]
            return result
        data = simple.servermanager.Fetch(proxy)
        if name == "read":
            fd = data.GetFieldData()
            result["solids"] = fd.GetArray("NumberOfSolids").GetValue(0)
            result["brep_volume"] = fd.GetArray("Volume").GetValue(0)
            result["unit"] = fd.GetAbstractArray("LengthUnit").GetValue(0)
        elif name == "surface":
            result["triangles"] = data.GetNumberOfCells()
            result["element_size"] = data.GetFieldData().GetArray("ElementSizeUsed").GetValue(0)
        else:
            fd = data.GetFieldData()
            result["tets"] = data.GetNumberOfCells()
            for key in ("InvalidCurvedElements", "StraightenedBoundaryEdges"):
                if fd.GetArray(key):
                    result[key] = fd.GetArray(key).GetValue(0)
    save_vtu(simple, tets, args.out)
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("step", choices=("surface", "volume", "pipeline", "cad"))
    parser.add_argument("input")
    parser.add_argument("--element-size", type=float, default=0.0)
    parser.add_argument("--out", default="")
    parser.add_argument("--threads", type=int, default=1,
                        help="NumberOfThreads of the volume step (default 1; 0: one per core)")
    args = parser.parse_args()
    from paraview import simple
    simple.LoadPlugin(bl.PLUGIN, ns=simple.__dict__)
    steps = {"surface": surface, "volume": volume, "pipeline": pipeline, "cad": cad}
    result = steps[args.step](simple, args)
    print("AFM_RESULT " + json.dumps(result), flush=True)


if __name__ == "__main__":
    main()
