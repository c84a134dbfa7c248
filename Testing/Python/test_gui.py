"""The ParaView GUI under Xvfb loads the plugin (PV_PLUGIN_PATH), opens a Data model and saves a
screenshot; the test checks the image shows a coloured model, not a blank view."""
import os
import shutil
import sys

import afm_testing as T

if shutil.which("xvfb-run") is None:
    print("xvfb-run not installed")
    sys.exit(1)
out_dir = os.environ.get("AFM_TEST_OUTPUT", os.getcwd())
os.makedirs(out_dir, exist_ok=True)
shot = os.path.join(out_dir, "gui_connecting_rod.png")
if os.path.exists(shot):
    os.remove(shot)
env = {}
env["AFM_GUI_MODEL"] = os.path.join(T.DATA_DIR, "connecting_rod.igs")
env["AFM_GUI_SCREENSHOT"] = shot
errors = os.path.join(out_dir, "gui_errors.txt")
if os.path.exists(errors):
    os.remove(errors)
env["AFM_GUI_ERRORS"] = errors
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gui_open_model.py")
returncode, log = T.run_gui_script(script, env, timeout=300)
print(log[-4000:])
if returncode is None:
    print("the GUI did not finish in 300 s")
    sys.exit(1)
if os.path.exists(errors):
    print("the GUI script failed:\n" + open(errors).read())
    sys.exit(1)
if not os.path.exists(shot):
    print("no screenshot written (paraview exit code %d)" % returncode)
    sys.exit(1)

from paraview.vtk.vtkIOImage import vtkPNGReader
from paraview.vtk.util.numpy_support import vtk_to_numpy

r = vtkPNGReader()
r.SetFileName(shot)
r.Update()
img = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
background = img[0]
differs = (abs(img - background).sum(axis=1) > 30).mean()
colours = len({tuple(p) for p in img[:: 7]})
print("screenshot %s: %.1f%% of pixels differ from the background, %d colours" % (shot, 100 * differs, colours))
c = T.Checker()
c.check(differs > 0.05, "the model covers only %.2f%% of the image" % (100 * differs))
c.check(colours > 20, "only %d colours: the FaceId colour map is not shown" % colours)
c.check("Traceback" not in log and "ERR|" not in log, "errors in the GUI log")
c.close()
