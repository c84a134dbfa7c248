"""Example pvpython script: mesh a CAD part, solve it with CalculiX, look at the displacements.

    pvpython Examples/solve_calculix.py [MODEL.igs] [--fixed ID] [--pressure ID] [--size H]
                                        [--out DIR]

Meshes the part into 10-node tetrahedra, prints its B-Rep faces (FaceId, area, centre; from the
tetrahedralizer's Boundary port) so that you can choose, writes the CalculiX deck (the mesh as
`mesh.inp` with the node sets FACE_<id> and element-face surfaces S_FACE_<id>, and `job.inp`:
steel, face --fixed clamped, a pressure of --value MPa on face --pressure), runs `ccx`, reads the
displacements back onto the mesh as the point array `Displacement` (`solved.vtu`) and saves
`displacement.png`: the part coloured by the displacement magnitude, deformed (exaggerated).
The defaults clamp the end x = 0 of Data/cantilever_beam.igs and press on its top face.
Rendering needs a display (run it under `xvfb-run -a` on a machine without one).
The plugin is found from $AFM_PLUGIN or the build tree next to this file (build/lib/...)."""
import argparse
import glob
import os
import subprocess
import sys

from paraview import simple
from paraview.vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))


def load_plugin():
    plugin = os.environ.get("AFM_PLUGIN") or next(iter(glob.glob(os.path.join(
        here, "..", "build", "lib", "paraview-*", "plugins", "AdvancingFrontMesher",
        "AdvancingFrontMesher.so"))), None)
    if not plugin:
        sys.exit("AdvancingFrontMesher.so not found: set AFM_PLUGIN")
    simple.LoadPlugin(plugin, ns=globals())  # defines IGESBRepReader, BRepSurfaceMesh, ...


def mesh_part(model, size, size_field=None):
    """Reader -> 6-node surface -> 10-node tets (with the SizeField input when given)."""
    part = IGESBRepReader(FileName=os.path.abspath(model))  # noqa: F821
    surface = BRepSurfaceMesh(Input=part, Order=2, ElementSize=size)  # noqa: F821
    tets = AdvancingFrontTetrahedralize(Input=surface)  # noqa: F821
    if size_field is not None:
        surface.SizeField = tets.SizeField = size_field
    tets.UpdatePipeline()
    return tets


def print_faces(tets):
    """The faces to choose from: area and centre of each FaceId's boundary triangles."""
    points = vtk_to_numpy(simple.servermanager.Fetch(tets).GetPoints().GetData())
    boundary = simple.servermanager.Fetch(tets, idx=2)  # the Boundary port
    face_of = vtk_to_numpy(boundary.GetCellData().GetArray("FaceId"))
    print("FaceId  triangles      area  centre")
    for face in sorted(set(face_of.tolist())):
        area, centre = 0.0, np.zeros(3)
        for cell in np.flatnonzero(face_of == face):
            ids = boundary.GetCell(int(cell)).GetPointIds()
            a, b, c = (points[ids.GetId(k)] for k in range(3))
            da = 0.5 * np.linalg.norm(np.cross(b - a, c - a))
            area, centre = area + da, centre + da * (a + b + c) / 3
        print("%6d %10d %9.4g  (%.4g, %.4g, %.4g)" % ((face, (face_of == face).sum(), area)
                                                      + tuple(centre / area)))
    return set(face_of.tolist())


def solve(tets, fixed, pressure, value, out):
    """Writes the deck (mesh.inp from the plugin's CalculiX writer, job.inp around it), runs
    ccx and returns the mesh with the point array Displacement (node n is point n - 1)."""
    os.makedirs(out, exist_ok=True)
    simple.SaveData(os.path.join(out, "mesh.inp"), proxy=simple.OutputPort(tets, 0))
    mesh = simple.servermanager.Fetch(tets)
    solids = sorted(set(int(s) for s in vtk_to_numpy(mesh.GetCellData().GetArray("SolidId"))))
    with open(os.path.join(out, "job.inp"), "w") as deck:
        deck.write("*INCLUDE, INPUT=mesh.inp\n*MATERIAL, NAME=STEEL\n*ELASTIC\n210000, 0.3\n")
        for solid in solids:
            deck.write("*SOLID SECTION, ELSET=SOLID_%d, MATERIAL=STEEL\n" % solid)
        deck.write("*BOUNDARY\nFACE_%d, 1, 3\n" % fixed)
        deck.write("*STEP\n*STATIC\n*DSLOAD\nS_FACE_%d, P, %g\n" % (pressure, value))
        deck.write("*NODE PRINT, NSET=NALL\nU\n*END STEP\n")
    run = subprocess.run(["ccx", "-i", "job"], cwd=out, capture_output=True, text=True)
    if run.returncode != 0 or "*ERROR" in run.stdout:
        sys.exit("ccx failed:\n" + run.stdout[-3000:])
    u = np.zeros((mesh.GetNumberOfPoints(), 3))
    with open(os.path.join(out, "job.dat")) as results:
        for line in results:
            fields = line.split()
            if len(fields) == 4 and fields[0].isdigit():
                u[int(fields[0]) - 1] = [float(v) for v in fields[1:]]
    displacement = numpy_to_vtk(u, deep=True)
    displacement.SetName("Displacement")
    mesh.GetPointData().AddArray(displacement)
    return mesh


