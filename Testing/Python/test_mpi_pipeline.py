"""mpirun -np 2 pvbatch runs reader -> surface mesh -> tetrahedralize without errors and gives the
serial run's element count and quality. A model with two solids is meshed half on each rank; a
single solid is meshed on one rank only, with no duplicated output on the other."""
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
serial_elements = {}
# The last case: a size field that ParaView distributes over the ranks (SizeField input).
for model, solids, options in (("box_with_hole.igs", 1, []), ("two_boxes.igs", 2, []),
                               ("two_boxes.igs", 2, ["--size-field"])):
    rc1, serial, _ = run(["pvbatch", script, model] + options)
    rc2, parallel, log = run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2",
                              "pvbatch", script, model] + options)
    model = " ".join([model] + options)
    c.check(rc1 == 0 and serial is not None, "%s: serial run failed" % model)
    c.check(rc2 == 0 and parallel is not None, "%s: parallel run failed" % model)
    c.check("ERR|" not in log, "%s: errors in the parallel run" % model)
    if not (serial and parallel):
        continue
    serial_elements[model] = serial["elements"]
    c.check(parallel["ranks"] == 2, "ranks %s" % parallel["ranks"])
    for key in ("cells", "fetched_cells", "surface_cells", "elements", "histogram_count",
                "histogram_counts"):
        c.check(parallel[key] == serial[key],
                "%s: %s: parallel %s, serial %s" % (model, key, parallel[key], serial[key]))
    for key in ("mean_s", "min_s", "fraction_good", "smallest_dihedral"):
        c.check(abs(parallel[key] - serial[key]) < 1e-12,
                "%s: %s parallel %s, serial %s" % (model, key, parallel[key], serial[key]))
    # Thread times are summed over the ranks' solids: there, and of the serial run's order.
    for key in ("seconds_front", "seconds_optimization"):
        c.check(parallel[key] is not None and 0 < parallel[key] < 10 * serial[key] + 1,
                "%s: %s parallel %s, serial %s" % (model, key, parallel[key], serial[key]))
    c.check(parallel["histogram_rows"] == 10, "%s: histogram rows %s" % (model, parallel["histogram_rows"]))
    # The summary in every piece's field data is the whole mesh's.
    c.check(parallel["rank_elements_fields"] == [serial["elements"]] * 2,
            "%s: per-rank summaries %s" % (model, parallel["rank_elements_fields"]))
    share = parallel["rank0_cells"] / float(parallel["cells"])
    print("%s: rank 0 holds %d of %d cells" % (model, parallel["rank0_cells"], parallel["cells"]))
    if solids == 1:
        c.check(share == 1.0, "%s: a single solid must be meshed on one rank, rank 0 has %.2f"
                % (model, share))
    else:
        c.check(0.2 < share < 0.8, "%s: the solids are not spread over the ranks (rank 0 has %.2f)"
                % (model, share))
plain, sized = serial_elements.get("two_boxes.igs"), serial_elements.get("two_boxes.igs --size-field")
c.check(plain and sized and sized > 1.5 * plain, "the size field did not refine two_boxes (%s, %s)"
        % (plain, sized))
c.close()
