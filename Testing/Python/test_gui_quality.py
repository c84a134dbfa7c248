"""The ParaView GUI under Xvfb runs reader -> surface mesh -> tetrahedralize on a Data model and
saves (gui_quality_views.py) a crinkle-clip screenshot coloured by NormalizedRadiusRatio with its
colour legend, and the quality histogram (output port 1) in a Bar Chart View. The test checks both
images: their size, that they are not blank, that the clip shows the colour map's colours on the
mesh and both of its end colours in the legend, and that the chart's bars have the heights of the
histogram's counts.

The PNGs stay in $AFM_TEST_OUTPUT. With AFM_UPDATE_DOC_IMAGES=1 a passing run also copies them
to Documentation/images/quality_clip.png and quality_histogram.png."""
import json
import os
import shutil
import sys

import numpy as np

import afm_testing as T

WIDTH, HEIGHT = 800, 600
MODEL = "cylinder_with_holes.igs"

if shutil.which("xvfb-run") is None or shutil.which("paraview") is None:
    print("xvfb-run or paraview not installed")
    sys.exit(T.SKIP)
out_dir = os.environ.get("AFM_TEST_OUTPUT", os.getcwd())
os.makedirs(out_dir, exist_ok=True)
clip_shot = os.path.join(out_dir, "gui_quality_clip.png")
chart_shot = os.path.join(out_dir, "gui_quality_histogram.png")
info_file = os.path.join(out_dir, "gui_quality_info.json")
errors = os.path.join(out_dir, "gui_quality_errors.txt")
for f in (clip_shot, chart_shot, info_file, errors):
    if os.path.exists(f):
        os.remove(f)

env = {}
env["AFM_GUI_MODEL"] = os.path.join(T.DATA_DIR, MODEL)
env["AFM_GUI_CLIP_SHOT"] = clip_shot
env["AFM_GUI_HISTOGRAM_SHOT"] = chart_shot
env["AFM_GUI_INFO"] = info_file
env["AFM_GUI_ERRORS"] = errors
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gui_quality_views.py")
returncode, log = T.run_gui_script(script, env, timeout=240)
if returncode is None:
    print(log[-4000:])
    print("the GUI did not finish in 240 s")
    sys.exit(1)
print(log[-4000:])
if os.path.exists(errors):
    print("the GUI script failed:\n" + open(errors).read())
    sys.exit(1)
for f in (clip_shot, chart_shot, info_file):
    if not os.path.exists(f):
        print("%s not written (paraview exit code %d)" % (f, returncode))
        sys.exit(1)
with open(info_file) as f:
    info = json.load(f)

from paraview.vtk.vtkIOImage import vtkPNGReader  # noqa: E402
from paraview.vtk.util.numpy_support import vtk_to_numpy  # noqa: E402


def read_png(path):
    """The image as a (height, width, 3) int array, row 0 at the top."""
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    image = r.GetOutput()
    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())[:, :3].astype(int)
    return pixels.reshape(h, w, 3)[::-1]


def distinct_colours(img):
    return len(np.unique(img.reshape(-1, 3), axis=0))


def near(img, rgb, tolerance):
    """Mask of the pixels within `tolerance` (largest channel difference, 0-255) of `rgb`."""
    return np.abs(img - np.asarray(rgb, dtype=float) * 255).max(axis=-1) <= tolerance


def shaded_match(img, colours, tolerance):
    """Mask of the pixels that are some lit shade k * c (0.45 <= k <= 1.15) of one of `colours`
    (0-1 RGB): what the lit surface of a cell coloured c looks like."""
    p = img.reshape(-1, 3).astype(float)
    best = np.full(len(p), np.inf)
    for c in np.asarray(colours, dtype=float) * 255:
        k = np.clip(p @ c / (c @ c), 0.45, 1.15)
        best = np.minimum(best, np.abs(p - k[:, None] * c[None, :]).max(axis=1))
    return (best <= tolerance).reshape(img.shape[:2])


