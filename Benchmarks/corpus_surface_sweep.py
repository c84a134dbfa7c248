#!/usr/bin/env python3
"""Sweep: every `solid` file of ../shared/corpus and ../shared/corpus2 through IGES B-Rep Reader
-> B-Rep Surface Mesh (default settings, Order 2), one pvpython process per file, and a record of
which faces fail and with what message (and which solids' surfaces are not closed).

    /usr/bin/python3 Benchmarks/corpus_surface_sweep.py [--out results/corpus_surface_sweep.json]
        [--files a,b] [--timeout 900] [--jobs 1]

Prints one line per file (faces, failed faces, open solids, seconds) and writes the details
(every message) to the JSON file. Not a test: nothing is asserted. Needs the plugin
(AFM_PLUGIN, or found under $AFM_BUILD_DIR, default build/)."""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import benchlib as bl  # noqa: E402

CHILD = r"""
import json, sys, time
from paraview import simple
from paraview.vtk.util.numpy_support import vtk_to_numpy
sys.path.insert(0, %(pydir)r)
from afm_mesh import MessageCollector, field
simple.LoadPlugin(%(plugin)r, ns=globals())
t = time.time()
reader = IGESBRepReader(FileName=%(path)r)
surface = BRepSurfaceMesh(Input=reader, Order=2)
msgs = MessageCollector(surface)
surface.UpdatePipeline()
out = simple.servermanager.Fetch(surface)
result = {"seconds": time.time() - t, "errors": list(msgs.errors), "warnings": list(msgs.warnings)}
if out is not None and out.GetFieldData().GetArray("FailedFaces") is not None:
    a = out.GetFieldData().GetArray("FailedFaces")
    result["failed"] = [int(a.GetValue(i)) for i in range(a.GetNumberOfTuples())]
    result["faces"] = field(out, "NumberOfFaces")
    result["triangles"] = out.GetNumberOfCells()
print("SWEEP-RESULT " + json.dumps(result))
"""


def solid_files():
    return [os.path.join(folder, name) for folder, name, expect, _, _ in bl.corpus_rows()
            if expect == "solid"]


def find_plugin():
    if os.environ.get("AFM_PLUGIN"):
        return os.environ["AFM_PLUGIN"]
    build = os.environ.get("AFM_BUILD_DIR", os.path.join(ROOT, "build"))
    found = glob.glob(os.path.join(build, "lib", "**", "AdvancingFrontMesher.so"), recursive=True)
    if not found:
        sys.exit("plugin not found under %s (set AFM_PLUGIN or AFM_BUILD_DIR)" % build)
    return found[0]


def parse(result):
    """Failed faces {face: message} and open-solid messages from the filter's error text."""
    faces, open_solids = {}, []
    for e in result.get("errors", []):
        for m in re.finditer(r"face (\d+) could not be meshed: ([^\n]*)", e):
            faces[int(m.group(1))] = m.group(2)
        for m in re.finditer(r"the surface mesh of solid (\d+) is not closed[^\n]*", e):
            open_solids.append(m.group(0))
    return faces, open_solids


def run_one(path, plugin, timeout):
    script = CHILD % {"pydir": os.path.join(ROOT, "Plugin", "python"), "plugin": plugin, "path": path}
    t = time.time()
    try:
        p = subprocess.run(["pvpython", "--force-offscreen-rendering", "-c", script],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"file": os.path.basename(path), "status": "timeout", "seconds": time.time() - t}
    line = [l for l in p.stdout.splitlines() if l.startswith("SWEEP-RESULT ")]
    if not line:
        return {"file": os.path.basename(path), "status": "crash rc=%d" % p.returncode,
                "seconds": time.time() - t, "log": p.stdout[-3000:]}
    result = json.loads(line[-1][len("SWEEP-RESULT "):])
    faces, open_solids = parse(result)
    result.update(file=os.path.basename(path), status="ok", failed_messages=faces,
                  open_solids=open_solids)
    return result


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=os.path.join(HERE, "results", "corpus_surface_sweep.json"))
    ap.add_argument("--files", default="")
    ap.add_argument("--timeout", type=float, default=900)
    ap.add_argument("--jobs", type=int, default=1)
    args = ap.parse_args()
    plugin = find_plugin()
    files = solid_files()
    if args.files:
        wanted = set(args.files.split(","))
        files = [f for f in files if os.path.basename(f) in wanted]
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = []
        for r in pool.map(lambda f: run_one(f, plugin, args.timeout), files):
            results.append(r)
            if r["status"] != "ok":
                print("%-60s %s" % (r["file"], r["status"]), flush=True)
                continue
            print("%-60s faces %4s failed %3d open solids %2d  %.1f s" % (
                r["file"], r.get("faces"), len(r["failed_messages"]), len(r["open_solids"]),
                r["seconds"]), flush=True)
            for f, m in sorted(r["failed_messages"].items()):
                print("    face %d: %s" % (f, m[:160]))
            for m in r["open_solids"]:
                print("    " + m[:160])
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as f:
        json.dump(results, f, indent=1, sort_keys=True)
    total = sum(len(r.get("failed_messages", {})) for r in results)
    print("%d files, %d failed faces, %d files with failures" % (
        len(results), total, sum(1 for r in results if r.get("failed_messages") or r["status"] != "ok")))


if __name__ == "__main__":
    main()
