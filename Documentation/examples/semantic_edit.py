#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Semantic-aware editing (Léon et al. 2016, §5, Figures 13-14): edits whose strength follows
the semantic descriptor, from a picked label, a picked point, or a point and one isoline.

Usage (Debian's python3-vtk9; the pictures need a display, e.g. under xvfb-run):
    PYTHONPATH=build/release/lib/python3/dist-packages \\
    xvfb-run -a /usr/bin/python3 Documentation/examples/semantic_edit.py OUTDIR [--size PIXELS]

From the shared PSB models (../shared/data/psb, with Kalogerakis et al.'s part labels):
- OUTDIR/semantic_edit_armadillo.png (Figure 13, armadillo 281): (a) the model; (b) its upper
  legs smoothed, the label picked (the weight drawn as the opacity of green); (c) Perlin noise
  spread from one picked point over the torso (opacity of blue); (d) both edits.
- OUTDIR/semantic_edit_shoulders.png (Figure 14, human 1): (a) the model with a point picked on
  one shoulder and the isoline picked through it (red: it comes back around the other
  shoulder); (b) everything inside the isoline extruded, the other shoulder as well (opacity of
  red).
Prints, for each edit, how much of the weight lies on each label.
"""
import argparse
import os
import sys

import selfsim
from vtkmodules.vtkFiltersCore import vtkContourFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer

import picture

HERE = os.path.dirname(os.path.abspath(__file__))
PSB = os.path.join(HERE, "..", "..", "..", "shared", "data", "psb")


def described(category, model):
    """A PSB model with its labels and its semantic descriptor."""
    reader = selfsim.vtkMeshReader()
    reader.SetFileName(os.path.join(PSB, "off", model + ".off"))
    labels = selfsim.vtkSemanticLabelReader()
    labels.SetInputConnection(reader.GetOutputPort())
    labels.SetFileName(os.path.join(PSB, "labels_kalogerakis2010", category,
                                    model + "_labels.txt"))
    signature = selfsim.vtkSemanticSignature()
    signature.SetInputConnection(labels.GetOutputPort())
    signature.Update()
    if signature.GetErrorCode() != 0:
        raise RuntimeError("no semantic descriptor for PSB model %s" % model)
    out = signature.GetOutput()
    names = out.GetFieldData().GetAbstractArray("SemanticLabelSet")
    return out, [names.GetValue(i) for i in range(names.GetNumberOfValues())]


def weight(mesh, mode, label=None, source=0, isoline=0.0, variance=None):
    """vtkSemanticWeight's output for one pick (variance: PointVariance, else the default)."""
    filter = selfsim.vtkSemanticWeight()
    if variance is not None:
        filter.SetPointVariance(variance)
    filter.SetInputData(mesh)
    filter.SetMode(mode)
    if label is not None:
        filter.SetLabelName(label)
    filter.SetSourceVertex(source)
    filter.SetIsolineValue(isoline)
    filter.Update()
    if filter.GetErrorCode() != 0:
        raise RuntimeError("no semantic weight")
    return filter.GetOutput()


def edit(mesh, operation, **settings):
    """vtkWeightedEdit's output: operation on the weight SemanticWeight of mesh."""
    filter = selfsim.vtkWeightedEdit()
    filter.SetInputData(mesh)
    filter.SetOperation(operation)
    for name, value in settings.items():
        getattr(filter, "Set" + name)(value)
    filter.Update()
    if filter.GetErrorCode() != 0:
        raise RuntimeError("no edit")
    return filter.GetOutput()


def paint(mesh, rgb, colours=None):
    """The weight as the opacity of rgb over light grey (or over colours, a painted mesh)."""
    if colours is not None:
        mesh.GetPointData().AddArray(colours.GetPointData().GetArray("Colour"))
    filter = selfsim.vtkSimilarityPaint()
    filter.SetInputData(mesh)
    filter.SetSimilarityArrayName("SemanticWeight")
    filter.SetBaseColour(0.85, 0.85, 0.85)
    filter.SetPaintColour(*rgb)
    filter.Update()
    return filter.GetOutput()


def vertices_of(mesh, label_index):
    """The point ids of the faces of one label."""
    cell_labels = mesh.GetCellData().GetArray("SemanticLabel")
    ids = set()
    for c in range(mesh.GetNumberOfCells()):
        if cell_labels.GetValue(c) == label_index:
            cell = mesh.GetCell(c)
            ids.update(cell.GetPointId(k) for k in range(cell.GetNumberOfPoints()))
    return ids


def weight_by_label(mesh, names):
    """The sum of SemanticWeight over each label's vertices (a vertex of two labels counts in
    both), as {label: share of the total}."""
    w = mesh.GetPointData().GetArray("SemanticWeight")
    totals = {name: sum(w.GetValue(v) for v in vertices_of(mesh, i))
              for i, name in enumerate(names)}
    whole = sum(totals.values()) or 1.0
    return {name: total / whole for name, total in totals.items()}


def armadillo(model="281"):
    """Figure 13: (original, smoothed, noisy, both, torso pick) of PSB armadillo model, each
    edited mesh painted with its weight."""
    mesh, names = described("Armadillo", model)
    # (b) The upper legs smoothed: the label picked.
    legs = weight(mesh, selfsim.vtkSemanticWeight.Label, label="upperLeg")
    smoothed = edit(legs, selfsim.vtkWeightedEdit.Smooth, Iterations=40, Relaxation=0.6)
    # (c) Noise from a point of the torso: the torso vertex farthest from every other part.
    d = mesh.GetPointData().GetArray("SemanticDistance")
    torso = names.index("torso")
    others = [i for i in range(len(names)) if i != torso]
    pick = max(vertices_of(mesh, torso),
               key=lambda v: min(d.GetComponent(v, i) for i in others))
    spot = weight(mesh, selfsim.vtkSemanticWeight.Point, source=pick)
    noisy = edit(spot, selfsim.vtkWeightedEdit.Noise, NoiseAmplitude=0.01, NoiseFrequency=50)
    # (d) Both: the noise of the same pick on the smoothed mesh.
    both_spot = weight(smoothed, selfsim.vtkSemanticWeight.Point, source=pick)
    both = edit(both_spot, selfsim.vtkWeightedEdit.Noise, NoiseAmplitude=0.01,
                NoiseFrequency=50)
    return mesh, names, legs, smoothed, spot, noisy, both, pick


def shoulders(model="1", isoline=3.0, variance=8.0):
    """Figure 14: (original, weight, extruded, pick, isoline value) of PSB human model: a point
    where an upper arm meets the torso, the highest, and its isoline. The transition outside the
    isoline is narrower than the paper's (σ² = variance instead of 50: with 50 the extrusion
    spreads over the whole chest of this model)."""
    mesh, names = described("Human", model)
    arm = vertices_of(mesh, names.index("upperarm"))
    shoulder = arm & vertices_of(mesh, names.index("torso"))
    bounds = mesh.GetBounds()
    extent = [bounds[2 * i + 1] - bounds[2 * i] for i in range(3)]
    up = max(range(3), key=lambda i: extent[i])
    view = min(range(3), key=lambda i: extent[i])
    sideways = 3 - up - view
    pick = max(shoulder, key=lambda v: (mesh.GetPoint(v)[up], mesh.GetPoint(v)[sideways]))
    region = weight(mesh, selfsim.vtkSemanticWeight.Isoline, source=pick, isoline=isoline,
                    variance=variance)
    extruded = edit(region, selfsim.vtkWeightedEdit.Extrude, ExtrusionDistance=0.025)
    return mesh, names, region, extruded, pick, isoline


def actor_of(polydata, colour_array=None):
    """The mesh, smooth-shaded, in its colour array's colours (else light grey)."""
    actor = vtkActor()
    actor.SetMapper(picture.smooth_mapper(polydata, colour_array, direct=True))
    if not colour_array:
        actor.GetProperty().SetColor(0.85, 0.85, 0.85)
    return actor


def marker(polydata, point, rgb):
    sphere = vtkSphereSource()
    sphere.SetCenter(*polydata.GetPoint(point))
    sphere.SetRadius(0.008 * polydata.GetLength())
    sphere.SetThetaResolution(16)
    sphere.SetPhiResolution(16)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(sphere.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*rgb)
    return actor


def view_axes(polydata):
    bounds = polydata.GetBounds()
    extent = [bounds[2 * i + 1] - bounds[2 * i] for i in range(3)]
    return max(range(3), key=lambda i: extent[i]), min(range(3), key=lambda i: extent[i])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("outdir")
    parser.add_argument("--size", type=int, default=500)
    args = parser.parse_args()
    if not (os.path.exists(os.path.join(PSB, "off", "281.off"))
            and os.path.exists(os.path.join(PSB, "off", "1.off"))):
        print("skipped: PSB models 281 and 1 are not in ../shared/data")
        return 0
    os.makedirs(args.outdir, exist_ok=True)

    mesh, names, legs, smoothed, spot, noisy, both, pick = armadillo()
    for title, weighted in (("smoothing (label upperLeg)", legs),
                            ("noise (point on the torso)", spot)):
        shares = weight_by_label(weighted, names)
        print("%s: %s" % (title, ", ".join("%s %.0f%%" % (n, 100 * s) for n, s in
                                            sorted(shares.items(), key=lambda x: -x[1])
                                            if s >= 0.01)))
    green, blue = (0.1, 0.7, 0.2), (0.15, 0.35, 0.9)
    painted_smooth = paint(smoothed, green)
    painted_noise = paint(noisy, blue)
    painted_both = paint(both, blue, paint(smoothed, green))
    panels = []
    for polydata, colours, dot in ((mesh, None, None), (painted_smooth, "Colour", None),
                                   (painted_noise, "Colour", pick),
                                   (painted_both, "Colour", None)):
        renderer = vtkRenderer()
        renderer.AddActor(actor_of(polydata, colours))
        if dot is not None:
            renderer.AddActor(marker(polydata, dot, (1.0, 1.0, 1.0)))
        panels.append(renderer)
    up, view = view_axes(mesh)
    picture.write_panels(panels, os.path.join(args.outdir, "semantic_edit_armadillo.png"),
                         args.size, view_axis=view, up_axis=up, zoom=1.25, view_sign=-1.0)

    human, human_names, region, extruded, shoulder, isoline = shoulders()
    shares = weight_by_label(region, human_names)
    print("extrusion (isoline %.0f from a shoulder point): %s" % (isoline, ", ".join(
        "%s %.0f%%" % (n, 100 * s) for n, s in sorted(shares.items(), key=lambda x: -x[1])
        if s >= 0.01)))
    # The picked isoline, drawn on the original: SemanticEditDistance at the isoline's value.
    contour = vtkContourFilter()
    contour.SetInputData(region)
    contour.SetInputArrayToProcess(0, 0, 0, 0, "SemanticEditDistance")
    contour.SetValue(0, isoline)
    contour.Update()
    line = picture.tube_actor(contour.GetOutput(), 0.003 * human.GetLength(), (0.85, 0.1, 0.1))
    first = vtkRenderer()
    first.AddActor(actor_of(human))
    first.AddActor(line)
    first.AddActor(marker(human, shoulder, (0.85, 0.1, 0.1)))
    second = vtkRenderer()
    second.AddActor(actor_of(paint(extruded, (0.85, 0.1, 0.1)), "Colour"))
    up, view = view_axes(human)
    picture.write_panels([first, second], os.path.join(args.outdir,
                                                       "semantic_edit_shoulders.png"),
                         args.size, view_axis=view, up_axis=up, zoom=1.1)
    print("wrote %s/semantic_edit_armadillo.png, semantic_edit_shoulders.png" % args.outdir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
