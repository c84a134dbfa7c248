"""Speed and memory of the volume step: our advancing front beside TetGen and gmsh (Delaunay,
HXT) on the same closed surface, for surfaces giving about 10k, 100k, 1M and 3M tetrahedra.

Run with the system Python (it starts pvpython, tetgen and gmsh as subprocesses):

    /usr/bin/python3 Benchmarks/volume_speed.py [--max-tets 100000] [--model sphere] [--timeout 1800]

For each target count N: our linear surface mesh of Data/MODEL.igs at an ElementSize h chosen for
N (calibrated on the previous case), written once as .vtu, .stl and .smesh with the same triangles.
Then on that surface, each in its own process on one core (and ours and HXT also on two):
  ours    AdvancingFrontTetrahedralize(ElementSize=h, NumberOfThreads=1 and 2); time = the
          filter's SecondsVolumeMeshing (optimization included) and SecondsAdvancingFront
  tetgen  tetgen -pYq1.414a<V> (-Y keeps the surface); time = its "Total running seconds"
  gmsh    gmsh -3 -nt 1, Mesh.Algorithm3D 1 (Delaunay, Mesh.Optimize 1) and 10 (HXT), on a .geo
          that merges the STL and makes a volume of it, Mesh.MeshSizeExtendFromBoundary 0,
          -clmax h'; time = its own "Done meshing 3D" wall time
The peers' size (V, h') is adjusted until their tet count is within 20% of ours (at most
--tries runs). Every mesh goes through meshcheck.py (validity, conformity with the surface,
S = 3r/R, dihedral angles). Memory: peak RSS of the process (/usr/bin/time), and KB per tet of
the memory the meshing added: ours over the pvpython process with the surface loaded, gmsh over
gmsh loading the same .geo without meshing, TetGen the whole process.
Writes Benchmarks/results/volume_speed.md.
"""
import argparse
import json
import math
import os
import re
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib as bl  # noqa: E402

TARGETS = (10_000, 100_000, 1_000_000, 3_000_000)
STEPS = os.path.join(bl.BENCH_DIR, "afm_steps.py")
TETS_PER_UNIT_VOLUME_H3 = 8.5  # first guess of N h^3 / V; recalibrated after every case


def pvpython_step(args, timeout):
    """Runs one afm_steps.py step; returns (its JSON result or None, the Run)."""
    result = bl.run(["pvpython", STEPS] + args, timeout=timeout)
    found = re.findall(r"^AFM_RESULT (.*)$", result.output, re.M)
    return (json.loads(found[-1]) if found else None), result


def stl_volume(path):
    """Enclosed volume of an ASCII STL (divergence theorem)."""
    with open(path) as f:
        v = np.array([line.split()[1:4] for line in f if line.lstrip().startswith("vertex")],
                     dtype=np.float64).reshape(-1, 3, 3)
    return float(np.sum(np.einsum("ij,ij->i", v[:, 0], np.cross(v[:, 1], v[:, 2]))) / 6.0)


def vtk_tet_count(path):
    """Number of tetrahedra in a binary legacy .vtk file (gmsh's -bin output)."""
    with open(path, "rb") as f:
        data = f.read()
    at = data.rindex(b"CELL_TYPES")
    header_end = data.index(b"\n", at)
    n = int(data[at:header_end].split()[1])
    types = np.frombuffer(data, dtype=">i4", count=n, offset=header_end + 1)
    return int(np.sum(types == 10))


def checked(mesh, surface, row):
    """Adds meshcheck's independent quality and validity to a result row."""
    report = bl.meshcheck(mesh, surface)
    q = report.get("quality", {})
    row.update(tets=report.get("tets", row.get("tets")), mean_s=q.get("S_mean"), min_s=q.get("S_min"),
               min_dihedral=q.get("dihedral_min_deg"), valid=report.get("ok"))
    if not report.get("ok"):
        row["note"] = (row.get("note", "") + " " + bl.meshcheck_problems(report)).strip()
    return row


def ours(surface_vtu, h, workdir, timeout, threads=1):
    out = os.path.join(workdir, "ours.vtu")
    tool = "ours, %d thread%s" % (threads, "" if threads == 1 else "s")
    result, run = pvpython_step(["volume", surface_vtu, "--element-size", repr(h), "--out", out,
                                 "--threads", str(threads)], timeout)
    if result is None or "error" in result:
        return {"tool": tool,
                "failed": run.failure() if result is None else "failed: " + result["error"][:150]}
    row = {"tool": tool, "tets": result["tets"], "seconds": result["seconds"],
           "front_seconds": result.get("front_seconds"),
           "peak_kb": run.peak_kb, "added_kb": result["rss_after_kb"] - result["rss_before_kb"]}
    checked(out, surface_vtu, row)
    os.remove(out)
    return row


