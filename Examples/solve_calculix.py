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
parser = argparse.ArgumentParser(usage=__doc__)
parser.add_argument("model", nargs="?", default=os.path.join(here, "..", "Data",
                                                             "cantilever_beam.igs"))
parser.add_argument("--fixed", type=int, default=0, help="FaceId of the clamped face")
parser.add_argument("--pressure", type=int, default=5, help="FaceId of the loaded face")
parser.add_argument("--value", type=float, default=0.5, help="pressure (MPa)")
parser.add_argument("--size", type=float, default=2.5, help="element size (model units, mm)")
parser.add_argument("--out", default="solve_calculix", help="folder for the deck and results")
args = parser.parse_args()
plugin = os.environ.get("AFM_PLUGIN") or next(iter(glob.glob(os.path.join(
    here, "..", "build", "lib", "paraview-*", "plugins", "AdvancingFrontMesher",
    "AdvancingFrontMesher.so"))), None)
if not plugin:
    sys.exit("AdvancingFrontMesher.so not found: set AFM_PLUGIN")
simple.LoadPlugin(plugin, ns=globals())  # defines IGESBRepReader, BRepSurfaceMesh, ...
os.makedirs(args.out, exist_ok=True)

part = IGESBRepReader(FileName=os.path.abspath(args.model))  # noqa: F821
surface = BRepSurfaceMesh(Input=part, Order=2, ElementSize=args.size)  # noqa: F821
tets = AdvancingFrontTetrahedralize(Input=surface)  # noqa: F821
tets.UpdatePipeline()
mesh = simple.servermanager.Fetch(tets)
boundary = simple.servermanager.Fetch(tets, idx=2)  # the Boundary port

# The faces to choose from: area and centre of each FaceId's boundary triangles.
points = vtk_to_numpy(mesh.GetPoints().GetData())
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
for option, face in (("--fixed", args.fixed), ("--pressure", args.pressure)):
    if face not in face_of:
        sys.exit("%s %d: the part has no face %d" % (option, face, face))

# The deck: the mesh from the plugin's CalculiX writer, the problem around it.
simple.SaveData(os.path.join(args.out, "mesh.inp"), proxy=simple.OutputPort(tets, 0))
sections = sorted(set(int(s) for s in vtk_to_numpy(mesh.GetCellData().GetArray("SolidId"))))
with open(os.path.join(args.out, "job.inp"), "w") as deck:
    deck.write("*INCLUDE, INPUT=mesh.inp\n*MATERIAL, NAME=STEEL\n*ELASTIC\n210000, 0.3\n")
    for solid in sections:
        deck.write("*SOLID SECTION, ELSET=SOLID_%d, MATERIAL=STEEL\n" % solid)
    deck.write("*BOUNDARY\nFACE_%d, 1, 3\n" % args.fixed)
    deck.write("*STEP\n*STATIC\n*DSLOAD\nS_FACE_%d, P, %g\n" % (args.pressure, args.value))
    deck.write("*NODE PRINT, NSET=NALL\nU\n*END STEP\n")
run = subprocess.run(["ccx", "-i", "job"], cwd=args.out, capture_output=True, text=True)
if run.returncode != 0 or "*ERROR" in run.stdout:
    sys.exit("ccx failed:\n" + run.stdout[-3000:])

# Node n of the deck is point n - 1 of the mesh: the displacements become a point array.
u = np.zeros((mesh.GetNumberOfPoints(), 3))
with open(os.path.join(args.out, "job.dat")) as results:
    for line in results:
        fields = line.split()
        if len(fields) == 4 and fields[0].isdigit():
            u[int(fields[0]) - 1] = [float(v) for v in fields[1:]]
displacement = numpy_to_vtk(u, deep=True)
displacement.SetName("Displacement")
mesh.GetPointData().AddArray(displacement)
magnitude = np.linalg.norm(u, axis=1)
print("largest displacement %.4g mm at (%.4g, %.4g, %.4g)"
      % ((magnitude.max(),) + tuple(points[magnitude.argmax()])))

solved = simple.TrivialProducer()
solved.GetClientSideObject().SetOutput(mesh)
simple.SaveData(os.path.join(args.out, "solved.vtu"), proxy=solved, DataMode="Binary")
warped = simple.WarpByVector(Input=solved, Vectors=["POINTS", "Displacement"],
                             ScaleFactor=0.1 * np.ptp(points, axis=0).max() / magnitude.max())
view = simple.CreateView("RenderView")
view.ViewSize = [1200, 500]
view.OrientationAxesVisibility = 0
display = simple.Show(warped, view)
simple.ColorBy(display, ("POINTS", "Displacement", "Magnitude"))
display.SetScalarBarVisibility(view, True)
bar = simple.GetScalarBar(simple.GetColorTransferFunction("Displacement"), view)
bar.Title, bar.ComponentTitle = "|u| (mm)", ""
simple.Show(solved, view).Representation = "Outline"
view.CameraPosition, view.CameraViewUp = [0.3, -1.0, 0.45], [0, 0, 1]
view.ResetCamera()
simple.Render(view)
simple.SaveScreenshot(os.path.join(args.out, "displacement.png"), view)
print("wrote %s" % ", ".join(os.path.join(args.out, f) for f in
                             ("mesh.inp", "job.inp", "solved.vtu", "displacement.png")))
