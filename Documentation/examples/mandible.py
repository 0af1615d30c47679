#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Mandibles (Documentation/Workflows.md): bone thickness by the shape diameter, a similarity map
from one labeled molar, and the survey's cross-subject sensitivity study on three real human
mandibles (../shared/data/mandible: two with the teeth fused into the surface, one cortical bone
with empty sockets).

- SDF on each mandible, in millimetres, drawn with a colour bar.
- On the ArtiSynth jaw (teeth fused): SSDS, one molar's crown labeled similar and a patch of the
  ramus dissimilar; the map should light up the other teeth and leave the ramus. Printed: the
  share of similar vertices on tooth crowns (above the alveolar crest: y < -3 mm and z > 40 mm in
  this model's frame) against the crowns' share of the mesh, the share of crowns reached, the
  share of the ramus (y > 5 mm) marked, and how much of the other side's first molar lights up.
- Corresponding landmarks on the three mandibles (both condyle tops, the chin, both gonial
  angles), chosen by the rules in landmarks() in each model's own frame (all three have z up,
  left-right along x, the rami towards +y or -y, found from the condyles), kept as
  mandible_landmarks.csv next to this script (mesh, vertex, set; a run writes
  OUT_PREFIX_landmarks.csv and says when the rules choose other points); then
  `selfsim study sensitivity` ranks the ring descriptors by how
  well they tell the landmarks apart across the three subjects.

Exits 3 when the molar map's similar vertices are not at least 1.5 times as often on tooth
crowns as the mesh's vertices are, when it marks more than 5% of the ramus, or when less than
half of the other side's first molar lights up.
Writes OUT_PREFIX_thickness.png (SDF, mm), OUT_PREFIX_molar.png (the molar map) and
OUT_PREFIX_landmarks.png and OUT_PREFIX_landmarks.csv, and with --study
OUT_PREFIX_sensitivity.csv.

Usage: PYTHONPATH=build/release/lib/python3/dist-packages \\
       xvfb-run -a /usr/bin/python3 Documentation/examples/mandible.py OUT_PREFIX \\
       [--selfsim build/release/bin/selfsim --study]
