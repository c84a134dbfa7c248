"""pvpython: one corpus file through the reader, checked against its README row: the `expect`
column, and where the README gives them (corpus2) the number of solids and their volume (2%).
Run in its own process per file, so a crash fails that file's test only.

    corpus_case.py NAME [--corpus DIR]      (DIR: ../shared/corpus by default)"""
import argparse
import os
import re
import sys

from paraview import simple

import afm_testing as T

parser = argparse.ArgumentParser()
parser.add_argument("name")
parser.add_argument("--corpus", default=T.CORPUS_DIR)
args = parser.parse_args()
name = args.name
readme = os.path.join(args.corpus, "README.md")
if not os.path.exists(readme):
    print("corpus not present: skipped")
    sys.exit(T.SKIP)
expect, row, header = None, None, None
for line in open(readme):
    cells = [x.strip() for x in line.strip().strip("|").split("|")]
    if line.startswith("| file"):
        header = cells
    m = re.match(r"\|\s*`([^`]+)`\s*\|\s*([a-z*]+)\s*\|", line)
    if m and m.group(1) == name:
        expect, row = m.group(2), dict(zip(header or [], cells))
if expect is None:
    print("%s has no expect column in the corpus README" % name)
    sys.exit(1)

T.load_plugin(globals())
c = T.Checker()
path = os.path.join(args.corpus, name)
reader = IGESBRepReader(FileName=path)  # noqa: F821
msgs = T.Messages(reader)
reader.UpdatePipeline()
data = simple.servermanager.Fetch(reader)
has_output = data is not None and T.field(data, "BRep") is not None
print("%s: expect %s; errors %s; warnings %s" % (name, expect, msgs.errors, msgs.warnings))
if has_output:
    print("solids %s closed shells %s faces %s free edges %s volume %s" % tuple(
        T.field(data, k) for k in ("NumberOfSolids", "NumberOfClosedShells", "NumberOfFaces",
                                   "NumberOfFreeEdges", "Volume")))

if expect == "none":
    c.check(not has_output, "a file without geometry produced output")
    c.check(any(path in e for e in msgs.errors), "no error naming the file")
elif expect == "open":
    c.check(has_output and T.field(data, "NumberOfFaces") > 0, "faces not output")
    # Why no solid: free edges after sewing, or faces that could not be split into solids.
    c.check(any("free edge" in w or "output as open faces" in w for w in msgs.warnings),
            "no warning that says why the faces make no solid")
    if has_output and T.field(data, "NumberOfFreeEdges") == 0:
        c.check(any("output as open faces" in w for w in msgs.warnings),
                "no free edges counted and no other reason given")
elif expect in ("solid", "solid*"):
    c.check(has_output and T.field(data, "NumberOfSolids") >= 1, "no closed solid")
    c.check(has_output and T.field(data, "Volume") > 0, "solid volume is not positive")
    c.check(not msgs.errors, "errors on a readable solid")
    if has_output and row and row.get("solids") and expect == "solid":
        solids, volume = int(row["solids"]), float(row["volume"])
        c.check(T.field(data, "NumberOfSolids") == solids, "%s solids, the reference has %d"
                % (T.field(data, "NumberOfSolids"), solids))
        c.check(abs(T.field(data, "Volume") - volume) <= 0.02 * volume,
                "volume %s, the reference is %g" % (T.field(data, "Volume"), volume))
# Whatever the file, the session stays usable: the next read works.
reader.FileName = os.path.join(T.DATA_DIR, "cube.igs")
msgs.clear()
reader.UpdatePipeline()
c.check(not msgs.errors and T.field(simple.servermanager.Fetch(reader), "NumberOfSolids") == 1,
        "the next file did not load")
c.close(known_defect=T.known_corpus_defect("reader", name))