def tetgen(smesh, target, volume, tries, timeout):
    """TetGen with the volume bound adjusted until its count is within 20% of the target."""
    bound = 2.0 * volume / target
    row = {"tool": "tetgen -pYq1.414a"}
    for _ in range(tries):
        run = bl.run(["tetgen", "-pYq1.414a%.6g" % bound, smesh], timeout=timeout)
        prefix = smesh[:-len(".smesh")] + ".1"
        if not run.ok:
            return {"tool": row["tool"], "failed": run.failure()}
        found = re.search(r"Mesh tetrahedra:\s*(\d+)", run.output)
        if not found:
            return {"tool": row["tool"], "failed": "failed: no tetrahedra reported"}
        count = int(found.group(1))
        seconds = re.search(r"Total running seconds:\s*([0-9.]+)", run.output)
        row.update(tets=count, seconds=float(seconds.group(1)) if seconds else run.seconds,
                   peak_kb=run.peak_kb, added_kb=run.peak_kb, setting="a=%.3g" % bound)
        if abs(count / target - 1) <= 0.2:
            break
        bound *= count / target
    checked(prefix + ".ele", smesh[:-len(".smesh")] + ".vtu", row)
    for ext in (".node", ".ele", ".face", ".edge"):
        if os.path.exists(prefix + ext):
            os.remove(prefix + ext)
    return row


def gmsh(stl, algorithm, name, target, h, tries, timeout, threads=1):
    """gmsh -3 on the merged STL with its size adjusted until its count is within 20% of target."""
    geo = stl[:-4] + ".geo"
    with open(geo, "w") as f:
        f.write('Merge "%s";\nSurface Loop(1) = {1};\nVolume(1) = {1};\n' % os.path.basename(stl))
    base = bl.run(["gmsh", geo, "-0", "-o", stl[:-4] + "_unrolled.geo_unrolled"], timeout=timeout)
    out = stl[:-4] + "_gmsh%d.vtk" % algorithm
    row = {"tool": name}
    size = h
    for _ in range(tries):
        run = bl.run(["gmsh", geo, "-3", "-nt", str(threads), "-bin", "-clmax", repr(size),
                      "-setnumber", "Mesh.Algorithm3D", str(algorithm),
                      "-setnumber", "Mesh.Optimize", "1",
                      "-setnumber", "Mesh.MeshSizeExtendFromBoundary", "0", "-o", out],
                     timeout=timeout)
        if not run.ok or not os.path.exists(out):
            return {"tool": name, "failed": run.failure()}
        count = vtk_tet_count(out)
        row.update(tets=count, seconds=bl.gmsh_wall(run.output, 3) or run.seconds,
                   peak_kb=run.peak_kb, added_kb=run.peak_kb - (base.peak_kb or 0),
                   setting="clmax=%.3g" % size)
        if abs(count / target - 1) <= 0.2:
            break
        size *= (count / target) ** (1.0 / 3.0)
    checked(out, stl[:-4] + ".vtu", row)
    os.remove(out)
    return row


def table_row(case, row):
    if "failed" in row:
        return [case, row["tool"], row["failed"]] + [None] * 11
    tets = row["tets"]
    front = row.get("front_seconds")
    return [case, row["tool"], tets, "%.2f" % row["seconds"],
            "%.0f" % (tets / row["seconds"]) if row["seconds"] > 0 else None,
            "%.2f" % front if front else None, "%.0f" % (tets / front) if front else None,
            "%.0f" % (row["peak_kb"] / 1024.0), "%.2f" % (row["added_kb"] / tets),
            bl.fmt(row.get("mean_s")), bl.fmt(row.get("min_s")), bl.fmt(row.get("min_dihedral")),
            "yes" if row.get("valid") else "no", (row.get("setting", "") + " " + row.get("note", "")).strip() or None]


