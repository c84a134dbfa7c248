"""Run by pvbatch (under mpirun -np 2, or alone): the whole pipeline on a Data model; prints one
JSON line with the gathered element count and quality summary and rank 0's own share, so the
driver can compare the parallel run with the serial one."""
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
if "--size-field" in sys.argv:
    # A size field that ParaView splits over the ranks (an image source with exact integer
    # coordinates, the same in every run): each filter must still see all of it. About half the
    # default size of two_boxes (1.118) in a ball across both boxes.
    image = simple.Wavelet(WholeExtent=[-2, 22, -2, 12, -2, 12])
    field = simple.Calculator(Input=image, ResultArrayName="Size", Function=(
        "1.2 - 0.65 * (sqrt((coordsX - 10)^2 + (coordsY - 5)^2 + (coordsZ - 5)^2) < 4.5)"))
    surface.SizeField = tets.SizeField = field
tets.UpdatePipeline()
info = tets.GetDataInformation()
ranks = vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
# ParaView 5.11's Fetch() without a rank returns only rank 0's piece under pvbatch (a Wavelet
# shows the same), so each rank's piece is fetched on its own.
pieces = [simple.servermanager.Fetch(tets, r) for r in range(ranks)]
mesh = pieces[0]
histogram = simple.servermanager.Fetch(tets, 0, idx=1)
print("RESULT " + json.dumps({
    "ranks": ranks,
    "cells": info.GetNumberOfCells(),
    "fetched_cells": sum(p.GetNumberOfCells() for p in pieces),
    "rank0_cells": pieces[0].GetNumberOfCells(),
    "histogram_rows": histogram.GetNumberOfRows(),
    "histogram_count": sum(histogram.GetColumnByName("Count").GetValue(i)
                           for i in range(histogram.GetNumberOfRows())),
    "histogram_counts": [histogram.GetColumnByName("Count").GetValue(i)
                         for i in range(histogram.GetNumberOfRows())],
    "fraction_good": T.field(mesh, "FractionNormalizedRadiusRatioAtLeast0.8"),
    "smallest_dihedral": T.field(mesh, "SmallestDihedralAngle"),
    "seconds_front": T.field(mesh, "SecondsAdvancingFront"),
    "seconds_optimization": T.field(mesh, "SecondsOptimization"),
    "elements": T.field(mesh, "NumberOfElements"),
    "rank_elements_fields": [T.field(p, "NumberOfElements") for p in pieces],
    "surface_cells": surface.GetDataInformation().GetNumberOfCells(),
    "mean_s": T.field(mesh, "MeanNormalizedRadiusRatio"),
    "min_s": T.field(mesh, "MinNormalizedRadiusRatio"),
}))
