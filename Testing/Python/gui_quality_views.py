"""Runs inside the ParaView GUI (paraview --script): the plugin is loaded from PV_PLUGIN_PATH.
reader -> surface mesh -> tetrahedralize on $AFM_GUI_MODEL, then saves two screenshots:
  $AFM_GUI_CLIP_SHOT       a crinkle Clip through the middle of the mesh (whole cells, so the
                           interior elements show), Surface With Edges, coloured by the cell array
                           NormalizedRadiusRatio with its colour legend;
  $AFM_GUI_HISTOGRAM_SHOT  output port 1 (the quality histogram) in a Bar Chart View.
What the driver needs to check the images (the colour map sampled, the bar colour, the mesh
summary) goes to $AFM_GUI_INFO as JSON. The GUI swallows Python errors, so a failure is written
to $AFM_GUI_ERRORS for the driver to report."""
import json
import os
import traceback

from paraview import simple

PRESET = "Viridis (matplotlib)"
BAR_COLOUR = [0.85, 0.33, 0.10]  # an orange no Viridis colour and no chart decoration has
SIZE = [800, 600]


def clip_view(tets, info):
    bounds = tets.GetDataInformation().GetBounds()
    centre = [0.5 * (bounds[2 * i] + bounds[2 * i + 1]) for i in range(3)]
    clip = simple.Clip(Input=tets)
    clip.ClipType = "Plane"
    clip.ClipType.Origin = centre
    clip.ClipType.Normal = [0, 1, 0]
    clip.Crinkleclip = 1
    clip.Invert = 1
    simple.RenameSource("Crinkle clip (y = middle)", clip)

    view = simple.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    display = simple.Show(clip, view)
    display.SetRepresentationType("Surface With Edges")
    display.EdgeColor = [0.15, 0.15, 0.15]
    simple.ColorBy(display, ("CELLS", "NormalizedRadiusRatio"))
    lut = simple.GetColorTransferFunction("NormalizedRadiusRatio")
    lut.ApplyPreset(PRESET, True)
    lut.RescaleTransferFunction(0.0, 1.0)
    lut.AutomaticRescaleRangeMode = "Never"
    display.SetScalarBarVisibility(view, True)
    bar = simple.GetScalarBar(lut, view)
    bar.Title = "Normalized radius ratio S"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.WindowLocation = "Any Location"
    bar.Position = [0.86, 0.12]
    bar.ScalarBarLength = 0.76
    bar.TitleFontSize = bar.LabelFontSize = 14
    bar.RangeLabelFormat = "%-#.1f"
    bar.AutomaticLabelFormat = 0
    bar.LabelFormat = "%-#.1f"
    simple.Hide3DWidgets(proxy=clip.ClipType)
    # Looking at the cut face (y = middle; the clip keeps the y < middle half, so the camera is
    # on +y looking back), a little from above so the outer surface shows too.
    size = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0] + 0.55 * size, centre[1] + 2.0 * size, centre[2] + 0.8 * size]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    simple.GetActiveCamera().Dolly(1.7)
    simple.Render(view)
    simple.SaveScreenshot(os.environ["AFM_GUI_CLIP_SHOT"], view, ImageResolution=SIZE,
                          TransparentBackground=0, FontScaling="Do not scale fonts")

    clip.UpdatePipeline()
    info["clip_cells"] = clip.GetDataInformation().GetNumberOfCells()
    info["scalar_bar_visible"] = int(bar.Visibility)
    info["lut_range"] = [0.0, 1.0]
    ctf = lut.GetClientSideObject()
    samples = []
    for v in range(33):
        rgb = [0.0, 0.0, 0.0]
        ctf.GetColor(v / 32.0, rgb)
        samples.append(rgb)
    info["lut_samples"] = samples


def histogram_view(tets, info):
    # Bars at the bin centres (BinStart + BinEnd) / 2, height Count.
    centres = simple.PythonCalculator(Input=simple.OutputPort(tets, 1))
    centres.ArrayAssociation = "Row Data"
    centres.Expression = "(inputs[0].RowData['BinStart'] + inputs[0].RowData['BinEnd']) / 2"
    centres.ArrayName = "BinCentre"
    simple.RenameSource("Quality histogram (bin centres)", centres)
    layout = simple.CreateLayout("Quality histogram")
    view = simple.CreateView("XYBarChartView")
    simple.AssignViewToLayout(view=view, layout=layout, hint=0)
    display = simple.Show(centres, view)
    display.UseIndexForXAxis = 0
    display.XArrayName = "BinCentre"
    display.SeriesVisibility = ["Count"]
    display.SeriesColor = ["Count"] + ["%g" % c for c in BAR_COLOUR]
    display.SeriesLabel = ["Count", "Elements per bin"]
    view.ChartTitle = "Element quality, %s" % os.path.basename(info["model"])
    view.ChartTitleFontSize = 18
    view.LeftAxisTitleFontSize = view.BottomAxisTitleFontSize = 16
    view.LeftAxisLabelFontSize = view.BottomAxisLabelFontSize = 14
    view.LegendFontSize = 14
    view.BottomAxisTitle = "Normalized radius ratio S (bin centre)"
    view.LeftAxisTitle = "Number of elements"
    view.BottomAxisUseCustomRange = 1
    view.BottomAxisRangeMinimum = 0.0
    view.BottomAxisRangeMaximum = 1.0
    view.LegendLocation = "TopLeft"
    simple.Render(view)
    simple.SaveScreenshot(os.environ["AFM_GUI_HISTOGRAM_SHOT"], view, ImageResolution=SIZE,
                          TransparentBackground=0, FontScaling="Do not scale fonts")

    table = simple.servermanager.Fetch(centres)
    info["bar_colour"] = BAR_COLOUR
    info["bins"] = table.GetNumberOfRows()
    info["counts"] = [int(table.GetValueByName(i, "Count").ToDouble())
                      for i in range(table.GetNumberOfRows())]
    info["centres"] = [table.GetValueByName(i, "BinCentre").ToDouble()
                       for i in range(table.GetNumberOfRows())]


def run(model):
    reader = simple.OpenDataFile(model)
    if reader is None or reader.GetXMLName() != "AFMIGESBRepReader":
        raise RuntimeError("OpenDataFile did not pick the IGES B-Rep Reader for %s" % model)
    surface = simple.BRepSurfaceMesh(Input=reader)
    tets = simple.AdvancingFrontTetrahedralize(Input=surface)
    tets.UpdatePipeline()
    info = {"model": model, "cells": tets.GetDataInformation().GetNumberOfCells()}
    clip_view(tets, info)
    histogram_view(tets, info)
    with open(os.environ["AFM_GUI_INFO"], "w") as f:
        json.dump(info, f, indent=1)


try:
    run(os.environ["AFM_GUI_MODEL"])
except Exception:
    with open(os.environ["AFM_GUI_ERRORS"], "w") as f:
        f.write(traceback.format_exc())