def measure(args, workroot):
    """All cases up to --max-tets; returns the table rows and every tool's (tets, seconds)."""
    calibration = TETS_PER_UNIT_VOLUME_H3
    rows, timings = [], {}
    for target in [t for t in TARGETS if t <= args.max_tets]:
        workdir = os.path.join(workroot, "n%d" % target)
        os.makedirs(workdir, exist_ok=True)
        case = "%s ~%dk" % (args.model, target // 1000)
        volume = bl.model_info(args.model)["original"]["volume"]
        h = (calibration * volume / target) ** (1.0 / 3.0)
        prefix = os.path.join(workdir, "surface")
        made, run = pvpython_step(["surface", os.path.join(bl.DATA, args.model + ".igs"),
                                   "--element-size", repr(h), "--out", prefix], args.timeout)
        if made is None or "error" in made:
            rows.append([case, "surface", run.failure() if made is None else made["error"]] + [None] * 11)
            continue
        case += " (h=%.3g, %d triangles)" % (h, made["triangles"])
        volume = stl_volume(prefix + ".stl")
        results = [ours(prefix + ".vtu", h, workdir, args.timeout, threads)
                   for threads in (1, 2)]
        matched = results[0].get("tets", target)
        if "tets" in results[0]:
            calibration *= results[0]["tets"] / target
        results.append(tetgen(prefix + ".smesh", matched, volume, args.tries, args.timeout))
        results.append(gmsh(prefix + ".stl", 1, "gmsh Delaunay", matched, h, args.tries, args.timeout))
        results.append(gmsh(prefix + ".stl", 10, "gmsh HXT", matched, h, args.tries, args.timeout))
        results.append(gmsh(prefix + ".stl", 10, "gmsh HXT, 2 threads", matched, h, args.tries,
                            args.timeout, threads=2))
        for r in results:
            if "tets" in r and "failed" not in r:
                timings.setdefault(r["tool"], []).append((r["tets"], r["seconds"]))
            rows.append(table_row(case, r))
            print(" | ".join(str(c) for c in rows[-1]), flush=True)
    return rows, timings


def growth_table(timings):
    """Exponent p of seconds ~ tets^p between successive cases (1 = linear; n log n from 10^5 to
    10^6 is about 1.08), per tool."""
    pairs = max((len(v) for v in timings.values()), default=0) - 1
    headers = ["mesher"] + ["p, case %d→%d" % (i + 1, i + 2) for i in range(pairs)]
    rows = []
    for tool, points in timings.items():
        cells = []
        for (n1, t1), (n2, t2) in zip(points, points[1:]):
            usable = t1 > 0 and t2 > 0 and n2 != n1
            cells.append("%.2f" % (math.log(t2 / t1) / math.log(n2 / n1)) if usable else None)
        rows.append([tool] + cells + [None] * (pairs - len(cells)))
    return bl.markdown_table(headers, rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--max-tets", type=int, default=TARGETS[-1],
                        help="largest target count (10000 and 100000 make a quick run)")
    parser.add_argument("--model", default="sphere", help="Data model whose surface is meshed")
    parser.add_argument("--timeout", type=float, default=1800, help="seconds per tool run")
    parser.add_argument("--tries", type=int, default=3, help="runs per peer to match the count")
    parser.add_argument("--keep", default="", help="folder to keep the surfaces in")
    args = parser.parse_args()
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        rows, timings = measure(args, args.keep)
    else:
        with tempfile.TemporaryDirectory(prefix="afm-bench-") as workroot:
            rows, timings = measure(args, workroot)
    headers = ["surface", "mesher", "tets", "seconds", "tets/s", "AF seconds", "AF tets/s",
               "peak RSS MB", "KB/tet added",
               "mean S", "min S", "min dihedral °", "valid", "setting / note"]
    bl.write_results(
        "volume_speed", "Volume step: speed and memory vs TetGen and gmsh",
        ["Same closed surface for every tool (our linear surface mesh of `Data/%s.igs`); one core "
         "(gmsh `-nt 1`, ours `NumberOfThreads` 1) unless the row says 2 threads; the peers' sizes "
         "adjusted until their count is within ±20%% of ours (of our 1-thread mesh: the 2-thread "
         "mesh is the same). "
         "Seconds: the volume step as each tool times it (ours: SecondsVolumeMeshing, default "
         "optimization included; AF seconds: SecondsAdvancingFront, the front alone; TetGen: "
         "Total running seconds; gmsh: Done meshing 3D wall time, optimization included). "
         "KB/tet added: peak RSS minus the process with the surface loaded (ours: pvpython "
         "before the filter runs; gmsh: loading the .geo only; TetGen: whole process), divided "
         "by tets. S = 3r/R and dihedral angles from meshcheck.py, which also checks validity "
         "and conformity with the surface (valid). Per-run time limit %d s. Goals (issue 12): "
         "advancing front ≥ 150k tets/s and the volume step ≥ 100k tets/s on one core, 2 "
         "threads ≥ 1.7× one at 1M tets, ≤ 0.5 KB/tet, n log n growth."
         % (args.model, args.timeout)],
        [("", bl.markdown_table(headers, rows)),
         ("Growth of the time with the count (seconds ~ tets^p)", growth_table(timings))])


if __name__ == "__main__":
    main()
