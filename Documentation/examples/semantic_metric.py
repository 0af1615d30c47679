#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The continuous semantic descriptor of a labeled human: its distance to one part, and the
semantic metric from one picked point with its isolines (Léon et al. 2016, Figures 7-8).

Usage (Debian's python3-vtk9; rendering needs a display, e.g. under xvfb-run):
    PYTHONPATH=build/release/lib/python3/dist-packages \\
    xvfb-run -a /usr/bin/python3 Documentation/examples/semantic_metric.py OUTDIR \\
        [--model ID] [--category NAME] [--label NAME] [--pick LABEL] [--size PIXELS]

Defaults: PSB human 1 of the shared collection (../shared/data/psb, with the part labels of
Kalogerakis et al. 2010), the distance to its head, and the metric from the outermost point of
one upper arm: its isolines circle both arms alike. Writes OUTDIR/semantic_distance.png, OUTDIR/semantic_metric.png and
OUTDIR/semantic.vtp, and prints which labels the picked point's isoline crosses.
"""
import argparse
import os
import sys

import selfsim
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersCore import vtkContourFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer

import picture

HERE = os.path.dirname(os.path.abspath(__file__))
PSB = os.path.join(HERE, "..", "..", "..", "shared", "data", "psb")


def render(polydata, scalars, value_range, png_file, size, lines=None):
    """The mesh coloured by a point array (blue near, red far), lines (optional) over it."""
    mapper = picture.smooth_mapper(polydata, scalars)
    table = vtkLookupTable()
    table.SetHueRange(0.66, 0.0)
    table.Build()
    mapper.SetLookupTable(table)
    mapper.SetScalarRange(*value_range)
    renderer = vtkRenderer()
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    if lines is not None:
        renderer.AddActor(picture.tube_actor(lines, 0.004 * polydata.GetLength(),
                                             (0.05, 0.05, 0.05)))
    # Looking along the mesh's thinnest side, its longest side up.
    up, view, _ = axes(polydata)
    picture.write_png(renderer, png_file, size, view_axis=view, up_axis=up, zoom=1.05)


def axes(polydata):
    """The mesh's longest extent (up), its thinnest (the view) and the third (sideways)."""
    bounds = polydata.GetBounds()
    extent = [bounds[2 * d + 1] - bounds[2 * d] for d in range(3)]
    up = max(range(3), key=lambda d: extent[d])
    view = min(range(3), key=lambda d: extent[d])
    return up, view, 3 - up - view


def run(mesh_file, labels_file, label, pick_label):
    """The descriptor, the picked point and its metric: (described mesh, metric output, pick)."""
    reader = selfsim.vtkMeshReader()
    reader.SetFileName(mesh_file)
    labels = selfsim.vtkSemanticLabelReader()
    labels.SetInputConnection(reader.GetOutputPort())
    labels.SetFileName(labels_file)
    signature = selfsim.vtkSemanticSignature()
    signature.SetInputConnection(labels.GetOutputPort())
    signature.Update()
    if signature.GetErrorCode() != 0:
        raise RuntimeError("no semantic descriptor")
    described = signature.GetOutput()
    names = described.GetFieldData().GetAbstractArray("SemanticLabelSet")
    label_names = [names.GetValue(i) for i in range(names.GetNumberOfValues())]
    if label not in label_names or pick_label not in label_names:
        raise RuntimeError("the labels are %s" % ", ".join(label_names))
    # The picked point: of the vertices of pick_label's faces, the farthest sideways (the axis
    # neither longest nor thinnest), i.e. the outer side of one of them.
    cell_labels = described.GetCellData().GetArray("SemanticLabel")
    wanted = label_names.index(pick_label)
    own = set()
    for c in range(described.GetNumberOfCells()):
        if cell_labels.GetValue(c) == wanted:
            cell = described.GetCell(c)
            for k in range(cell.GetNumberOfPoints()):
                own.add(cell.GetPointId(k))
    sideways = axes(described)[2]
    pick = max(own, key=lambda v: described.GetPoint(v)[sideways])
    metric = selfsim.vtkSemanticDistanceMap()
    metric.SetInputData(described)
    metric.SetSourceVertex(pick)
    metric.Update()
    return described, metric.GetOutput(), pick, label_names


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("outdir")
    parser.add_argument("--model", default="1")
    parser.add_argument("--category", default="Human")
    parser.add_argument("--label", default="head")
    parser.add_argument("--pick", default="upperarm")
    parser.add_argument("--size", type=int, default=600)
    args = parser.parse_args()
    mesh_file = os.path.join(PSB, "off", args.model + ".off")
    labels_file = os.path.join(PSB, "labels_kalogerakis2010", args.category,
                               args.model + "_labels.txt")
    if not (os.path.exists(mesh_file) and os.path.exists(labels_file)):
        print("skipped: PSB model %s is not in ../shared/data" % args.model)
        return 0
    os.makedirs(args.outdir, exist_ok=True)
    described, result, pick, label_names = run(mesh_file, labels_file, args.label, args.pick)

    # One component of the descriptor, by name.
    d = described.GetPointData().GetArray("SemanticDistance")
    component = label_names.index(args.label)
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    single = vtkDoubleArray()
    single.SetName("Distance")
    for v in range(d.GetNumberOfTuples()):
        single.InsertNextValue(d.GetComponent(v, component))
    described.GetPointData().AddArray(single)
    render(described, "Distance", single.GetRange(),
           os.path.join(args.outdir, "semantic_distance.png"), args.size)

    # The metric from the pick and four of its isolines.
    metric = result.GetPointData().GetArray("SemanticMetric")
    finite = [metric.GetValue(v) for v in range(metric.GetNumberOfTuples())
              if metric.GetValue(v) < float("inf")]
    top = max(finite)
    contour = vtkContourFilter()
    contour.SetInputData(result)
    contour.SetInputArrayToProcess(0, 0, 0, 0, "SemanticMetric")
    levels = [0.04, 0.08, 0.16, 0.32]
    for i, level in enumerate(levels):
        contour.SetValue(i, level * top)
    contour.Update()
    render(result, "SemanticMetric", (0.0, top), os.path.join(args.outdir, "semantic_metric.png"),
           args.size, contour.GetOutput())
    # Which labels the region within the first isoline covers, on the pick's side and on the
    # other: the picked part and its twin.
    cell_labels = result.GetCellData().GetArray("SemanticLabel")
    sideways = axes(result)[2]
    bounds = result.GetBounds()
    centre = 0.5 * (bounds[2 * sideways] + bounds[2 * sideways + 1])
    side = result.GetPoint(pick)[sideways] > centre
    for level in levels[:2]:
        near = {}
        for c in range(result.GetNumberOfCells()):
            cell = result.GetCell(c)
            if all(metric.GetValue(cell.GetPointId(k)) < level * top
                   for k in range(cell.GetNumberOfPoints())):
                x = result.GetPoint(cell.GetPointId(0))[sideways]
                where = "pick's side" if (x > centre) == side else "other side"
                key = "%s (%s)" % (label_names[cell_labels.GetValue(c)], where)
                near[key] = near.get(key, 0) + 1
        print("picked vertex %d on %s; faces within the isoline at %.0f%% of the largest: %s" % (
            pick, args.pick, 100 * level, ", ".join("%s %d" % item for item in sorted(near.items()))))
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(args.outdir, "semantic.vtp"))
    writer.SetInputData(result)
    writer.Write()
    print("wrote %s/semantic_distance.png, semantic_metric.png, semantic.vtp" % args.outdir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
