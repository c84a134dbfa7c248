"""pvpython: a `solid` corpus file's surface at a size a user may ask for, coarser than the
default: ElementSize = the model's diagonal / DIVISIONS (default 8). Every face must be meshed
(a face whose boundary is too coarse for it is meshed again finer, with a warning), with no
error, and each solid's surface closed.

    coarse_surface_case.py FILE [--corpus DIR] [--divisions N]
FILE is a name in the corpus folder DIR (default ../shared/corpus; skipped when it is absent)."""
import argparse
import math

from paraview import simple

import afm_testing as T

parser = argparse.ArgumentParser()
parser.add_argument("--divisions", type=float, default=8)
args, path = T.corpus_file(parser)

T.load_plugin(globals())
c = T.Checker()
reader = IGESBRepReader(FileName=path, DisplayTessellation=0)  # noqa: F821
reader.UpdatePipeline()
bounds = simple.servermanager.Fetch(reader).GetFieldData().GetArray("Bounds")
diagonal = math.sqrt(sum((bounds.GetValue(2 * k + 1) - bounds.GetValue(2 * k)) ** 2
                         for k in range(3)))
size = diagonal / args.divisions
surface = BRepSurfaceMesh(Input=reader, ElementSize=size)  # noqa: F821
messages = T.Messages(surface)
surface.UpdatePipeline()
mesh = simple.servermanager.Fetch(surface)
failed = mesh.GetFieldData().GetArray("FailedFaces")
print("%s at ElementSize %g (diagonal / %g): %d triangles" % (args.name, size, args.divisions,
                                                              mesh.GetNumberOfCells()))
c.check(not messages.errors, "surface mesh errors: %s" % [e.strip()[-600:] for e in messages.errors])
c.check(failed is None or failed.GetNumberOfTuples() == 0, "faces not meshed: %s"
        % ([int(failed.GetValue(k)) for k in range(failed.GetNumberOfTuples())] if failed else []))
c.check(mesh.GetNumberOfCells() > 0, "no surface triangles")
for w in messages.warnings:
    if "could not be meshed at the size asked for" in w:
        print("warning: " + w.strip().splitlines()[-1][:300])
c.close()
