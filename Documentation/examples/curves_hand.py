# SPDX-License-Identifier: GPL-3.0-or-later
"""Rings on fingers (Graus et al. 2021, Figure 2; Documentation/Algorithms.md §7.8): a ring drawn
around one finger, its k most similar placements elsewhere, and a ring geometry copied onto each.

    python3 curves_hand.py ../shared/data/psb/off/181.off \
        --labels ../shared/data/psb/labels_kalogerakis2010/Hand/181_labels.txt -o hand_rings.png

The source ring is the finger (a labelled part, `finger1` by default) cut across its principal
axis through its centroid. The pipeline: vtkSmoothShapeDiameterSignature → vtkCurvePropagation
(ring as port 1) → vtkCurveGeometryTransfer (a torus modelled around the source ring). Needs a
display for the picture (run under xvfb-run on a headless machine).
"""
import argparse
import math
import sys

import selfsim
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkCommonCore import vtkIdList, vtkMath, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPlane, vtkPolyData
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkCutter, vtkPolyDataNormals, vtkStripper, vtkTubeFilter
from vtkmodules.vtkFiltersExtraction import vtkExtractCells
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL backend)


def read_labels(path):
    """Kalogerakis label files: a name line, then a line of 1-based face ids, repeated."""
    labels = {}
    with open(path) as stream:
        lines = [line.strip() for line in stream if line.strip()]
    for name, ids in zip(lines[0::2], lines[1::2]):
        labels[name] = [int(f) - 1 for f in ids.split()]
    return labels


def principal_axis(points):
    """Centroid and the direction of largest spread of a list of 3-D points."""
    n = len(points)
    centre = [sum(p[k] for p in points) / n for k in range(3)]
    covariance = [[sum((p[i] - centre[i]) * (p[j] - centre[j]) for p in points) for j in range(3)]
                  for i in range(3)]
    axis = [1.0, 1.0, 1.0]
    for _ in range(200):  # power iteration: the dominant eigenvector of the covariance
        axis = [sum(covariance[i][j] * axis[j] for j in range(3)) for i in range(3)]
        length = math.sqrt(sum(a * a for a in axis))
        axis = [a / length for a in axis]
    return centre, axis


