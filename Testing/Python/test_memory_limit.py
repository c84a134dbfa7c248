"""A mesh too large for the memory at hand ends in a clear message and no output file, never an
OOM kill: (1) free memory below the reserve (AFM_MEMORY_RESERVE_MB, set here above the machine's
total so that the guard fires at its first look; a real run stops when the free memory falls
to it) stops the advancing front; (2) an address-space limit (RLIMIT_AS) 250 MB above what
pvpython needs before meshing makes an allocation fail midway: the out-of-memory error, not a
crash."""
import os
import resource
import subprocess
import sys
import tempfile

import afm_testing as T

exe = os.environ["AFM_MESH_EXE"]
c = T.Checker()
tmp = tempfile.mkdtemp()
model = os.path.join(T.DATA_DIR, "cube.igs")
# Side 10 at size 0.15: ~50k surface triangles (some 100 MB) and ~2.5M tets (over 1 GB).
args = [exe, model, "--element-size", "0.15", "--order", "1", "--no-optimize"]


def total_mb():
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemTotal:"):
                return int(line.split()[1]) // 1024
    return None


def run(name, extra_env=None, preexec=None):
    out = os.path.join(tmp, name + ".vtu")
    env = dict(os.environ, **(extra_env or {}))
    p = subprocess.run(args + ["-o", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True, timeout=900, env=env, preexec_fn=preexec)
    print(name, "exit", p.returncode, p.stderr[-1500:])
    c.check(p.returncode > 0, "%s: exit code %d (negative: killed by a signal)" % (name, p.returncode))
    c.check("out of memory" in p.stderr, "%s: no out-of-memory message" % name)
    c.check(model in p.stderr or "Advancing front" in p.stderr or "Surface meshing" in p.stderr,
            "%s: the message does not say what ran out" % name)
    c.check(not os.path.exists(out), "%s: an output file was written" % name)


total = total_mb()
if total is None:
    print("no /proc/meminfo: skipped")
    raise SystemExit(T.SKIP)
run("reserve", {"AFM_MEMORY_RESERVE_MB": str(total + 1)})

# The same reserve as the filter's property (what the GUI and state files see), over the
# environment's: a reserve of 0 there would switch the guard off.
reserve_script = os.path.join(tmp, "reserve.py")
with open(reserve_script, "w") as f:
    f.write("import afm_testing as T\nT.load_plugin(globals())\n"
            "s = BRepSurfaceMesh(Input=IGESBRepReader(FileName=%r), ElementSize=0.15, Order=1)\n"
            "t = AdvancingFrontTetrahedralize(Input=s, Optimize=0, MemoryReserve=%d)\n"
            "m = T.Messages(t)\nt.UpdatePipeline()\nprint('ERRORS', m.errors)\n"
            % (model, total + 1))
prop = subprocess.run([sys.argv[1], reserve_script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                      text=True, timeout=900, env=dict(os.environ, AFM_MEMORY_RESERVE_MB="0"))
print("property", prop.stdout[-800:])
c.check("out of memory" in prop.stdout and "Advancing front" in prop.stdout,
        "MemoryReserve property: no out-of-memory error: %s" % prop.stdout[-500:])

# The address space afm-mesh's pvpython needs before meshing (ParaView, OCCT, the model and its
# surface mesh, about 1 GB), measured on the same model at its default size.
probe_script = os.path.join(tmp, "probe.py")
with open(probe_script, "w") as f:
    f.write("import afm_testing as T\nT.load_plugin(globals())\n"
            "s = BRepSurfaceMesh(Input=IGESBRepReader(FileName=%r))\ns.UpdatePipeline()\n"
            "print(open('/proc/self/status').read())\n" % model)
probe = subprocess.run([sys.argv[1], probe_script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True, timeout=600)
baseline = [int(l.split()[1]) for l in probe.stdout.splitlines() if l.startswith("VmPeak:")]
c.check(probe.returncode == 0 and baseline, "probe failed: %s" % probe.stderr[-500:])
limit = (max(baseline or [1 << 20]) + 250 * 1024) * 1024
print("address-space limit %d MB" % (limit >> 20))


def limit_address_space():
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


run("rlimit", preexec=limit_address_space)
c.close()