c = T.Checker()
c.check("Traceback" not in log and "ERR|" not in log, "errors in the GUI log")

# --- the crinkle clip coloured by S ------------------------------------------------------------
clip = read_png(clip_shot)
c.check(clip.shape == (HEIGHT, WIDTH, 3), "clip screenshot is %s, not %dx%d" % (clip.shape, WIDTH, HEIGHT))
background = clip[0, 0]
c.check(np.abs(background - 255).max() <= 2, "clip background %s is not the white asked for" % background)
foreground = np.abs(clip - background).max(axis=-1) > 12
n_colours = distinct_colours(clip)
print("clip: %.1f%% of the pixels not background, %d colours" % (100 * foreground.mean(), n_colours))
c.check(foreground.mean() > 0.10, "the clipped mesh covers only %.1f%% of the image" % (100 * foreground.mean()))
c.check(n_colours > 1000, "only %d colours in the clip screenshot" % n_colours)
c.check(0 < info["clip_cells"] < info["cells"],
        "the clip keeps %d of %d cells: it does not cut the mesh" % (info["clip_cells"], info["cells"]))
c.check(info["scalar_bar_visible"] == 1, "the scalar bar is not visible")

lut = info["lut_samples"]  # 33 colours at S = 0, 1/32, ..., 1 (range [0, 1])
# The legend is unlit: both end colours of the map appear as they are. No element has S near 0,
# so the low-end colour comes from the legend only.
low, high = near(clip, lut[0], 8), near(clip, lut[-1], 8)
print("clip: %d pixels of the low-end colour, %d of the high-end colour" % (low.sum(), high.sum()))
c.check(low.sum() >= 40, "the colour legend's low end (%s) is not in the image" % lut[0])
c.check(high.sum() >= 40, "the colour legend's high end (%s) is not in the image" % lut[-1])
legend_columns = np.nonzero((low | high).any(axis=0))[0]
c.check(len(legend_columns) > 0 and legend_columns.min() > WIDTH * 0.6,
        "the legend's end colours are not in a bar at the right of the image")

# The mesh (left of the legend): cell faces are lit shades of the map's colours; most elements
# have S >= 0.7 (the histogram), so most coloured pixels are shades of the map's upper part.
mesh_part = clip[:, : int(WIDTH * 0.84)]
mesh_fg = foreground[:, : int(WIDTH * 0.84)]
any_map = shaded_match(mesh_part, lut, 14) & mesh_fg
upper_map = shaded_match(mesh_part, lut[int(0.7 * 32):], 14) & mesh_fg
n_fg = max(mesh_fg.sum(), 1)
print("clip mesh: %.1f%% of its pixels are shades of the colour map, %.1f%% of its S >= 0.7 part"
      % (100 * any_map.sum() / n_fg, 100 * upper_map.sum() / n_fg))
c.check(any_map.sum() / n_fg > 0.5, "only %.1f%% of the mesh pixels have colour-map colours: "
        "the mesh is not coloured by S" % (100 * any_map.sum() / n_fg))
c.check(upper_map.sum() / n_fg > 0.35, "only %.1f%% of the mesh pixels have the colours of S >= 0.7"
        % (100 * upper_map.sum() / n_fg))
# Surface With Edges: the dark edge colour draws the cell edges.
edges = near(mesh_part, [0.15, 0.15, 0.15], 30) & mesh_fg
c.check(edges.sum() / n_fg > 0.03, "only %.1f%% edge pixels: not Surface With Edges" % (100 * edges.sum() / n_fg))

