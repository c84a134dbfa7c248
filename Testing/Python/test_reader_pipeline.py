"""pvpython: the IGES B-Rep Reader on every Data model, OpenDataFile, Fetch, the block
hierarchy, the read-once cache, and clean errors on bad files followed by a good read."""
import os
import shutil
import subprocess
import tempfile

from paraview import simple
from paraview.vtk.vtkCommonDataModel import vtkMultiBlockDataSet, vtkPolyData

import afm_testing as T

T.load_plugin(globals())
c = T.Checker()
models = T.data_models()
c.check(len(models) >= 10, "models.json lists %d models" % len(models))


def block_names(mb):
    return [mb.GetMetaData(i).Get(vtkMultiBlockDataSet.NAME()) for i in range(mb.GetNumberOfBlocks())]


for model in models:
    for entry in model["files"]:
        path = os.path.join(T.DATA_DIR, entry["file"])
        reader = IGESBRepReader(FileName=path)  # noqa: F821 (defined by the plugin)
        msgs = T.Messages(reader)
        reader.UpdatePipeline()
        data = simple.servermanager.Fetch(reader)
        name = entry["file"]
        c.check(not msgs.errors, "%s: errors %s" % (name, msgs.errors))
        ref = model["original"]
        c.check(T.field(data, "NumberOfSolids") == ref["solids"],
                "%s: %s solids, expected %d" % (name, T.field(data, "NumberOfSolids"), ref["solids"]))
        c.check(T.field(data, "NumberOfFaces") == ref["faces"],
                "%s: %s faces, expected %d" % (name, T.field(data, "NumberOfFaces"), ref["faces"]))
        c.check(T.field(data, "NumberOfFreeEdges") == 0, "%s: free edges" % name)
        # Volume: exact against OCCT's read-back of the same file; within the NURBS conversion
        # error of the original solid.
        vol = T.field(data, "Volume")
        back = entry["read_back"]["volume"]
        c.check(vol is not None and abs(vol - back) <= 1e-6 * abs(back),
                "%s: volume %s, read back by OCCT %.12g" % (name, vol, back))
        c.check(vol is not None and abs(vol - ref["volume"]) <= 1e-4 * abs(ref["volume"]),
                "%s: volume %s, original %.12g" % (name, vol, ref["volume"]))
        c.check(T.field(data, "LengthUnit") == "MM", "%s: unit %s" % (name, T.field(data, "LengthUnit")))
        brep = T.field(data, "BRep")
        c.check(brep is not None and "CASCADE Topology" in brep[:200], "%s: no BRep text" % name)
        # Hierarchy: Solids > Solid i > Face k, Open Faces, Edges.
        c.check(block_names(data) == ["Solids", "Open Faces", "Edges"], "%s: blocks %s" % (name, block_names(data)))
        solids = data.GetBlock(0)
        c.check(solids.GetNumberOfBlocks() == ref["solids"], "%s: solid blocks" % name)
        face_ids = set()
        for s in range(solids.GetNumberOfBlocks()):
            solid = solids.GetBlock(s)
            for f in range(solid.GetNumberOfBlocks()):
                face = solid.GetBlock(f)
                c.check(isinstance(face, vtkPolyData) and face.GetNumberOfCells() > 0,
                        "%s: solid %d face block %d is empty" % (name, s, f))
                fid = face.GetCellData().GetArray("FaceId")
                sid = face.GetCellData().GetArray("SolidId")
                c.check(fid is not None and sid is not None and sid.GetValue(0) == s,
                        "%s: FaceId/SolidId arrays" % name)
                if fid is not None:
                    face_ids.add(fid.GetValue(0))
        c.check(len(face_ids) == ref["faces"], "%s: %d distinct FaceIds" % (name, len(face_ids)))
        edges = data.GetBlock(2)
        c.check(edges.GetNumberOfCells() > 0 and edges.GetCellData().GetArray("EdgeId") is not None,
                "%s: edges block" % name)
        simple.Delete(reader)

# OpenDataFile picks our reader for .igs and .IGS.
tmp = tempfile.mkdtemp()
cube = os.path.join(T.DATA_DIR, "cube.igs")
for ext in (".igs", ".IGS", ".iges"):
    copy = os.path.join(tmp, "cube" + ext)
    shutil.copy(cube, copy)
    r = simple.OpenDataFile(copy)
    c.check(r is not None and r.GetXMLName() == "AFMIGESBRepReader",
            "OpenDataFile(%s) gave %s" % (ext, r and r.GetXMLName()))
    if r is not None:
        simple.Delete(r)

# STEP (written by the Data generator) and BRep (the reader's own BRep field data) files open
# with our reader too, and give the same solid as the IGES file.
cube_faces = [m for m in T.data_models() if m["name"] == "cube"][0]["original"]["faces"]
subprocess.run([os.environ["AFM_GENERATE_MODELS"], "--step", tmp], check=True,
               stdout=subprocess.DEVNULL, timeout=300)
