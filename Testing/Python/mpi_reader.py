"""pvbatch under mpirun -np 2: the reader runs on both ranks without errors; piece 0 holds the
display geometry and the other piece none, so the gathered data is not duplicated.
(pvbatch runs this script on rank 0 only; a failure raises, which makes pvbatch exit non-zero.)"""
import os

from paraview import simple
from paraview.modules.vtkRemotingCore import vtkProcessModule

import afm_testing as T

T.load_plugin(globals())
ranks = vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
model = [m for m in T.data_models() if m["name"] == "connecting_rod"][0]
reader = IGESBRepReader(FileName=os.path.join(T.DATA_DIR, "connecting_rod.igs"))  # noqa: F821
reader.UpdatePipeline()
info = reader.GetDataInformation()
data = simple.servermanager.Fetch(reader)
solids = T.field(data, "NumberOfSolids")
# Every face must arrive exactly once in the gathered data (no copy from the other rank).
face_blocks = {}
it = data.NewIterator()
it.InitTraversal()
while not it.IsDoneWithTraversal():
    leaf = it.GetCurrentDataObject()
    ids = leaf.GetCellData().GetArray("FaceId")
    if ids is not None and leaf.GetNumberOfCells() > 0:
        face_blocks[ids.GetValue(0)] = face_blocks.get(ids.GetValue(0), 0) + 1
    it.GoToNextItem()
gathered_faces = len(face_blocks)
print("ranks %d, solids %s, faces %d, cells %d" % (ranks, solids, gathered_faces,
                                                  info.GetNumberOfCells()))
problems = []
if ranks != 2:
    problems.append("expected 2 ranks, got %d" % ranks)
if solids != 1:
    problems.append("NumberOfSolids %s" % solids)
if gathered_faces != model["original"]["faces"]:
    problems.append("%d face blocks gathered, expected %d" % (gathered_faces, model["original"]["faces"]))
if any(n != 1 for n in face_blocks.values()):
    problems.append("faces duplicated across ranks: %s" % face_blocks)
if problems:
    raise RuntimeError("; ".join(problems))
print("all checks passed")
