"""The examples Examples/solve_calculix.py and Examples/adaptive_step.py run under pvpython
(xvfb-run for their pictures) with ccx.

solve_calculix: the cantilever beam under a uniform pressure q on its top face; the largest
displacement must match beam theory, q b L^4 / (8 E I) plus the shear term q b L^2 / (2 kappa G A),
within 1%. adaptive_step: the second mesh has more tets than the first, and its edges are shorter
near the clamped end's top and bottom (where the strain peaks) than far from it."""
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

import afm_testing as T

if shutil.which("ccx") is None or shutil.which("xvfb-run") is None:
    print("ccx or xvfb-run not installed: skipped")
    sys.exit(T.SKIP)
c = T.Checker()
pvpython = sys.argv[1]
out = tempfile.mkdtemp()


def run(example, *arguments):
    cmd = ["xvfb-run", "-a", "-s", T.XVFB_SERVER_ARGS, pvpython,
           os.path.join(T.SOURCE_DIR, "Examples", example)] + list(arguments)
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    errors = [line for line in p.stderr.splitlines() if "ERR|" in line]
    print(p.stdout[-3000:], "\n".join(errors[:5]), p.stderr[-2000:])
    c.check(p.returncode == 0, "%s: exit code %d" % (example, p.returncode))
    return p.stdout


text = run("solve_calculix.py", "--out", os.path.join(out, "solve"))
largest = [float(line.split()[2]) for line in text.splitlines()
           if line.startswith("largest displacement")]
E, NU, L, H, Q = 210000.0, 0.3, 200.0, 10.0, 0.5
inertia, area, kappa = H ** 4 / 12, H * H, 10 * (1 + NU) / (12 + 11 * NU)
theory = Q * H * L ** 4 / (8 * E * inertia) + Q * H * L ** 2 / (2 * kappa * E / (2 * (1 + NU)) * area)
if largest:
    print("largest displacement %.5g mm, beam theory %.5g mm (%+.2f%%)"
          % (largest[0], theory, 100 * (largest[0] / theory - 1)))
c.check(largest and abs(largest[0] / theory - 1) <= 0.01, "largest displacement %s, theory %.5g"
        % (largest, theory))
for name in ("mesh.inp", "job.inp", "solved.vtu", "displacement.png"):
    c.check(os.path.getsize(os.path.join(out, "solve", name)) > 0 if os.path.exists(
        os.path.join(out, "solve", name)) else False, "solve_calculix wrote no %s" % name)

text = run("adaptive_step.py", "--out", os.path.join(out, "adaptive"))
counts = [line for line in text.splitlines() if line.startswith("first mesh")]
if counts:
    words = counts[0].split()
    first, second = int(words[2]), int(words[6])
    c.check(second > first, "the second mesh (%d tets) is not finer than the first (%d)"
            % (second, first))
second_file = os.path.join(out, "adaptive", "second.vtu")
if os.path.exists(second_file):
    from paraview.vtk.vtkIOXML import vtkXMLUnstructuredGridReader
    from paraview.vtk.util.numpy_support import vtk_to_numpy
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(second_file)
    reader.Update()
    grid = reader.GetOutput()
    points = vtk_to_numpy(grid.GetPoints().GetData())
    near, far = [], []
    for cell in range(grid.GetNumberOfCells()):
        ids = [grid.GetCell(cell).GetPointId(k) for k in range(4)]
        centre = points[ids].mean(axis=0)
        edges = [np.linalg.norm(points[ids[a]] - points[ids[b]])
                 for a in range(4) for b in range(a + 1, 4)]
        if centre[0] < 20 and abs(centre[2] - 5) > 3:
            near += edges
        elif centre[0] > 150:
            far += edges
    print("median edge near the clamped end's top and bottom %.3g, far from it %.3g"
          % (np.median(near), np.median(far)))
    c.check(np.median(near) < 0.8 * np.median(far), "no refinement where the strain peaks")
c.check(os.path.exists(os.path.join(out, "adaptive", "adaptive_step.png")), "no picture")
c.close()
