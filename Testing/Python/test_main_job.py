"""The README's main job command (afm-mesh on a Data model) meshes the model, writes a valid
mesh (checked by meshcheck.py) and prints the B-Rep summary and quality report; a bad file
makes it exit non-zero with a message naming the file and writes nothing."""
import json
import os
import pty
import re
import subprocess
import tempfile

import afm_testing as T

exe = os.environ["AFM_MESH_EXE"]
c = T.Checker()
tmp = tempfile.mkdtemp()
model = os.path.join(T.DATA_DIR, "box_with_hole.igs")
out = os.path.join(tmp, "box_with_hole.vtu")
p = subprocess.run([exe, model, "-o", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                   text=True, timeout=600)
print(p.stdout, p.stderr)
c.check(p.returncode == 0, "exit code %d" % p.returncode)
ref = [m for m in T.data_models() if m["name"] == "box_with_hole"][0]["original"]
for text in ("solids       1", "faces        %d" % ref["faces"], "bounding box", "MM",
             "tetrahedra (10-node)", "quality S=3r/R", "histogram of S", "wrote"):
    c.check(text in p.stdout, "%r not printed" % text)
c.check(os.path.exists(out), "no mesh written")
report = T.meshcheck(out)
if report is not None:
    c.check(report["ok"], "written mesh fails meshcheck: %s" % json.dumps(report)[:1500])

# The command's defaults are the filters' defaults: the same mesh as the pipeline built here.
from paraview import simple
T.load_plugin(globals())
reader = IGESBRepReader(FileName=model)  # noqa: F821
pipeline = simple.servermanager.Fetch(AdvancingFrontTetrahedralize(Input=BRepSurfaceMesh(Input=reader)))  # noqa: F821
written = simple.servermanager.Fetch(simple.XMLUnstructuredGridReader(FileName=out))
c.check(written.GetNumberOfCells() == pipeline.GetNumberOfCells() and
        written.GetNumberOfPoints() == pipeline.GetNumberOfPoints(),
        "afm-mesh wrote %d tets, %d nodes; the filters' defaults give %d, %d" %
        (written.GetNumberOfCells(), written.GetNumberOfPoints(), pipeline.GetNumberOfCells(),
         pipeline.GetNumberOfPoints()))

# Exodus (ParaView's writer factory does not offer it by extension; afm-mesh must).
exo = os.path.join(tmp, "box_with_hole.exo")
p = subprocess.run([exe, model, "-o", exo], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                   text=True, timeout=600)
c.check(p.returncode == 0 and os.path.exists(exo), "Exodus: exit %d, stderr %r" % (p.returncode, p.stderr[-300:]))
if os.path.exists(exo):
    vtu = simple.servermanager.Fetch(simple.XMLUnstructuredGridReader(FileName=out))
    blocks = simple.servermanager.Fetch(simple.ExodusIIReader(FileName=exo))
    it = blocks.NewIterator()
    it.InitTraversal()
    grid = it.GetCurrentDataObject()
    c.check(grid.GetNumberOfCells() == vtu.GetNumberOfCells() and
            grid.GetNumberOfPoints() == vtu.GetNumberOfPoints() and
            grid.GetCellType(0) == vtu.GetCellType(0) == 24,
            "Exodus file: %d cells, %d points, type %d; .vtu: %d cells, %d points" %
            (grid.GetNumberOfCells(), grid.GetNumberOfPoints(), grid.GetCellType(0),
             vtu.GetNumberOfCells(), vtu.GetNumberOfPoints()))
    c.check(grid.GetCellData().GetArray("NormalizedRadiusRatio") is not None,
            "Exodus file lacks NormalizedRadiusRatio")
# Two solids: one element block each (block id SolidId + 1).
exo2 = os.path.join(tmp, "two_boxes.exo")
p = subprocess.run([exe, os.path.join(T.DATA_DIR, "two_boxes.igs"), "-o", exo2],
                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)
c.check(p.returncode == 0 and os.path.exists(exo2), "Exodus two_boxes: exit %d" % p.returncode)
if os.path.exists(exo2):
    blocks = simple.servermanager.Fetch(simple.ExodusIIReader(FileName=exo2))
    counts = []
    it = blocks.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        counts.append(it.GetCurrentDataObject().GetNumberOfCells())
        it.GoToNextItem()
    print("two_boxes.exo: element blocks with %s cells" % counts)
    c.check(len(counts) == 2 and min(counts) > 0, "two_boxes.exo: blocks %s" % counts)

# On a terminal each stage shows its progress on one line (pvpython's sys.stderr is never a
# terminal, so this needs the process's own standard error).
try:
    master, slave = pty.openpty()
except OSError as error:  # e.g. a chroot without /dev/pts
    master = None
    print("no pseudo-terminal (%s): the progress display is not checked" % error)
if master is not None:
    p = subprocess.Popen([exe, model, "--order", "1", "-o", os.path.join(tmp, "tty.vtu")],
                         stdout=slave, stderr=slave)
    os.close(slave)
    shown = b""
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # the terminal closes when the process ends
            break
        if not chunk:
            break
        shown += chunk
    p.wait(timeout=600)
    shown = shown.decode(errors="replace")
    for stage in ("reading", "surface mesh", "volume mesh"):
        steps = re.findall(r"\r%s +(\d+)%%" % stage, shown)
        c.check(len(steps) >= 3 and steps[-1] == "100" and ("\r%-28s done" % stage) in shown,
                "no progress shown for %s on a terminal: %r" % (stage, shown[:500]))

p = subprocess.run([exe, "--help"], stdout=subprocess.PIPE, text=True, timeout=300)
for option in ("--output", "--element-size", "--order", "--sewing-tolerance", "--unit", "--no-optimize",
               "--curvature-elements", "--growth-rate", "--volume-growth-rate"):
    c.check(option in p.stdout, "--help does not document %s" % option)

bad = os.path.join(T.DATA_DIR, "no_such_model.igs")
bad_out = os.path.join(tmp, "bad.vtu")
p = subprocess.run([exe, bad, "-o", bad_out], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                   text=True, timeout=300)
c.check(p.returncode != 0 and bad in p.stderr, "bad file: exit %d, stderr %r" % (p.returncode, p.stderr[-300:]))
c.check(not os.path.exists(bad_out), "a mesh was written for a bad file")

# An output format afm-mesh does not write: a clear error listing the ones it does, at once
# (before any meshing), nothing written.
med = os.path.join(tmp, "mesh.med")
p = subprocess.run([exe, model, "-o", med], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                   text=True, timeout=300)
c.check(p.returncode == 2 and "'.med' is not an output format" in p.stderr and ".vtu" in p.stderr
        and ".exo" in p.stderr and ".inp" in p.stderr and ".msh" in p.stderr
        and "Traceback" not in p.stderr,
        "unknown extension: exit %d, stderr %r" % (p.returncode, p.stderr[-400:]))
c.check(not os.path.exists(med) and "volume mesh" not in p.stdout, "meshed or wrote for .med")
for bad_args, what in ((["--element-size", "-1"], "--element-size must be at least 0"),
                       (["--growth-rate", "0.9"], "--growth-rate must be greater than 1"),
                       (["--order", "3"], "invalid choice")):
    p = subprocess.run([exe, model] + bad_args, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True, timeout=300)
    c.check(p.returncode == 2 and what in p.stderr and "Traceback" not in p.stderr,
            "%s: exit %d, stderr %r" % (bad_args, p.returncode, p.stderr[-300:]))
c.close()
