# ParaView view of a riprap run, written by `riprap run` into its output folder.
#   paraview --script=DIR/paraview.py            (the GUI, one click)
#   pvbatch DIR/paraview.py --png view.png       (no window: saves the view as a PNG)
# Opens the stone series (vtk/stones.pvd) as spheres at their true radius coloured by size
# class, the bed (vtk/bed.vtp), and, when the run wrote one, the flow series (vtk/flow.pvd:
# cell data velocity, pressure, fluid_fraction) with a vertical slice along the current
# coloured by speed. The time is set to the last frame (where the stones came to rest).
import json
import os
import sys

try:
    RUN_DIR = os.path.dirname(os.path.abspath(__file__))
except NameError:  # some ParaView versions run --script without __file__
    RUN_DIR = __RUN_DIR__
# This file is called paraview.py: its own folder on sys.path would shadow the paraview package.
sys.path = [p for p in sys.path if os.path.abspath(p or ".") != RUN_DIR]
if getattr(sys.modules.get("paraview"), "__file__", None) == os.path.join(RUN_DIR, "paraview.py"):
    del sys.modules["paraview"]

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction,
                             GetScalarBar, Glyph, OpenDataFile, Render, SaveScreenshot,
                             Show, Slice)  # noqa: E402

VTK_DIR = os.path.join(RUN_DIR, "vtk")


def timesteps(proxy):
    t = proxy.TimestepValues
    if t is None:
        return []
    return list(t) if hasattr(t, "__len__") else [t]


def class_names():
    """Class number -> label with its diameter, from summary.json (when it is there)."""
    try:
        with open(os.path.join(RUN_DIR, "summary.json")) as f:
            classes = json.load(f)["classes"]
        return [(c["class"], "class %d (d = %.3g m)" % (c["class"], c["diameter"])) for c in classes]
    except (OSError, KeyError, ValueError):
        return []


view = GetActiveViewOrCreate("RenderView")
view.Background = [1.0, 1.0, 1.0]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.OrientationAxesVisibility = 1

stones = OpenDataFile(os.path.join(VTK_DIR, "stones.pvd"))
times = timesteps(stones)
if times:
    view.ViewTime = times[-1]

# A unit-diameter sphere scaled by each stone's diameter: the true size.
spheres = Glyph(Input=stones, GlyphType="Sphere")
spheres.GlyphType.Radius = 0.5
spheres.GlyphType.ThetaResolution = 16
spheres.GlyphType.PhiResolution = 12
spheres.ScaleArray = ["POINTS", "diameter"]
spheres.ScaleFactor = 1.0
spheres.OrientationArray = ["POINTS", "No orientation array"]
spheres.GlyphMode = "All Points"
stone_display = Show(spheres, view)
ColorBy(stone_display, ("POINTS", "class"))
lut = GetColorTransferFunction("class")
lut.InterpretValuesAsCategories = 1
names = class_names()
if names:
    lut.Annotations = [str(v) for pair in names for v in (pair[0], pair[1])]
    lut.IndexedColors = sum(([0.12, 0.47, 0.71], [1.0, 0.5, 0.05], [0.17, 0.63, 0.17],
                             [0.84, 0.15, 0.16], [0.58, 0.4, 0.74], [0.55, 0.34, 0.29],
                             [0.89, 0.47, 0.76], [0.5, 0.5, 0.5])[:max(1, len(names))], [])
stone_display.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = "size class"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
bar.TitleFontSize = bar.LabelFontSize = 12
bar.ScalarBarLength = 0.25
bar.WindowLocation = "Upper Left Corner"

bed_file = os.path.join(VTK_DIR, "bed.vtp")
if os.path.exists(bed_file):
    bed = OpenDataFile(bed_file)
    bed_display = Show(bed, view)
    bed_display.ColorArrayName = ["POINTS", ""]  # a plain colour
    bed_display.DiffuseColor = [0.80, 0.72, 0.55]
    bed_display.Opacity = 0.6

flow_file = os.path.join(VTK_DIR, "flow.pvd")
if os.path.exists(flow_file):
    flow = OpenDataFile(flow_file)
    flow.UpdatePipeline(times[-1] if times else 0.0)
    b = flow.GetDataInformation().GetBounds()
    cut = Slice(Input=flow)
    cut.SliceType = "Plane"
    cut.SliceType.Origin = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    cut.SliceType.Normal = [0.0, 1.0, 0.0]  # the x-z plane: along the current, through the middle
    cut_display = Show(cut, view)
    ColorBy(cut_display, ("CELLS", "velocity", "Magnitude"))
    cut_display.RescaleTransferFunctionToDataRange(True, False)
    cut_display.SetScalarBarVisibility(view, True)
    speed_bar = GetScalarBar(GetColorTransferFunction("velocity"), view)
    speed_bar.Title = "flow speed [m/s]"
    speed_bar.ComponentTitle = ""
    speed_bar.TitleColor = speed_bar.LabelColor = [0.1, 0.1, 0.1]
    speed_bar.TitleFontSize = speed_bar.LabelFontSize = 12
    speed_bar.ScalarBarLength = 0.25
    speed_bar.WindowLocation = "Upper Right Corner"
    cut_display.Opacity = 0.85
    outline = Show(flow, view)
    outline.SetRepresentationType("Outline")
    outline.ColorArrayName = ["POINTS", ""]
    outline.AmbientColor = outline.DiffuseColor = [0.3, 0.3, 0.3]

# Frame the stones from release to rest (the bed and the flow box reach far beyond them).
box = [1e300, -1e300] * 3
for t in (times[0], times[-1]) if times else (0.0,):
    spheres.UpdatePipeline(t)
    b = spheres.GetDataInformation().GetBounds()
    for k in range(3):
        box[2 * k] = min(box[2 * k], b[2 * k])
        box[2 * k + 1] = max(box[2 * k + 1], b[2 * k + 1])
box[4] = min(box[4], 0.0)  # down to the bed
pad = 0.05 * max(box[1] - box[0], box[3] - box[2], box[5] - box[4]) + 0.3
box = [v + (pad if k % 2 else -pad) for k, v in enumerate(box)]

# Look across the current from slightly above (from -y), z up: drift runs left to right. The
# distance fits the box into the 30 degree view angle.
Render(view)
centre = [0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3]), 0.5 * (box[4] + box[5])]
extent = max(box[1] - box[0], 1.7 * (box[5] - box[4]))  # the image is 1.7 times wider than tall
direction = [0.25, -1.0, 0.3]
norm = sum(d * d for d in direction) ** 0.5
distance = 0.5 * extent / 0.268 + 0.5 * (box[3] - box[2])  # tan(15 deg) = 0.268
view.CameraFocalPoint = centre
view.CameraPosition = [c + distance * d / norm for c, d in zip(centre, direction)]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 30
Render(view)

if "--png" in sys.argv:
    png = sys.argv[sys.argv.index("--png") + 1]
    SaveScreenshot(png, view, ImageResolution=[1200, 700])