# --- the histogram in a Bar Chart View --------------------------------------------------------
chart = read_png(chart_shot)
c.check(chart.shape == (HEIGHT, WIDTH, 3), "chart is %s, not %dx%d" % (chart.shape, WIDTH, HEIGHT))
n_colours = distinct_colours(chart)
chart_bg = chart[HEIGHT // 2, 3]
chart_fg = np.abs(chart - chart_bg).max(axis=-1) > 12
print("chart: %.1f%% of the pixels not background, %d colours" % (100 * chart_fg.mean(), n_colours))
c.check(n_colours > 20, "only %d colours in the chart" % n_colours)
counts, centres = info["counts"], info["centres"]
c.check(len(counts) == 10, "the histogram has %d bins, not 10" % len(counts))
c.check(sum(counts) == info["cells"], "the histogram counts %d elements, the mesh has %d"
        % (sum(counts), info["cells"]))
bar = near(chart, info["bar_colour"], 10)
# The legend's swatch is bar-coloured too: leave out the top 12% of the chart (title, legend).
bar[: int(0.12 * HEIGHT)] = False
c.check(bar.mean() > 0.03, "only %.2f%% bar-coloured pixels in the chart" % (100 * bar.mean()))
# Each run of bar-coloured columns is a bar; its height is its tallest column.
column_height = bar.sum(axis=0)
bars, start = [], None
for x in range(WIDTH + 1):
    filled = x < WIDTH and column_height[x] > 0
    if filled and start is None:
        start = x
    elif not filled and start is not None:
        bars.append((0.5 * (start + x - 1), int(column_height[start:x].max())))
        start = None
print("chart bars (centre x, height px): %s" % bars)
print("histogram counts: %s" % counts)
if bars:
    tallest = max(h for _, h in bars)
    scale = tallest / float(max(counts))  # pixels per element
    # Bars stand at their bin centres on the bottom axis, which spans S = 0 .. 1: from the left
    # axis (the column with the most dark pixels) to the bottom axis line's right end (the row
    # with the most dark pixels).
    dark = chart.max(axis=-1) < 110
    axis_row = int(np.argmax(dark.sum(axis=1)))
    x0 = int(np.argmax(dark.sum(axis=0)))
    x1 = int(np.nonzero(dark[axis_row])[0].max())
    print("chart: the S axis runs from x = %d to %d (row %d)" % (x0, x1, axis_row))
    c.check(x1 - x0 > WIDTH / 2, "the S axis spans only %d px" % (x1 - x0))
    tolerance = 0.01 * (x1 - x0) + 2

    def bar_at(s):
        want = x0 + s * (x1 - x0)
        near_bars = [b for b in bars if abs(b[0] - want) <= tolerance]
        return near_bars[0] if near_bars else None

    # Every bin tall enough to see has its bar, of its height, at its centre; every visible bar
    # belongs to a bin with elements (a bar of a pixel or two may or may not be drawn).
    for s, n in zip(centres, counts):
        if n * scale >= 4:
            b = bar_at(s)
            c.check(b is not None, "no bar at the bin centre S = %.2f (%d elements)" % (s, n))
            if b is not None:
                c.check(abs(b[1] - n * scale) <= 0.05 * n * scale + 3, "the bar of S = %.2f is %d "
                        "px, its count makes it %.0f px" % (s, b[1], n * scale))
    for px, h in bars:
        if h >= 4:
            s = (px - x0) / float(x1 - x0)
            owners = [n for sc, n in zip(centres, counts)
                      if abs(x0 + sc * (x1 - x0) - px) <= tolerance]
            c.check(owners and owners[0] > 0, "a bar of %d px at S = %.2f where no bin has elements"
                    % (h, s))

if not c.failures and os.environ.get("AFM_UPDATE_DOC_IMAGES") == "1":
    images = os.path.join(T.SOURCE_DIR, "Documentation", "images")
    os.makedirs(images, exist_ok=True)
    shutil.copyfile(clip_shot, os.path.join(images, "quality_clip.png"))
    shutil.copyfile(chart_shot, os.path.join(images, "quality_histogram.png"))
    print("copied the images to " + images)
c.close()
