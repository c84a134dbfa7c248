"""Run by pvbatch (under mpirun -np 2, or alone): the whole pipeline on a Data model; prints one
JSON line with the gathered element count and quality summary, so the driver can compare the
parallel run with the serial one."""
import json
import os
import sys

from paraview import simple
from paraview.modules.vtkRemotingCore import vtkProcessModule

import afm_testing as T

T.load_plugin(globals())
model = sys.argv[1]
reader = IGESBRepReader(FileName=os.path.join(T.DATA_DIR, model))  # noqa: F821
surface = BRepSurfaceMesh(Input=reader)  # noqa: F821
tets = AdvancingFrontTetrahedralize(Input=surface)  # noqa: F821
tets.UpdatePipeline()
info = tets.GetDataInformation()
mesh = simple.servermanager.Fetch(tets)
print("RESULT " + json.dumps({
    "ranks": vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions(),
    "cells": info.GetNumberOfCells(),
    "fetched_cells": mesh.GetNumberOfCells(),
    "surface_cells": surface.GetDataInformation().GetNumberOfCells(),
    "mean_s": T.field(mesh, "MeanNormalizedRadiusRatio"),
    "min_s": T.field(mesh, "MinNormalizedRadiusRatio"),
}))