"""
import argparse
import os
import subprocess
import sys

import numpy as np
import selfsim
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow

import picture  # Documentation/examples/picture.py: the examples' shared drawing

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.join(HERE, "..", "..", "..", "shared", "data", "mandible")
MANDIBLES = ["artisynth-dynjaw-jaw_smooth.obj", "artisynth-vkh-Mandible.obj",
             "openmandible-CorticalBone-surface.vtp"]
LANDMARKS = os.path.join(HERE, "mandible_landmarks.csv")


def read(name):
    reader = selfsim.vtkMeshReader()
    reader.SetFileName(os.path.join(SHARED, name))
    reader.Update()
    mesh = vtkPolyData()
    mesh.ShallowCopy(reader.GetOutput())
    return mesh


def run(filter_, mesh):
    filter_.SetInputData(mesh)
    filter_.Update()
    if filter_.GetErrorCode() != 0:
        raise SystemExit("%s failed" % filter_.GetClassName())
    result = vtkPolyData()
    result.ShallowCopy(filter_.GetOutput())
    return result


def back_direction(points):
    """+1 when the rami (the highest points) are towards +y, -1 when towards -y."""
    centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
    top = points[:, 2] > points[:, 2].max() - 0.1 * (points[:, 2].max() - points[:, 2].min())
    return 1.0 if points[top, 1].mean() > centre[1] else -1.0


def landmarks(points):
    """Both condyle tops (each side's highest point), the chin (the front-most point near the
    midline) and both gonial angles (each side's point farthest back and down: largest
    back - z among points below mid height), in the model's own frame: z up, left-right along
    x, the rami towards +y or -y (back_direction tells which)."""
    centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
    x, y, z = (points - centre).T
    back = back_direction(points) * y
    chosen = {}
    for side, mask in (("left", x < 0), ("right", x > 0)):
        ids = np.nonzero(mask)[0]
        chosen["condyle_" + side] = int(ids[np.argmax(z[ids])])
        low = ids[z[ids] < 0]
        chosen["gonion_" + side] = int(low[np.argmax(back[low] - z[low])])
    middle = np.nonzero(np.abs(x) < 0.05 * (points[:, 0].max() - points[:, 0].min()))[0]
    chosen["chin"] = int(middle[np.argmin(back[middle])])
    return chosen


def render(meshes, png, scalars=None, lut_range=None, bar_title=None, colours=None,
           markers=None, titles=None, size=(1500, 560)):
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*size)
    for index, mesh in enumerate(meshes):
        normals = vtkPolyDataNormals()
        normals.SetInputData(mesh)
        normals.SplittingOff()
        normals.Update()
        surface = normals.GetOutput()
        mapper = vtkPolyDataMapper()
        mapper.SetInputData(surface)
        lut = vtkLookupTable()
        if scalars is not None:
            surface.GetPointData().SetScalars(numpy_to_vtk(
                np.asarray(scalars[index], dtype=np.float64), deep=True))
            if colours is None:
                lut.SetHueRange(0.667, 0.0)  # blue thin … red thick
            else:
                lut.SetNumberOfTableValues(len(colours))
                for i, colour in enumerate(colours):
                    lut.SetTableValue(i, *colour, 1.0)
            lut.SetRange(*lut_range)
            if colours is None:
                lut.Build()
            mapper.SetLookupTable(lut)
            mapper.SetScalarRange(*lut_range)
            mapper.SetScalarModeToUsePointData()
        else:
            mapper.ScalarVisibilityOff()
        actor = vtkActor()
        actor.SetMapper(mapper)
        renderer = vtkRenderer()
        renderer.SetViewport(index / len(meshes), 0, (index + 1) / len(meshes), 1)
        renderer.SetBackground(1, 1, 1)
        renderer.AddActor(actor)
        points = vtk_to_numpy(mesh.GetPoints().GetData())
        extent = float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))
        for vertex in (markers[index].values() if markers else []):
            sphere = vtkSphereSource()
            sphere.SetCenter(*points[vertex])
            sphere.SetRadius(0.025 * extent)
            sphere.SetThetaResolution(24)
            sphere.SetPhiResolution(16)
            marker_mapper = vtkPolyDataMapper()
            marker_mapper.SetInputConnection(sphere.GetOutputPort())
            marker = vtkActor()
            marker.SetMapper(marker_mapper)
            marker.GetProperty().SetColor(0.85, 0.1, 0.1)
            renderer.AddActor(marker)
        centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
        camera = renderer.GetActiveCamera()
        camera.SetFocalPoint(*centre)
        # From the front, above and to the left: teeth, chin, a ramus and both condyles show.
        front = -back_direction(points)
        camera.SetPosition(*(centre + np.array([-0.55, front, 0.75])))
        camera.SetViewUp(0, 0, 1)
        renderer.ResetCamera()
        if bar_title and index == len(meshes) - 1:
            bar = vtkScalarBarActor()
            bar.SetLookupTable(lut)
            bar.SetTitle(bar_title)
            bar.SetNumberOfLabels(5)
            bar.SetLabelFormat("%.0f")
            bar.UnconstrainedFontSizeOn()
            bar.GetTitleTextProperty().SetColor(0, 0, 0)
            bar.GetTitleTextProperty().SetFontSize(18)
            bar.GetLabelTextProperty().SetColor(0, 0, 0)
            bar.GetLabelTextProperty().SetFontSize(16)
            bar.SetWidth(0.18)
            bar.SetHeight(0.7)
            bar.SetPosition(0.8, 0.15)
            renderer.AddActor2D(bar)
        if titles:
            renderer.AddActor2D(picture.title_actor(titles[index], 18))
        window.AddRenderer(renderer)
    picture.write_window(window, png)
    print("wrote " + png)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("prefix")
    parser.add_argument("--selfsim", help="the selfsim command (for the sensitivity study)")
    parser.add_argument("--study", action="store_true", help="run the sensitivity study")
    parser.add_argument("--scales", type=int, default=40)
    args = parser.parse_args(argv)
    if not all(os.path.exists(os.path.join(SHARED, m)) for m in MANDIBLES):
        print("skipped: the mandibles are not in ../shared/data")
        return 0
    meshes = [read(m) for m in MANDIBLES]

    # Bone thickness: the shape diameter in the meshes' units (millimetres).
    thickness = []
    for name, mesh in zip(MANDIBLES, meshes):
        sdf = run(selfsim.vtkShapeDiameterFunction(), mesh)
        values = vtk_to_numpy(sdf.GetPointData().GetArray("ShapeDiameter"))
        thickness.append(values)
        print("%s: %d vertices; shape diameter median %.1f mm, 5-95%% %.1f-%.1f mm"
              % (name, mesh.GetNumberOfPoints(), np.median(values), np.percentile(values, 5),
                 np.percentile(values, 95)))
    render(meshes, args.prefix + "_thickness.png", thickness, (0.0, 20.0),
           "SDF (mm)", titles=["ArtiSynth jaw", "ArtiSynth VKH", "OpenMandible"])

    # One molar labeled similar, a patch of the ramus dissimilar, on the ArtiSynth jaw.
    jaw = meshes[0]
    points = vtk_to_numpy(jaw.GetPoints().GetData()).astype(np.float64)
    faces = vtk_to_numpy(jaw.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    column = np.hypot(points[:, 0] + 27.0, points[:, 1] + 12.0) < 3.0  # the left first molar
    molar_top = points[np.nonzero(column)[0][np.argmax(points[column, 2])]]
    ramus_spot = np.array([-48.0, 10.0, 50.0])
    molar = np.linalg.norm(points - molar_top, axis=1) < 4.5
    ramus_patch = np.linalg.norm(points - ramus_spot, axis=1) < 6.0
    label = np.zeros(len(faces), dtype=np.uint8)
    label[molar[faces].all(axis=1)] = 1
    label[ramus_patch[faces].all(axis=1)] = 2
    ssds = selfsim.vtkSmoothShapeDiameterSignature()
    ssds.SetNumberOfScales(args.scales)
    signed = run(ssds, jaw)
    array = numpy_to_vtk(label, deep=True)
    array.SetName("Label")
    signed.GetCellData().AddArray(array)
    similarity = selfsim.vtkSimilarityMap()
    similarity.SetSignatureArrayName("SSDS")
    similar = vtk_to_numpy(run(similarity, signed).GetPointData().GetArray("Similar")).astype(bool)
    crowns = (points[:, 1] < -3.0) & (points[:, 2] > 40.0)
    ramus = points[:, 1] > 5.0
    other_molar = np.hypot(points[:, 0] - 27.0, points[:, 1] + 12.0) < 3.0
    other_molar &= points[:, 2] > 44.0
    # Shares of the vertices the map found (the labeled molar is similar by definition).
    found = similar & ~molar
    share = float(crowns[found].mean()) if found.any() else 0.0
    ramus_share = float(similar[ramus].mean())
    other = float(similar[other_molar].mean())
    print("molar map: %d of %d vertices similar, %d of them labeled; of the others %.3f on tooth "
          "crowns (%.3f of the mesh), %.3f of the unlabeled crowns reached, %.3f of the ramus "
          "marked; the other side's first molar %.2f similar"
          % (similar.sum(), len(points), int((similar & molar).sum()), share,
             float(crowns.mean()), float(found[crowns & ~molar].mean()), ramus_share, other))
    shown = similar.astype(float)
    shown[molar] = 2.0
    render([jaw], args.prefix + "_molar.png", [shown], (0, 2), None,
           colours=[(0.85, 0.85, 0.82), (0.95, 0.5, 0.1), (0.6, 0.2, 0.05)],
           titles=["Similar to one labeled molar (SSDS); the label darker"], size=(900, 700))

    # Corresponding landmarks on the three subjects, saved, and the sensitivity study.
    chosen = [landmarks(vtk_to_numpy(m.GetPoints().GetData()).astype(np.float64)) for m in meshes]
    # Written beside the other outputs and compared with the copy kept in the repository (the
    # study reads the kept one, so that it is the same points wherever it runs).
    found = args.prefix + "_landmarks.csv"
    with open(found, "w") as out:
        out.write("mesh,vertex,set\n")
        for index, points_of in enumerate(chosen):
            for name in sorted(points_of):
                out.write("%s,%d,%s\n" % (MANDIBLES[index], points_of[name], name))
    kept = LANDMARKS if os.path.exists(LANDMARKS) else found
    if open(kept).read() != open(found).read():
        print("note: the rules now choose other landmarks than %s (see %s)" % (LANDMARKS, found))
    render(meshes, args.prefix + "_landmarks.png", markers=chosen,
           titles=["ArtiSynth jaw", "ArtiSynth VKH", "OpenMandible"])
    if args.study:
        command = [args.selfsim or "selfsim", "study", "sensitivity"] + \
            [os.path.join(SHARED, m) for m in MANDIBLES] + \
            ["--points", kept, "-o", args.prefix + "_sensitivity.csv", "-q"]
        subprocess.run(command, check=True)
        print(open(args.prefix + "_sensitivity.csv").read())
    return 3 if share < 1.5 * float(crowns.mean()) or ramus_share > 0.05 or other < 0.5 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
