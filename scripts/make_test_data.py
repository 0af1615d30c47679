#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Regenerates the derived test meshes in Data/ (see Data/README.md).

Usage: /usr/bin/python3 scripts/make_test_data.py   (needs Debian's python3-vtk9)
"""
import os

from vtkmodules.vtkFiltersCore import vtkStripper
from vtkmodules.vtkIOGeometry import vtkOBJReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data")


def outward_tetrahedron(ids, points):
    """The four faces of a tetrahedron, each ordered so that its normal points outward."""
    faces = []
    centroid = [sum(points[i][k] for i in ids) / 4.0 for k in range(3)]
    for skip in range(4):
        a, b, c = [ids[k] for k in range(4) if k != skip]
        pa, pb, pc = points[a], points[b], points[c]
        u = [pb[k] - pa[k] for k in range(3)]
        w = [pc[k] - pa[k] for k in range(3)]
        n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        out = [pa[k] - centroid[k] for k in range(3)]
        faces.append((a, b, c) if sum(n[k] * out[k] for k in range(3)) > 0 else (a, c, b))
    return faces


def write_nonmanifold():
    """Two tetrahedra sharing an edge (a non-manifold edge with four faces) and a third one
    touching the first at a single vertex (a non-manifold vertex)."""
    points = [
        (0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.5, 0.8, 0.3), (0.5, 0.3, 0.9),   # tetrahedron A
        (0.5, -0.8, 0.3), (0.5, -0.3, -0.9),                                   # B shares edge 0-1
        (0.5, 0.6, 1.8), (1.2, 0.2, 1.7), (0.0, 0.1, 1.6),                     # C touches A at 3
    ]
    faces = (outward_tetrahedron([0, 1, 2, 3], points) + outward_tetrahedron([0, 1, 4, 5], points)
             + outward_tetrahedron([3, 6, 7, 8], points))
    with open(os.path.join(DATA, "nonmanifold_tetrahedra.off"), "w") as out:
        out.write("OFF\n# SelfSim test mesh: a non-manifold edge (0-1) and vertex (3)\n")
        out.write("%d %d 0\n" % (len(points), len(faces)))
        for p in points:
            out.write("%g %g %g\n" % p)
        for f in faces:
            out.write("3 %d %d %d\n" % f)


def write_strips():
    """hand_lowres.obj stored as triangle strips."""
    reader = vtkOBJReader()
    reader.SetFileName(os.path.join(DATA, "hand_lowres.obj"))
    stripper = vtkStripper()
    stripper.SetInputConnection(reader.GetOutputPort())
    stripper.JoinContiguousSegmentsOn()
    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(stripper.GetOutputPort())
    writer.SetFileName(os.path.join(DATA, "hand_lowres_strips.vtp"))
    writer.SetDataModeToAscii()
    writer.Write()


def write_creature():
    """The studio's quick-start mesh: the similarity scenario's creature (a body, four thin
    fingers and four thicker toes, marching cubes) with its point array Part (0 body, 1-4
    fingers, 5-8 toes). Needs numpy (Debian python3-numpy)."""
    import sys
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    sys.path.insert(0, os.path.join(DATA, "..", "Documentation", "examples"))
    from similarity_scenario import creature
    mesh, part = creature()
    array = numpy_to_vtk(part.astype(np.int32), deep=True)
    array.SetName("Part")
    mesh.GetPointData().AddArray(array)
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(mesh)
    writer.SetFileName(os.path.join(DATA, "creature.vtp"))
    writer.SetDataModeToBinary()
    writer.SetCompressorTypeToZLib()
    writer.Write()


def write_creature_labels():
    """Part labels of Data/creature.vtp in the PSB's text format (a name line, then the 1-based
    ids of its faces), for the studio's semantic mode test: a face is "finger" or "toe" when
    all its corners have a finger's or a toe's Part, else "body"."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(DATA, "creature.vtp"))
    reader.Update()
    mesh = reader.GetOutput()
    part = mesh.GetPointData().GetArray("Part")
    faces = {"body": [], "finger": [], "toe": []}
    for c in range(mesh.GetNumberOfCells()):
        cell = mesh.GetCell(c)
        parts = [part.GetValue(cell.GetPointId(k)) for k in range(cell.GetNumberOfPoints())]
        if all(1 <= p <= 4 for p in parts):
            faces["finger"].append(c + 1)
        elif all(5 <= p <= 8 for p in parts):
            faces["toe"].append(c + 1)
        else:
            faces["body"].append(c + 1)
    path = os.path.join(DATA, "..", "Testing", "Data", "creature_labels.txt")
    with open(path, "w") as out:
        for name, ids in faces.items():
            out.write(name + "\n" + " ".join(str(i) for i in ids) + "\n")


if __name__ == "__main__":
    write_nonmanifold()
    write_strips()
    write_creature()
    write_creature_labels()
