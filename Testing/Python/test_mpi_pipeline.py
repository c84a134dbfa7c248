"""mpirun -np 2 pvbatch runs reader -> surface mesh -> tetrahedralize without errors and gives the
serial run's element count and quality (the meshing happens once, not once per rank)."""
import json
import os
import subprocess
import sys

import afm_testing as T

here = os.path.dirname(os.path.abspath(__file__))
script = os.path.join(here, "mpi_pipeline.py")
model = "box_with_hole.igs"


def run(cmd):
    # A parent that initialised MPI (pvpython does) leaves OMPI/PMIx variables that break mpirun.
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_"))}
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=600, env=env)
    print(p.stdout[-3000:])
    lines = [l for l in p.stdout.splitlines() if l.startswith("RESULT ")]
    return p.returncode, (json.loads(lines[-1][7:]) if lines else None), p.stdout


c = T.Checker()
rc1, serial, _ = run(["pvbatch", script, model])
rc2, parallel, log = run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2",
                          "pvbatch", script, model])
c.check(rc1 == 0 and serial is not None, "serial run failed")
c.check(rc2 == 0 and parallel is not None, "parallel run failed")
c.check("ERR|" not in log, "errors in the parallel run")
if serial and parallel:
    c.check(parallel["ranks"] == 2, "ranks %s" % parallel["ranks"])
    for key in ("cells", "fetched_cells", "surface_cells"):
        c.check(parallel[key] == serial[key], "%s: parallel %s, serial %s" % (key, parallel[key], serial[key]))
    c.check(abs(parallel["mean_s"] - serial["mean_s"]) < 1e-12, "mean S differs")
c.close()
