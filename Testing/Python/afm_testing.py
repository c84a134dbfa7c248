"""Shared helpers for the pvpython tests: plugin loading, field-data access, message capture."""
import json
import os
import sys

SKIP = 77  # ctest SKIP_RETURN_CODE

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DATA_DIR = os.path.join(SOURCE_DIR, "Data")
CORPUS_DIR = os.environ.get("AFM_CORPUS", os.path.join(SOURCE_DIR, "..", "shared", "corpus"))


CORPUS2_DIR = os.environ.get("AFM_CORPUS2", os.path.join(SOURCE_DIR, "..", "shared", "corpus2"))
KNOWN_DEFECTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus_known_defects.txt")


def corpus_file(parser):
    """Adds the corpus file's NAME and --corpus DIR (default ../shared/corpus) to `parser`,
    parses the command line and returns (args, the file's path); exits with a visible skip when
    the folder or the file is not there."""
    parser.add_argument("name")
    parser.add_argument("--corpus", default=CORPUS_DIR)
    args = parser.parse_args()
    path = os.path.join(args.corpus, args.name)
    if not os.path.isdir(args.corpus) or not os.path.exists(path):
        print("SKIPPED: %s is not there" % path)
        sys.exit(SKIP)
    return args, path


def known_corpus_defect(kind, name):
    """What corpus_known_defects.txt says fails today in the `kind` test ("reader" or
    "pipeline") of the corpus file `name`, or None."""
    for line in open(KNOWN_DEFECTS):
        if not line.strip() or line.startswith("#"):
            continue
        test, _, why = line.partition("|")
        if test.split() == [kind, name]:
            return why.strip()
    return None


def plugin_path():
    path = os.environ.get("AFM_PLUGIN", "")
    if not path or not os.path.exists(path):
        raise SystemExit("AFM_PLUGIN does not name the built plugin: %r" % path)
    return path


def load_plugin(ns):
    from paraview import simple
    simple.LoadPlugin(plugin_path(), ns=ns)


def data_models():
    """The shipped models and their reference summaries (written by Data/GenerateModels)."""
    with open(os.path.join(DATA_DIR, "models.json")) as f:
        return json.load(f)["models"]


def save(path, proxy):
    """SaveData with inline base64 for VTK XML files: VTK 9.2's reader cannot parse raw appended
    data with the expat of an up-to-date bookworm (2.5.0-1+deb12u5, reparse deferral)."""
    from paraview import simple
    if os.path.splitext(path)[1] in (".vtu", ".vtp", ".vtm", ".vti", ".vts", ".vtr"):
        simple.SaveData(path, proxy=proxy, DataMode="Binary")
    else:
        simple.SaveData(path, proxy=proxy)


def write_xml(writer, path, data):
    """Writes `data` with a VTK XML writer in inline binary mode (see save())."""
    writer.SetFileName(path)
    writer.SetInputData(data)
    writer.SetDataModeToBinary()
    if not writer.Write():
        raise RuntimeError("could not write " + path)


# -noreset: Xvfb otherwise resets whenever its last client disconnects, and a window opened during
# that reset gets "bad X server connection" and aborts (example.solver with both cores busy: 1 run
# in 5 before, none in 10 with it).
XVFB_SERVER_ARGS = "-screen 0 1280x1024x24 -noreset"


def run_gui_script(script, extra_env, timeout, test_scripts=(), macros=()):
    """Runs `script` in the paraview GUI under Xvfb with the plugin on PV_PLUGIN_PATH and returns
    (exit code, log), or (None, log) if it did not finish within `timeout` seconds. A private
    settings directory and --dr (no registry): the user's settings do not change the images, and
    the "Welcome to ParaView" dialog, which a nested event loop (creating a layout) otherwise
    opens modally under Xvfb and which waits forever, stays closed. xvfb-run, Xvfb and paraview
    run as one process group, ended together on a hang. `test_scripts` (QtTesting XML event files)
    are played after `script`, in order; `macros` (Python files) are installed as Macros-menu
    entries named by their file names, for the event files to run."""
    import signal
    import subprocess
    import tempfile
    env = dict(os.environ, **extra_env)
    env["PV_PLUGIN_PATH"] = os.path.dirname(plugin_path())
    env["XDG_CONFIG_HOME"] = tempfile.mkdtemp(prefix="afm_gui_settings_")
    for macro in macros:
        folder = os.path.join(env["XDG_CONFIG_HOME"], "ParaView", "Macros")
        os.makedirs(folder, exist_ok=True)
        import shutil
        shutil.copy(macro, folder)
    cmd = ["xvfb-run", "-a", "-s", XVFB_SERVER_ARGS, "paraview", "--dr",
           "--script=" + script] + ["--test-script=" + t for t in test_scripts] + ["--exit"]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)
    try:
        log, _ = proc.communicate(timeout=timeout)
        return proc.returncode, log
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        log, _ = proc.communicate()
        return None, log


