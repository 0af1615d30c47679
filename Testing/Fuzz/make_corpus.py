#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the seed corpus of the fuzz targets (Testing/Fuzz/corpus/<Target>/) with SelfSim's own
writers, so that the seeds are valid files of each format to mutate. Run once from the release
build (the files are committed):

  PYTHONPATH=build/release/lib/python3/dist-packages /usr/bin/python3 Testing/Fuzz/make_corpus.py
"""
import os
import shutil
import struct
import tempfile

import selfsim
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkIntArray, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersSources import vtkPlatonicSolidSource
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
scratch = tempfile.mkdtemp()


def put(target, name, data):
    folder = os.path.join(here, "corpus", target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def read(path):
    with open(path, "rb") as f:
        return f.read()


# An icosphere of 42 points and 80 faces, as the targets' SmallMesh.
solid = vtkPlatonicSolidSource()
solid.SetSolidTypeToIcosahedron()
subdivide = vtkLoopSubdivisionFilter()
subdivide.SetInputConnection(solid.GetOutputPort())
subdivide.SetNumberOfSubdivisions(1)
subdivide.Update()
mesh = vtkPolyData()
mesh.DeepCopy(subdivide.GetOutput())
mesh.GetPointData().Initialize()
# The targets read this very mesh (SmallMesh in selfsimFuzz.cxx): written, then read back, so
# that the seeds below are made for exactly the points the targets see.
sphere_writer = selfsim.vtkOFFWriter()
sphere_writer.SetInputData(mesh)
sphere_writer.SetFileName(os.path.join(here, "sphere.off"))
sphere_writer.Write()
sphere_reader = selfsim.vtkOFFReader()
sphere_reader.SetFileName(os.path.join(here, "sphere.off"))
sphere_reader.Update()
mesh = vtkPolyData()
mesh.DeepCopy(sphere_reader.GetOutput())

# OFF: a bundled small file, a tetrahedron, and the sphere.
put("FuzzOFF", "nonmanifold_tetrahedra.off", read(os.path.join(root, "Data", "nonmanifold_tetrahedra.off")))
put("FuzzOFF", "tetrahedron.off", b"OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
put("FuzzOFF", "quad_comments.off", b"# a comment\nOFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")
put("FuzzOFF", "sphere.off", read(os.path.join(here, "sphere.off")))

# The mesh gate: byte layouts FuzzMeshGate.cxx reads (point count, raw flag, points, cells).
tetra = bytes([4, 0]) + bytes([4, 4, 4, 5, 4, 4, 4, 5, 4, 4, 4, 5]) + \
    bytes([0x08, 8, 9, 10, 0x08, 8, 9, 11, 0x08, 8, 11, 10, 0x08, 9, 10, 11])
put("FuzzMeshGate", "tetrahedron.bin", tetra)
put("FuzzMeshGate", "strip_and_line.bin", bytes([5, 0]) + bytes(range(15)) +
    bytes([0x0d, 8, 9, 10, 11, 0x04, 8, 12, 9]))
put("FuzzMeshGate", "nan_points.bin", bytes([3, 1]) + struct.pack("<9d", float("nan"), 0, 0, 1, float("inf"), 0, 0, 1, 0) +
    bytes([0x08, 8, 9, 10]))

# Curves: a curve on the sphere through three faces, as JSON and as OBJ.
curve = vtkPolyData()
from vtkmodules.vtkCommonCore import vtkPoints
points = vtkPoints()
face_ids = vtkIntArray()
face_ids.SetName("FaceId")
barycentric = vtkDoubleArray()
barycentric.SetName("Barycentric")
barycentric.SetNumberOfComponents(3)
ids = vtkIdList()
for f in (0, 1, 2):
    mesh.GetCellPoints(f, ids)
    centre = [sum(mesh.GetPoint(ids.GetId(k))[c] for k in range(3)) / 3 for c in range(3)]
    points.InsertNextPoint(centre)
    face_ids.InsertNextValue(f)
    barycentric.InsertNextTuple3(1 / 3, 1 / 3, 1 / 3)
line = vtkCellArray()
line.InsertNextCell(3)
for k in range(3):
    line.InsertCellPoint(k)
curve.SetPoints(points)
curve.SetLines(line)
curve.GetPointData().AddArray(face_ids)
curve.GetPointData().AddArray(barycentric)
for extension, selector in (("json", b"\x00"), ("obj", b"\x01")):
    writer = selfsim.vtkSurfaceCurveWriter()
    writer.SetInputData(curve)
    path = os.path.join(scratch, "curve." + extension)
    writer.SetFileName(path)
    writer.Write()
    if os.path.exists(path):
        put("FuzzCurve", "curve." + extension, selector + read(path))

# Labels for the 80 faces in the PSB text format (a label name, then its face ids from 1).
text = "cap\n" + " ".join(str(f + 1) for f in range(40)) + "\nband\n" + \
    " ".join(str(f + 1) for f in range(40, 80)) + "\n"
put("FuzzLabels", "labels.txt", text.encode())

# GIfTI: the sphere in ASCII, base64 and gzip-base64 encodings, and gzipped.
for encoding, name in ((0, "ascii"), (1, "base64"), (2, "gzipbase64")):
    writer = selfsim.vtkGIfTIWriter()
    writer.SetInputData(mesh)
    path = os.path.join(scratch, name + ".gii")
    writer.SetFileName(path)
    try:
        writer.SetEncoding(encoding)
    except AttributeError:
        pass
    writer.Write()
    if os.path.exists(path):
        put("FuzzGIfTI", name + ".gii", b"\x00" + read(path))
writer = selfsim.vtkGIfTIWriter()
writer.SetInputData(mesh)
writer.SetFileName(os.path.join(scratch, "sphere.gii.gz"))
writer.Write()
if os.path.exists(os.path.join(scratch, "sphere.gii.gz")):
    put("FuzzGIfTI", "sphere.gii.gz", b"\x01" + read(os.path.join(scratch, "sphere.gii.gz")))

# FreeSurfer: a surface, a morphometry file and an annotation for the 42 points.
withData = vtkPolyData()
withData.DeepCopy(mesh)
thickness = vtkDoubleArray()
thickness.SetName("Thickness")
annotation = vtkIntArray()
annotation.SetName("Annotation")
for p in range(withData.GetNumberOfPoints()):
    thickness.InsertNextValue(2.0 + 0.01 * p)
    annotation.InsertNextValue(p % 3)
withData.GetPointData().AddArray(thickness)
withData.GetPointData().AddArray(annotation)
surface = selfsim.vtkFreeSurferSurfaceWriter()
surface.SetInputData(withData)
surface.SetFileName(os.path.join(scratch, "lh.white"))
surface.SetMorphometryArrayName("Thickness")
surface.SetMorphometryFileName(os.path.join(scratch, "lh.thickness"))
surface.Write()
put("FuzzFreeSurfer", "lh.white", b"\x00" + read(os.path.join(scratch, "lh.white")))
put("FuzzFreeSurfer", "lh.thickness", b"\x01" + read(os.path.join(scratch, "lh.thickness")))
annot = selfsim.vtkFreeSurferAnnotationWriter()
annot.SetInputData(withData)
annot.SetArrayName("Annotation")
annot.SetFileName(os.path.join(scratch, "lh.aparc.annot"))
annot.Write()
if os.path.exists(os.path.join(scratch, "lh.aparc.annot")):
    put("FuzzFreeSurfer", "lh.aparc.annot", b"\x02" + read(os.path.join(scratch, "lh.aparc.annot")))

# A similarity model: the sphere with an HKS of 8 scales, two faces similar, one dissimilar.
hks = selfsim.vtkHeatKernelSignature()
hks.SetInputData(mesh)
hks.SetNumberOfScales(8)
hks.Update()
labeled = vtkPolyData()
labeled.DeepCopy(hks.GetOutput())
labels = vtkIntArray()
labels.SetName("Label")
for c in range(labeled.GetNumberOfCells()):
    labels.InsertNextValue(1 if c in (0, 1) else 2 if c == 60 else 0)
labeled.GetCellData().AddArray(labels)
similarity = selfsim.vtkSimilarityMap()
similarity.SetInputData(labeled)
similarity.Update()
similarity.GetModel().Commit()
similarity.GetModel().Save(os.path.join(scratch, "model.json"))
if os.path.exists(os.path.join(scratch, "model.json")):
    put("FuzzModel", "model.json", read(os.path.join(scratch, "model.json")))

# A descriptor transform fitted to the FuzzTransform target's 6-component descriptor.
described = vtkPolyData()
described.DeepCopy(mesh)
descriptor = vtkDoubleArray()
descriptor.SetName("Descriptor")
descriptor.SetNumberOfComponents(6)
for p in range(described.GetNumberOfPoints()):
    descriptor.InsertNextTuple([(p * 7 + c * 3) % 11 - 5.0 for c in range(6)])
described.GetPointData().AddArray(descriptor)
fit = selfsim.vtkDescriptorReduction()
fit.SetInputData(described)
fit.SetDescriptorArrayName("Descriptor")
fit.SetTransformFileName(os.path.join(scratch, "transform.json"))
fit.Update()
if os.path.exists(os.path.join(scratch, "transform.json")):
    put("FuzzTransform", "transform.json", read(os.path.join(scratch, "transform.json")))

# A small classifier (two trees) trained on the sphere's caps and band.
names = vtkStringArray()
names.SetName("SemanticLabelNames")
names.InsertNextValue("cap")
names.InsertNextValue("band")
training = []
for level in (1, 2):
    sub = vtkLoopSubdivisionFilter()
    sub.SetInputConnection(solid.GetOutputPort())
    sub.SetNumberOfSubdivisions(level)
    sub.Update()
    sphere = vtkPolyData()
    sphere.DeepCopy(sub.GetOutput())
    semantic = vtkIntArray()
    semantic.SetName("SemanticLabel")
    for c in range(sphere.GetNumberOfCells()):
        sphere.GetCellPoints(c, ids)
        z = sum(sphere.GetPoint(ids.GetId(k))[2] for k in range(3)) / 3
        semantic.InsertNextValue(0 if abs(z) > 0.5 else 1)
    sphere.GetCellData().AddArray(semantic)
    sphere.GetFieldData().AddArray(names)
    training.append(sphere)
classifier = selfsim.vtkSemanticClassifier()
classifier.SetNumberOfTrees(2)
for k, sphere in enumerate(training):
    classifier.AddTrainingMesh(sphere, "sphere%d" % k)
if classifier.Train():
    classifier.Write(os.path.join(scratch, "classifier.json"))
    put("FuzzClassifier", "classifier.json", read(os.path.join(scratch, "classifier.json")))

shutil.rmtree(scratch)
for target in sorted(os.listdir(os.path.join(here, "corpus"))):
    files = os.listdir(os.path.join(here, "corpus", target))
    print(target, len(files), sum(os.path.getsize(os.path.join(here, "corpus", target, f)) for f in files))
