"""The example script Examples/mesh_part.py runs under pvpython on a Data model, prints the
summary and histogram and writes a mesh that meshcheck.py accepts."""
import json
import os
import subprocess
import sys
import tempfile

import afm_testing as T

c = T.Checker()
out = os.path.join(tempfile.mkdtemp(), "cylinder.vtu")
example = os.path.join(T.SOURCE_DIR, "Examples", "mesh_part.py")
p = subprocess.run([sys.argv[1], example, os.path.join(T.DATA_DIR, "cylinder.igs"), out],
                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=600)
print(p.stdout, p.stderr[-2000:])
c.check(p.returncode == 0, "exit code %d" % p.returncode)
for text in ("solids 1", "NumberOfElements", "MeanNormalizedRadiusRatio", "S 0.9-1.0", "wrote"):
    c.check(text in p.stdout, "%r not printed" % text)
c.check(os.path.exists(out), "no mesh written")
report = T.meshcheck(out) if os.path.exists(out) else None
if report is not None:
    c.check(report["ok"], "the example's mesh fails meshcheck: %s" % json.dumps(report)[:1000])
c.close()
