# SPDX-License-Identifier: GPL-3.0-or-later
"""The selfsim Python package: import, run filters in a VTK pipeline, read the results."""
import os
import sys
import tempfile
import unittest

import selfsim
from vtkmodules.vtkCommonCore import vtkIdList, vtkObject

DATA = os.environ.get("SELFSIM_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))


def field(poly, name):
    return poly.GetFieldData().GetArray(name).GetValue(0)



def joint_hks():
    """The HKS filter on the bundled joint (not yet updated)."""
    reader = selfsim.vtkMeshReader()
    reader.SetFileName(os.path.join(DATA, "joint.off"))
    hks = selfsim.vtkHeatKernelSignature()
    hks.SetInputConnection(reader.GetOutputPort())
    return hks


def first_cells(count):
    """A vtkIdList of the cell ids 0 .. count-1."""
    cells = vtkIdList()
    for c in range(count):
        cells.InsertNextId(c)
    return cells

class SelfSimPythonTest(unittest.TestCase):
    def test_classes_are_exported(self):
        for name in ("vtkMeshValidator", "vtkMeshReader", "vtkMeshWriter", "vtkOFFReader",
                     "vtkOFFWriter", "vtkHeatGeodesicDistance", "vtkShapeDiameterFunction",
                     "vtkSmoothShapeDiameterSignature", "vtkLaplaceBeltramiEigenpairs",
                     "vtkHeatKernelSignature", "vtkWaveKernelSignature", "vtkSimilarityMap",
                     "vtkMinCutSegmentation", "vtkRingDescriptors",
                     "vtkDescriptorReduction", "vtkDescriptorStability",
                     "vtkDescriptorSensitivity", "vtkCurvePropagation",
                     "vtkCurveGeometryTransfer", "vtkCurveImprint", "vtkSurfaceCurveReader",
                     "vtkSurfaceCurveWriter", "vtkLabelBrushWidget", "vtkLabelBrushRepresentation",
                     "vtkSurfaceCurveWidget", "vtkSurfaceCurveRepresentation",
                     "vtkGeodesicFans", "vtkFanSimilarityMap", "vtkSimilarityPaint",
                     "vtkSimilarityDeform", "vtkSimilarityFilter", "vtkFanSpokes",
                     "vtkSemanticSignature", "vtkSemanticLabelReader",
                     "vtkSemanticDistanceMap", "vtkSemanticCorrespondence"):
            self.assertTrue(hasattr(selfsim, name), name)

    def test_validator_pipeline(self):
        reader = selfsim.vtkMeshReader()
        reader.SetFileName(os.path.join(DATA, "hand_lowres.obj"))
        validator = selfsim.vtkMeshValidator()
        validator.SetInputConnection(reader.GetOutputPort())
        validator.Update()
        output = validator.GetOutput()
        self.assertEqual(field(output, "NumberOfVertices"), 810)
        self.assertEqual(field(output, "NumberOfBoundaryLoops"), 1)
        self.assertEqual(field(output, "Genus"), 0)
        self.assertIn("boundary loops", validator.GetReportText())
        report = output.GetFieldData().GetAbstractArray("ValidationReport").GetValue(0)
        self.assertIn("genus", report)

    def test_parameters(self):
        validator = selfsim.vtkMeshValidator()
        self.assertEqual(validator.GetDuplicateTolerance(), 1e-6)
        validator.SetDuplicateTolerance(2.0)
        self.assertEqual(validator.GetDuplicateTolerance(), 1.0)
        validator.SetRepair(True)
        self.assertTrue(validator.GetMergeDuplicatePoints())

    def test_geodesic_distance(self):
        reader = selfsim.vtkMeshReader()
        reader.SetFileName(os.path.join(DATA, "joint.off"))
        geodesic = selfsim.vtkHeatGeodesicDistance()
        geodesic.SetInputConnection(reader.GetOutputPort())
        ids = vtkIdList()
        ids.InsertNextId(0)
        geodesic.SetSourcePointIds(ids)
        geodesic.Update()
        distance = geodesic.GetOutput().GetPointData().GetArray("GeodesicDistance")
        self.assertEqual(distance.GetNumberOfTuples(), 221)
        self.assertAlmostEqual(distance.GetValue(0), 0.0, places=9)
        self.assertGreater(distance.GetRange()[1], 0.5)

    def test_signatures(self):
        reader = selfsim.vtkMeshReader()
        reader.SetFileName(os.path.join(DATA, "joint.off"))
        ssds = selfsim.vtkSmoothShapeDiameterSignature()
        ssds.SetInputConnection(reader.GetOutputPort())
        ssds.SetNumberOfScales(8)
        ssds.GetShapeDiameterFunction().SetNumberOfRays(16)
        ssds.Update()
        out = ssds.GetOutput()
        self.assertEqual(out.GetPointData().GetArray("SSDS").GetNumberOfComponents(), 8)
        self.assertEqual(out.GetFieldData().GetArray("SSDSScales").GetNumberOfTuples(), 8)
        self.assertEqual(out.GetFieldData().GetAbstractArray("SSDSScaleKind").GetValue(0), "log-length")
        self.assertGreater(out.GetPointData().GetArray("ShapeDiameter").GetRange()[0], 0.0)

    def test_spectral(self):
        reader = selfsim.vtkMeshReader()
        reader.SetFileName(os.path.join(DATA, "joint.off"))
        eigen = selfsim.vtkLaplaceBeltramiEigenpairs()
        eigen.SetInputConnection(reader.GetOutputPort())
        eigen.SetNumberOfEigenpairs(20)
        hks = selfsim.vtkHeatKernelSignature()
        hks.SetInputConnection(eigen.GetOutputPort())
        hks.SetNumberOfScales(5)
        hks.Update()
        out = hks.GetOutput()
        self.assertEqual(out.GetPointData().GetArray("HKS").GetNumberOfComponents(), 5)
        self.assertEqual(out.GetFieldData().GetArray("Eigenvalues").GetNumberOfTuples(), 20)

    def test_similarity_and_segmentation(self):
        hks = joint_hks()
        similarity = selfsim.vtkSimilarityMap()
        similarity.SetInputConnection(hks.GetOutputPort())
        similarity.GetModel().AddRegion(first_cells(4), 1)
        segmentation = selfsim.vtkMinCutSegmentation()
        segmentation.SetInputConnection(similarity.GetOutputPort())
        segmentation.GenerateSegmentPiecesOn()
        segmentation.Update()
        out = segmentation.GetOutput()
        count = field(out, "SegmentCount")
        self.assertGreaterEqual(count, 1)
        ids = out.GetCellData().GetArray("SegmentId")
        self.assertEqual(ids.GetNumberOfTuples(), out.GetNumberOfCells())
        self.assertEqual(ids.GetValue(0), 0)  # a labeled similar cell is in the first segment
        self.assertEqual(segmentation.GetSegmentPieces().GetNumberOfBlocks(), count)

    def test_session(self):
        hks = joint_hks()
        hks.Update()
        session = selfsim.vtkSimilaritySession()
        session.SetMesh(hks.GetOutput())
        cells = first_cells(4)
        self.assertEqual(session.Label(cells, 1), 4)
        self.assertEqual(session.Query(), 1)
        similar = session.GetNumberOfSimilarPoints()
        self.assertGreater(similar, 0)
        self.assertEqual(session.Segment(), 1)
        self.assertGreaterEqual(session.GetNumberOfSegments(), 1)
        self.assertEqual(session.Undo(), 1)
        self.assertEqual(session.GetNumberOfLabeledCells(1), 0)
        self.assertEqual(session.Query(), 0)  # nothing labeled: no map
        session.Label(cells, 1)
        self.assertEqual(session.Query(), 1)
        self.assertEqual(session.GetNumberOfSimilarPoints(), similar)
        self.assertEqual(session.Commit(), 1)
        self.assertEqual(session.GetNumberOfCommittedSets(), 1)
        self.assertEqual(session.GetModel().GetNumberOfCommittedSets(), 1)

    def test_fans_and_editing(self):
        # Fans of the joint, one vertex's similarity, then paint and push what is similar.
        reader = selfsim.vtkMeshReader()
        reader.SetFileName(os.path.join(DATA, "joint.off"))
        fans = selfsim.vtkGeodesicFans()
        fans.SetInputConnection(reader.GetOutputPort())
        fans.SetNumberOfSpokes(10)
        fans.SetExtent(0.05)
        similarity = selfsim.vtkFanSimilarityMap()
        similarity.SetInputConnection(fans.GetOutputPort())
        similarity.SetSourceVertex(10)
        paint = selfsim.vtkSimilarityPaint()
        paint.SetInputConnection(similarity.GetOutputPort())
        deform = selfsim.vtkSimilarityDeform()
        deform.SetInputConnection(paint.GetOutputPort())
        similarity.Update()
        self.assertEqual(similarity.GetErrorCode(), 0)
        out = similarity.GetOutput()
        self.assertEqual(out.GetPointData().GetArray("FanValues").GetNumberOfComponents(),
                         10 * 8 * 3)
        self.assertEqual(out.GetPointData().GetArray("FanDistance").GetValue(10), 0.0)
        self.assertEqual(out.GetPointData().GetArray("FanSimilarity").GetValue(10), 1.0)
        normal = out.GetPointData().GetArray("FanNormal").GetTuple3(10)
        deform.SetDisplacement(0.01 * normal[0], 0.01 * normal[1], 0.01 * normal[2])
        deform.Update()
        self.assertEqual(deform.GetErrorCode(), 0)
        moved = deform.GetOutput().GetPointData().GetArray("SimilarityDisplacement")
        self.assertAlmostEqual(sum(c * c for c in moved.GetTuple3(10)) ** 0.5, 0.01, places=9)
        self.assertIsNotNone(deform.GetOutput().GetPointData().GetArray("Colour"))
        # The picked fan's spokes, traced again from the fans' own parameters.
        spokes = selfsim.vtkFanSpokes()
        spokes.SetInputConnection(similarity.GetOutputPort())
        spokes.SetVertex(10)
        spokes.Update()
        self.assertEqual(spokes.GetErrorCode(), 0)
        self.assertEqual(spokes.GetOutput().GetNumberOfLines(), 10)
        self.assertEqual(spokes.GetOutput().GetCellData().GetArray("SpokeId").GetRange()[1], 9)

    def test_semantic_descriptor(self):
        # A sphere in two labels: distances to each, the metric from a point, a correspondence
        # of the sphere with itself.
        from vtkmodules.vtkCommonCore import vtkIntArray, vtkStringArray
        from vtkmodules.vtkFiltersSources import vtkSphereSource
        sphere = vtkSphereSource()
        sphere.SetThetaResolution(24)
        sphere.SetPhiResolution(24)
        sphere.Update()
        mesh = sphere.GetOutput()
        labels = vtkIntArray()
        labels.SetName("SemanticLabel")
        for c in range(mesh.GetNumberOfCells()):
            bounds = mesh.GetCell(c).GetBounds()
            labels.InsertNextValue(0 if bounds[4] + bounds[5] > 0 else 1)
        mesh.GetCellData().AddArray(labels)
        names = vtkStringArray()
        names.SetName("SemanticLabelNames")
        names.InsertNextValue("top")
        names.InsertNextValue("bottom")
        mesh.GetFieldData().AddArray(names)
        signature = selfsim.vtkSemanticSignature()
        signature.SetInputData(mesh)
        metric = selfsim.vtkSemanticDistanceMap()
        metric.SetInputConnection(signature.GetOutputPort())
        metric.SetSourceVertex(3)
        metric.Update()
        self.assertEqual(metric.GetErrorCode(), 0)
        out = metric.GetOutput()
        d = out.GetPointData().GetArray("SemanticDistance")
        self.assertEqual(d.GetNumberOfComponents(), 2)
        self.assertEqual(d.GetComponentName(1), "bottom")
        self.assertEqual(out.GetPointData().GetArray("SemanticMetric").GetValue(3), 0.0)
        match = selfsim.vtkSemanticCorrespondence()
        match.SetInputConnection(signature.GetOutputPort())
        match.SetTargetConnection(signature.GetOutputPort())
        match.Update()
        self.assertEqual(match.GetErrorCode(), 0)
        gap = match.GetOutput().GetPointData().GetArray("SemanticMatchDistance")
        self.assertLess(max(gap.GetValue(i) for i in range(gap.GetNumberOfTuples())), 1e-12)

    def test_semantic_labeling(self):
        # Spheres with two caps and a band: a classifier trained on two tessellations labels the
        # segments of a third, is written and read back, and refuses a file that is not one.
        from vtkmodules.vtkCommonCore import vtkIntArray, vtkStringArray
        from vtkmodules.vtkFiltersSources import vtkSphereSource

        def banded(resolution):
            sphere = vtkSphereSource()
            sphere.SetThetaResolution(resolution)
            sphere.SetPhiResolution(resolution)
            sphere.Update()
            mesh = sphere.GetOutput()
            labels = vtkIntArray()
            labels.SetName("SemanticLabel")
            for c in range(mesh.GetNumberOfCells()):
                bounds = mesh.GetCell(c).GetBounds()
                labels.InsertNextValue(0 if abs(bounds[4] + bounds[5]) > 0.5 else 1)
            mesh.GetCellData().AddArray(labels)
            names = vtkStringArray()
            names.SetName("SemanticLabelNames")
            names.InsertNextValue("cap")
            names.InsertNextValue("band")
            mesh.GetFieldData().AddArray(names)
            return mesh

        classifier = selfsim.vtkSemanticClassifier()
        classifier.SetNumberOfTrees(30)
        for resolution in (20, 28):
            self.assertEqual(classifier.AddTrainingMesh(banded(resolution), "r%d" % resolution), 1)
        self.assertEqual(classifier.Train(), 1)
        self.assertEqual(classifier.GetNumberOfLabels(), 2)
        self.assertEqual(classifier.GetLabelName(1), "band")
        path = os.path.join(tempfile.mkdtemp(), "classifier.json")
        self.assertEqual(classifier.Write(path), 1)
        read = selfsim.vtkSemanticClassifier()
        self.assertEqual(read.Read(path), 1)
        target = banded(24)
        labeling = selfsim.vtkSemanticLabeling()
        labeling.SetInputData(target)
        labeling.SetClassifier(read)
        labeling.SetSegmentArrayName("SemanticLabel")
        labeling.Update()
        self.assertEqual(labeling.GetErrorCode(), 0)
        out = labeling.GetOutput()
        found = out.GetCellData().GetArray("SemanticLabel")
        truth = target.GetCellData().GetArray("SemanticLabel")
        right = sum(found.GetValue(c) == truth.GetValue(c) for c in range(out.GetNumberOfCells()))
        self.assertEqual(right, out.GetNumberOfCells())
        self.assertEqual(out.GetFieldData().GetArray("SemanticSegmentProbabilities")
                         .GetNumberOfTuples(), 3)
        self.assertEqual(out.GetFieldData().GetArray("SemanticSearchComplete").GetValue(0), 1)
        bad = selfsim.vtkSemanticClassifier()
        with open(path + ".bad", "w") as f:
            f.write("{}")
        silence = vtkObject.GetGlobalWarningDisplay()
        vtkObject.GlobalWarningDisplayOff()
        self.assertEqual(bad.Read(path + ".bad"), 0)
        vtkObject.SetGlobalWarningDisplay(silence)
        self.assertFalse(bad.IsReady())

    def test_semantic_example(self):
        """Documentation/examples/semantic_metric.py on PSB human 1 (skipped without the data):
        the metric from one upper arm comes back low on the other upper arm."""
        psb = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data", "psb")
        mesh = os.path.join(psb, "off", "1.off")
        labels = os.path.join(psb, "labels_kalogerakis2010", "Human", "1_labels.txt")
        if not (os.path.exists(mesh) and os.path.exists(labels)):
            self.skipTest("PSB human 1 is not in ../shared/data")
        sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "Documentation",
                                        "examples"))
        import semantic_metric
        described, result, pick, names = semantic_metric.run(mesh, labels, "head", "upperarm")
        metric = result.GetPointData().GetArray("SemanticMetric")
        cell_labels = result.GetCellData().GetArray("SemanticLabel")
        sideways = semantic_metric.axes(result)[2]
        bounds = result.GetBounds()
        centre = 0.5 * (bounds[2 * sideways] + bounds[2 * sideways + 1])
        mine = result.GetPoint(pick)[sideways] > centre
        top = max(metric.GetValue(v) for v in range(metric.GetNumberOfTuples()))
        # The mean metric over each upper arm's vertices, and over the legs'.
        totals = {}
        for c in range(result.GetNumberOfCells()):
            name = names[cell_labels.GetValue(c)]
            x = result.GetPoint(result.GetCell(c).GetPointId(0))[sideways]
            key = (name, (x > centre) == mine) if name == "upperarm" else (name, None)
            value = metric.GetValue(result.GetCell(c).GetPointId(0)) / top
            total, count = totals.get(key, (0.0, 0))
            totals[key] = (total + value, count + 1)
        mean = {key: total / count for key, (total, count) in totals.items()}
        self.assertLess(mean[("upperarm", False)], 0.15)  # the other arm: near in the metric
        self.assertGreater(mean[("lowerleg", None)], 3 * mean[("upperarm", False)])

    def test_semantic_label_example(self):
        """Documentation/examples/semantic_label.py on the PSB glasses (skipped without the data):
        trained on the other models, it labels held-out model 42 nearly as the ground truth."""
        psb = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data", "psb")
        if not os.path.isdir(os.path.join(psb, "labels_kalogerakis2010", "Glasses")):
            self.skipTest("the PSB glasses are not in ../shared/data")
        sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "Documentation",
                                        "examples"))
        import semantic_label
        out, accuracy, names, truth = semantic_label.run("Glasses", "42")
        self.assertEqual(sorted(names), ["lens", "middle", "skeleton"])
        self.assertGreater(accuracy, 90.0)
        self.assertEqual(out.GetFieldData().GetArray("SemanticSearchComplete").GetValue(0), 1)

    def test_semantic_edit_example(self):
        """Documentation/examples/semantic_edit.py (Figures 13-14; skipped without the PSB data):
        the label and the torso pick weight the armadillo's parts as the paper shows, and the
        shoulder isoline of the human takes both shoulders but not the hands or the legs."""
        psb = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data", "psb")
        if not (os.path.exists(os.path.join(psb, "off", "281.off"))
                and os.path.exists(os.path.join(psb, "off", "1.off"))):
            self.skipTest("PSB models 281 and 1 are not in ../shared/data")
        sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "Documentation",
                                        "examples"))
        import semantic_edit as se

        def mean_and_max(mesh, names, label, array="SemanticWeight"):
            values = mesh.GetPointData().GetArray(array)
            ids = se.vertices_of(mesh, names.index(label))
            return (sum(values.GetValue(v) for v in ids) / len(ids),
                    max(values.GetValue(v) for v in ids))

        mesh, names, legs, smoothed, spot, noisy, both, pick = se.armadillo()
        self.assertGreater(mean_and_max(legs, names, "upperLeg")[0], 0.9)
        for far in ("hand", "head", "ear"):
            self.assertLess(mean_and_max(legs, names, far)[1], 0.01)
        self.assertGreater(mean_and_max(spot, names, "torso")[0], 0.3)
        for far in ("hand", "foot"):
            self.assertLess(mean_and_max(spot, names, far)[1], 0.05)
        # The edits move what they weight and nothing far from it.
        moved = smoothed.GetPointData().GetArray("SimilarityDisplacement")
        hand = se.vertices_of(mesh, names.index("hand"))
        self.assertLess(max(sum(c * c for c in moved.GetTuple3(v)) for v in hand), 1e-12)
        leg = se.vertices_of(mesh, names.index("upperLeg"))
        self.assertGreater(sum(sum(c * c for c in moved.GetTuple3(v)) > 0 for v in leg),
                           0.9 * len(leg))

        human, human_names, region, extruded, shoulder, isoline = se.shoulders()
        weights = region.GetPointData().GetArray("SemanticWeight")
        up, view = se.view_axes(human)
        sideways = 3 - up - view
        bounds = human.GetBounds()
        centre = 0.5 * (bounds[2 * sideways] + bounds[2 * sideways + 1])
        picked_side = human.GetPoint(shoulder)[sideways] > centre
        joint = (se.vertices_of(human, human_names.index("upperarm"))
                 & se.vertices_of(human, human_names.index("torso")))
        for side in (picked_side, not picked_side):  # both shoulders
            ids = [v for v in joint if (human.GetPoint(v)[sideways] > centre) == side]
            self.assertGreater(sum(weights.GetValue(v) for v in ids) / len(ids), 0.3)
        for far in ("hand", "foot", "lowerleg"):
            self.assertLess(mean_and_max(region, human_names, far)[1], 1e-3)

    def test_freesurfer_nibabel(self):
        """FreeSurfer files written by nibabel (the peer) read bit for bit: the fsaverage5 left
        pial surface and its sulcal depth (shared GIfTI, converted by nibabel), with a volume
        geometry footer whose c_ras SelfSim applies on request. Skipped without nibabel or the
        shared data."""
        try:
            import nibabel
            import numpy
            from nibabel.freesurfer import io as fsio
        except ImportError:
            self.skipTest("nibabel (python3-nibabel) is not installed")
        fsaverage = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data",
                                 "nilearn-fsaverage5")
        if not os.path.exists(os.path.join(fsaverage, "pial_left.gii.gz")):
            self.skipTest("fsaverage5 is not in ../shared/data")
        pial = nibabel.load(os.path.join(fsaverage, "pial_left.gii.gz"))
        coords = pial.darrays[0].data.astype(numpy.float32)
        faces = pial.darrays[1].data.astype(numpy.int32)
        sulc = nibabel.load(os.path.join(fsaverage, "sulc_left.gii.gz")).darrays[0].data
        directory = tempfile.mkdtemp()
        surface_file = os.path.join(directory, "lh.pial")
        sulc_file = os.path.join(directory, "lh.sulc")
        volume_info = {"head": [2, 0, 20], "valid": "1  # volume info valid",
                       "filename": "orig.mgz", "volume": [256, 256, 256],
                       "voxelsize": [1.0, 1.0, 1.0], "xras": [-1.0, 0.0, 0.0],
                       "yras": [0.0, 0.0, -1.0], "zras": [0.0, 1.0, 0.0],
                       "cras": [2.5, -18.0, 11.25]}
        fsio.write_geometry(surface_file, coords, faces, create_stamp="created by nibabel",
                            volume_info=volume_info)
        fsio.write_morph_data(sulc_file, sulc, fnum=faces.shape[0])
        reader = selfsim.vtkFreeSurferSurfaceReader()
        reader.SetFileName(surface_file)
        morphometry = selfsim.vtkFreeSurferMorphometryReader()
        morphometry.SetInputConnection(reader.GetOutputPort())
        morphometry.SetFileName(sulc_file)
        morphometry.Update()
        self.assertEqual(morphometry.GetErrorCode(), 0)
        out = morphometry.GetOutput()
        self.assertEqual((out.GetNumberOfPoints(), out.GetNumberOfCells()), (10242, 20480))
        from vtkmodules.util.numpy_support import vtk_to_numpy
        self.assertTrue(numpy.array_equal(vtk_to_numpy(out.GetPoints().GetData()), coords))
        polys = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        self.assertTrue(numpy.array_equal(polys, faces))
        self.assertTrue(numpy.array_equal(vtk_to_numpy(out.GetPointData().GetArray("Sulc")),
                                          sulc.astype(numpy.float32)))
        self.assertEqual(out.GetFieldData().GetAbstractArray("FreeSurferCreatedBy").GetValue(0),
                         "created by nibabel")
        self.assertEqual(out.GetFieldData().GetArray("FreeSurferCenterRAS").GetTuple3(0),
                         (2.5, -18.0, 11.25))
        # Scanner coordinates, as nibabel's coordinates plus c_ras.
        reader.ApplyCenterRASOn()
        reader.Update()
        moved = vtk_to_numpy(reader.GetOutput().GetPoints().GetData())
        expected = (coords + numpy.array([2.5, -18.0, 11.25], dtype=numpy.float32))
        self.assertTrue(numpy.allclose(moved, expected, rtol=0, atol=1e-5))
        # vtkMeshReader finds the format by content.
        any_mesh = selfsim.vtkMeshReader()
        any_mesh.SetFileName(surface_file)
        any_mesh.Update()
        self.assertEqual(any_mesh.GetOutput().GetNumberOfCells(), 20480)
        # And the other way: SelfSim writes what it read (tkregister coordinates), nibabel reads
        # the same surface, footer and values.
        writer = selfsim.vtkFreeSurferSurfaceWriter()
        writer.SetInputData(out)
        writer.SetFileName(os.path.join(directory, "rh.selfsim"))
        writer.SetMorphometryArrayName("Sulc")
        writer.SetMorphometryFileName(os.path.join(directory, "rh.sulc"))
        self.assertEqual(writer.Write(), 1)
        read_coords, read_faces, read_info, read_stamp = fsio.read_geometry(
            os.path.join(directory, "rh.selfsim"), read_metadata=True, read_stamp=True)
        self.assertTrue(numpy.array_equal(read_coords.astype(numpy.float32), coords))
        self.assertTrue(numpy.array_equal(read_faces, faces))
        self.assertEqual(read_stamp, "created by nibabel")
        self.assertTrue(numpy.array_equal(read_info["cras"], [2.5, -18.0, 11.25]))
        self.assertTrue(numpy.array_equal(
            fsio.read_morph_data(os.path.join(directory, "rh.sulc")), sulc.astype(numpy.float32)))
        with open(surface_file, "rb") as a, open(os.path.join(directory, "rh.selfsim"), "rb") as b:
            self.assertEqual(a.read(), b.read())  # nibabel's file, written back byte for byte
        # An annotation nibabel writes (gyri and sulci by the sign of sulc, the first 100
        # vertices unlabeled) reads as nibabel reads it: labels, names and colours.
        labels = (sulc > 0).astype(numpy.int32)
        labels[:100] = -1
        ctab = numpy.array([[220, 180, 140, 0, 0], [60, 80, 200, 0, 0]], dtype=numpy.int32)
        annot_file = os.path.join(directory, "lh.gyri.annot")
        fsio.write_annot(annot_file, labels, ctab, [b"gyrus", b"sulcus"], fill_ctab=True)
        peer_labels, peer_ctab, peer_names = fsio.read_annot(annot_file)
        annotation = selfsim.vtkFreeSurferAnnotationReader()
        annotation.SetInputData(out)
        annotation.SetFileName(annot_file)
        annotation.Update()
        self.assertEqual(annotation.GetErrorCode(), 0)
        annotated = annotation.GetOutput()
        self.assertTrue(numpy.array_equal(
            vtk_to_numpy(annotated.GetPointData().GetArray("Annotation")), peer_labels))
        names = annotated.GetFieldData().GetAbstractArray("AnnotationNames")
        self.assertEqual([names.GetValue(i) for i in range(names.GetNumberOfValues())],
                         [n.decode() for n in peer_names])
        colours = vtk_to_numpy(annotated.GetFieldData().GetArray("AnnotationColours"))
        self.assertTrue(numpy.array_equal(colours[:, :3], peer_ctab[:, :3]))
        self.assertTrue(numpy.array_equal(colours[:, 3], 255 - peer_ctab[:, 3]))
        # SelfSim's annotation writer: nibabel reads the same labels, names and colours.
        annot_writer = selfsim.vtkFreeSurferAnnotationWriter()
        annot_writer.SetInputData(annotated)
        annot_writer.SetFileName(os.path.join(directory, "rh.selfsim.annot"))
        self.assertEqual(annot_writer.Write(), 1)
        back_labels, back_ctab, back_names = fsio.read_annot(
            os.path.join(directory, "rh.selfsim.annot"))
        self.assertTrue(numpy.array_equal(back_labels, peer_labels))
        self.assertEqual(back_names, peer_names)
        self.assertTrue(numpy.array_equal(back_ctab[:, :4], peer_ctab[:, :4]))

    def test_gifti_nibabel(self):
        """GIfTI files written by nibabel (the peer) in every encoding and both byte orders read
        bit for bit, with a label table; the files SelfSim writes in every encoding read in
        nibabel as SelfSim read them. Skipped without nibabel or the shared data."""
        try:
            import nibabel
            import numpy
            from nibabel import gifti
        except ImportError:
            self.skipTest("nibabel (python3-nibabel) is not installed")
        fsaverage = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data",
                                 "nilearn-fsaverage5")
        if not os.path.exists(os.path.join(fsaverage, "white_left.gii.gz")):
            self.skipTest("fsaverage5 is not in ../shared/data")
        from vtkmodules.util.numpy_support import vtk_to_numpy
        white = nibabel.load(os.path.join(fsaverage, "white_left.gii.gz"))
        coords = white.darrays[0].data.astype(numpy.float32)
        faces = white.darrays[1].data.astype(numpy.int32)
        sulc = nibabel.load(os.path.join(fsaverage, "sulc_left.gii.gz")).darrays[0].data
        labels = (sulc > 0).astype(numpy.int32) + 1
        directory = tempfile.mkdtemp()
        for encoding in ("ASCII", "B64BIN", "B64GZ"):
            for endian in ("little", "big"):
                image = gifti.GiftiImage()
                image.labeltable.labels.append(gifti.GiftiLabel(1, 0.8, 0.6, 0.4, 1.0))
                image.labeltable.labels[-1].label = "gyrus"
                image.labeltable.labels.append(gifti.GiftiLabel(2, 0.2, 0.3, 0.9, 1.0))
                image.labeltable.labels[-1].label = "sulcus"
                order = ">" if endian == "big" else "<"
                for data, intent, name in ((coords, "NIFTI_INTENT_POINTSET", None),
                                           (faces, "NIFTI_INTENT_TRIANGLE", None),
                                           (sulc.astype(numpy.float32), "NIFTI_INTENT_SHAPE",
                                            "lh.sulc"),
                                           (labels, "NIFTI_INTENT_LABEL", "Gyri")):
                    array = gifti.GiftiDataArray(
                        data.astype(data.dtype.newbyteorder(order)), intent=intent,
                        encoding=encoding, endian=endian)
                    if name:
                        array.meta["Name"] = name
                    image.add_gifti_data_array(array)
                path = os.path.join(directory, "nibabel_%s_%s.surf.gii" % (encoding, endian))
                nibabel.save(image, path)
                reader = selfsim.vtkGIfTIReader()
                reader.SetFileName(path)
                reader.Update()
                self.assertEqual(reader.GetErrorCode(), 0, path)
                out = reader.GetOutput()
                # What nibabel reads back from its own file (its ASCII keeps six decimals; the
                # binary encodings are the values themselves).
                peer = [a.data for a in nibabel.load(path).darrays]
                if encoding != "ASCII":
                    self.assertTrue(numpy.array_equal(peer[0], coords), path)
                    self.assertTrue(numpy.array_equal(peer[2], sulc.astype(numpy.float32)), path)
                self.assertTrue(numpy.array_equal(vtk_to_numpy(out.GetPoints().GetData()),
                                                  peer[0]), path)
                polys = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
                self.assertTrue(numpy.array_equal(polys, faces), path)
                self.assertTrue(numpy.array_equal(vtk_to_numpy(out.GetPointData().GetArray(
                    "Sulc")), peer[2]), path)
                self.assertTrue(numpy.array_equal(vtk_to_numpy(out.GetPointData().GetArray(
                    "Gyri")), labels), path)
                names = out.GetFieldData().GetAbstractArray("GIfTILabelNames")
                self.assertEqual([names.GetValue(i) for i in range(2)], ["gyrus", "sulcus"])
        # The other way: SelfSim writes in every encoding, nibabel reads the same values.
        for encoding in (1, 2, 3, 4):
            for suffix in (".gii", ".gii.gz"):
                path = os.path.join(directory, "selfsim_%d%s" % (encoding, suffix))
                writer = selfsim.vtkGIfTIWriter()
                writer.SetInputData(out)
                writer.SetFileName(path)
                writer.SetEncoding(encoding)
                self.assertEqual(writer.Write(), 1)
                if suffix == ".gii.gz":
                    import gzip
                    plain = path[:-3] + ".unzipped.gii"
                    with gzip.open(path, "rb") as a, open(plain, "wb") as b:
                        b.write(a.read())
                    # (An external data file keeps the zipped file's name, beside it.)
                    path = plain
                peer = nibabel.load(path)
                self.assertTrue(numpy.array_equal(peer.darrays[0].data, coords), path)
                self.assertTrue(numpy.array_equal(peer.darrays[1].data, faces), path)
                arrays = {a.meta.get("Name"): a.data for a in peer.darrays[2:]}
                self.assertTrue(numpy.array_equal(arrays["Sulc"], sulc.astype(numpy.float32)),
                                path)
                self.assertTrue(numpy.array_equal(arrays["Gyri"], labels))
                self.assertEqual(peer.labeltable.get_labels_as_dict(), {1: "gyrus", 2: "sulcus"})

    def test_errors_leave_no_output(self):
        validator = selfsim.vtkMeshValidator()
        from vtkmodules.vtkCommonDataModel import vtkPolyData
        validator.SetInputData(vtkPolyData())
        validator.Update()
        self.assertEqual(validator.GetErrorCode(), selfsim.vtkMeshValidator.EmptyInputError)
        self.assertEqual(validator.GetOutput().GetNumberOfPoints(), 0)


    def test_curves_example(self):
        """Documentation/examples/curves_hand.py on PSB hand 181 (skipped without shared data)."""
        shared = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data", "psb")
        mesh = os.path.join(shared, "off", "181.off")
        labels = os.path.join(shared, "labels_kalogerakis2010", "Hand", "181_labels.txt")
        if not (os.path.exists(mesh) and os.path.exists(labels)):
            self.skipTest("PSB hand 181 is not in ../shared/data")
        sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "Documentation",
                                        "examples"))
        import curves_hand
        suggestions, rings, landed = curves_hand.run(mesh, labels, k=4)
        self.assertEqual(suggestions.GetNumberOfLines(), 4)
        others = {name for name in landed.values() if name not in ("finger1", "hand")}
        self.assertGreaterEqual(len(others), 3)
        self.assertEqual(rings.GetCellData().GetArray("CurveIndex").GetRange()[1], 3)
        # The suggestions written as curve JSON and read back are the same polylines.
        path = os.path.join(os.environ.get("TMPDIR", "/tmp"), "selfsim_python_curves.json")
        writer = selfsim.vtkSurfaceCurveWriter()
        writer.SetFileName(path)
        writer.SetInputData(suggestions)
        self.assertEqual(writer.Write(), 1)
        reader = selfsim.vtkSurfaceCurveReader()
        reader.SetFileName(path)
        reader.Update()
        back = reader.GetOutput()
        self.assertEqual(back.GetNumberOfLines(), 4)
        self.assertEqual(back.GetPoint(7), suggestions.GetPoint(7))


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
