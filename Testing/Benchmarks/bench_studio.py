#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The studio's stroke-to-picture time on a large sphere (software rendering under xvfb).

Makes a UV sphere of about VERTICES vertices (vtkSphereSource), computes its SSDS with 20
scales (`selfsim ssds`, once: the studio then opens the mesh from the file), and replays three
strokes in an 800x600 window: a similar one, a dissimilar one (Shift) and a second similar one.
Prints the studio's lines "similar vertices: ... (map X ms, stroke to picture Y ms)", one per
stroke; the first stroke also reads the signature into the similarity model.

Usage: xvfb-run -a -s "-screen 0 1280x1024x24" /usr/bin/python3 Testing/Benchmarks/bench_studio.py
       SELFSIM SELFSIM_STUDIO [--vertices 1000000] [--work DIR]
"""
import argparse
import math
import os
import subprocess
import tempfile

parser = argparse.ArgumentParser()
parser.add_argument("selfsim")
parser.add_argument("studio")
parser.add_argument("--vertices", type=int, default=1000000)
parser.add_argument("--work", default=None)
args = parser.parse_args()

from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

work = args.work or tempfile.mkdtemp(prefix="selfsim-bench-studio-")
os.makedirs(work, exist_ok=True)
mesh = os.path.join(work, "sphere_%d.vtp" % args.vertices)
signed = os.path.join(work, "sphere_%d_ssds.vtp" % args.vertices)
if not os.path.isfile(signed):
    theta = int(round(math.sqrt(args.vertices * 1.6)))
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(theta)
    sphere.SetPhiResolution(int(round(args.vertices / theta)) + 1)
    sphere.SetRadius(1.0)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(mesh)
    writer.SetInputConnection(sphere.GetOutputPort())
    if not writer.Write():
        raise SystemExit("could not write " + mesh)
    subprocess.run([args.selfsim, "ssds", mesh, "--scales", "20", "-o", signed, "-q"],
                   check=True)


def drag(x0, y0, x1, y1, steps, modifiers):
    lines = ["MouseMoveEvent %d %d %d 0 0 0" % (x0, y0, modifiers),
             "LeftButtonPressEvent %d %d %d 0 0 0" % (x0, y0, modifiers)]
    for k in range(1, steps + 1):
        x = round(x0 + (x1 - x0) * k / steps)
        y = round(y0 + (y1 - y0) * k / steps)
        lines.append("MouseMoveEvent %d %d %d 0 0 0" % (x, y, modifiers))
    lines.append("LeftButtonReleaseEvent %d %d %d 0 0 0" % (x1, y1, modifiers))
    return lines


events = os.path.join(work, "strokes.txt")
with open(events, "w") as out:
    out.write("# StreamVersion 1.1\n")
    out.write("\n".join(drag(380, 330, 430, 330, 10, 0) + drag(380, 250, 430, 250, 10, 1)
                        + drag(360, 300, 420, 300, 10, 0)) + "\n")
result = subprocess.run([args.studio, signed, "--play", events, "--width", "800", "--height",
                         "600", "--output-dir", work], capture_output=True, text=True)
for line in result.stdout.splitlines():
    if "stroke to picture" in line:
        print(line)
if result.returncode != 0:
    raise SystemExit("the studio failed: " + result.stderr.strip())
