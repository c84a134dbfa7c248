"""Surface-mesh quality of our B-Rep Surface Mesh beside gmsh 2D, on every Data model.

Run with pvpython (it loads the plugin):

    pvpython Benchmarks/surface_quality.py [--models cube,sphere] [--divisions 40,80]

For each model, first at our filter's default settings (h = the ElementSizeUsed it reports),
then at each explicit size h = bounding-box diagonal / D (D = 40 by default), it meshes the B-Rep
IGES file with our filter and with gmsh -2 (Mesh.Algorithm 1 MeshAdapt and 6 Frontal-Delaunay)
at the same settings: largest size h, smallest h/100, 12 elements per 2*pi of curvature (ours: ElementSize, MinElementSize,
CurvatureElements; gmsh: -clmax, -clmin, Mesh.MeshSizeFromCurvature). The quality of every tool's
triangles is computed here by the same code (benchlib.triangle_quality, corner nodes only):
fraction with minimum angle >= 30 deg, minimum angle, number below 15 deg, mean 2r/R.
Seconds: ours is the surface filter's update (edges and faces, reader excluded); gmsh's is its
own reported wall time of the 1D plus 2D steps (file loading excluded).
Last, a speed table: ours and gmsh Frontal-Delaunay on --speed-model at a size giving about
100k triangles. Writes Benchmarks/results/surface_quality.md.
"""
import argparse
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib as bl  # noqa: E402

GMSH_ALGORITHMS = ((1, "gmsh MeshAdapt"), (6, "gmsh Frontal-Delaunay"))
CURVATURE_ELEMENTS = 12
MIN_SIZE_RATIO = 0.01
SPEED_TRIANGLES = 100_000


def our_surface(simple, model, h, order=2):
    """Meshes the model with IGESBRepReader -> BRepSurfaceMesh at size h, or at the filter's
    defaults when h is None; returns (stats or failure text, the size it used)."""
    from paraview.vtk.util.numpy_support import vtk_to_numpy
    reader = simple.IGESBRepReader(FileName=os.path.join(bl.DATA, model + ".igs"))
    reader.UpdatePipeline()
    if h is None:
        surface = simple.BRepSurfaceMesh(Input=reader, Order=order)
    else:
        surface = simple.BRepSurfaceMesh(Input=reader, Order=order, ElementSize=h,
                                         MinElementSize=MIN_SIZE_RATIO * h,
                                         CurvatureElements=CURVATURE_ELEMENTS)
    start = time.time()
    surface.UpdatePipeline()
    seconds = time.time() - start
    mesh = simple.servermanager.Fetch(surface)
    simple.Delete(surface)
    simple.Delete(reader)
    if mesh is None or mesh.GetNumberOfCells() == 0:
        return "failed: no triangles", None
    h = mesh.GetFieldData().GetArray("ElementSizeUsed").GetValue(0)
    failed = mesh.GetFieldData().GetAbstractArray("FailedFaces")
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    offsets = vtk_to_numpy(mesh.GetCells().GetOffsetsArray())
    conn = vtk_to_numpy(mesh.GetCells().GetConnectivityArray())
    triangles = conn[offsets[:-1, None] + [0, 1, 2]]
    stats = bl.triangle_stats(points, triangles)
    stats["seconds"] = seconds
    if failed is not None and failed.GetNumberOfTuples():
        stats["note"] = "%d faces failed" % failed.GetNumberOfTuples()
    return stats, h


def gmsh_surface(model, h, algorithm, workdir):
    """Meshes the model's IGES file with gmsh -2 at size h; returns its stats or a failure text."""
    out = os.path.join(workdir, "%s_%d.msh" % (model, algorithm))
    cmd = ["gmsh", os.path.join(bl.DATA, model + ".igs"), "-2", "-format", "msh2",
           "-clmax", repr(h), "-clmin", repr(MIN_SIZE_RATIO * h),
           "-setnumber", "Mesh.Algorithm", str(algorithm),
           "-setnumber", "Mesh.MeshSizeFromCurvature", str(CURVATURE_ELEMENTS),
           "-o", out]
    result = bl.run(cmd, timeout=600)
    if not result.ok or not os.path.exists(out):
        return result.failure()
    points, elements = bl.read_msh2(out)
    os.remove(out)
    if 2 not in elements:
        return "failed: no triangles"
    stats = bl.triangle_stats(points, elements[2])
    walls = [bl.gmsh_wall(result.output, d) for d in (1, 2)]
    stats["seconds"] = sum(w for w in walls if w is not None)
    return stats


