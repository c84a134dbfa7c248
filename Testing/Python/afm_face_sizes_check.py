"""A Macros-menu entry of the GUI test test_gui_face_sizes.py, run by its event file after the
panel has set a face size and Apply was pressed: writes what the surface mesh got (FaceSizes,
the median edge per face) and what the tetrahedralizer makes of it to $AFM_GUI_RESULT."""
import json
import os

from paraview.simple import AdvancingFrontTetrahedralize, FindSource, servermanager

result = {}
try:
    surface = FindSource("BRepSurfaceMesh1")
    result["FaceSizes"] = list(surface.FaceSizes)
    grid = servermanager.Fetch(surface)
    faces = grid.GetCellData().GetArray("FaceId")
    lengths = {}
    for cell in range(grid.GetNumberOfCells()):
        ids = [grid.GetCell(cell).GetPointId(k) for k in range(3)]
        p = [grid.GetPoint(i) for i in ids]
        for k in range(3):
            a, b = p[k], p[(k + 1) % 3]
            lengths.setdefault(int(faces.GetValue(cell)), []).append(
                sum((a[i] - b[i]) ** 2 for i in range(3)) ** 0.5)
    result["median_edge"] = {str(f): sorted(v)[len(v) // 2] for f, v in lengths.items()}
    tets = AdvancingFrontTetrahedralize(Input=surface)
    tets.UpdatePipeline()
    result["tets"] = int(servermanager.Fetch(tets).GetFieldData().GetArray(
        "NumberOfElements").GetValue(0))
except Exception as error:  # noqa: BLE001 (reported to the test)
    result["error"] = repr(error)
with open(os.environ["AFM_GUI_RESULT"], "w") as f:
    json.dump(result, f)
