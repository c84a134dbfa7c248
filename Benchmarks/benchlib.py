"""Shared helpers of the benchmarks: paths, running a tool with its time and peak memory,
reading gmsh .msh v2 files, triangle quality, the independent tet checker, Markdown tables.

Importable from pvpython and from /usr/bin/python3 alike (numpy only), so every tool's mesh
is measured by the same code.
"""
import datetime
import json
import os
import re
import subprocess
import time

import numpy as np

BENCH_DIR = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(BENCH_DIR)
DATA = os.path.join(REPO, "Data")
RESULTS = os.path.join(BENCH_DIR, "results")
BUILD = os.path.abspath(os.environ.get("AFM_BUILD_DIR", os.path.join(REPO, "build")))
PLUGIN = os.environ.get("AFM_PLUGIN", os.path.join(
    BUILD, "lib", "paraview-5.11", "plugins", "AdvancingFrontMesher", "AdvancingFrontMesher.so"))
MESHCHECK = os.environ.get("AFM_MESHCHECK",
                           os.path.join(REPO, "..", "shared", "tools", "meshcheck.py"))
SYSTEM_PYTHON = "/usr/bin/python3"
CORPORA = [os.path.join(REPO, "..", "shared", "corpus"), os.path.join(REPO, "..", "shared", "corpus2")]

DATA_MODELS = ["cube", "cylinder", "sphere", "torus", "box_with_hole", "two_boxes",
               "cylinder_with_holes", "connecting_rod", "object_with_holes", "forging_die"]
PAPER_MODELS = ["cylinder_with_holes", "connecting_rod", "object_with_holes", "forging_die"]


def model_info(name):
    """The model's entry of Data/models.json (description, exact volume, bounding box)."""
    with open(os.path.join(DATA, "models.json")) as f:
        return next(m for m in json.load(f)["models"] if m["name"] == name)


def corpus_rows():
    """(folder, file, expect, reference volume or None, reference solids or None) per README row."""
    rows = []
    for folder in CORPORA:
        readme = os.path.join(folder, "README.md")
        if not os.path.exists(readme):
            continue
        header = None
        for line in open(readme):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if line.startswith("| file"):
                header = cells
                continue
            m = re.match(r"`([^`]+)`", cells[0]) if header and line.startswith("| `") else None
            if not m:
                continue
            row = dict(zip(header, cells))
            volume = float(row["volume"]) if "volume" in row else None
            solids = int(row["solids"]) if "solids" in row else None
            rows.append((folder, m.group(1), row["expect"], volume, solids))
    return rows


def diagonal(name):
    """Bounding-box diagonal of a Data model (our default ElementSize is 1/20 of it)."""
    b = model_info(name)["original"]["bbox"]
    return ((b[3] - b[0]) ** 2 + (b[4] - b[1]) ** 2 + (b[5] - b[2]) ** 2) ** 0.5


class Run:
    """Outcome of one external command: exit status, wall seconds, peak RSS (KB), output."""

    def __init__(self, returncode, seconds, peak_kb, output, timed_out):
        self.returncode, self.seconds, self.peak_kb = returncode, seconds, peak_kb
        self.output, self.timed_out = output, timed_out

    @property
    def ok(self):
        return self.returncode == 0 and not self.timed_out

    def failure(self):
        """A short reason for a table cell."""
        if self.timed_out:
            return "failed: no result within %d s (killed)" % self.seconds
        last = [line for line in self.output.strip().splitlines() if line.strip()][-1:]
        return "failed: exit %d%s" % (self.returncode, (" (" + last[0][-80:] + ")") if last else "")


def run(cmd, timeout=None, cwd=None, env=None):
    """Runs cmd, returning its wall time, its own peak RSS and its output.

    The peak comes from /usr/bin/time, whose child is forked from a small process: rusage of a
    child forked from this (large) interpreter would count the interpreter's pages. Output goes
    to a temporary file so that large logs cannot block a pipe; on timeout the whole process
    group is killed.
    """
    import tempfile
    with tempfile.TemporaryFile(mode="w+") as log, \
            tempfile.NamedTemporaryFile(mode="r", suffix=".rss") as rss:
        start = time.time()
        proc = subprocess.Popen(["/usr/bin/time", "-f", "%M", "-o", rss.name] + list(cmd),
                                stdout=log, stderr=subprocess.STDOUT, cwd=cwd, env=env,
                                start_new_session=True)
        try:
            proc.wait(timeout=timeout)
            timed_out = False
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, 9)
            proc.wait()
            timed_out = True
        seconds = timeout if timed_out else time.time() - start
        log.seek(0)
        peak = re.findall(r"^(\d+)$", rss.read(), re.M)
        return Run(proc.returncode, seconds, int(peak[-1]) if peak else None, log.read(),
                   timed_out)


