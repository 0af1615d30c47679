#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Similarity-based modelling with geodesic fans: pick one vertex, then paint and push every
place that looks like it, and write before/after pictures.

Usage (Debian's python3-vtk9; rendering needs a display, e.g. under xvfb-run):
    PYTHONPATH=build/release/lib/python3/dist-packages \\
    xvfb-run -a /usr/bin/python3 Documentation/examples/fans_paint.py OUTDIR \\
        [--mesh MESH] [--at VERTEX] [--extent FRACTION] [--height H] [--size PIXELS]

Defaults: the closed hand of the shared collection (../shared/data/odedstein-meshes/
hand_closed.obj, cut from SMPL, CC BY 4.0) and the vertex farthest from its centroid, the
middle fingertip; the similar places are the other fingertips. Writes
OUTDIR/fans_before.png (the similarity to the picked vertex), fans_painted.png,
fans_deformed.png (every similar place pushed along its normal) and fans_edited.vtp, and prints
how many vertices are similar.
"""
import argparse
import os
import sys

import selfsim
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer

import picture

HERE = os.path.dirname(os.path.abspath(__file__))
HAND = os.path.join(HERE, "..", "..", "..", "shared", "data", "odedstein-meshes",
                    "hand_closed.obj")


def render(polydata, png_file, size, scalars=None, direct=False):
    """Renders polydata from the side (looking along −z), coloured by a point array."""
    mapper = picture.smooth_mapper(polydata, scalars, direct)
    if scalars and not direct:
        table = vtkLookupTable()  # white (dissimilar) to red (as similar as the pick)
        table.SetHueRange(0.0, 0.0)
        table.SetSaturationRange(0.0, 1.0)
        table.SetValueRange(0.95, 0.85)
        table.Build()
        mapper.SetLookupTable(table)
        mapper.SetScalarRange(0.0, 1.0)
        mapper.UseLookupTableScalarRangeOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    picture.write_png(renderer, png_file, size, view_axis=2, up_axis=1, zoom=1.3)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("outdir")
    parser.add_argument("--mesh", default=HAND)
    parser.add_argument("--at", type=int, default=-1,
                        help="the picked vertex (default: the farthest from the centroid)")
    parser.add_argument("--extent", type=float, default=0.06)
    parser.add_argument("--fraction", type=float, default=0.05,
                        help="the fraction of the vertices called similar (sets alpha)")
    parser.add_argument("--smoothing", type=int, default=2)
    parser.add_argument("--height", type=float, default=0.06,
                        help="the push along the normal, as a fraction of the mesh's height")
    parser.add_argument("--size", type=int, default=600)
    args = parser.parse_args()
    if not os.path.exists(args.mesh):
        print("skipped: no mesh %s (the shared collection is absent)" % args.mesh)
        return 0
    os.makedirs(args.outdir, exist_ok=True)

    reader = selfsim.vtkMeshReader()
    reader.SetFileName(args.mesh)
    reader.Update()
    mesh = reader.GetOutput()
    bounds = mesh.GetBounds()
    at = args.at
    if at < 0:  # the farthest vertex from the centroid: on the hand, the middle fingertip
        n = mesh.GetNumberOfPoints()
        centre = [sum(mesh.GetPoint(v)[d] for v in range(n)) / n for d in range(3)]
        at = max(range(n), key=lambda v: sum((mesh.GetPoint(v)[d] - centre[d]) ** 2
                                             for d in range(3)))

    fans = selfsim.vtkGeodesicFans()
    fans.SetInputConnection(reader.GetOutputPort())
    fans.SetExtent(args.extent)
    similarity = selfsim.vtkFanSimilarityMap()
    similarity.SetInputConnection(fans.GetOutputPort())
    similarity.SetSourceVertex(at)
    similarity.SetSimilarFraction(args.fraction)
    similarity.SetSmoothingIterations(args.smoothing)
    similarity.Update()
    if similarity.GetErrorCode() != 0:
        return 1
    result = similarity.GetOutput()
    values = result.GetPointData().GetArray("FanSimilarity")
    similar = sum(1 for v in range(values.GetNumberOfTuples()) if values.GetValue(v) > 0.0)
    print("picked vertex %d; %d of %d vertices similar (alpha %.4g)" % (
        at, similar, result.GetNumberOfPoints(),
        result.GetFieldData().GetArray("FanAlpha").GetValue(0)))
    render(result, os.path.join(args.outdir, "fans_before.png"), args.size, "FanSimilarity")

    paint = selfsim.vtkSimilarityPaint()
    paint.SetInputConnection(similarity.GetOutputPort())
    paint.SetPaintColour(0.9, 0.25, 0.1)
    deform = selfsim.vtkSimilarityDeform()
    deform.SetInputConnection(paint.GetOutputPort())
    normal = result.GetPointData().GetArray("FanNormal").GetTuple3(at)
    push = args.height * (bounds[3] - bounds[2])
    deform.SetDisplacement(push * normal[0], push * normal[1], push * normal[2])
    deform.Update()
    if paint.GetErrorCode() != 0 or deform.GetErrorCode() != 0:
        return 1
    render(paint.GetOutput(), os.path.join(args.outdir, "fans_painted.png"), args.size, "Colour",
           direct=True)
    render(deform.GetOutput(), os.path.join(args.outdir, "fans_deformed.png"), args.size,
           "Colour", direct=True)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(args.outdir, "fans_edited.vtp"))
    writer.SetInputConnection(deform.GetOutputPort())
    writer.Write()
    print("wrote %s/fans_before.png, fans_painted.png, fans_deformed.png, fans_edited.vtp"
          % args.outdir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
