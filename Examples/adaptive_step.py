"""Example pvpython script: one adaptive step, the solution of a first mesh sizes the second.

    pvpython Examples/adaptive_step.py [--size H] [--out DIR]

Meshes Data/cantilever_beam.igs uniformly (10-node tets, element size --size), clamps its end
x = 0 and presses on its top face with CalculiX (see solve_calculix.py), then computes from the
displacements a point array Size on the first mesh: the element size where the equivalent
strain is below half its peak, down to a third of it at the peak. That mesh, solution and all,
is the SizeField input of both meshers for the second mesh, which is refined where the strain
concentrates (the clamped end's top and bottom) and keeps the old size elsewhere. Writes
`first.vtu`, `second.vtu` and `adaptive_step.png` (the two meshes one above the other, coloured by
the size field) and prints both element counts. Needs `ccx` and a display (`xvfb-run -a`)."""
import argparse
import os

import numpy as np
from paraview import simple
from paraview.vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import solve_calculix as solver

parser = argparse.ArgumentParser(usage=__doc__)
parser.add_argument("--size", type=float, default=5.0, help="first mesh's element size (mm)")
parser.add_argument("--out", default="adaptive_step", help="folder for the results")
args = parser.parse_args()
model = os.path.join(solver.here, "..", "Data", "cantilever_beam.igs")
solver.load_plugin()

first = solver.mesh_part(model, args.size)
mesh = solver.solve(first, fixed=0, pressure=5, value=0.5, out=os.path.join(args.out, "solve"))

# The equivalent (von Mises) strain of each tet from its corners' displacements, then per point
# the largest of its tets'.
points = vtk_to_numpy(mesh.GetPoints().GetData())
u = vtk_to_numpy(mesh.GetPointData().GetArray("Displacement"))
strain_at = np.zeros(len(points))
for cell in range(mesh.GetNumberOfCells()):
    ids = [mesh.GetCell(cell).GetPointId(k) for k in range(4)]
    edges = points[ids[1:]] - points[ids[0]]            # rows: x_k - x_0
    gradient = np.linalg.solve(edges, u[ids[1:]] - u[ids[0]]).T  # du_i / dx_j
    e = 0.5 * (gradient + gradient.T)
    deviator = e - np.trace(e) / 3 * np.eye(3)
    equivalent = np.sqrt(2.0 / 3.0 * np.sum(deviator * deviator))
    for n in ids:
        strain_at[n] = max(strain_at[n], equivalent)
for cell in range(mesh.GetNumberOfCells()):  # the mid-nodes: the mean of their edge's corners
    c = mesh.GetCell(cell)
    for e, (a, b) in enumerate(((0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3))):
        strain_at[c.GetPointId(4 + e)] = 0.5 * (strain_at[c.GetPointId(a)] +
                                                strain_at[c.GetPointId(b)])
relative = np.clip((strain_at / strain_at.max() - 0.5) / 0.5, 0.0, 1.0)
size = args.size * (1.0 - 2.0 / 3.0 * relative)
size_array = numpy_to_vtk(size, deep=True)
size_array.SetName("Size")
mesh.GetPointData().AddArray(size_array)
field = solver.producer(mesh)
simple.SaveData(os.path.join(args.out, "first.vtu"), proxy=field, DataMode="Binary")

second = solver.mesh_part(model, args.size, size_field=field)
simple.SaveData(os.path.join(args.out, "second.vtu"), proxy=simple.OutputPort(second, 0),
                DataMode="Binary")
counts = [int(simple.servermanager.Fetch(m).GetNumberOfCells()) for m in (first, second)]
print("first mesh %d tets, second mesh %d tets (size %.3g down to %.3g where the strain peaks)"
      % (counts[0], counts[1], size.max(), size.min()))

# The two meshes one above the other (the second shifted down), edges shown, coloured by Size.
view = simple.CreateView("RenderView")
probed = simple.ResampleWithDataset(SourceDataArrays=field,
                                    DestinationMesh=simple.OutputPort(second, 0))
shifted = simple.Transform(Input=probed)
shifted.Transform.Translate = [0, 0, -25]
for source in (field, shifted):
    display = simple.Show(source, view)
    display.Representation = "Surface With Edges"
    simple.ColorBy(display, ("POINTS", "Size"))
lut = simple.GetColorTransferFunction("Size")
lut.RescaleTransferFunction(float(size.min()), float(size.max()))
display.SetScalarBarVisibility(view, True)
simple.GetScalarBar(lut, view).Title = "Size (mm)"
bounds = list(mesh.GetBounds())
bounds[4] -= 25  # both meshes
solver.frame(view, bounds, [0.25, -1.0, 0.35], [0, 0, 1], [1400, 600])
simple.Render(view)
simple.SaveScreenshot(os.path.join(args.out, "adaptive_step.png"), view)
print("wrote %s" % ", ".join(os.path.join(args.out, f) for f in
                             ("first.vtu", "second.vtu", "adaptive_step.png")))
