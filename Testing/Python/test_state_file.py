"""pvpython: the pipeline reader -> surface mesh -> tetrahedralize saved as a ParaView state file
(.pvsm) and loaded back into a fresh session reproduces the same mesh."""
import os
import tempfile

from paraview import simple

import afm_testing as T

T.load_plugin(globals())
c = T.Checker()
state = os.path.join(tempfile.mkdtemp(), "pipeline.pvsm")
reader = IGESBRepReader(FileName=os.path.join(T.DATA_DIR, "cylinder.igs"))  # noqa: F821
surface = BRepSurfaceMesh(Input=reader, ElementSize=1.5, Order="Linear (3-node)")  # noqa: F821
tets = AdvancingFrontTetrahedralize(Input=surface)  # noqa: F821
simple.RenameSource("tets", tets)
simple.Show(tets)
tets.UpdatePipeline()
before = simple.servermanager.Fetch(tets)
simple.SaveState(state)

simple.ResetSession()
T.load_plugin(globals())
simple.LoadState(state)
loaded = simple.FindSource("tets")
c.check(loaded is not None, "the tetrahedralizer is not in the loaded state")
if loaded is not None:
    c.check(loaded.GetXMLName() == "AFMAdvancingFrontTetrahedralize", "wrong proxy %s" % loaded.GetXMLName())
    loaded.UpdatePipeline()
    after = simple.servermanager.Fetch(loaded)
    c.check(after.GetNumberOfCells() == before.GetNumberOfCells() > 0,
            "cells %d after loading, %d before" % (after.GetNumberOfCells(), before.GetNumberOfCells()))
    c.check(after.GetNumberOfPoints() == before.GetNumberOfPoints(), "points differ")
    c.check(T.field(after, "MeanNormalizedRadiusRatio") == T.field(before, "MeanNormalizedRadiusRatio"),
            "quality differs")
    upstream = loaded.Input
    c.check(upstream.GetXMLName() == "AFMBRepSurfaceMesh" and upstream.ElementSize == 1.5,
            "surface mesh properties not restored")
c.close()
