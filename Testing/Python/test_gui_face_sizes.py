"""The ParaView GUI under Xvfb: a face size typed into the B-Rep Surface Mesh's panel (the
FaceSizes table: Add, then FaceId and size in the new row's two cells, then Apply) meshes that
face at its size, and the tetrahedralizer fills the result.

The events are QtTesting's (the format of ParaView's own GUI tests), played after a setup
script; a Macros-menu entry (afm_face_sizes_check.py) reports what the filter got."""
import json
import os
import shutil
import sys
import tempfile

import afm_testing as T

if shutil.which("xvfb-run") is None or shutil.which("paraview") is None:
    print("xvfb-run or paraview not installed")
    sys.exit(T.SKIP)
FACE, SIZE = 0, 0.4  # cube.igs: the element size is 0.866 (1/20 of the diagonal)
work = tempfile.mkdtemp()
result_file = os.path.join(work, "result.json")
table = ("pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/"
         "scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/FaceSizes/ScalarValueList")
editor = table + "/Table/qt_scrollarea_viewport/1QExpandingLineEdit0"
events = [(table + "/Add", "activate", "")]
for column, value in ((0, FACE), (1, SIZE)):
    events += [(table + "/Table", "edit", "0.%d" % column), (editor, "set_string", str(value)),
               (table + "/Table", "editAccepted", "0.%d,%s" % (column, value))]
events += [("pqClientMainWindow/propertiesDock/propertiesPanel/Accept", "activate", ""),
           ("pqClientMainWindow/menubar", "activate", "menu_Macros"),
           ("pqClientMainWindow/menubar/menu_Macros", "activate", "afm_face_sizes_check")]
event_file = os.path.join(work, "face_sizes.xml")
with open(event_file, "w") as f:
    f.write('<?xml version="1.0" ?>\n<pqevents>\n')
    for obj, command, arguments in events:
        f.write('  <pqevent object="%s" command="%s" arguments="%s" />\n' % (obj, command, arguments))
    f.write("</pqevents>\n")

here = os.path.dirname(os.path.abspath(__file__))
env = {"AFM_GUI_MODEL": os.path.join(T.DATA_DIR, "cube.igs"), "AFM_GUI_RESULT": result_file}
returncode, log = T.run_gui_script(os.path.join(here, "gui_face_sizes_setup.py"), env,
                                   timeout=240, test_scripts=[event_file],
                                   macros=[os.path.join(here, "afm_face_sizes_check.py")])
print(log[-3000:])
c = T.Checker()
c.check(returncode is not None, "the GUI did not finish in 240 s")
c.check("Success =  true" in log or "Success = true" in log, "the event playback failed")
c.check(os.path.exists(result_file), "the check macro wrote nothing")
if os.path.exists(result_file):
    with open(result_file) as f:
        result = json.load(f)
    print(result)
    c.check("error" not in result, "the check macro failed: %s" % result.get("error"))
    c.check(result.get("FaceSizes") == [FACE, SIZE], "FaceSizes from the panel: %s"
            % result.get("FaceSizes"))
    median = result.get("median_edge", {}).get(str(FACE), 0)
    c.check(abs(median / SIZE - 1) <= 0.2, "median edge on face %d: %.4g, asked %g"
            % (FACE, median, SIZE))
    others = [v for f, v in result.get("median_edge", {}).items() if f != str(FACE)]
    c.check(others and min(others) > 1.5 * SIZE, "the other faces were refined too: %s" % others)
    c.check(result.get("tets", 0) > 0, "no tetrahedra")
c.close()
