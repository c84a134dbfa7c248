"""Run by test_gui_face_sizes.py in the ParaView GUI (--script): a Data model read and its
B-Rep Surface Mesh made the active source, so that the event file edits its panel."""
import os

from paraview.simple import BRepSurfaceMesh, IGESBRepReader, Render, SetActiveSource, Show

reader = IGESBRepReader(FileName=os.environ["AFM_GUI_MODEL"])
Show(reader)
surface = BRepSurfaceMesh(Input=reader)
Show(surface)
SetActiveSource(surface)
Render()