r = IGESBRepReader(FileName=cube)  # noqa: F821
r.UpdatePipeline()
with open(os.path.join(tmp, "cube.brep"), "w") as f:
    f.write(T.field(simple.servermanager.Fetch(r), "BRep"))
simple.Delete(r)
for name, written in (("cube.step", "cube.step"), ("cube.stp", "cube.step"), ("cube.STEP", "cube.step"),
                      ("cube.brep", "cube.brep"), ("cube.BREP", "cube.brep")):
    path = os.path.join(tmp, name)
    if name != written:
        shutil.copy(os.path.join(tmp, written), path)
    r = simple.OpenDataFile(path)
    c.check(r is not None and r.GetXMLName() == "AFMIGESBRepReader",
            "OpenDataFile(%s) gave %s" % (name, r and r.GetXMLName()))
    if r is not None:
        d = simple.servermanager.Fetch(r)
        c.check(T.field(d, "NumberOfSolids") == 1 and T.field(d, "NumberOfFaces") == cube_faces,
                "%s: %s solids, %s faces" % (name, T.field(d, "NumberOfSolids"),
                                             T.field(d, "NumberOfFaces")))
        simple.Delete(r)

# Read once: updates that change nothing reuse the read; a changed option re-reads.
r = IGESBRepReader(FileName=cube)  # noqa: F821
r.UpdatePipeline()


def file_reads(proxy):
    proxy.UpdatePropertyInformation()
    return proxy.GetProperty("NumberOfFileReads").GetData()


r.UpdatePipeline()
r.GetClientSideObject().Modified()
r.UpdatePipeline()
c.check(file_reads(r) == 1, "reads after 3 updates: %d" % file_reads(r))
r.SewingTolerance = 1e-4
r.UpdatePipeline()
c.check(file_reads(r) == 2, "reads after an option change: %d" % file_reads(r))

# DisplayTessellation off: the same blocks with no triangles or lines and the same exact shape
# (what afm-mesh and the meshers need); switching it does not read the file again.
d = simple.servermanager.Fetch(r)
shape = T.field(d, "BRep")
drawn = sum(d.GetBlock(0).GetBlock(0).GetBlock(k).GetNumberOfCells()
            for k in range(d.GetBlock(0).GetBlock(0).GetNumberOfBlocks()))
c.check(drawn > 0, "the display tessellation drew no triangles")
reads = file_reads(r)
r.DisplayTessellation = 0
r.UpdatePipeline()
d = simple.servermanager.Fetch(r)
faces = d.GetBlock(0).GetBlock(0)
c.check(faces.GetNumberOfBlocks() == cube_faces and all(
    faces.GetBlock(k).GetNumberOfCells() == 0 and faces.GetBlock(k).GetCellData().GetArray("FaceId")
    for k in range(cube_faces)), "DisplayTessellation 0: face blocks not empty or missing")
c.check(d.GetBlock(2).GetNumberOfCells() == 0, "DisplayTessellation 0: edges drawn")
c.check(T.field(d, "BRep") == shape and T.field(d, "NumberOfSolids") == 1,
        "DisplayTessellation 0: the exact shape changed")
c.check(file_reads(r) == reads, "DisplayTessellation re-read the file")
r.DisplayTessellation = 1
r.UpdatePipeline()
c.check(file_reads(r) == reads, "DisplayTessellation re-read the file")

# Output unit conversion.
r.OutputUnit = "M"
r.UpdatePipeline()
d = simple.servermanager.Fetch(r)
b = T.field(d, "Bounds")
c.check(T.field(d, "LengthUnit") == "M" and abs((b[1] - b[0]) - 0.01) < 1e-6,
        "OutputUnit M: unit %s, x extent %s" % (T.field(d, "LengthUnit"), b and b[1] - b[0]))
simple.Delete(r)

# Bad files: a clean error naming the file, no output; then a good file reads fine.
bad_files = {
    "missing.igs": None,
    "empty.igs": b"",
    "garbage.igs": b"\x00\x01 this is not IGES \xff\n" * 20,
}
for name, content in bad_files.items():
    path = os.path.join(tmp, name)
    if content is not None:
        with open(path, "wb") as f:
            f.write(content)
    r = IGESBRepReader(FileName=path)  # noqa: F821
    msgs = T.Messages(r)
    r.UpdatePipeline()
    c.check(any(path in e for e in msgs.errors), "%s: error naming the file, got %s" % (name, msgs.errors))
    d = simple.servermanager.Fetch(r)
    c.check(d is None or T.field(d, "BRep") is None, "%s: output after an error" % name)
    r.FileName = cube
    msgs.clear()
    r.UpdatePipeline()
    d = simple.servermanager.Fetch(r)
    c.check(not msgs.errors and T.field(d, "NumberOfSolids") == 1, "%s: next file did not load" % name)
    simple.Delete(r)

shutil.rmtree(tmp)
c.close()
