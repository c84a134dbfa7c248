"""Tetrahedron quality of our whole pipeline beside gmsh and Netgen on every Data model, at
element counts matched within 20%, and the S histograms of the paper-like models.

Run with the system Python (it starts pvpython, gmsh and Netgen as subprocesses):

    /usr/bin/python3 Benchmarks/quality_vs_peers.py [--models cube,sphere] [--timeout 600]

For each model at default settings, ours: IGESBRepReader -> BRepSurfaceMesh -> Advancing Front
Tetrahedralize (linear), seconds = surface + volume filter updates. Then, with the size adjusted
until the tet count is within 20% of ours (at most --tries runs):
  gmsh Delaunay / HXT   gmsh -3 -nt 1 on the same IGES file, Mesh.Algorithm3D 1 (with
                        Mesh.Optimize 1) or 10, -clmax h -clmin h/100,
                        Mesh.MeshSizeFromCurvature 12 (our CurvatureElements); seconds = its
                        own 1D + 2D + 3D wall times
  Netgen (STEP)         python3-netgen on a STEP export of the model (its IGES loading is
                        broken), MeshingParameters(maxh); this module keeps one surface mesh
                        whatever maxh, so its count may stay unmatched (said in the note)
  Netgen (our surface)  Netgen's volume mesher on our surface mesh, maxh adjusted
Every mesh is measured by meshcheck.py: mean S = 3r/R, fraction S >= 0.8, min S, min dihedral
angle, validity. Writes Benchmarks/results/quality_vs_peers.md and s_histograms.png.
"""
import argparse
import json
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchlib as bl  # noqa: E402

STEPS = os.path.join(bl.BENCH_DIR, "afm_steps.py")
NETGEN = os.path.join(bl.BENCH_DIR, "netgen_mesh.py")
CURVATURE_ELEMENTS = 12


def measured(tool, mesh, seconds, note="", surface=None):
    """A result row from meshcheck's report on the mesh file."""
    report = bl.meshcheck(mesh, surface)
    if "quality" not in report:
        return {"tool": tool, "failed": "failed: meshcheck: " + str(report.get("error"))[:120]}
    q = report["quality"]
    note = "; ".join(n for n in (note, bl.meshcheck_problems(report)) if n)
    return {"tool": tool, "tets": report["tets"], "seconds": seconds, "note": note,
            "mean_s": q["S_mean"], "frac08": q["S_frac_ge_0.8"], "min_s": q["S_min"],
            "min_dihedral": q["dihedral_min_deg"], "valid": report["ok"],
            "histogram": q["histogram_0.1"]}


def forced_note(result):
    """The tets the surface forces (all nodes on it), reported apart as the targets ask."""
    if "forced_tets" not in result:
        return ""
    note = "%d tets forced by the surface (all nodes on it)" % result["forced_tets"]
    if result.get("min_s_forced") is not None:
        note += ", worst S %.3f" % result["min_s_forced"]
        if result.get("worst_forced_triangle") is not None:
            note += " on a surface triangle of 2r/R %.3f" % result["worst_forced_triangle"]
        else:
            note += " (no face of it on the surface: it bridges surface nodes)"
    if result.get("min_s_unforced") is not None:
        note += "; min S of the other tets %.3f" % result["min_s_unforced"]
    return note


def ours(model, workdir, timeout):
    out = os.path.join(workdir, model + "_ours.vtu")
    run = bl.run(["pvpython", STEPS, "pipeline", os.path.join(bl.DATA, model + ".igs"),
                  "--out", out], timeout=timeout)
    found = re.findall(r"^AFM_RESULT (.*)$", run.output, re.M)
    if not found:
        return {"tool": "ours", "failed": run.failure()}, None
    result = json.loads(found[-1])
    if "error" in result:
        return {"tool": "ours", "failed": "failed: " + result["error"][:160]}, result.get("element_size")
    # A face shared by two solids is in our surface once per solid but is no boundary face of
    # the conforming tet mesh, so the exact boundary = surface check applies to one solid only.
    single = bl.model_info(model)["original"]["solids"] == 1
    row = measured("ours", out, result["surface_seconds"] + result["volume_seconds"],
                   "h=%.3g (default), %d triangles; advancing front %.2f s, optimization %.2f s; %s"
                   % (result["element_size"], result["triangles"], result.get("front_seconds", 0),
                      result.get("optimization_seconds", 0), forced_note(result)),
                   surface=out[:-4] + "_surface.vtu" if single else None)
    return row, result["element_size"]


def gmsh_at(model, algorithm, name, workdir, timeout):
    def mesh(h):
        out = os.path.join(workdir, "%s_gmsh%d.vtk" % (model, algorithm))
        run = bl.run(["gmsh", os.path.join(bl.DATA, model + ".igs"), "-3", "-nt", "1", "-bin",
                      "-clmax", repr(h), "-clmin", repr(0.01 * h),
                      "-setnumber", "Mesh.MeshSizeFromCurvature", str(CURVATURE_ELEMENTS),
                      "-setnumber", "Mesh.Algorithm3D", str(algorithm),
                      "-setnumber", "Mesh.Optimize", "1", "-o", out], timeout=timeout)
        if not run.ok or not os.path.exists(out):
            return {"tool": name, "failed": run.failure()}
        walls = [bl.gmsh_wall(run.output, d) for d in (1, 2, 3)]
        return measured(name, out, sum(w for w in walls if w), "clmax=%.3g" % h)
    return mesh


