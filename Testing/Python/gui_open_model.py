"""Runs inside the ParaView GUI (paraview --script): the plugin is loaded from PV_PLUGIN_PATH;
open a Data model with File > Open's machinery, show it, save a screenshot. The GUI swallows
Python errors, so a failure is written to $AFM_GUI_ERRORS for the driver to report."""
import os
import traceback

from paraview import simple


def run(model):
    reader = simple.OpenDataFile(model)
    if reader is None or reader.GetXMLName() != "AFMIGESBRepReader":
        raise RuntimeError("OpenDataFile did not pick the IGES B-Rep Reader for %s" % model)
    view = simple.GetActiveViewOrCreate("RenderView")
    display = simple.Show(reader, view)
    simple.ColorBy(display, ("CELLS", "FaceId"))
    display.RescaleTransferFunctionToDataRange(True)
    view.CameraPosition = [1, -1.5, 1]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    simple.Render(view)
    simple.SaveScreenshot(os.environ["AFM_GUI_SCREENSHOT"], view, ImageResolution=[800, 600])


try:
    run(os.environ["AFM_GUI_MODEL"])
except Exception:
    with open(os.environ["AFM_GUI_ERRORS"], "w") as f:
        f.write(traceback.format_exc())
