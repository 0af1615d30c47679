#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Semantic labeling as an inverse problem (Léon et al. 2016, §4): a classifier trained on the
labeled models of one PSB category labels the segments of a model it has not seen.

Usage (Debian's python3-vtk9; the picture needs a display, e.g. under xvfb-run):
    PYTHONPATH=build/release/lib/python3/dist-packages \\
    xvfb-run -a /usr/bin/python3 Documentation/examples/semantic_label.py OUTDIR \\
        [--category NAME] [--model ID] [--geometric] [--size PIXELS]

Defaults: the Airplane category of the shared collection (../shared/data/psb, Kalogerakis et
al.'s labels), model 62 held out. The held-out model's segments are its ground-truth parts (the
paper's protocol) with their labels hidden; the classifier is trained on the category's other
models. Writes OUTDIR/semantic_label.png (the labels found; faces labeled wrongly drawn dark)
and OUTDIR/semantic_label.vtp, and prints the accuracy and every segment's label and probability.
"""
import argparse
import glob
import os
import sys

import selfsim
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer, vtkTextActor

import picture

HERE = os.path.dirname(os.path.abspath(__file__))
PSB = os.path.join(HERE, "..", "..", "..", "shared", "data", "psb")


def labeled(mesh_file, labels_file):
    """A PSB model with its ground-truth labels (cell SemanticLabel, field SemanticLabelNames)."""
    reader = selfsim.vtkMeshReader()
    reader.SetFileName(mesh_file)
    labels = selfsim.vtkSemanticLabelReader()
    labels.SetInputConnection(reader.GetOutputPort())
    labels.SetFileName(labels_file)
    labels.Update()
    if labels.GetErrorCode() != 0:
        raise RuntimeError("cannot read %s with %s" % (mesh_file, labels_file))
    return labels.GetOutput()


def run(category, held_out, geometric=False):
    """Trains on the category's other models and labels the held-out one: (output, accuracy %,
    label names, truth names per cell)."""
    label_files = sorted(glob.glob(os.path.join(PSB, "labels_kalogerakis2010", category,
                                                "*_labels.txt")))
    classifier = selfsim.vtkSemanticClassifier()
    classifier.SetGeometricFeatures(geometric)
    target = None
    for labels_file in label_files:
        model = os.path.basename(labels_file).split("_")[0]
        mesh = labeled(os.path.join(PSB, "off", model + ".off"), labels_file)
        if model == held_out:
            target = mesh
        elif not classifier.AddTrainingMesh(mesh, model):
            raise RuntimeError("cannot train on model %s" % model)
    if target is None:
        raise RuntimeError("model %s is not in category %s" % (held_out, category))
    if not classifier.Train():
        raise RuntimeError("training failed")
    labeling = selfsim.vtkSemanticLabeling()
    labeling.SetInputData(target)
    labeling.SetClassifier(classifier)
    labeling.SetSegmentArrayName("SemanticLabel")  # the ground-truth parts, labels hidden
    labeling.Update()
    if labeling.GetErrorCode() != 0:
        raise RuntimeError("labeling failed")
    out = labeling.GetOutput()
    names = [classifier.GetLabelName(i) for i in range(classifier.GetNumberOfLabels())]
    truth_names = target.GetFieldData().GetAbstractArray("SemanticLabelNames")
    truth = target.GetCellData().GetArray("SemanticLabel")
    found = out.GetCellData().GetArray("SemanticLabel")
    truth_per_cell = [truth_names.GetValue(truth.GetValue(c)) for c in range(out.GetNumberOfCells())]
    right = sum(names[found.GetValue(c)] == truth_per_cell[c] for c in range(out.GetNumberOfCells()))
    return out, 100.0 * right / out.GetNumberOfCells(), names, truth_per_cell


def render(out, names, truth_per_cell, png_file, size):
    """Faces coloured by the label found, dark where it is not the ground truth's."""
    palette = [(228, 26, 28), (55, 126, 184), (77, 175, 74), (152, 78, 163), (255, 127, 0),
               (255, 255, 51), (166, 86, 40), (247, 129, 191), (153, 153, 153), (102, 194, 165),
               (141, 160, 203), (231, 138, 195)]
    found = out.GetCellData().GetArray("SemanticLabel")
    colours = vtkUnsignedCharArray()
    colours.SetName("Colours")
    colours.SetNumberOfComponents(3)
    for c in range(out.GetNumberOfCells()):
        label = found.GetValue(c)
        rgb = palette[label % len(palette)]
        if names[label] != truth_per_cell[c]:
            rgb = tuple(v // 4 for v in rgb)
        colours.InsertNextTuple3(*rgb)
    out.GetCellData().AddArray(colours)
    mapper = picture.smooth_mapper(out, "Colours", direct=True)
    mapper.SetScalarModeToUseCellFieldData()  # the colours are per face
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    # A legend: each label in its colour, and the dark shade of a wrong label.
    for row, name in enumerate(names + ["(dark: wrong)"]):
        text = vtkTextActor()
        text.SetInput(name)
        text.GetTextProperty().SetFontSize(max(12, size // 30))
        rgb = palette[row % len(palette)] if row < len(names) else (40, 40, 40)
        text.GetTextProperty().SetColor(*[v / 255.0 for v in rgb])
        text.SetDisplayPosition(10, size - (row + 1) * (max(12, size // 30) + 6))
        renderer.AddViewProp(text)
    bounds = out.GetBounds()
    extent = [bounds[2 * d + 1] - bounds[2 * d] for d in range(3)]
    up = max(range(3), key=lambda d: extent[d])
    view = min(range(3), key=lambda d: extent[d])
    picture.write_png(renderer, png_file, size, view_axis=view, up_axis=up, zoom=1.05)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("outdir")
    parser.add_argument("--category", default="Airplane")
    parser.add_argument("--model", default="62")
    parser.add_argument("--geometric", action="store_true")
    parser.add_argument("--size", type=int, default=600)
    args = parser.parse_args()
    if not os.path.isdir(os.path.join(PSB, "labels_kalogerakis2010", args.category)):
        print("skipped: the PSB category %s is not in ../shared/data" % args.category)
        return 0
    os.makedirs(args.outdir, exist_ok=True)
    out, accuracy, names, truth_per_cell = run(args.category, args.model, args.geometric)
    probabilities = out.GetFieldData().GetArray("SemanticSegmentProbabilities")
    segment_of = out.GetCellData().GetArray("SemanticSegment")
    found = out.GetCellData().GetArray("SemanticLabel")
    seen = {}
    for c in range(out.GetNumberOfCells()):
        seen.setdefault(segment_of.GetValue(c), (found.GetValue(c), truth_per_cell[c]))
    for segment in sorted(seen):
        label, truth = seen[segment]
        print("segment %2d: %-10s p = %.2f (ground truth %s)" % (
            segment, names[label], probabilities.GetComponent(segment, label), truth))
    print("%.1f%% of the faces labeled as the ground truth" % accuracy)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(args.outdir, "semantic_label.vtp"))
    writer.SetInputData(out)
    writer.Write()
    render(out, names, truth_per_cell, os.path.join(args.outdir, "semantic_label.png"), args.size)
    return 0


if __name__ == "__main__":
    sys.exit(main())
