"""Client/server: a pvserver on localhost runs reader -> surface mesh -> tetrahedralize with the
plugin loaded on the server only; the pvpython client fetches the reader's field data (the exact
B-Rep travels as text in the string array BRep), the tetrahedral mesh and its histogram. Every
number the client gets must equal those of a builtin (not connected) pvpython run of the same
pipeline (client_server_pipeline.py, run both ways here).

Usage: test_client_server.py PVPYTHON [PVSERVER] (else pvserver beside pvpython or on PATH). Skips (77) only when pvserver is not installed.
The pvserver runs in its own process group under coreutils `timeout`, and is killed in a finally
block whatever happens."""
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time

import afm_testing as T

MODEL = "box_with_hole.igs"
CLIENT_TIMEOUT = 150  # seconds, each pvpython run
SERVER_LIFETIME = 280  # seconds: `timeout` ends the pvserver even if this script is killed

here = os.path.dirname(os.path.abspath(__file__))
script = os.path.join(here, "client_server_pipeline.py")
pvpython = sys.argv[1] if len(sys.argv) > 1 else shutil.which("pvpython")
pvserver = sys.argv[2] if len(sys.argv) > 2 else ""  # may be CMake's AFM_PVSERVER-NOTFOUND
if not os.path.exists(pvserver):
    beside = os.path.join(os.path.dirname(os.path.realpath(pvpython or "")), "pvserver")
    pvserver = beside if os.path.exists(beside) else shutil.which("pvserver")
if not pvserver or not os.path.exists(pvserver):
    print("pvserver is not installed: client/server test skipped")
    sys.exit(T.SKIP)

# A parent that initialised MPI (pvpython does) leaves OMPI/PMIx variables that confuse the
# MPI initialisation of the processes started here.
env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_"))}
env.pop("DISPLAY", None)  # the server renders nothing; it must not need an X display


def free_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def run_client(extra):
    cmd = [pvpython, script, MODEL] + extra
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                         start_new_session=True)
    try:
        out, _ = p.communicate(timeout=CLIENT_TIMEOUT)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, _ = p.communicate()
        out += "\n(killed after %d s)" % CLIENT_TIMEOUT
    lines = [l for l in out.splitlines() if l.startswith("RESULT ")]
    print("--- %s (exit %s):\n%s" % (" ".join(cmd), p.returncode,
                                     "\n".join(l for l in out.splitlines()[-30:] if not l.startswith("RESULT "))))
    return p.returncode, (json.loads(lines[-1][7:]) if lines else None), out