def producer(data):
    """A pipeline source that holds `data` (for saving, showing, or as a SizeField input)."""
    source = simple.TrivialProducer()
    source.GetClientSideObject().SetOutput(data)
    source.UpdatePipeline()
    return source


def show_displacement(view, mesh_source, scale):
    """The mesh deformed by `scale` x Displacement, coloured by its magnitude, with the
    undeformed outline."""
    warped = simple.WarpByVector(Input=mesh_source, Vectors=["POINTS", "Displacement"],
                                 ScaleFactor=scale)
    display = simple.Show(warped, view)
    display.Representation = "Surface With Edges"
    simple.ColorBy(display, ("POINTS", "Displacement", "Magnitude"))
    display.SetScalarBarVisibility(view, True)
    bar = simple.GetScalarBar(simple.GetColorTransferFunction("Displacement"), view)
    bar.Title, bar.ComponentTitle = "|u| (mm)", ""
    bar.WindowLocation = "Upper Right Corner"
    simple.Show(mesh_source, view).Representation = "Outline"
    return display


def frame(view, bounds, direction, up, size):
    """A parallel projection of `bounds` seen along -`direction`, filling a view of `size`."""
    view.ViewSize = size
    simple.Render(view)  # the first render resets the camera: frame after it
    view.OrientationAxesVisibility = 0
    low, high = np.array(bounds[0::2]), np.array(bounds[1::2])
    centre, diagonal = 0.5 * (low + high), np.linalg.norm(high - low)
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = centre.tolist()
    view.CameraPosition = (centre + diagonal * np.asarray(direction, float)).tolist()
    view.CameraViewUp = up
    view.CameraParallelScale = 0.6 * diagonal * size[1] / size[0] + 0.02 * diagonal


def main():
    parser = argparse.ArgumentParser(usage=__doc__)
    parser.add_argument("model", nargs="?", default=os.path.join(here, "..", "Data",
                                                                 "cantilever_beam.igs"))
    parser.add_argument("--fixed", type=int, default=0, help="FaceId of the clamped face")
    parser.add_argument("--pressure", type=int, default=5, help="FaceId of the loaded face")
    parser.add_argument("--value", type=float, default=0.5, help="pressure (MPa)")
    parser.add_argument("--size", type=float, default=2.5, help="element size (model unit)")
    parser.add_argument("--out", default="solve_calculix", help="folder for deck and results")
    args = parser.parse_args()
    load_plugin()
    tets = mesh_part(args.model, args.size)
    faces = print_faces(tets)
    for option, face in (("--fixed", args.fixed), ("--pressure", args.pressure)):
        if face not in faces:
            sys.exit("%s %d: the part has no face %d" % (option, face, face))
    mesh = solve(tets, args.fixed, args.pressure, args.value, args.out)
    points = vtk_to_numpy(mesh.GetPoints().GetData())
    magnitude = np.linalg.norm(vtk_to_numpy(mesh.GetPointData().GetArray("Displacement")), axis=1)
    print("largest displacement %.4g mm at (%.4g, %.4g, %.4g)"
          % ((magnitude.max(),) + tuple(points[magnitude.argmax()])))
    solved = producer(mesh)
    simple.SaveData(os.path.join(args.out, "solved.vtu"), proxy=solved, DataMode="Binary")
    view = simple.CreateView("RenderView")
    show_displacement(view, solved, 0.1 * np.ptp(points, axis=0).max() / magnitude.max())
    frame(view, mesh.GetBounds(), [0.3, -1.0, 0.45], [0, 0, 1], [1200, 450])
    simple.Render(view)
    simple.SaveScreenshot(os.path.join(args.out, "displacement.png"), view)
    print("wrote %s" % ", ".join(os.path.join(args.out, f) for f in
                                 ("mesh.inp", "job.inp", "solved.vtu", "displacement.png")))


if __name__ == "__main__":
    main()
