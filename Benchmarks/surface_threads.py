"""The surface step alone on a number of threads: B-Rep Surface Mesh (NumberOfThreads) on one
model, read once, updated --repeat times. Prints one JSON line: triangles (6-node at Order 2),
the seconds of every update and their median, and triangles per second at the median.

    pvpython Benchmarks/surface_threads.py MODEL.igs --threads N [--element-size H]
        [--order 1|2] [--repeat R]

Seconds are the filter's update (edges, faces, mid-nodes and the proximity/crossing passes; the
reader excluded), wall-clock, so a busy machine shows in them.
"""
import argparse
import json
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib as bl  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("model")
parser.add_argument("--threads", type=int, default=1)
parser.add_argument("--element-size", type=float, default=0.0)
parser.add_argument("--order", type=int, choices=(1, 2), default=2)
parser.add_argument("--repeat", type=int, default=3)
args = parser.parse_args()

from paraview import simple  # noqa: E402

simple.LoadPlugin(bl.PLUGIN, ns=simple.__dict__)
reader = simple.IGESBRepReader(FileName=os.path.abspath(args.model), DisplayTessellation=0)
reader.UpdatePipeline()
seconds = []
surface = None
for _ in range(max(1, args.repeat)):
    if surface is not None:
        simple.Delete(surface)
    # A new filter each time: the reader's output is reused, the surface is meshed again.
    surface = simple.BRepSurfaceMesh(Input=reader, Order=args.order,
                                     ElementSize=args.element_size, NumberOfThreads=args.threads)
    start = time.perf_counter()
    surface.UpdatePipeline()
    seconds.append(time.perf_counter() - start)
mesh = simple.servermanager.Fetch(surface)
median = statistics.median(seconds)
print(json.dumps({
    "model": os.path.basename(args.model), "threads": args.threads, "order": args.order,
    "element_size_used": mesh.GetFieldData().GetArray("ElementSizeUsed").GetValue(0),
    "triangles": mesh.GetNumberOfCells(), "points": mesh.GetNumberOfPoints(),
    "seconds": [round(s, 4) for s in seconds], "median_seconds": round(median, 4),
    "triangles_per_second": round(mesh.GetNumberOfCells() / median),
    "load_average": os.getloadavg()[0]}))
