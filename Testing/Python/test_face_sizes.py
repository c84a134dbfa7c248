"""FaceSizes on the B-Rep Surface Mesh: one face of a Data model meshed at its own size.

The median edge on that face is within 20% of the size asked for, the rest of the model keeps its
median (within 10%), neighbouring triangles differ in size by the grading limit (GrowthRate 1.3:
99% of neighbour pairs within 1.35, none beyond 1.6), and the tetrahedra of the sized surface are valid and conforming (meshcheck)
with min dihedral >= 10 deg. A FaceId the model lacks is a warning, not an error."""
import os

import numpy as np
from paraview import simple
from paraview.vtk.util.numpy_support import vtk_to_numpy

import afm_testing as T

T.load_plugin(globals())
c = T.Checker()
MODEL, FACE = "object_with_holes", 1  # face 1: a 60 x 20 side of the block, with two holes
reader = IGESBRepReader(FileName=os.path.join(T.DATA_DIR, MODEL + ".igs"))  # noqa: F821


def edge_medians(surface):
    """Median corner-to-corner edge length on FACE and on the other faces."""
    surface.UpdatePipeline()
    grid = simple.servermanager.Fetch(surface)
    points = vtk_to_numpy(grid.GetPoints().GetData())
    faces = vtk_to_numpy(grid.GetCellData().GetArray("FaceId"))
    on, off = [], []
    for cell in range(grid.GetNumberOfCells()):
        ids = [grid.GetCell(cell).GetPointId(k) for k in range(3)]
        lengths = [np.linalg.norm(points[ids[k]] - points[ids[(k + 1) % 3]]) for k in range(3)]
        (on if faces[cell] == FACE else off).extend(lengths)
    return np.median(on), np.median(off), T.field(grid, "ElementSizeUsed")


default = BRepSurfaceMesh(Input=reader)  # noqa: F821
face_before, rest_before, element_size = edge_medians(default)
size = round(0.5 * element_size, 3)
sized = BRepSurfaceMesh(Input=reader, FaceSizes=[FACE, size])  # noqa: F821
messages = T.Messages(sized)
face_after, rest_after, _ = edge_medians(sized)
print("face %d: median edge %.4g -> %.4g (asked %.4g); other faces %.4g -> %.4g"
      % (FACE, face_before, face_after, size, rest_before, rest_after))
c.check(not messages.errors and not messages.warnings, "messages: %s %s"
        % (messages.errors, messages.warnings))
c.check(abs(face_after / size - 1) <= 0.2, "median edge on the face %.4g, asked %.4g"
        % (face_after, size))
c.check(abs(rest_after / rest_before - 1) <= 0.1, "median edge elsewhere moved from %.4g to %.4g"
        % (rest_before, rest_after))

T.check_grading(c, simple.servermanager.Fetch(sized))

tets = AdvancingFrontTetrahedralize(Input=sized)  # noqa: F821
tets.UpdatePipeline()
T.check_tets(c, simple.OutputPort(tets, 0))

# A face the model does not have: a warning naming it, and the mesh of the other settings.
missing = BRepSurfaceMesh(Input=reader, FaceSizes=[99, size, FACE, size])  # noqa: F821
missing_messages = T.Messages(missing)
face_missing, _, _ = edge_medians(missing)
c.check(not missing_messages.errors, "errors %s" % missing_messages.errors)
c.check(any("face 99 does not exist" in w for w in missing_messages.warnings),
        "no warning for face 99: %s" % missing_messages.warnings)
c.check(face_missing == face_after, "the valid row was not applied beside the invalid one")
c.close()
