"""The README's main job command (afm-mesh on a Data model) prints the B-Rep summary; a bad file
makes it exit non-zero with a message naming the file."""
import os
import subprocess
import sys

import afm_testing as T

exe = os.environ["AFM_MESH_EXE"]
c = T.Checker()
model = os.path.join(T.DATA_DIR, "connecting_rod.igs")
p = subprocess.run([exe, model], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300)
print(p.stdout, p.stderr)
c.check(p.returncode == 0, "exit code %d" % p.returncode)
ref = [m for m in T.data_models() if m["name"] == "connecting_rod"][0]["original"]
c.check("solids       1" in p.stdout, "solid count not printed")
c.check(("faces        %d" % ref["faces"]) in p.stdout, "face count not printed")
c.check("bounding box" in p.stdout and "MM" in p.stdout, "bounding box / unit not printed")
bad = os.path.join(T.DATA_DIR, "no_such_model.igs")
p = subprocess.run([exe, bad], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300)
c.check(p.returncode != 0 and bad in p.stderr, "bad file: exit %d, stderr %r" % (p.returncode, p.stderr[-300:]))
c.close()
