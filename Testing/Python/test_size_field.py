"""The SizeField input of both meshers: a ParaView-made size field halves the element size in a
ball inside a Data model.

The field is a Resample To Image of a box around the part with a Calculator: the default mesh's
median tet edge in the ball, halved, inside a ball of radius 10, and the element size outside.
The median tet edge in the ball must come within 25% of the halved size, the mesh must be valid
and conforming (meshcheck) with min dihedral >= 10 deg, the surface graded (99% of neighbouring
triangles within 1.35 in size, none beyond 1.6), and a missing array is a clear error."""
import os

import numpy as np
from paraview import simple
from paraview.vtk.util.numpy_support import vtk_to_numpy

import afm_testing as T

T.load_plugin(globals())
c = T.Checker()
CENTRE, RADIUS = np.array([30.0, 20.0, 10.0]), 10.0  # in object_with_holes' block (60 x 40 x 20)
reader = IGESBRepReader(FileName=os.path.join(T.DATA_DIR, "object_with_holes.igs"))  # noqa: F821


def median_edge_in_ball(tets):
    """Median edge of the tets whose centroid is well inside the ball (0.8 of its radius)."""
    tets.UpdatePipeline()
    grid = simple.servermanager.Fetch(tets)
    points = vtk_to_numpy(grid.GetPoints().GetData())
    lengths = []
    for cell in range(grid.GetNumberOfCells()):
        ids = [grid.GetCell(cell).GetPointId(k) for k in range(4)]
        if np.linalg.norm(points[ids].mean(axis=0) - CENTRE) < 0.8 * RADIUS:
            lengths += [np.linalg.norm(points[ids[a]] - points[ids[b]])
                        for a in range(4) for b in range(a + 1, 4)]
    return np.median(lengths), grid.GetNumberOfCells()


surface = BRepSurfaceMesh(Input=reader)  # noqa: F821
default_tets = AdvancingFrontTetrahedralize(Input=surface)  # noqa: F821
before, count_before = median_edge_in_ball(default_tets)
surface.UpdatePipeline()
size = T.field(simple.servermanager.Fetch(surface), "ElementSizeUsed")
wanted = 0.5 * before

box = simple.Box(XLength=80, YLength=60, ZLength=40, Center=[30, 20, 10])
image = simple.ResampleToImage(Input=box, SamplingDimensions=[41, 31, 21], UseInputBounds=1)
field = simple.Calculator(Input=image, ResultArrayName="Size", Function=(
    "%.9g - %.9g * (sqrt((coordsX - %g)^2 + (coordsY - %g)^2 + (coordsZ - %g)^2) < %g)"
    % ((size, size - wanted) + tuple(CENTRE) + (RADIUS,))))
sized_surface = BRepSurfaceMesh(Input=reader, SizeField=field)  # noqa: F821
sized_tets = AdvancingFrontTetrahedralize(Input=sized_surface, SizeField=field)  # noqa: F821
messages = T.Messages(sized_tets)
after, count_after = median_edge_in_ball(sized_tets)
print("median tet edge in the ball: %.4g (%d tets) -> %.4g (%d tets), asked %.4g"
      % (before, count_before, after, count_after, wanted))
c.check(not messages.errors, "errors: %s" % messages.errors)
c.check(abs(after / wanted - 1) <= 0.25, "median edge in the ball %.4g, asked %.4g"
        % (after, wanted))

T.check_grading(c, simple.servermanager.Fetch(sized_surface))

T.check_tets(c, simple.OutputPort(sized_tets, 0))

# An array the size field does not have: an error that names it and lists what there is.
for proxy in (BRepSurfaceMesh(Input=reader, SizeField=field, SizeArray="Spacing"),  # noqa: F821
              AdvancingFrontTetrahedralize(Input=surface, SizeField=field,  # noqa: F821
                                           SizeArray="Spacing")):
    wrong = T.Messages(proxy)
    proxy.UpdatePipeline()
    c.check(any("no one-component point array 'Spacing'" in e and "Size" in e
                for e in wrong.errors), "no clear error for a missing array: %s" % wrong.errors)
c.close()