MESHCHECK = os.environ.get("AFM_MESHCHECK",
                           os.path.join(SOURCE_DIR, "..", "shared", "tools", "meshcheck.py"))
# Set when a test wanted meshcheck.py and it was absent: Checker.close() then reports a skip
# (ctest SKIP_RETURN_CODE) instead of a pass, once every other check has passed.
meshcheck_missing = False


def check_grading(checker, grid, p99_limit=1.35, largest_limit=1.6):
    """Checks that neighbouring triangles of `grid` differ in size by the grading limit."""
    p99, largest = neighbour_size_ratios(grid)
    print("neighbouring triangles' size ratio: 99%% within %.3f, largest %.3f" % (p99, largest))
    checker.check(p99 <= p99_limit and largest <= largest_limit,
                  "grading: 99%% of neighbours within %.3f, largest %.3f" % (p99, largest))


def check_tets(checker, port, min_dihedral=10.0):
    """Saves the tets of `port` and checks them with meshcheck: valid, conforming, min dihedral."""
    import tempfile
    mesh_file = os.path.join(tempfile.mkdtemp(), "tets.vtu")
    save(mesh_file, port)
    report = meshcheck(mesh_file)
    if report is None:
        return
    checker.check(report.get("ok"), "meshcheck: %s" % str(report)[:2000])
    quality = report.get("quality", {})
    dihedral = quality.get("dihedral_min_deg", 0)
    print("tets: %d, min dihedral %.2f deg, mean S %.3f"
          % (report.get("tets", 0), dihedral, quality.get("S_mean", 0)))
    checker.check(dihedral >= min_dihedral, "min dihedral %.2f deg < %g" % (dihedral, min_dihedral))


def neighbour_size_ratios(grid):
    """(99th percentile, largest) over the triangles of `grid` sharing an edge of the ratio of
    their sizes (mean corner-to-corner edge): how far the grading limit holds."""
    import numpy as np
    points = [grid.GetPoint(i) for i in range(grid.GetNumberOfPoints())]
    triangles = [[grid.GetCell(c).GetPointId(k) for k in range(3)]
                 for c in range(grid.GetNumberOfCells())]
    size = [np.mean([np.linalg.norm(np.subtract(points[t[k]], points[t[(k + 1) % 3]]))
                     for k in range(3)]) for t in triangles]
    sharing = {}
    for i, t in enumerate(triangles):
        for k in range(3):
            sharing.setdefault(tuple(sorted((t[k], t[(k + 1) % 3]))), []).append(i)
    ratios = [max(size[a], size[b]) / min(size[a], size[b])
              for pair in sharing.values() if len(pair) == 2 for a, b in [pair]]
    return float(np.percentile(ratios, 99)), float(max(ratios))


def meshcheck(mesh, surface=None, array="NormalizedRadiusRatio"):
    """The independent checker's JSON report on `mesh`, or None when meshcheck.py is absent."""
    import subprocess
    global meshcheck_missing
    if not os.path.exists(MESHCHECK):
        print("meshcheck.py not present (%s): independent checks skipped" % MESHCHECK)
        meshcheck_missing = True
        return None
    cmd = ["/usr/bin/python3", MESHCHECK, mesh]
    if surface:
        cmd += ["--surface", surface]
    if array:
        cmd += ["--array", array]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        return json.loads(p.stdout)
    except ValueError:
        return {"ok": False, "error": p.stdout[-2000:] + p.stderr[-2000:]}


# The command-line entry point's collector of an algorithm's errors and warnings (builtin
# session) and its field-data accessor, shared so the tests see what users of afm-mesh see.
sys.path.insert(0, os.path.join(SOURCE_DIR, "Plugin", "python"))
from afm_mesh import MessageCollector as Messages, field  # noqa: E402,F401


class Checker:
    """Collects failed expectations so one run reports all of them."""

    def __init__(self):
        self.failures = []

    def check(self, condition, message):
        if not condition:
            self.failures.append(message)
            print("FAIL: " + message)

    def close(self, trace=None, known_defect=None):
        if known_defect is not None:
            if self.failures:
                print("SKIPPED: a known defect (corpus_known_defects.txt: %s); %d check(s) failed"
                      % (known_defect, len(self.failures)))
                sys.exit(SKIP)
            print("FAIL: every check passed, but corpus_known_defects.txt still lists this file "
                  "(%s): take it off the list" % known_defect)
            sys.exit(1)
        if self.failures:
            print("%d check(s) failed" % len(self.failures))
            sys.exit(1)
        if meshcheck_missing:
            print("SKIPPED: the other checks passed, but meshcheck.py was not there to check the "
                  "mesh independently")
            sys.exit(SKIP)
        print("all checks passed")
        sys.exit(0)