def finger_ring(mesh, cells, samples=30):
    """The closed polyline where the plane across the part's axis through its centroid cuts it."""
    ids = vtkIdList()
    for c in cells:
        ids.InsertNextId(c)
    extract = vtkExtractCells()
    extract.SetInputData(mesh)
    extract.SetCellList(ids)
    surface = vtkGeometryFilter()
    surface.SetInputConnection(extract.GetOutputPort())
    surface.Update()
    part = surface.GetOutput()
    centre, axis = principal_axis([part.GetPoint(i) for i in range(part.GetNumberOfPoints())])
    plane = vtkPlane()
    plane.SetOrigin(centre)
    plane.SetNormal(axis)
    cut = vtkCutter()
    cut.SetInputData(part)
    cut.SetCutFunction(plane)
    strip = vtkStripper()
    strip.SetInputConnection(cut.GetOutputPort())
    strip.JoinContiguousSegmentsOn()
    strip.Update()
    loops = strip.GetOutput()
    longest = max(range(loops.GetNumberOfCells()), key=lambda c: loops.GetCell(c).GetNumberOfPoints())
    cell = loops.GetCell(longest)
    loop = [loops.GetPoint(cell.GetPointId(i)) for i in range(cell.GetNumberOfPoints())]
    if loop[0] == loop[-1]:
        loop.pop()
    step = max(1, len(loop) // samples)
    ring = vtkPolyData()
    points = vtkPoints()
    points.SetDataTypeToDouble()
    line = vtkIdList()
    for p in loop[::step]:
        line.InsertNextId(points.InsertNextPoint(p))
    line.InsertNextId(0)  # closed
    lines = vtkCellArray()
    lines.InsertNextCell(line)
    ring.SetPoints(points)
    ring.SetLines(lines)
    return ring, centre, axis


def torus_around(centre, axis, radius, thickness):
    """A torus of the given major radius around the axis through centre (the template)."""
    torus = vtkParametricTorus()
    torus.SetRingRadius(radius)
    torus.SetCrossSectionRadius(thickness)
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(torus)
    source.SetUResolution(48)
    source.SetVResolution(12)
    # The torus's axis is z: turn z onto the axis, then move it to centre.
    z = (0.0, 0.0, 1.0)
    turn = [0.0, 0.0, 0.0]
    vtkMath.Cross(z, axis, turn)
    angle = math.degrees(math.atan2(vtkMath.Norm(turn), vtkMath.Dot(z, axis)))
    transform = vtkTransform()
    transform.Translate(centre)
    if vtkMath.Norm(turn) > 1e-12:
        transform.RotateWXYZ(angle, turn)
    move = vtkTransformPolyDataFilter()
    move.SetInputConnection(source.GetOutputPort())
    move.SetTransform(transform)
    move.Update()
    return move.GetOutput()


def actor_of(data, colour, tube=0.0, smooth=False):
    mapper = vtkPolyDataMapper()
    if tube > 0.0:
        tubes = vtkTubeFilter()
        tubes.SetInputData(data)
        tubes.SetRadius(tube)
        tubes.SetNumberOfSides(10)
        mapper.SetInputConnection(tubes.GetOutputPort())
    elif smooth:
        normals = vtkPolyDataNormals()
        normals.SetInputData(data)
        normals.SplittingOff()
        mapper.SetInputConnection(normals.GetOutputPort())
    else:
        mapper.SetInputData(data)
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(colour)
    return actor


def run(mesh_file, labels_file, part="finger1", k=4, png_file=None, size=(900, 700),
        first_point_frame=False):
    """Returns (suggestions, transferred rings, {suggestion: part}) and writes the picture."""
    reader = selfsim.vtkMeshReader()
    reader.SetFileName(mesh_file)
    reader.Update()
    mesh = reader.GetOutput()
    labels = read_labels(labels_file)
    ring, centre, axis = finger_ring(mesh, labels[part])

    ssds = selfsim.vtkSmoothShapeDiameterSignature()
    ssds.SetInputData(mesh)
    propagation = selfsim.vtkCurvePropagation()
    propagation.SetInputConnection(ssds.GetOutputPort())
    propagation.SetCurveData(ring)
    propagation.SetNumberOfSuggestions(k)
    propagation.Update()
    suggestions = propagation.GetOutput()

    source = propagation.GetOutput(1)
    radius = sum(math.dist(source.GetPoint(i), centre) for i in range(source.GetNumberOfPoints()))
    radius /= source.GetNumberOfPoints()
    template = torus_around(centre, axis, 1.15 * radius, 0.25 * radius)
    transfer = selfsim.vtkCurveGeometryTransfer()
    transfer.SetTemplateData(template)
    if first_point_frame:
        transfer.SetAlignmentToFirstPointFrame()
    transfer.SetSourceCurveConnection(propagation.GetOutputPort(1))
    transfer.SetTargetCurvesConnection(propagation.GetOutputPort(0))
    transfer.Update()

    part_of_face = {}
    for name, faces in labels.items():
        for f in faces:
            part_of_face[f] = name
    faces = suggestions.GetPointData().GetArray("FaceId")
    landed = {}
    ids = vtkIdList()
    for c in range(suggestions.GetNumberOfLines()):
        suggestions.GetCellPoints(c, ids)
        counts = {}
        for i in range(ids.GetNumberOfIds() - 1):
            name = part_of_face[int(faces.GetValue(ids.GetId(i)))]
            counts[name] = counts.get(name, 0) + 1
        landed[c] = max(counts, key=counts.get)

    if png_file:
        renderer = vtkRenderer()
        renderer.SetBackground(1.0, 1.0, 1.0)
        renderer.AddActor(actor_of(mesh, (0.85, 0.82, 0.78), smooth=True))
        renderer.AddActor(actor_of(source, (0.85, 0.1, 0.1), tube=0.15 * radius))
        renderer.AddActor(actor_of(suggestions, (0.1, 0.3, 0.85), tube=0.15 * radius))
        renderer.AddActor(actor_of(template, (0.85, 0.1, 0.1), smooth=True))
        renderer.AddActor(actor_of(transfer.GetOutput(), (0.9, 0.7, 0.1), smooth=True))
        renderer.ResetCamera()
        renderer.GetActiveCamera().Zoom(1.8)
        window = vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.AddRenderer(renderer)
        window.SetSize(*size)
        window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.Update()
        writer = vtkPNGWriter()
        writer.SetFileName(png_file)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
    return suggestions, transfer.GetOutput(), landed


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mesh")
    parser.add_argument("--labels", required=True, help="Kalogerakis per-face label file")
    parser.add_argument("--part", default="finger1")
    parser.add_argument("-k", type=int, default=4)
    parser.add_argument("-o", "--output", default="hand_rings.png")
    parser.add_argument("--first-point-frame", action="store_true",
                        help="align the copies by the frame at each curve's first point")
    args = parser.parse_args(argv)
    suggestions, _, landed = run(args.mesh, args.labels, args.part, args.k, args.output,
                                 first_point_frame=args.first_point_frame)
    energies = suggestions.GetCellData().GetArray("Energy")
    for c, name in landed.items():
        print("suggestion %d: %s (energy %.3g)" % (c, name, energies.GetValue(c)))
    print("wrote", args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