def speed_rows(simple, model, target, workdir):
    """Ours (Order 2 = default, with mid-nodes on the exact geometry, and Order 1) and gmsh
    Frontal-Delaunay at a size giving about `target` triangles (estimated from the area)."""
    h = (bl.model_info(model)["original"]["area"] / (0.433 * target)) ** 0.5
    rows = []
    for tool, stats in (("ours, Order 2", our_surface(simple, model, h, 2)[0]),
                        ("ours, Order 1", our_surface(simple, model, h, 1)[0]),
                        ("gmsh Frontal-Delaunay", gmsh_surface(model, h, 6, workdir))):
        if isinstance(stats, str):
            rows.append([model, bl.fmt(h), tool, stats, None, None])
        else:
            rows.append([model, bl.fmt(h), tool, stats["triangles"], "%.2f" % stats["seconds"],
                         "%.0f" % (stats["triangles"] / stats["seconds"])])
    return rows


def row(model, h, tool, stats):
    """One table row: the measured columns, or the failure text across them."""
    if isinstance(stats, str):
        return [model, bl.fmt(h), tool, stats, None, None, None, None, None]
    name = tool + (" (%s)" % stats["note"] if "note" in stats else "")
    return [model, bl.fmt(h), name, stats["triangles"], "%.2f%%" % (100 * stats["frac_ge30"]),
            "%.1f" % stats["min_angle"], stats["below15"], "%.3f" % stats["mean_ratio"],
            "%.2f" % stats["seconds"]]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--models", default=",".join(bl.DATA_MODELS))
    parser.add_argument("--speed-model", default="box_with_hole",
                        help="model meshed at about 100k triangles for the speed table ('' = none)")
    parser.add_argument("--divisions", default="40",
                        help="explicit sizes as bounding-box diagonal / D, after the default pass")
    args = parser.parse_args()
    from paraview import simple
    simple.LoadPlugin(bl.PLUGIN, ns=simple.__dict__)
    headers = ["model", "h", "mesher", "triangles", "min angle >= 30°", "min angle °",
               "# < 15°", "mean 2r/R", "seconds"]
    tables = []
    with tempfile.TemporaryDirectory() as workdir:
        for divisions in [None] + [int(d) for d in args.divisions.split(",") if d]:
            rows = []
            for model in args.models.split(","):
                ours, h = our_surface(simple, model,
                                      divisions and bl.diagonal(model) / divisions)
                rows.append(row(model, h, "ours (BRepSurfaceMesh)", ours))
                for algorithm, name in GMSH_ALGORITHMS:
                    rows.append(row(model, h, name, gmsh_surface(model, h, algorithm, workdir)
                                    if h else "failed: no size to match"))
                print("\n".join(" ".join(str(c) for c in r) for r in rows[-3:]), flush=True)
            caption = ("our default settings (ElementSize 0: 1/20 of the diagonal of OCCT's "
                       "tight bounding box of the shape; h = the size it used)"
                       if divisions is None else "h = bounding-box diagonal / %d" % divisions)
            tables.append((caption, bl.markdown_table(headers, rows)))
        if args.speed_model:
            rows = speed_rows(simple, args.speed_model, SPEED_TRIANGLES, workdir)
            tables.append(("Speed at about %dk triangles (issue 3: ≥ 100k triangles/s)"
                           % (SPEED_TRIANGLES // 1000),
                           bl.markdown_table(["model", "h", "mesher", "triangles", "seconds",
                                              "triangles/s"], rows)))
    bl.write_results(
        "surface_quality", "Surface mesh quality: ours vs gmsh 2D",
        ["Same IGES file (`Data/NAME.igs`, B-Rep form) and the same nominal size for every "
         "mesher: largest size h, smallest h/100, %d elements per 2π of curvature. Quality "
         "from the triangles' corner nodes, computed by `benchlib.triangle_quality` for every "
         "tool. Our target (issue 3): ≥ 99%% of triangles with minimum angle ≥ 30°, none "
         "below 15° except forced by a sharp boundary corner, mean 2r/R ≥ 0.9. Seconds: our "
         "filter's update (edges, faces, 6-node mid-nodes on the exact geometry); gmsh's own "
         "wall time for 1D + 2D. Timings are wall-clock on a shared machine (see the load "
         "average)." % CURVATURE_ELEMENTS],
        tables)


if __name__ == "__main__":
    main()