def netgen_at(mode, source, name, out, timeout):
    def mesh(h):
        run = bl.run([bl.SYSTEM_PYTHON, NETGEN, mode, source, "--maxh", repr(h), "--out", out],
                     timeout=timeout)
        found = re.findall(r"^NETGEN_RESULT (.*)$", run.output, re.M)
        if not found:
            return {"tool": name, "failed": run.failure()}
        result = json.loads(found[-1])
        if not result["tets"]:
            return {"tool": name, "failed": "failed: no tetrahedra (%d surface triangles)" % result["triangles"]}
        return measured(name, out, result["seconds"],
                        "maxh=%.3g, %d surface triangles" % (h, result["triangles"]))
    return mesh


def step_files(workdir):
    """STEP copies of the Data models, written by the build's afm_generate_models."""
    folder = os.path.join(workdir, "step")
    os.makedirs(folder, exist_ok=True)
    run = bl.run([os.path.join(bl.BUILD, "Data", "afm_generate_models"), "--step", folder])
    return folder if run.ok else None


def table_row(model, ours_tets, row):
    if "failed" in row:
        return [model, row["tool"], row["failed"]] + [None] * 8
    ratio = "%.2f" % (row["tets"] / ours_tets) if ours_tets else None
    return [model, row["tool"], row["tets"], ratio, "%.3f" % row["mean_s"],
            "%.1f%%" % (100 * row["frac08"]), "%.3f" % row["min_s"], "%.1f" % row["min_dihedral"],
            "%.2f" % row["seconds"], "yes" if row["valid"] else "no", row["note"] or None]


def plot_histograms(histograms, path):
    """Our S histograms (fraction per 0.1 bin) of the paper-like models, in one PNG."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(histograms), figsize=(4 * len(histograms), 3.4), squeeze=False)
    for ax, (model, counts) in zip(axes[0], histograms.items()):
        total = float(sum(counts))
        ax.bar([0.05 + 0.1 * i for i in range(10)], [c / total for c in counts], width=0.09,
               color="tab:blue")
        ax.axvspan(0.8, 1.0, color="tab:green", alpha=0.12, label="paper: most elements here")
        ax.set_title("%s\n%d tets, %.0f%% with S ≥ 0.8" % (model, total, 100 * sum(counts[8:]) / total),
                     fontsize=9)
        ax.set_xlabel("S = 3r/R")
        ax.set_xlim(0, 1)
    axes[0][0].set_ylabel("fraction of tetrahedra")
    axes[0][0].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print("wrote " + path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--models", default=",".join(bl.DATA_MODELS))
    parser.add_argument("--timeout", type=float, default=600, help="seconds per tool run")
    parser.add_argument("--tries", type=int, default=5, help="runs per peer to match the count")
    args = parser.parse_args()
    rows, histograms = [], {}
    with tempfile.TemporaryDirectory(prefix="afm-quality-") as workdir:
        steps = step_files(workdir)
        for model in args.models.split(","):
            mine, h = ours(model, workdir, args.timeout)
            target = mine.get("tets")
            h = h or bl.diagonal(model) / 20
            results = [mine]
            for algorithm, name in ((1, "gmsh Delaunay+optimize"), (10, "gmsh HXT")):
                results.append(bl.match_count(gmsh_at(model, algorithm, name, workdir, args.timeout),
                                              target, h, args.tries, -3))
            step = os.path.join(steps, model + ".step") if steps else None
            if step and os.path.exists(step):
                results.append(bl.match_count(
                    netgen_at("step", step, "Netgen (STEP)", os.path.join(workdir, model + "_ng.vtk"),
                              args.timeout), target, h, args.tries, -3))
            else:
                results.append({"tool": "Netgen (STEP)", "failed": "failed: no STEP file written"})
            surface = os.path.join(workdir, model + "_ours_surface.vtu")
            if os.path.exists(surface):
                results.append(bl.match_count(
                    netgen_at("surface", surface, "Netgen (our surface)",
                              os.path.join(workdir, model + "_ngs.vtk"), args.timeout),
                    target, h, args.tries, -3))
            if model in bl.PAPER_MODELS and "histogram" in mine:
                histograms[model] = mine["histogram"]
            for r in results:
                rows.append(table_row(model, target, r))
                print(" | ".join(str(c) for c in rows[-1]), flush=True)
    headers = ["model", "mesher", "tets", "tets / ours", "mean S", "S ≥ 0.8", "min S",
               "min dihedral °", "seconds", "valid", "setting / note"]
    if histograms:
        os.makedirs(bl.RESULTS, exist_ok=True)
        plot_histograms(histograms, os.path.join(bl.RESULTS, "s_histograms.png"))
    bl.write_results(
        "quality_vs_peers", "Tetrahedron quality: ours vs gmsh and Netgen",
        ["Every Data model (B-Rep IGES; STEP for Netgen) at our default settings; the peers' "
         "sizes adjusted until their tet count is within ±20%% of ours (tets / ours). Linear "
         "tetrahedra. S = 3r/R, fraction S ≥ 0.8, min S and min dihedral angle from "
         "meshcheck.py for every tool; valid = positive volumes, conforming, closed boundary, "
         "volume enclosed (and, for ours on one-solid models, boundary = our surface mesh). "
         "Seconds: ours surface + volume filters; gmsh its 1D+2D+3D wall times; Netgen "
         "GenerateMesh or GenerateVolumeMesh. Netgen (STEP) keeps one coarse surface whatever "
         "maxh (this module's limitation), so its rows are not at our surface resolution. "
         "Targets (issue 5): mean S ≥ 0.87 and above every peer, ≥ 85%% with S ≥ 0.8, min "
         "dihedral ≥ 10°, min S ≥ 0.2. Per-run time limit %d s." % args.timeout,
         "![S histograms](s_histograms.png)" if histograms else ""],
        [("", bl.markdown_table(headers, rows))])


if __name__ == "__main__":
    main()
