"""Run by pvpython: reader -> surface mesh -> tetrahedralize on a Data model, in the builtin
session, or with --connect PORT on a pvserver at localhost:PORT (the plugin loaded on the server).
Prints one line "RESULT {json}" with what reached this (client) process: the reader's field data
(the exact B-Rep as text, its hash and length), the fetched tetrahedral mesh's summary (cells,
points, bounds, min/mean NormalizedRadiusRatio computed here from the fetched cell array, the
field-data summary, the data-information range) and the fetched histogram (output port 1)."""
import argparse
import hashlib
import json
import os

from paraview import simple
from paraview import servermanager as sm

import afm_testing as T

parser = argparse.ArgumentParser()
parser.add_argument("model")
parser.add_argument("--connect", type=int, default=0, help="port of a pvserver on localhost")
args = parser.parse_args()

if args.connect:
    connection = simple.Connect("127.0.0.1", args.connect, timeout=60)
    if connection is None or not connection.IsRemote():
        raise SystemExit("could not connect to pvserver on localhost:%d" % args.connect)
    # The proxy definitions come with the server's plugin: nothing is loaded in this process.
    simple.LoadPlugin(T.plugin_path(), remote=True, ns=globals())
else:
    simple.LoadPlugin(T.plugin_path(), remote=False, ns=globals())

reader = IGESBRepReader(FileName=os.path.join(T.DATA_DIR, args.model))  # noqa: F821
surface = BRepSurfaceMesh(Input=reader)  # noqa: F821
tets = AdvancingFrontTetrahedralize(Input=surface)  # noqa: F821
tets.UpdatePipeline()


def field_arrays(data):
    fd = data.GetFieldData()
    return {fd.GetAbstractArray(i).GetName(): fd.GetAbstractArray(i) for i in range(fd.GetNumberOfArrays())}


brep_data = sm.Fetch(reader)
arrays = field_arrays(brep_data)
brep = arrays.get("BRep")
brep_text = brep.GetValue(0) if brep is not None and brep.GetNumberOfTuples() else ""
if isinstance(brep_text, bytes):
    brep_text = brep_text.decode("utf-8", "replace")

mesh = sm.Fetch(tets)
quality = mesh.GetCellData().GetArray("NormalizedRadiusRatio")
values = [quality.GetValue(i) for i in range(quality.GetNumberOfTuples())] if quality else []
info = tets.GetDataInformation()
cell_info = tets.GetCellDataInformation().GetArray("NormalizedRadiusRatio")

histogram = sm.Fetch(tets, idx=1)
counts = []
if histogram is not None and histogram.IsA("vtkTable"):
    column = histogram.GetColumnByName("Count")
    counts = [int(column.GetTuple1(i)) for i in range(column.GetNumberOfTuples())] if column else []

print("RESULT " + json.dumps({
    "remote": bool(sm.ActiveConnection.IsRemote()),
    "reader_class": brep_data.GetClassName(),
    "reader_field_arrays": sorted(arrays),
    "brep_array_class": brep.GetClassName() if brep is not None else None,
    "brep_chars": len(brep_text),
    "brep_sha256": hashlib.sha256(brep_text.encode("utf-8")).hexdigest(),
    "brep_head": brep_text[:80],
    "number_of_solids": T.field(brep_data, "NumberOfSolids"),
    "volume": T.field(brep_data, "Volume"),
    "mesh_class": mesh.GetClassName(),
    "cells": mesh.GetNumberOfCells(),
    "points": mesh.GetNumberOfPoints(),
    "info_cells": info.GetNumberOfCells(),
    "bounds": list(mesh.GetBounds()),
    "min_s": min(values) if values else None,
    "mean_s": sum(values) / len(values) if values else None,
    "info_range_s": list(cell_info.GetRange()) if cell_info else None,
    "field_min_s": T.field(mesh, "MinNormalizedRadiusRatio"),
    "field_mean_s": T.field(mesh, "MeanNormalizedRadiusRatio"),
    "histogram_class": histogram.GetClassName() if histogram is not None else None,
    "histogram_counts": counts,
}))
if args.connect:
    simple.Disconnect()
