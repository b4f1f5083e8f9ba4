"""DIR/paraview.py (docs/outputs.md) rendered by a real ParaView: pvbatch runs the script a
run wrote (under a private Xvfb: Debian's ParaView draws through X only) with --png. The image must
not be blank: the stones' class colours (the script's categorical palette) appear in the view,
away from the legend. Then a hand-made flow series (vtk/flow.pvd, two .vti frames with cell
data velocity, pressure, fluid_fraction, solid_velocity, as the two-way runs write it) is added
and the script must show its slice: many more coloured pixels than without it.
Needs pvbatch and Xvfb (scripts/setup-paraview); skipped, loudly, without them.
The X server runs with -noreset: an X server resets when its last client disconnects, and
pvbatch closes a first connection (its OpenGL capability probe) and opens the next one at once;
under load the second one lands in the reset and pvbatch aborts with "bad X server connection"
(seen with `xvfb-run -a`, which does not pass -noreset). -displayfd lets the server itself pick a
free display and say which, instead of guessing one before it starts.
usage: paraview_script_test.py RIPRAP PARAVIEW_CACHE
"""
import os
import select
import shutil
import subprocess
import sys

from desk_util import Scratch, check, init_run, must

riprap, cache = sys.argv[1], sys.argv[2]
if not shutil.which("pvbatch") or not shutil.which("Xvfb"):
    print("\n*** paraview.py test SKIPPED: pvbatch or Xvfb not found; run "
          "scripts/setup-paraview ***\n")
    sys.exit(77)  # ctest SKIP_RETURN_CODE
env = dict(os.environ)
dist = os.environ.get("RIPRAP_PARAVIEW_PYTHONPATH") or os.path.join(
    cache, "root/usr/lib/python3/dist-packages")
if os.path.isdir(os.path.join(dist, "paraview")):
    env["PYTHONPATH"] = dist

from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402  (python3-vtk9)
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402
import numpy as np  # noqa: E402

BLUE, ORANGE = (0.12, 0.47, 0.71), (1.0, 0.5, 0.05)  # classes 0 and 1 in templates/paraview.py


def pixels(png):
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(int)
    return a[::-1]  # VTK images start at the bottom row


def class_pixels(a, colour):
    """Pixels of a palette colour (shaded: the same chromaticity, each channel over the
    brightest within 0.1), below the legends (the top 35 % of the image) and away from the
    sides (15 %), where the stones lie on the bed at the last frame."""
    h, w = a.shape[0], a.shape[1]
    body = a[int(0.35 * h) :, int(0.15 * w) : int(0.85 * w)].astype(float)
    top = body.max(axis=2)
    lit = top > 60
    ratio = body / np.maximum(top, 1)[:, :, None]
    want = np.array(colour) / max(colour)
    return int((lit & (abs(ratio - want) < 0.1).all(axis=2)).sum())


def coloured(a):
    """Pixels that are neither white background nor grey (saturated colours)."""
    body = a[:, int(0.15 * a.shape[1]) : int(0.85 * a.shape[1])]
    return int((body.max(axis=2) - body.min(axis=2) > 60).sum())


def under_xvfb(args):
    """Runs args (must) with DISPLAY on an Xvfb of its own; the server writes the display
    number it took to the pipe given by -displayfd once it accepts connections."""
    rd, wr = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(wr), "-screen", "0", "1600x1200x24",
                               "-nolisten", "tcp", "-noreset"], pass_fds=(wr,), stdout=subprocess.DEVNULL,
                              stderr=subprocess.PIPE)
    os.close(wr)
    try:
        number = b""
        while not number.endswith(b"\n"):
            ready, _, _ = select.select([rd], [], [], 30.0)
            chunk = os.read(rd, 16) if ready else b""
            if not chunk:
                server.kill()
                check(False, "Xvfb gave no display number within 30 s: %s"
                      % server.communicate()[1].decode(errors="replace"))
            number += chunk
        must(args, env=dict(env, DISPLAY=":" + number.decode().strip()))
    finally:
        os.close(rd)
        if server.poll() is None:
            server.terminate()
        server.wait()


def render(out, name):
    png = os.path.join(out, name)
    under_xvfb(["pvbatch", os.path.join(out, "paraview.py"), "--png", png])
    check(os.path.exists(png), "pvbatch wrote no " + png)
    return pixels(png)


def write_flow(out):
    """vtk/flow.pvd with two ImageData frames over the stones' water column."""
    nx, ny, nz, h = 20, 8, 10, 1.0
    for k, t in enumerate((0.0, 2.0)):
        n = nx * ny * nz
        cells = [(i, j, l) for l in range(nz) for j in range(ny) for i in range(nx)]
        vel = " ".join("%g 0 0" % (0.3 + 0.15 * l + 0.1 * k) for (i, j, l) in cells)
        with open(os.path.join(out, "vtk", "flow_%06d.vti" % k), "w") as f:
            f.write('<?xml version="1.0"?>\n<VTKFile type="ImageData" version="1.0" '
                    'byte_order="LittleEndian">\n<ImageData WholeExtent="0 %d 0 %d 0 %d" '
                    'Origin="-5 -4 0" Spacing="%g %g %g">\n<Piece Extent="0 %d 0 %d 0 %d">\n'
                    '<CellData Vectors="velocity">\n' % (nx, ny, nz, h, h, h, nx, ny, nz))
            f.write('<DataArray type="Float64" Name="velocity" NumberOfComponents="3" '
                    'format="ascii">%s</DataArray>\n' % vel)
            f.write('<DataArray type="Float64" Name="pressure" format="ascii">%s</DataArray>\n'
                    % " ".join("%g" % (9810 * (nz - l - 0.5) * h) for (i, j, l) in cells))
            f.write('<DataArray type="Float64" Name="fluid_fraction" format="ascii">%s'
                    '</DataArray>\n' % " ".join(["1"] * n))
            f.write('<DataArray type="Float64" Name="solid_velocity" NumberOfComponents="3" '
                    'format="ascii">%s</DataArray>\n' % " ".join(["0 0 0"] * n))
            f.write("</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n")
    with open(os.path.join(out, "vtk", "flow.pvd"), "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="1.0">\n<Collection>\n'
                '<DataSet timestep="0" part="0" file="flow_000000.vti"/>\n'
                '<DataSet timestep="2" part="0" file="flow_000001.vti"/>\n'
                "</Collection>\n</VTKFile>\n")


with Scratch("paraview") as tmp:
    # one-way: the run writes no flow series of its own; the test adds a hand-made one below
    _, out = init_run(riprap, "point", tmp, ["--set", "output.report=false",
                                             "--set", "output.hdf5=false",
                                             "--set", "fluid.coupling=one_way"])
    check(os.path.exists(os.path.join(out, "paraview.py")), "the run wrote no paraview.py")
    a = render(out, "stones.png")
    blue = class_pixels(a, BLUE)
    orange = class_pixels(a, ORANGE)
    base = coloured(a)
    check(blue > 20 and orange > 20, "stones not drawn in their class colours: %d blue, %d "
          "orange pixels" % (blue, orange))

    write_flow(out)
    b = render(out, "stones_flow.png")
    with_flow = coloured(b)
    check(with_flow > base + 0.1 * b.shape[0] * b.shape[1],
          "no flow slice: %d coloured pixels with the flow series, %d without" % (with_flow, base))
    print("ok: class colours %d + %d px; coloured %d px, with the flow slice %d px" % (
        blue, orange, base, with_flow))