def machine():
    """Date, core count, CPU model and peer versions: the header of every results table."""
    cpu = "unknown"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    versions = []
    for name, cmd in (("gmsh", ["gmsh", "--version"]),):
        try:
            out = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
            versions.append("%s %s" % (name, (out.stdout + out.stderr).strip().splitlines()[-1]))
        except (OSError, subprocess.SubprocessError, IndexError):
            versions.append("%s missing" % name)
    for pkg in ("tetgen", "python3-netgen"):
        out = subprocess.run(["dpkg-query", "-W", "-f=${Version}", pkg],
                             capture_output=True, text=True)
        versions.append("%s %s" % (pkg, out.stdout.strip() or "missing"))
    load = os.getloadavg()[0]
    return ("%s; Debian %s; nproc %d; CPU %s; load average at start %.1f; %s; %s"
            % (datetime.date.today().isoformat(), _debian(), os.cpu_count(), cpu, load,
               ", ".join(versions), _build_source()))


def _build_source():
    """Which source was measured: when the plugin was built, and the work tree's commit now."""
    git = ["git", "-C", REPO]
    head = subprocess.run(git + ["rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    dirty = subprocess.run(git + ["status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True)
    built = (datetime.datetime.fromtimestamp(os.path.getmtime(PLUGIN)).strftime("%Y-%m-%d %H:%M")
             if os.path.exists(PLUGIN) else "?")
    return "plugin built %s from the work tree; its HEAD now %s%s" % (
        built, head.stdout.strip() or "?", " (with uncommitted changes)" if dirty.stdout.strip() else "")


def _debian():
    try:
        return open("/etc/debian_version").read().strip()
    except OSError:
        return "?"


def read_msh2(path):
    """Nodes (n,3) and elements by gmsh type (2: triangle, 4: tetrahedron) of an ASCII .msh 2.2."""
    with open(path) as f:
        text = f.read()
    nodes_block = text.split("$Nodes\n", 1)[1].split("$EndNodes", 1)[0].split("\n", 1)[1]
    raw = np.array(nodes_block.split(), dtype=np.float64).reshape(-1, 4)
    tags = raw[:, 0].astype(np.int64)
    index = np.full(tags.max() + 1, -1, dtype=np.int64)
    index[tags] = np.arange(len(tags))
    points = raw[:, 1:4]
    elements = {}
    lines = text.split("$Elements\n", 1)[1].split("$EndElements", 1)[0].split("\n")[1:]
    by_type = {}
    for line in lines:
        fields = line.split()
        if len(fields) > 2:
            by_type.setdefault(int(fields[1]), []).append(fields)
    for etype, nodes_per in ((2, 3), (4, 4)):
        rows = by_type.get(etype)
        if rows:
            ntags = int(rows[0][2])
            conn = np.array([r[3 + ntags:3 + ntags + nodes_per] for r in rows], dtype=np.int64)
            elements[etype] = index[conn]
    return points, elements


def triangle_quality(points, triangles):
    """Minimum angle (degrees) and 2r/R of each triangle (corner nodes only)."""
    a, b, c = (points[triangles[:, k]] for k in range(3))
    la, lb, lc = (np.linalg.norm(b - c, axis=1), np.linalg.norm(c - a, axis=1),
                  np.linalg.norm(a - b, axis=1))
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        def angle(opposite, s1, s2):
            return np.degrees(np.arccos(np.clip((s1 ** 2 + s2 ** 2 - opposite ** 2) / (2 * s1 * s2), -1, 1)))
        min_angle = np.minimum(np.minimum(angle(la, lb, lc), angle(lb, lc, la)), angle(lc, la, lb))
        # r = 2A/(a+b+c), R = abc/(4A): 2r/R = 16 A^2 / (abc (a+b+c))
        ratio = 16 * area ** 2 / (la * lb * lc * (la + lb + lc))
    return np.nan_to_num(min_angle), np.nan_to_num(ratio)


def triangle_stats(points, triangles):
    """The surface-quality columns of the tables for one triangle set."""
    min_angle, ratio = triangle_quality(points, triangles)
    return {"triangles": len(triangles), "frac_ge30": float(np.mean(min_angle >= 30.0)),
            "min_angle": float(min_angle.min()), "below15": int(np.sum(min_angle < 15.0)),
            "mean_ratio": float(ratio.mean())}


def meshcheck(mesh, surface=None, timeout=3600):
    """Runs the independent checker on a mesh file (any tool's) and returns its JSON report."""
    cmd = [SYSTEM_PYTHON, MESHCHECK, mesh]
    if surface:
        cmd += ["--surface", surface]
    result = run(cmd, timeout=timeout)
    try:
        return json.loads(result.output[result.output.index("{"):])
    except ValueError:
        return {"ok": False, "error": result.output.strip()[-200:]}


def meshcheck_problems(report):
    """What made meshcheck reject a mesh, as a short text ('' when it passed)."""
    if report.get("ok"):
        return ""
    keys = ("error", "nonpositive_volume", "faces_shared_by_more_than_two",
            "boundary_edges_not_shared_by_two", "surface_triangles_missing",
            "boundary_faces_not_in_surface", "inconsistent_mid_nodes")
    found = ["%s %s" % (k, report[k]) for k in keys if report.get(k)]
    if report.get("volume_rel_diff", 0) >= 1e-8:
        found.append("volume_rel_diff %.2g" % report["volume_rel_diff"])
    return "meshcheck: " + (", ".join(found) or "not ok")


def gmsh_wall(log, dim):
    """Wall seconds gmsh itself reports for meshing dimension dim ('Done meshing 3D (Wall 1.2s')."""
    found = re.findall(r"Done meshing %dD \(Wall ([0-9.eE+-]+)s" % dim, log)
    return float(found[-1]) if found else None


def write_legacy_vtk(path, points, tets):
    """Writes linear tetrahedra as a legacy ASCII .vtk unstructured grid (for meshcheck)."""
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 3.0\nbench\nASCII\nDATASET UNSTRUCTURED_GRID\n")
        f.write("POINTS %d double\n" % len(points))
        np.savetxt(f, points, fmt="%.17g")
        f.write("CELLS %d %d\n" % (len(tets), 5 * len(tets)))
        np.savetxt(f, np.hstack([np.full((len(tets), 1), 4), tets]), fmt="%d")
        f.write("CELL_TYPES %d\n" % len(tets))
        np.savetxt(f, np.full(len(tets), 10), fmt="%d")


def match_count(mesh_at, target, size, tries, exponent):
    """Runs mesh_at(size) -> row until row["tets"] is within 20% of target (at most `tries` runs).

    The count is taken to follow size**exponent (-3 for a length, -1 for a volume bound); after
    two runs the exponent is re-estimated from them (a secant step in log-log), since surface
    refinement makes a CAD model's count grow slower than the nominal size predicts. A step
    changes the size by at most a factor e. Returns the matched row, or else the closest one
    with a note saying the count stayed unmatched.
    """
    import math
    history, best = [], None
    for _ in range(tries):
        row = mesh_at(size)
        if "failed" in row or not target or abs(row["tets"] / target - 1) <= 0.2:
            return row
        if best is None or abs(math.log(row["tets"] / target)) < abs(math.log(best["tets"] / target)):
            best = row
        history.append((math.log(size), math.log(row["tets"])))
        if len(history) >= 2 and history[-1][0] != history[-2][0]:
            slope = (history[-1][1] - history[-2][1]) / (history[-1][0] - history[-2][0])
            exponent = min(max(slope, -6.0), -0.5)
        step = (math.log(target) - history[-1][1]) / exponent
        size = math.exp(history[-1][0] + min(max(step, -1.0), 1.0))
    best["note"] = (best.get("note", "") + "; count not matched in %d tries" % tries).lstrip("; ")
    return best


def markdown_table(headers, rows):
    """A GitHub Markdown table; None cells print as an em dash."""
    def cell(v):
        return "—" if v is None else str(v)
    lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in rows]
    return "\n".join(lines)


def write_results(name, title, notes, tables):
    """Writes Benchmarks/results/NAME.md: a title, the machine line, notes and the tables."""
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, name + ".md")
    with open(path, "w") as f:
        f.write("# %s\n\n%s\n\n" % (title, machine()))
        for note in notes:
            f.write(note + "\n\n")
        for caption, table in tables:
            if caption:
                f.write("### %s\n\n" % caption)
            f.write(table + "\n\n")
    print("wrote " + path)
    return path


def fmt(value, digits=3):
    """A number for a table cell with the given significant digits (None stays None)."""
    if value is None:
        return None
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    return "%.*g" % (digits, value)
