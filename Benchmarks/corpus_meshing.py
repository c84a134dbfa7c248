"""Real CAD files from both corpora (../shared/corpus, ../shared/corpus2) through our whole
pipeline at default settings (10-node, what afm-mesh does) beside gmsh 4.8.4 on the same file at
the same size, in one run: how many files each tool meshes validly.

    /usr/bin/python3 Benchmarks/corpus_meshing.py [--files a.igs,b.stp] [--timeout 600] [--no-gmsh]
        [--update]   (--update: measure --files again, keep the other rows of the last run)
    /usr/bin/python3 Benchmarks/corpus_meshing.py --data connecting_rod,forging_die --out data_pipeline
        the same on Data models (Data/NAME.igs) instead of the corpora: the whole pipeline
        (IGES -> 10-node tets) beside gmsh's (OCC import, 2D, 3D, second order), issue 12
    /usr/bin/python3 Benchmarks/corpus_meshing.py --folder DIR --out external_meshing
        the same on every CAD file in DIR (files from outside the corpora, each taken as a solid
        file; its volume compared with OCCT's volume of our reader's B-Rep)

Ours: `afm_steps.py cad` (reader without display tessellation -> BRepSurfaceMesh ->
AdvancingFrontTetrahedralize), seconds per stage. gmsh: `gmsh FILE -3 -order 2 -nt 1` with OCC
healing and sewing (Geometry.OCCFixDegenerated, OCCFixSmallEdges, OCCFixSmallFaces,
OCCSewFaces, OCCMakeSolids, Geometry.Tolerance = 1e-3 of the diagonal, as our sewing; in the
file's unit, Geometry.OCCTargetUnit),
Delaunay (Mesh.Algorithm3D 1, Mesh.Optimize 1), -clmax = our ElementSizeUsed, -clmin = 1/100
of it, Mesh.MeshSizeFromCurvature 12 (our CurvatureElements); seconds = its 1D+2D+3D wall times
plus the rest of its run (import, second order). Every mesh goes through meshcheck.py; the volume
is compared with the corpus README's reference (corpus2) or OCCT's volume of the B-Rep as our
reader builds it (corpus, which has no reference column). `open`/`none` files get one row each:
what ours says and how long it takes. Writes Benchmarks/results/corpus_meshing.md.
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


def ours(path, workdir, timeout):
    out = os.path.join(workdir, os.path.basename(path) + "_ours.vtu")
    run = bl.run(["pvpython", STEPS, "cad", path, "--out", out], timeout=timeout)
    found = re.findall(r"^AFM_RESULT (.*)$", run.output, re.M)
    if not found:
        return {"failed": run.failure(), "seconds": run.seconds}
    result = json.loads(found[-1])
    result["seconds"] = run.seconds
    if not result["errors"]:
        result["report"] = bl.meshcheck(out)
    return result


# Our unit names -> OCCT's (xstep.cascade.unit): gmsh then works in the file's unit, as ours does
# and as the reference volumes are (OCCT's default would convert every file to millimetres).
OCCT_UNITS = {"MM": "MM", "CM": "CM", "M": "M", "IN": "INCH", "FT": "FT", "MI": "MI", "KM": "KM",
              "MIL": "MIL", "UM": "UM", "UIN": "UIN"}


def gmsh(path, h, unit, workdir, timeout):
    out = os.path.join(workdir, os.path.basename(path) + "_gmsh.vtk")
    cmd = ["gmsh", path, "-3", "-order", "2", "-nt", "1", "-bin", "-o", out,
           "-setnumber", "Mesh.MeshSizeFromCurvature", "12",
           "-setnumber", "Mesh.Algorithm3D", "1", "-setnumber", "Mesh.Optimize", "1"]
    for option in ("OCCFixDegenerated", "OCCFixSmallEdges", "OCCFixSmallFaces", "OCCSewFaces",
                   "OCCMakeSolids"):
        cmd += ["-setnumber", "Geometry." + option, "1"]
    # OCCT already works in millimetres by default; and gmsh 4.8.4 fails on IGES files when asked
    # for MM explicitly ("Could not set OpenCASCADE target unit 'MM'", exit 1).
    if unit in OCCT_UNITS and unit != "MM":
        cmd += ["-setstring", "Geometry.OCCTargetUnit", OCCT_UNITS[unit]]
    if h:
        # Our default size is 1/20 of the diagonal; our sewing tolerance 1e-3 of it.
        cmd += ["-clmax", repr(h), "-clmin", repr(0.01 * h),
                "-setnumber", "Geometry.Tolerance", repr(1e-3 * 20 * h)]
    run = bl.run(cmd, timeout=timeout)
    if not run.ok or not os.path.exists(out):
        return {"failed": run.failure(), "seconds": run.seconds}
    return {"seconds": run.seconds, "report": bl.meshcheck(out)}


def quality_cells(report, reference):
    """tets, mean S, min S, min dihedral, volume error, valid (from meshcheck's report)."""
    if not report or "quality" not in report:
        return ["-"] * 5 + ["no: " + str((report or {}).get("error", "no report"))[:60]]
    q = report["quality"]
    volume = report.get("volume_tets")
    error = "-"
    if reference and volume:
        error = "%+.2f%%" % (100 * (volume / reference - 1))
    return [report["tets"], bl.fmt(q["S_mean"]), bl.fmt(q["S_min"]),
            "%.1f" % q["dihedral_min_deg"], error,
            "yes" if report["ok"] else "no: " + bl.meshcheck_problems(report)[11:80]]


def measure(folder, name, expect, ref_volume, ref_solids, workdir, args):
    """One file's row: ('solid', row) or ('other', row)."""
    path = os.path.join(folder, name)
    corpus = os.path.basename(folder)
    r = ours(path, workdir, args.timeout)
    print(name, json.dumps({k: v for k, v in r.items() if k != "report"})[:600], flush=True)
    if expect not in ("solid", "solid*"):
        outcome = r.get("failed") or ("; ".join(r["errors"])[:160] if r["errors"] else
                                       "meshed (%s tets)" % r.get("tets"))
        return "other", [corpus, "`%s`" % name, expect, outcome, "%.1f" % r["seconds"]]
    reference = ref_volume or r.get("brep_volume")
    ours_cells = quality_cells(r.get("report"), reference)
    if r.get("failed") or r.get("errors"):
        ours_cells[-1] = "no: " + (r.get("failed") or "; ".join(r["errors"]))[:110]
    stage = ["%.1f" % r[k] if k in r else "-" for k in
             ("read_seconds", "surface_seconds", "volume_seconds")]
    row = [corpus, "`%s`" % name, "%s/%s" % (r.get("solids", "-"), ref_solids or "?")]
    row += stage + ours_cells
    if not args.no_gmsh:
        g = gmsh(path, r.get("element_size"), r.get("unit"), workdir, args.timeout)
        g_cells = quality_cells(g.get("report"), reference)
        if g.get("failed"):
            g_cells[-1] = "no: " + g["failed"][:80]
        row += ["%.1f" % g["seconds"], g_cells[0], g_cells[1], g_cells[3], g_cells[4],
                g_cells[5]]
        print("  gmsh", g_cells, flush=True)
    return "solid", row


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--files", default="", help="comma-separated file names (default: all)")
    parser.add_argument("--timeout", type=float, default=600)
    parser.add_argument("--no-gmsh", action="store_true")
    parser.add_argument("--update", action="store_true",
                        help="measure only --files again and keep the other rows of the last run "
                             "(Benchmarks/results/OUT.json)")
    parser.add_argument("--render", action="store_true",
                        help="measure nothing: write the table again from OUT.json")
    parser.add_argument("--out", default="corpus_meshing")
    parser.add_argument("--data", default="",
                        help="comma-separated Data model names, measured instead of the corpora")
    parser.add_argument("--folder", default="",
                        help="measure every .igs/.iges/.stp/.step/.brep file of this folder "
                             "instead of the corpora")
    args = parser.parse_args()
    wanted = set(filter(None, args.files.split(",")))
    workdir = tempfile.mkdtemp(prefix="afm_corpus_bench_")
    rows_file = os.path.join(bl.RESULTS, args.out + ".json")
    rows = {}  # file name -> [kind, row], in corpus order
    if (args.update or args.render) and os.path.exists(rows_file):
        rows = json.load(open(rows_file))
    os.makedirs(bl.RESULTS, exist_ok=True)
    order = []
    if args.data:
        sources = [(bl.DATA, m + ".igs", "solid", None, None) for m in args.data.split(",")]
    elif args.folder:
        cad = (".igs", ".iges", ".stp", ".step", ".brep")
        sources = [(os.path.abspath(args.folder), name, "solid", None, None)
                   for name in sorted(os.listdir(args.folder)) if name.lower().endswith(cad)]
    else:
        sources = bl.corpus_rows()
    for folder, name, expect, ref_volume, ref_solids in sources:
        order.append(name)
        if args.render or (wanted and name not in wanted):
            continue
        rows[name] = list(measure(folder, name, expect, ref_volume, ref_solids, workdir, args))
        with open(rows_file, "w") as f:  # after every file: a long run keeps what it measured
            json.dump(rows, f, indent=0)
    # One line per cell: messages with line breaks would break the Markdown table.
    def cells(row):
        return [str(v).replace("\n", " ").replace("|", "/") for v in row]
    solid_rows = [cells(rows[n][1]) for n in order if n in rows and rows[n][0] == "solid"]
    other_rows = [cells(rows[n][1]) for n in order if n in rows and rows[n][0] == "other"]
    with_gmsh = bool(solid_rows) and len(solid_rows[0]) > 12
    headers = ["corpus", "file", "solids ours/ref", "read s", "surface s", "volume s", "tets",
               "mean S", "min S", "min dihedral", "corner-tet volume vs ref", "valid"]
    if with_gmsh:
        headers += ["gmsh s", "gmsh tets", "gmsh mean S", "gmsh min dihedral", "gmsh volume",
                    "gmsh valid"]
    summary = "Solid files: %d; meshed validly by ours: %d%s." % (
        len(solid_rows), sum(r[11] == "yes" for r in solid_rows),
        ", by gmsh: %d" % sum(r[-1] == "yes" for r in solid_rows) if with_gmsh else "")
    notes = [summary,
             "Ours at default settings, 10-node (afm-mesh's defaults, threads: all cores, used "
             "across solids); gmsh at our element size, second order, OCC healing and sewing, "
             "one thread. Volume vs " + ("OCCT's volume of our reader's B-Rep" if args.folder
                                          else "the corpus2 README's reference (corpus: OCCT's "
                                               "volume of our reader's B-Rep)") +
             ", of the corner tetrahedra for both tools "
             "(a 10-node mesh fills the curved volume; the corpus test checks that within 2%). "
             "'valid' is meshcheck.py's verdict "
             "(positive, conforming, closed, tet volume = enclosed volume)."]
    tables = [("Solid files", bl.markdown_table(headers, solid_rows))]
    if other_rows:
        tables.append(("Open and none files: what ours says",
                       bl.markdown_table(["corpus", "file", "expect", "ours", "seconds"],
                                         other_rows)))
    title = ("Data models, whole pipeline: ours vs gmsh" if args.data else
             "CAD files of %s: ours vs gmsh" % os.path.basename(os.path.abspath(args.folder))
             if args.folder else "Real CAD files: ours vs gmsh")
    bl.write_results(args.out, title, notes, tables)
    print(summary)


if __name__ == "__main__":
    main()
