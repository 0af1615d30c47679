#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Scenarios A and B (Algorithms.md §5.1) on a generated creature, with before/after pictures.

A body with a "hand" of four thin fingers and a "foot" of four thicker, shorter toes is
generated (marching cubes of the union of an ellipsoid and capsules). Its SSDS is computed,
then, through vtkSimilaritySession: (1) one finger is labeled similar; (2) one toe is labeled
dissimilar as well; (3) the relation set is committed and another finger is labeled alone
(scenario B). Steps 1 and 2 are rendered (similar vertices orange, labeled faces darker) and the
intersection over union of the similar vertices with the fingers is printed.

Usage (Debian's python3-vtk9; rendering needs a display, e.g. under xvfb-run):
    PYTHONPATH=build/release/lib/python3/dist-packages \\
    xvfb-run -a /usr/bin/python3 Documentation/examples/similarity_scenario.py OUT_PREFIX \\
        [--signature ssds|hks]
writes OUT_PREFIX_before.png (one finger) and OUT_PREFIX_after.png (and a toe dissimilar).
"""
import argparse
import math
import sys

import numpy as np
import selfsim
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList, vtkLookupTable
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D, vtkPolyDataNormals
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL backend)


def capsule_distance(p, a, b, radius):
    d = b - a
    t = np.clip(((p - a) @ d) / (d @ d), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[:, None] * d), axis=1) - radius


def creature():
    """The mesh and each point's part: 0 body, 1-4 fingers, 5-8 toes."""
    parts = []
    for side, start, end, lift_start, lift_end, radius in ((1, 0.75, 1.6, 0.2, 0.3, 0.065),
                                                           (-1, 0.75, 1.25, 0.22, 0.32, 0.095)):
        for i in range(4):
            angle = 0.5 * math.pi * i + 0.25 * math.pi
            radial = np.array([0.0, math.cos(angle), math.sin(angle)])
            parts.append((np.array([side * start, 0, 0]) + lift_start * radial,
                          np.array([side * end, 0, 0]) + lift_end * radial, radius))

    def distances(p):
        body = (np.linalg.norm(p / np.array([1.0, 0.55, 0.55]), axis=1) - 1.0) * 0.55
        return np.stack([body] + [capsule_distance(p, a, b, r) for a, b, r in parts], axis=1)

    h, origin, dims = 0.025, np.array([-1.45, -0.7, -0.7]), (134, 57, 57)
    k, j, i = np.meshgrid(*(np.arange(n) for n in dims[::-1]), indexing="ij")
    grid = origin + h * np.stack([i.ravel(), j.ravel(), k.ravel()], axis=1)
    image = vtkImageData()
    image.SetDimensions(*dims)
    image.SetOrigin(*origin)
    image.SetSpacing(h, h, h)
    image.GetPointData().SetScalars(numpy_to_vtk(distances(grid).min(axis=1), deep=True))
    contour = vtkFlyingEdges3D()
    contour.SetInputData(image)
    contour.SetValue(0, 0.0)
    contour.ComputeNormalsOff()
    contour.ComputeScalarsOff()
    contour.Update()
    mesh = vtkPolyData()
    mesh.SetPoints(contour.GetOutput().GetPoints())
    mesh.SetPolys(contour.GetOutput().GetPolys())
    points = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    return mesh, distances(points).argmin(axis=1)


def cells_of(mesh, part, which):
    faces = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    ids = vtkIdList()
    for cell in np.nonzero((part[faces] == which).all(axis=1))[0]:
        ids.InsertNextId(int(cell))
    return ids


def render(poly, path, labeled):
    normals = vtkPolyDataNormals()
    normals.SetInputData(poly)
    normals.SplittingOff()
    normals.Update()
    shaded = normals.GetOutput()
    similar = vtk_to_numpy(poly.GetPointData().GetArray("Similar")).astype(np.float64)
    shaded.GetPointData().SetScalars(numpy_to_vtk(similar + 0.5 * labeled, deep=True))
    table = vtkLookupTable()
    table.SetNumberOfTableValues(4)
    # not similar, labeled dissimilar, similar, labeled similar
    for index, rgb in enumerate(((0.75, 0.78, 0.82), (0.35, 0.4, 0.5), (0.95, 0.55, 0.15),
                                 (0.7, 0.3, 0.05))):
        table.SetTableValue(index, *rgb, 1.0)
    table.SetRange(0.0, 1.5)
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(shaded)
    mapper.SetLookupTable(table)
    mapper.SetScalarRange(0.0, 1.5)
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(1, 1, 1)
    renderer.GetActiveCamera().SetPosition(0.4, -3.0, 2.2)
    renderer.GetActiveCamera().SetViewUp(0, 0, 1)
    renderer.ResetCamera()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(640, 360)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


def iou(poly, part, truth):
    similar = vtk_to_numpy(poly.GetPointData().GetArray("Similar")) > 0
    inside = np.isin(part, truth)
    return (similar & inside).sum() / max(1, (similar | inside).sum())


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("prefix")
    parser.add_argument("--signature", choices=("ssds", "hks"), default="ssds")
    args = parser.parse_args(argv)
    mesh, part = creature()
    if args.signature == "ssds":
        signature = selfsim.vtkSmoothShapeDiameterSignature()
        signature.GetShapeDiameterFunction().SetNumberOfRays(64)
        signature.SetNumberOfScales(30)
    else:
        signature = selfsim.vtkHeatKernelSignature()
    signature.SetInputData(mesh)
    signature.Update()
    if signature.GetErrorCode() != 0:
        return 1
    # The workflow object the studio and the command line use: labels with undo, queries,
    # commits (Documentation/Architecture.md, "The workflow in the library").
    signed = vtkPolyData()
    signed.DeepCopy(signature.GetOutput())
    session = selfsim.vtkSimilaritySession()
    session.SetMesh(signed)
    labeled = np.zeros(mesh.GetNumberOfPoints())
    fingers = [1, 2, 3, 4]
    session.Label(cells_of(mesh, part, 1), 1)
    labeled[part == 1] = 1
    if session.Query() != 1:
        return 1
    before = vtkPolyData()
    before.DeepCopy(session.GetSimilarityMap())
    render(before, args.prefix + "_before.png", labeled)
    print("one finger similar: IoU with the fingers %.3f, with fingers and toes %.3f"
          % (iou(before, part, fingers), iou(before, part, fingers + [5, 6, 7, 8])))
    session.Label(cells_of(mesh, part, 5), 2)
    labeled[part == 5] = 1
    if session.Query() != 1:
        return 1
    after = vtkPolyData()
    after.DeepCopy(session.GetSimilarityMap())
    render(after, args.prefix + "_after.png", labeled)
    print("and one toe dissimilar: IoU with the fingers %.3f" % iou(after, part, fingers))
    # Scenario B: commit this relation set, then another finger alone.
    session.Commit()
    session.Label(cells_of(mesh, part, 3), 1)
    if session.Query() != 1:
        return 1
    print("scenario B, another finger after the commit: IoU with the fingers %.3f"
          % iou(session.GetSimilarityMap(), part, fingers))
    return 0 if iou(after, part, fingers) >= 0.75 else 3

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
