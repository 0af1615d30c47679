#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes an event stream for selfsim-studio on the PSB hand 181 (800x600 window): one stroke
along finger1 (similar), then `g` (segments). Used for Documentation/images/studio_psb_hand.png:

    /usr/bin/python3 scripts/make_psb_hand_events.py ../shared/data/psb OUT_EVENTS.txt
    cp ../shared/data/psb/off/181.off /tmp/181.off
    xvfb-run -a build/release/bin/selfsim-studio /tmp/181.off --play OUT_EVENTS.txt \\
      --width 800 --height 600 --screenshot Documentation/images/studio_psb_hand.png

The display positions come from the studio's default camera, as in make_studio_events.py.
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOGeometry import vtkOBJReader  # noqa: F401
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

WIDTH, HEIGHT = 800, 600


def read_off(path):
    with open(path) as f:
        assert f.readline().strip() == "OFF"
        nv, nf, _ = map(int, f.readline().split())
        v = np.array([list(map(float, f.readline().split())) for _ in range(nv)])
        t = np.array([list(map(int, f.readline().split()))[1:4] for _ in range(nf)])
    return v, t


def main():
    root, out = sys.argv[1], sys.argv[2]
    v, t = read_off(os.path.join(root, "off", "181.off"))
    lines = open(os.path.join(root, "labels_kalogerakis2010", "Hand", "181_labels.txt")).read().split()
    cells, current = {}, None
    for word in lines:
        if word.isdigit():
            cells.setdefault(current, []).append(int(word) - 1)
        else:
            current = word
    renderer = vtkRenderer()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(WIDTH, HEIGHT)
    bounds = [v[:, 0].min(), v[:, 0].max(), v[:, 1].min(), v[:, 1].max(), v[:, 2].min(),
              v[:, 2].max()]
    renderer.ResetCamera(bounds)
    camera = renderer.GetActiveCamera()
    camera.Elevation(30.0)
    camera.Azimuth(20.0)
    camera.OrthogonalizeViewUp()
    renderer.ResetCamera(bounds)
    eye = np.array(camera.GetPosition())

    def display(x):
        renderer.SetWorldPoint(x[0], x[1], x[2], 1.0)
        renderer.WorldToDisplay()
        d = renderer.GetDisplayPoint()
        return int(round(d[0])), int(round(d[1]))

    finger = np.unique(t[cells["finger1"]].ravel())
    p = v[finger]
    centre = p.mean(0)
    axis = np.linalg.svd(p - centre)[2][0]
    s = (p - centre) @ axis
    path = []
    for f in np.linspace(0.1, 0.9, 7):
        lo, hi = np.quantile(s, f - 0.05), np.quantile(s, f + 0.05)
        chunk = p[(s >= lo) & (s <= hi)]
        path.append(chunk[np.argmin(((chunk - eye) ** 2).sum(1))])
    events = ["# StreamVersion 1.1", "# PSB hand 181 (800x600): finger1 similar, then g;",
              "# written by scripts/make_psb_hand_events.py"]
    start = display(path[0])
    events.append("MouseMoveEvent %d %d 0 0 0 0" % start)
    events.append("LeftButtonPressEvent %d %d 0 0 0 0" % start)
    at = start
    for a, b in zip(path, path[1:]):
        for k in range(1, 5):
            at = display(a + k / 4.0 * (b - a))
            events.append("MouseMoveEvent %d %d 0 0 0 0" % at)
    events.append("LeftButtonReleaseEvent %d %d 0 0 0 0" % at)
    events += ["KeyPressEvent 400 300 0 103 1 g", "KeyReleaseEvent 400 300 0 103 1 g"]
    with open(out, "w") as handle:
        handle.write("\n".join(events) + "\n")
    print("wrote", out)


if __name__ == "__main__":
    main()
