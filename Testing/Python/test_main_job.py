"""The README's main job command (afm-mesh on a Data model) meshes the model, writes a valid
mesh (checked by meshcheck.py) and prints the B-Rep summary and quality report; a bad file
makes it exit non-zero with a message naming the file and writes nothing."""
import json
import os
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

p = subprocess.run([exe, "--help"], stdout=subprocess.PIPE, text=True, timeout=300)
for option in ("--output", "--element-size", "--order", "--sewing-tolerance", "--unit", "--no-optimize",
               "--curvature-elements", "--growth-rate"):
    c.check(option in p.stdout, "--help does not document %s" % option)

bad = os.path.join(T.DATA_DIR, "no_such_model.igs")
bad_out = os.path.join(tmp, "bad.vtu")
p = subprocess.run([exe, bad, "-o", bad_out], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                   text=True, timeout=300)
c.check(p.returncode != 0 and bad in p.stderr, "bad file: exit %d, stderr %r" % (p.returncode, p.stderr[-300:]))
c.check(not os.path.exists(bad_out), "a mesh was written for a bad file")
c.close()