class Server:
    """pvserver on a free port, its output collected by a thread."""

    def __init__(self):
        self.proc, self.port, self.lines = None, None, []

    def start(self):
        for attempt in range(3):
            self.port = free_port()
            cmd = [pvserver, "--server-port=%d" % self.port, "--force-offscreen-rendering",
                   "--timeout=4"]
            if shutil.which("timeout"):
                cmd = ["timeout", "-s", "KILL", str(SERVER_LIFETIME)] + cmd
            self.lines = []
            self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                         text=True, env=env, start_new_session=True)
            threading.Thread(target=self._read, daemon=True).start()
            deadline = time.time() + 60
            while time.time() < deadline and self.proc.poll() is None:
                if any("Accepting connection" in l for l in self.lines):
                    print("pvserver (pid %d) listening on port %d" % (self.proc.pid, self.port))
                    return True
                time.sleep(0.2)
            print("pvserver did not start on port %d (attempt %d):\n%s"
                  % (self.port, attempt + 1, "".join(self.lines[-20:])))
            self.stop()
        return False

    def _read(self):
        for line in self.proc.stdout:
            self.lines.append(line)

    def stop(self):
        """Ends the server's process group: SIGTERM, then SIGKILL after 10 s."""
        if self.proc is None:
            return
        if self.proc.poll() is None:
            try:
                os.killpg(self.proc.pid, signal.SIGTERM)
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=10)
            except ProcessLookupError:
                pass
        try:  # anything left in the group (pvserver under `timeout`)
            os.killpg(self.proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


c = T.Checker()
rc_builtin, builtin, _ = run_client([])
server = Server()
remote, rc_remote = None, None
try:
    c.check(server.start(), "pvserver did not start")
    if server.proc is not None and server.proc.poll() is None:
        rc_remote, remote, log = run_client(["--connect", str(server.port)])
        c.check("ERR|" not in log, "errors in the connected client's log")
        # The client disconnects at its end; the server then exits by itself.
        try:
            server.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            print("pvserver still running 20 s after the client's end: killed")
finally:
    server.stop()
print("--- pvserver:\n" + "".join(server.lines[-20:]))
c.check(server.proc is None or server.proc.poll() is not None, "pvserver is still running")

c.check(rc_builtin == 0 and builtin is not None, "the builtin run failed")
c.check(rc_remote == 0 and remote is not None, "the client/server run failed")
c.check(any("Client connected" in l for l in server.lines), "no client connected to the pvserver")
if builtin is not None and remote is not None:
    print("builtin: %s" % json.dumps({k: builtin[k] for k in ("cells", "min_s", "mean_s", "brep_chars")}))
    print("remote : %s" % json.dumps({k: remote[k] for k in ("cells", "min_s", "mean_s", "brep_chars")}))
    c.check(builtin["remote"] is False and remote["remote"] is True,
            "connections: builtin remote=%s, client remote=%s" % (builtin["remote"], remote["remote"]))
    # The exact B-Rep crosses the wire as text in the reader's field data.
    c.check(remote["brep_array_class"] == "vtkStringArray", "BRep field array is %s" % remote["brep_array_class"])
    c.check(remote["brep_head"].lstrip().startswith("CASCADE Topology"),
            "the BRep text is not an OCCT shape: %r" % remote["brep_head"])
    c.check(remote["brep_chars"] > 1000, "the BRep text has only %d characters" % remote["brep_chars"])
    c.check(remote["brep_chars"] == builtin["brep_chars"] and remote["brep_sha256"] == builtin["brep_sha256"],
            "the B-Rep text differs: %d chars sha %s over the wire, %d chars sha %s builtin"
            % (remote["brep_chars"], remote["brep_sha256"][:12], builtin["brep_chars"], builtin["brep_sha256"][:12]))
    for key in ("reader_class", "reader_field_arrays", "number_of_solids", "volume", "mesh_class",
                "cells", "points", "info_cells", "histogram_class", "histogram_counts"):
        c.check(remote[key] == builtin[key], "%s: %r over the wire, %r builtin" % (key, remote[key], builtin[key]))
    c.check(remote["cells"] > 1000 and remote["mesh_class"] == "vtkUnstructuredGrid",
            "%d cells of %s fetched" % (remote["cells"], remote["mesh_class"]))
    c.check(remote["number_of_solids"] == 1, "NumberOfSolids %s" % remote["number_of_solids"])
    c.check(max(abs(a - b) for a, b in zip(remote["bounds"], builtin["bounds"])) < 1e-12, "bounds differ")
    for key in ("min_s", "mean_s", "field_min_s", "field_mean_s"):
        a, b = remote[key], builtin[key]
        c.check(a is not None and b is not None and abs(a - b) < 1e-12, "%s: %r over the wire, %r builtin" % (key, a, b))
    if remote["min_s"] is not None and remote["info_range_s"]:
        # The server-side data information, the fetched cell array and the field summary agree.
        c.check(abs(remote["info_range_s"][0] - remote["min_s"]) < 1e-12, "information range %s, fetched min %s"
                % (remote["info_range_s"], remote["min_s"]))
        c.check(abs(remote["field_mean_s"] - remote["mean_s"]) < 1e-9, "field mean %s, fetched mean %s"
                % (remote["field_mean_s"], remote["mean_s"]))
        c.check(0.2 < remote["min_s"] <= remote["mean_s"] < 1, "S min %s mean %s" % (remote["min_s"], remote["mean_s"]))
    c.check(sum(remote["histogram_counts"]) == remote["cells"], "the fetched histogram counts %d of %d elements"
            % (sum(remote["histogram_counts"]), remote["cells"]))
c.close()
