#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes Testing/Data/studio_scenario_a.txt: the recorded strokes of the studio's scenario A on
Data/creature.vtp (one finger painted similar, a screenshot (w), then one toe dissimilar),
as vtkInteractorEventRecorder events (StreamVersion 1.1) for an 800×600 studio window.

The display positions come from the studio's default camera (ResetCamera on the mesh), so the
strokes land on the finger and the toe that face the viewer.

Usage: /usr/bin/python3 scripts/make_studio_events.py
"""
import os

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindow
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

HERE = os.path.dirname(os.path.abspath(__file__))
WIDTH, HEIGHT = 800, 600


def main():
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(HERE, "..", "Data", "creature.vtp"))
    reader.Update()
    mesh = reader.GetOutput()
    part = mesh.GetPointData().GetArray("Part")
    renderer = vtkRenderer()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(WIDTH, HEIGHT)
    # The studio's camera: ResetCamera, then a three-quarter view.
    renderer.ResetCamera(mesh.GetBounds())
    camera = renderer.GetActiveCamera()
    camera.Elevation(30.0)
    camera.Azimuth(20.0)
    camera.OrthogonalizeViewUp()
    renderer.ResetCamera(mesh.GetBounds())

    def display(x):
        renderer.SetWorldPoint(x[0], x[1], x[2], 1.0)
        renderer.WorldToDisplay()
        d = renderer.GetDisplayPoint()
        return int(round(d[0])), int(round(d[1]))

    def stroke(which, modifiers):
        # Along the part from near its base to near its tip, on the side facing the viewer:
        # the part's points ordered along x, the nearest to the camera of each slice.
        eye = camera.GetPosition()
        points = [mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints()) if part.GetValue(i) == which]
        points.sort(key=lambda p: abs(p[0]))
        n = len(points)
        path = []
        for f in (0.15, 0.35, 0.55, 0.75, 0.9):
            chunk = points[int(f * n) - n // 20:int(f * n) + n // 20]
            path.append(min(chunk, key=lambda p: sum((p[d] - eye[d]) ** 2 for d in range(3))))
        lines = []
        start = display(path[0])
        lines.append("MouseMoveEvent %d %d %d 0 0 0" % (start[0], start[1], modifiers))
        lines.append("LeftButtonPressEvent %d %d %d 0 0 0" % (start[0], start[1], modifiers))
        at = start
        for a, b in zip(path, path[1:]):
            for k in range(1, 5):
                t = k / 4.0
                at = display([a[d] + t * (b[d] - a[d]) for d in range(3)])
                lines.append("MouseMoveEvent %d %d %d 0 0 0" % (at[0], at[1], modifiers))
        lines.append("LeftButtonReleaseEvent %d %d %d 0 0 0" % (at[0], at[1], modifiers))
        return lines

    events = ["# StreamVersion 1.1",
              "# scenario A on Data/creature.vtp (800x600): finger 1 similar, toe 5 dissimilar;",
              "# written by scripts/make_studio_events.py"]
    events += stroke(1, 0)
    events += ["KeyPressEvent 400 300 0 119 1 w", "KeyReleaseEvent 400 300 0 119 1 w"]  # screenshot
    events += stroke(5, 1)
    path = os.path.join(HERE, "..", "Testing", "Data", "studio_scenario_a.txt")
    with open(path, "w") as out:
        out.write("\n".join(events) + "\n")
    print("wrote", path)

    def key(symbol, code):
        return ["KeyPressEvent 400 300 0 %d 1 %s" % (code, symbol),
                "KeyReleaseEvent 400 300 0 %d 1 %s" % (code, symbol)]

    # The other tools: segment and back, save the model, commit, then a curve along the same
    # finger, placements elsewhere, accept the first, export.
    tools = ["# StreamVersion 1.1",
             "# the studio's tools on Data/creature.vtp (800x600); written by scripts/make_studio_events.py"]
    tools += stroke(1, 0)
    tools += key("g", 103) + key("g", 103) + key("s", 115) + key("k", 107)
    tools += key("m", 109) + stroke(1, 0) + key("p", 112) + key("1", 49) + key("a", 97)
    tools += key("e", 101) + key("h", 104)
    path = os.path.join(HERE, "..", "Testing", "Data", "studio_tools.txt")
    with open(path, "w") as out:
        out.write("\n".join(tools) + "\n")
    print("wrote", path)

    # The fan mode: click finger 1's tip (its farthest points, the one nearest the camera),
    # paint, drag up from the tip (a push along its normal), push with a key, smooth, undo the
    # smoothing, save the edited mesh.
    eye = camera.GetPosition()
    finger = [mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints()) if part.GetValue(i) == 1]
    far = max(abs(p[0]) for p in finger)
    tip = min((p for p in finger if abs(p[0]) > far - 0.05),
              key=lambda p: sum((p[d] - eye[d]) ** 2 for d in range(3)))
    at = display(tip)
    fans = ["# StreamVersion 1.1",
            "# the studio's fan mode on Data/creature.vtp (800x600); written by "
            "scripts/make_studio_events.py"]
    fans += key("f", 102)
    fans += ["MouseMoveEvent %d %d 0 0 0 0" % at, "LeftButtonPressEvent %d %d 0 0 0 0" % at,
             "LeftButtonReleaseEvent %d %d 0 0 0 0" % at]
    fans += key("b", 98)
    fans += ["LeftButtonPressEvent %d %d 0 0 0 0" % at]
    fans += ["MouseMoveEvent %d %d 0 0 0 0" % (at[0], at[1] + dy) for dy in (10, 20, 30)]
    fans += ["LeftButtonReleaseEvent %d %d 0 0 0 0" % (at[0], at[1] + 30)]
    fans += key("Up", 0) + key("o", 111) + key("u", 117) + key("e", 101)
    path = os.path.join(HERE, "..", "Testing", "Data", "studio_fans.txt")
    with open(path, "w") as out:
        out.write("\n".join(fans) + "\n")
    print("wrote", path)

    # The semantic mode (with Testing/Data/creature_labels.txt: body, finger, toe), after a fan
    # paint: click the same fingertip (every fingertip weighs alike), extrude; pick the isoline
    # through the finger's middle, extrude; pick the label toe (3), smooth; the tip again,
    # noise; undo five times, back past the fan paint (the descriptor is made again); save the
    # edited mesh.
    middle_x = 0.5 * (min(abs(p[0]) for p in finger) + far)
    middle = min((p for p in finger if abs(abs(p[0]) - middle_x) < 0.05),
                 key=lambda p: sum((p[d] - eye[d]) ** 2 for d in range(3)))
    mid = display(middle)
    semantic = ["# StreamVersion 1.1",
                "# the studio's semantic mode on Data/creature.vtp (800x600); written by "
                "scripts/make_studio_events.py"]
    click = ["MouseMoveEvent %d %d 0 0 0 0" % at, "LeftButtonPressEvent %d %d 0 0 0 0" % at,
             "LeftButtonReleaseEvent %d %d 0 0 0 0" % at]
    semantic += key("f", 102) + click + key("b", 98) + key("f", 102)
    semantic += key("d", 100) + click + key("Up", 0)
    semantic += key("i", 105) + ["MouseMoveEvent %d %d 0 0 0 0" % mid,
                                 "LeftButtonPressEvent %d %d 0 0 0 0" % mid,
                                 "LeftButtonReleaseEvent %d %d 0 0 0 0" % mid]
    semantic += key("Up", 0) + key("3", 51) + key("o", 111) + click + key("n", 110)
    semantic += key("u", 117) * 5 + key("e", 101)
    path = os.path.join(HERE, "..", "Testing", "Data", "studio_semantic.txt")
    with open(path, "w") as out:
        out.write("\n".join(semantic) + "\n")
    print("wrote", path)


if __name__ == "__main__":
    main()
