// SPDX-License-Identifier: GPL-3.0-or-later
// Curves as an editing tool: curve files, reading the signature at a scale, accept/reject
// feedback, geometry transfer, imprinting, bad input, and a ring around a PSB finger.
#include "selfsimTestMeshes.h"
#include "vtkCurveGeometryTransfer.h"
#include "vtkCurveImprint.h"
#include "vtkCurvePropagation.h"
#include "vtkSimilarityMap.h"
#include "vtkSmoothShapeDiameterSignature.h"
#include "vtkSurfaceCurveReader.h"
#include "vtkSurfaceCurveWriter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <set>

namespace
{
Eigen::Vector3d PointOf(vtkPolyData* data, vtkIdType id)
{
  double x[3];
  data->GetPoint(id, x);
  return { x[0], x[1], x[2] };
}

/// The jack's suggestions for the ring around +x (5 of them), from a fresh filter.
vtkSmartPointer<vtkCurvePropagation> JackPropagation(vtkPolyData* mesh, int k = 5)
{
  vtkNew<vtkCurvePropagation> propagation;
  propagation->SetInputData(mesh);
  propagation->SetCurveData(selfsim::test::JackRingPolyline(true));
  propagation->SetSignatureArrayName("Radius");
  propagation->SetNumberOfSuggestions(k);
  propagation->Update();
  return propagation.Get();
}

/// The protrusion (0..5: +x, −x, +y, −y, +z, −z) a point of the jack is on.
int Protrusion(const Eigen::Vector3d& x)
{
  Eigen::Index axis = 0;
  x.cwiseAbs().maxCoeff(&axis);
  return 2 * static_cast<int>(axis) + (x[axis] < 0 ? 1 : 0);
}

std::vector<std::vector<vtkIdType>> Lines(vtkPolyData* curves)
{
  std::vector<std::vector<vtkIdType>> lines;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < curves->GetNumberOfLines(); ++c)
  {
    curves->GetLines()->GetCellAtId(c, ids);
    lines.emplace_back(ids->begin(), ids->end());
  }
  return lines;
}

void ExpectSameCurves(vtkPolyData* a, vtkPolyData* b, double tolerance)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  EXPECT_EQ(Lines(a), Lines(b));
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    EXPECT_LE((PointOf(a, p) - PointOf(b, p)).norm(), tolerance) << p;
  }
}
} // namespace

// JSON keeps every array and reads back bit-identical; OBJ keeps points and polylines;
// suggestions read back from JSON as a source give the same suggestions; bad files say why.
TEST(CurveFiles, JsonAndObjRoundTrip)
{
  vtkSmartPointer<vtkPolyData> mesh = selfsim::test::JackWithRadius();
  vtkSmartPointer<vtkCurvePropagation> propagation = JackPropagation(mesh);
  vtkPolyData* curves = propagation->GetOutput();
  ASSERT_EQ(curves->GetNumberOfLines(), 5);
  for (const std::string extension : { ".json", ".obj" })
  {
    const std::string path = selfsim::test::ScratchFile("curves" + extension);
    vtkNew<vtkSurfaceCurveWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(curves);
    ASSERT_EQ(writer->Write(), 1);
    vtkNew<vtkSurfaceCurveReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    ASSERT_EQ(reader->GetErrorCode(), 0u);
    vtkPolyData* back = reader->GetOutput();
    ExpectSameCurves(curves, back, 0.0);
    if (extension == ".obj")
    {
      EXPECT_EQ(back->GetPointData()->GetArray("FaceId"), nullptr);
      continue;
    }
    for (const char* name : { "FaceId", "Barycentric", "Tangent", "Normal" })
    {
      vtkDataArray* original = curves->GetPointData()->GetArray(name);
      vtkDataArray* read = back->GetPointData()->GetArray(name);
      ASSERT_NE(read, nullptr) << name;
      for (vtkIdType i = 0; i < original->GetNumberOfTuples(); ++i)
      {
        for (int c = 0; c < original->GetNumberOfComponents(); ++c)
        {
          EXPECT_EQ(original->GetComponent(i, c), read->GetComponent(i, c)) << name;
        }
      }
    }
    for (const char* name : { "Energy", "Rank" })
    {
      ASSERT_NE(back->GetCellData()->GetArray(name), nullptr) << name;
      for (vtkIdType c = 0; c < 5; ++c)
      {
        EXPECT_EQ(back->GetCellData()->GetArray(name)->GetComponent(c, 0),
          curves->GetCellData()->GetArray(name)->GetComponent(c, 0));
      }
    }
  }
  // The source written as JSON and read back gives the same suggestions.
  const std::string sourcePath = selfsim::test::ScratchFile("source.json");
  vtkNew<vtkSurfaceCurveWriter> writer;
  writer->SetFileName(sourcePath.c_str());
  writer->SetInputData(propagation->GetOutput(1));
  ASSERT_EQ(writer->Write(), 1);
  vtkNew<vtkSurfaceCurveReader> reader;
  reader->SetFileName(sourcePath.c_str());
  vtkNew<vtkCurvePropagation> again;
  again->SetInputData(mesh);
  again->SetCurveConnection(reader->GetOutputPort());
  again->SetSignatureArrayName("Radius");
  again->Update();
  ASSERT_EQ(again->GetErrorCode(), 0u);
  ExpectSameCurves(curves, again->GetOutput(), 0.0);

  // Bad files.
  const std::map<std::string, std::string> bad = {
    { "wrongformat.json", R"({"format": "something-else", "version": 1, "curves": []})" },
    { "newer.json", R"({"format": "selfsim-surface-curves", "version": 99, "curves": []})" },
    { "nopoints.json",
      R"({"format": "selfsim-surface-curves", "version": 1, "curves": [{"closed": false}]})" },
    { "badnumber.json",
      R"({"format": "selfsim-surface-curves", "version": 1, "curves": )"
      R"([{"points": [{"position": [0, "x", 0]}]}]})" },
    { "notjson.json", "{ curves" },
    { "mesh.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n" },
    { "badindex.obj", "v 0 0 0\nv 1 0 0\nl 1 2 3\n" },
    { "curves.txt", "v 0 0 0\n" },
  };
  for (const auto& [name, text] : bad)
  {
    const std::string path = selfsim::test::ScratchFile(name);
    std::ofstream(path) << text;
    vtkNew<vtkSurfaceCurveReader> badReader;
    badReader->SetFileName(path.c_str());
    badReader->Update();
    EXPECT_NE(badReader->GetErrorCode(), 0u) << name;
    EXPECT_EQ(badReader->GetOutput()->GetNumberOfPoints(), 0) << name;
  }
  vtkNew<vtkSurfaceCurveWriter> badWriter;
  badWriter->SetFileName(selfsim::test::ScratchFile("curves.txt").c_str());
  badWriter->SetInputData(curves);
  EXPECT_EQ(badWriter->Write(), 0);
}

// The signature read at a scale: an exact sample, between samples (linear in log t), and the
// similarity map's perturbed signature when it is there.
TEST(CurvePropagation, ReadsTheSignatureAtAScale)
{
  vtkSmartPointer<vtkPolyData> jack = selfsim::test::JackWithRadius();
  vtkDataArray* radius = jack->GetPointData()->GetArray("Radius");
  auto withColumns = [&](const std::vector<double>& factors, const char* name)
  {
    vtkNew<vtkPolyData> mesh;
    mesh->ShallowCopy(jack);
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfComponents(static_cast<int>(factors.size()));
    array->SetNumberOfTuples(mesh->GetNumberOfPoints());
    for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
    {
      for (size_t j = 0; j < factors.size(); ++j)
      {
        array->SetComponent(v, static_cast<int>(j), factors[j] * radius->GetComponent(v, 0));
      }
    }
    mesh->GetPointData()->AddArray(array);
    return vtkSmartPointer<vtkPolyData>(mesh);
  };
  auto run = [](vtkPolyData* mesh, const char* name, double scale)
  {
    vtkNew<vtkCurvePropagation> propagation;
    propagation->SetInputData(mesh);
    propagation->SetCurveData(selfsim::test::JackRingPolyline(true));
    propagation->SetSignatureArrayName(name);
    propagation->SetScale(scale);
    propagation->Update();
    return vtkSmartPointer<vtkCurvePropagation>(propagation);
  };
  vtkSmartPointer<vtkPolyData> multi = withColumns({ 1.0, 2.0, 4.0 }, "Sig");
  vtkNew<vtkDoubleArray> scales;
  scales->SetName("SigScales");
  for (double t : { 1.0, 2.0, 4.0 })
  {
    scales->InsertNextValue(t);
  }
  multi->GetFieldData()->AddArray(scales);
  vtkNew<vtkStringArray> kind;
  kind->SetName("SigScaleKind");
  kind->InsertNextValue("log");
  multi->GetFieldData()->AddArray(kind);

  vtkSmartPointer<vtkCurvePropagation> atSample = run(multi, "Sig", 2.0);
  vtkSmartPointer<vtkCurvePropagation> single = run(withColumns({ 2.0 }, "Sig"), "Sig", -1.0);
  ASSERT_EQ(atSample->GetErrorCode(), 0u);
  EXPECT_EQ(
    atSample->GetOutput()->GetFieldData()->GetArray("PropagationScale")->GetComponent(0, 0), 2.0);
  EXPECT_EQ(
    single->GetOutput()->GetFieldData()->GetArray("PropagationScale")->GetComponent(0, 0), -1.0);
  ExpectSameCurves(atSample->GetOutput(), single->GetOutput(), 0.0);

  // Half-way in log t between 1 and 2: φ = 1.5 · radius.
  vtkSmartPointer<vtkCurvePropagation> between = run(multi, "Sig", std::sqrt(2.0));
  vtkSmartPointer<vtkCurvePropagation> half = run(withColumns({ 1.5 }, "Sig"), "Sig", -1.0);
  EXPECT_NEAR(
    between->GetOutput()->GetFieldData()->GetArray("PropagationScale")->GetComponent(0, 0),
    std::sqrt(2.0), 1e-12);
  ExpectSameCurves(between->GetOutput(), half->GetOutput(), 1e-6);

  // <Name>AtSimilarityScale wins when no scale is asked for.
  vtkNew<vtkPolyData> modelled;
  modelled->ShallowCopy(multi);
  vtkNew<vtkDoubleArray> perturbed;
  perturbed->DeepCopy(
    withColumns({ 1.5 }, "SigAtSimilarityScale")->GetPointData()->GetArray("SigAtSimilarityScale"));
  modelled->GetPointData()->AddArray(perturbed);
  ExpectSameCurves(run(modelled, "Sig", -1.0)->GetOutput(), half->GetOutput(), 0.0);

  // A scale without <Name>Scales to find it in is an error.
  vtkSmartPointer<vtkCurvePropagation> noScales = run(withColumns({ 1.0, 2.0 }, "Sig"), "Sig", 2.0);
  EXPECT_NE(noScales->GetErrorCode(), 0u);
  EXPECT_EQ(noScales->GetOutput()->GetNumberOfPoints(), 0);
}

// Accepted and rejected suggestions labeled in a cell array: the next suggestions avoid their
// faces and go to the protrusions left; covers and picked suggestions are available.
TEST(CurvePropagation, AvoidsLabeledSuggestions)
{
  vtkSmartPointer<vtkPolyData> mesh = selfsim::test::JackWithRadius();
  vtkSmartPointer<vtkCurvePropagation> first = JackPropagation(mesh);
  ASSERT_EQ(first->GetOutput()->GetNumberOfLines(), 5);
  vtkNew<vtkIdList> cells;
  ASSERT_TRUE(first->GetCoverFaces(-1, cells));
  EXPECT_GT(cells->GetNumberOfIds(), 10);
  EXPECT_FALSE(first->GetCoverFaces(5, cells));
  EXPECT_EQ(cells->GetNumberOfIds(), 0);
  // The covers are an output (port 2): the mesh's cells marked by the cover holding them.
  vtkPolyData* covers = first->GetOutput(2);
  ASSERT_EQ(covers->GetNumberOfCells(), mesh->GetNumberOfCells());
  vtkDataArray* cover = covers->GetCellData()->GetArray("CurveCover");
  ASSERT_NE(cover, nullptr);
  EXPECT_EQ(covers->GetFieldData()->GetArray("CurveCoverCount")->GetComponent(0, 0), 6.0);
  vtkIdType sourceCells = 0;
  for (vtkIdType c = 0; c < cover->GetNumberOfTuples(); ++c)
  {
    sourceCells += cover->GetComponent(c, 0) == -1.0;
    EXPECT_GE(cover->GetComponent(c, 0), -2.0);
    EXPECT_LE(cover->GetComponent(c, 0), 4.0);
  }
  ASSERT_TRUE(vtkCurvePropagation::CoverFaces(covers, -1, cells));
  EXPECT_EQ(cells->GetNumberOfIds(), sourceCells);
  EXPECT_FALSE(vtkCurvePropagation::CoverFaces(mesh, 0, cells)); // not a covers output

  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName("SimilarityLabel");
  labels->SetNumberOfValues(mesh->GetNumberOfCells());
  labels->Fill(0);
  std::set<vtkIdType> labeled;
  std::set<int> decided;
  for (int i : { 0, 1, 2 })
  {
    first->GetCoverFaces(i, cells);
    for (vtkIdType c : *cells)
    {
      labels->SetValue(c, i < 2 ? 1 : 2); // accepted 0 and 1, rejected 2
      labeled.insert(c);
    }
    const vtkIdType start = Lines(first->GetOutput())[static_cast<size_t>(i)].front();
    decided.insert(Protrusion(PointOf(first->GetOutput(), start)));
  }
  vtkNew<vtkIdList> ranks;
  ranks->InsertNextId(2);
  ranks->InsertNextId(0);
  vtkNew<vtkPolyData> picked;
  ASSERT_TRUE(first->GetSuggestions(ranks, picked));
  ASSERT_EQ(picked->GetNumberOfLines(), 2);
  EXPECT_EQ(picked->GetCellData()->GetArray("Rank")->GetComponent(0, 0), 2);
  EXPECT_EQ(PointOf(picked, 0), PointOf(first->GetOutput(), Lines(first->GetOutput())[2].front()));
  ranks->InsertNextId(7);
  EXPECT_FALSE(first->GetSuggestions(ranks, picked));

  vtkNew<vtkPolyData> labeledMesh;
  labeledMesh->ShallowCopy(mesh);
  labeledMesh->GetCellData()->AddArray(labels);
  vtkNew<vtkCurvePropagation> next;
  next->SetInputData(labeledMesh);
  next->SetCurveData(selfsim::test::JackRingPolyline(true));
  next->SetSignatureArrayName("Radius");
  next->SetNumberOfSuggestions(2);
  next->SetAvoidLabelArrayName("SimilarityLabel");
  next->Update();
  ASSERT_EQ(next->GetOutput()->GetNumberOfLines(), 2);
  std::set<int> fresh;
  for (int i = 0; i < 2; ++i)
  {
    next->GetCoverFaces(i, cells);
    for (vtkIdType c : *cells)
    {
      EXPECT_EQ(labeled.count(c), 0u);
    }
    const int part = Protrusion(
      PointOf(next->GetOutput(), Lines(next->GetOutput())[static_cast<size_t>(i)].front()));
    EXPECT_EQ(decided.count(part), 0u) << part;
    EXPECT_NE(part, 0); // the source's
    fresh.insert(part);
  }
  EXPECT_EQ(fresh.size(), 2u);
}

// Bad input: a single point, points far from the surface, faces that do not exist, no
// signature; k beyond what fits comes back short; on an open plane no suggestion is clipped.
TEST(CurvePropagation, BadInput)
{
  vtkSmartPointer<vtkPolyData> mesh = selfsim::test::JackWithRadius();
  auto fails = [&](vtkPolyData* curve, const char* signature = "Radius")
  {
    vtkNew<vtkCurvePropagation> propagation;
    propagation->SetInputData(mesh);
    propagation->SetCurveData(curve);
    propagation->SetSignatureArrayName(signature);
    propagation->Update();
    return propagation->GetErrorCode() != 0 && propagation->GetOutput()->GetNumberOfPoints() == 0;
  };
  vtkNew<vtkPolyData> single;
  vtkNew<vtkPoints> one;
  one->InsertNextPoint(1.0, 0.14, 0.0);
  single->SetPoints(one);
  EXPECT_TRUE(fails(single));
  vtkNew<vtkPolyData> far;
  vtkNew<vtkPoints> farPoints;
  farPoints->InsertNextPoint(10.0, 0.0, 0.0);
  farPoints->InsertNextPoint(10.0, 1.0, 0.0);
  far->SetPoints(farPoints);
  EXPECT_TRUE(fails(far));
  vtkNew<vtkPolyData> badFaces;
  badFaces->DeepCopy(selfsim::test::JackRingPolyline(false));
  vtkNew<vtkIdTypeArray> faceIds;
  faceIds->SetName("FaceId");
  vtkNew<vtkDoubleArray> weights;
  weights->SetName("Barycentric");
  weights->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < badFaces->GetNumberOfPoints(); ++i)
  {
    faceIds->InsertNextValue(i == 3 ? mesh->GetNumberOfCells() : i);
    weights->InsertNextTuple3(0.2, 0.3, 0.5);
  }
  badFaces->GetPointData()->AddArray(faceIds);
  badFaces->GetPointData()->AddArray(weights);
  EXPECT_TRUE(fails(badFaces));
  EXPECT_TRUE(fails(selfsim::test::JackRingPolyline(true), "NoSuchArray"));

  // More than fit: fewer come back, none overlapping.
  vtkSmartPointer<vtkCurvePropagation> many = JackPropagation(mesh, 40);
  ASSERT_EQ(many->GetErrorCode(), 0u);
  const vtkIdType found = many->GetOutput()->GetNumberOfLines();
  EXPECT_GE(found, 5);
  EXPECT_LT(found, 40);
  std::set<vtkIdType> covered;
  vtkNew<vtkIdList> cells;
  for (int i = 0; i < found; ++i)
  {
    many->GetCoverFaces(i, cells);
    for (vtkIdType c : *cells)
    {
      EXPECT_TRUE(covered.insert(c).second);
    }
  }

  // An open plane: a long stripe; every suggestion keeps the stripe's shape (no clipping at
  // the boundary): its consecutive distances equal the source's.
  vtkSmartPointer<vtkPolyData> plane =
    selfsim::test::ToPolyData(selfsim::test::TriangularGrid(2.0, 0.05));
  vtkNew<vtkDoubleArray> field;
  field->SetName("X");
  for (vtkIdType v = 0; v < plane->GetNumberOfPoints(); ++v)
  {
    field->InsertNextValue(PointOf(plane, v).x());
  }
  plane->GetPointData()->AddArray(field);
  vtkNew<vtkPolyData> stripe;
  vtkNew<vtkPoints> stripePoints;
  for (int i = 0; i < 20; ++i)
  {
    stripePoints->InsertNextPoint(-0.3, -0.9 + 0.09 * i, 0.0);
  }
  stripe->SetPoints(stripePoints);
  vtkNew<vtkCurvePropagation> onPlane;
  onPlane->SetInputData(plane);
  onPlane->SetCurveData(stripe);
  onPlane->SetSignatureArrayName("X");
  onPlane->SetNumberOfSuggestions(8);
  onPlane->Update();
  ASSERT_EQ(onPlane->GetErrorCode(), 0u);
  vtkPolyData* out = onPlane->GetOutput();
  vtkPolyData* projected = onPlane->GetOutput(1);
  EXPECT_GE(out->GetNumberOfLines(), 1);
  for (const std::vector<vtkIdType>& line : Lines(out))
  {
    ASSERT_EQ(line.size(), 20u);
    for (size_t i = 0; i + 1 < line.size(); ++i)
    {
      const double length = (PointOf(projected, i + 1) - PointOf(projected, i)).norm();
      EXPECT_NEAR((PointOf(out, line[i + 1]) - PointOf(out, line[i])).norm(), length, 1e-9);
    }
  }
}

// Transfer: onto the source itself the template comes back unchanged; onto a rigidly moved or
// scaled copy of the source it moves the same way; on the jack each ring sits around its
// protrusion.
TEST(CurveGeometryTransfer, RingsOnTheJack)
{
  vtkSmartPointer<vtkPolyData> mesh = selfsim::test::JackWithRadius();
  vtkSmartPointer<vtkCurvePropagation> propagation = JackPropagation(mesh);
  vtkPolyData* source = propagation->GetOutput(1);
  // A torus ring around the +x protrusion: the template's axis z turned to x, moved to x = 1.
  selfsim::TriangleMesh torus = selfsim::test::Torus(24, 8, 0.2, 0.03);
  for (Eigen::Index v = 0; v < torus.Vertices.rows(); ++v)
  {
    const Eigen::Vector3d x = torus.Vertices.row(v).transpose();
    torus.Vertices.row(v) << x.z() + 1.0, x.x(), x.y();
  }
  vtkSmartPointer<vtkPolyData> ring = selfsim::test::ToPolyData(torus);
  for (const int alignment :
    { vtkCurveGeometryTransfer::FirstPointFrame, vtkCurveGeometryTransfer::BestFit })
  {
    SCOPED_TRACE(alignment == vtkCurveGeometryTransfer::BestFit ? "best fit" : "first-point frame");
    auto transfer = [&](vtkPolyData* targets, bool scale)
    {
      vtkNew<vtkCurveGeometryTransfer> filter;
      filter->SetTemplateData(ring);
      filter->SetSourceCurveData(source);
      filter->SetTargetCurvesData(targets);
      filter->SetScaleByLength(scale);
      filter->SetAlignment(alignment);
      filter->Update();
      return vtkSmartPointer<vtkCurveGeometryTransfer>(filter);
    };
    vtkSmartPointer<vtkCurveGeometryTransfer> same = transfer(source, true);
    ASSERT_EQ(same->GetErrorCode(), 0u);
    ASSERT_EQ(same->GetOutput()->GetNumberOfPoints(), ring->GetNumberOfPoints());
    for (vtkIdType p = 0; p < ring->GetNumberOfPoints(); ++p)
    {
      EXPECT_LE((PointOf(same->GetOutput(), p) - PointOf(ring, p)).norm(), 1e-12);
    }
    // Rigidly moved (and, second, scaled ×2 about the origin) copies of the source.
    const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Vector3d t(0.3, -1.0, 2.0);
    for (const bool scaled : { false, true })
    {
      vtkNew<vtkPolyData> moved;
      moved->DeepCopy(source);
      for (vtkIdType p = 0; p < moved->GetNumberOfPoints(); ++p)
      {
        const Eigen::Vector3d x = scaled ? Eigen::Vector3d(2.0 * PointOf(source, p))
                                         : Eigen::Vector3d(R * PointOf(source, p) + t);
        moved->GetPoints()->SetPoint(p, x.data());
        for (const char* name : { "Tangent", "Normal" })
        {
          double v[3];
          source->GetPointData()->GetArray(name)->GetTuple(p, v);
          const Eigen::Vector3d turned = scaled
            ? Eigen::Vector3d(v[0], v[1], v[2])
            : Eigen::Vector3d(R * Eigen::Vector3d(v[0], v[1], v[2]));
          moved->GetPointData()->GetArray(name)->SetTuple(p, turned.data());
        }
      }
      vtkSmartPointer<vtkCurveGeometryTransfer> copy = transfer(moved, scaled);
      ASSERT_EQ(copy->GetErrorCode(), 0u);
      EXPECT_NEAR(copy->GetOutput()->GetFieldData()->GetArray("CurveScales")->GetComponent(0, 0),
        scaled ? 2.0 : 1.0, 1e-12);
      for (vtkIdType p = 0; p < ring->GetNumberOfPoints(); ++p)
      {
        const Eigen::Vector3d expected = scaled ? Eigen::Vector3d(2.0 * PointOf(ring, p))
                                                : Eigen::Vector3d(R * PointOf(ring, p) + t);
        EXPECT_LE((PointOf(copy->GetOutput(), p) - expected).norm(), 1e-9);
      }
    }
    // On the suggestions: each copy circles its protrusion's axis near height 1.
    vtkSmartPointer<vtkCurveGeometryTransfer> rings = transfer(propagation->GetOutput(), false);
    ASSERT_EQ(rings->GetErrorCode(), 0u);
    vtkPolyData* out = rings->GetOutput();
    ASSERT_EQ(out->GetNumberOfPoints(), 5 * ring->GetNumberOfPoints());
    vtkDataArray* index = out->GetCellData()->GetArray("CurveIndex");
    ASSERT_NE(index, nullptr);
    EXPECT_EQ(index->GetComponent(out->GetNumberOfCells() - 1, 0), 4);
    const std::vector<std::vector<vtkIdType>> targets = Lines(propagation->GetOutput());
    for (vtkIdType i = 0; i < 5; ++i)
    {
      Eigen::MatrixXd X(ring->GetNumberOfPoints(), 3);
      for (vtkIdType p = 0; p < ring->GetNumberOfPoints(); ++p)
      {
        X.row(p) = PointOf(out, i * ring->GetNumberOfPoints() + p).transpose();
      }
      const Eigen::RowVector3d centre = X.colwise().mean();
      const int part =
        Protrusion(PointOf(propagation->GetOutput(), targets[static_cast<size_t>(i)].front()));
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      axis[part / 2] = part % 2 ? -1.0 : 1.0;
      const double along = centre.dot(axis.transpose());
      EXPECT_NEAR(along, 1.0, 0.08) << i;
      EXPECT_LE((centre.transpose() - along * axis).norm(), 0.03) << i;
      // The ring's plane is perpendicular to the axis: its smallest principal direction is the
      // axis.
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(
        (X.rowwise() - centre).transpose() * (X.rowwise() - centre));
      EXPECT_GE(std::abs(pca.eigenvectors().col(0).dot(axis)), 0.98) << i;
    }
    // No normals on the targets: refused by the first-point frame, not needed by the best fit.
    vtkNew<vtkPolyData> bare;
    bare->DeepCopy(propagation->GetOutput());
    bare->GetPointData()->RemoveArray("Normal");
    vtkSmartPointer<vtkCurveGeometryTransfer> withoutNormals = transfer(bare, false);
    if (alignment == vtkCurveGeometryTransfer::FirstPointFrame)
    {
      EXPECT_NE(withoutNormals->GetErrorCode(), 0u);
      EXPECT_EQ(withoutNormals->GetOutput()->GetNumberOfPoints(), 0);
    }
    else
    {
      ASSERT_EQ(withoutNormals->GetErrorCode(), 0u);
      ASSERT_EQ(withoutNormals->GetOutput()->GetNumberOfPoints(), out->GetNumberOfPoints());
      for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
      {
        EXPECT_EQ(PointOf(withoutNormals->GetOutput(), p), PointOf(out, p));
      }
      // A target with another number of points cannot be paired.
      vtkNew<vtkPolyData> shorter;
      shorter->DeepCopy(source);
      vtkNew<vtkIdList> part;
      for (vtkIdType p = 0; p < 10; ++p)
      {
        part->InsertNextId(p);
      }
      vtkNew<vtkCellArray> partLines;
      partLines->InsertNextCell(part);
      shorter->SetLines(partLines);
      EXPECT_NE(transfer(shorter, false)->GetErrorCode(), 0u);
    }
  }
}

// Imprinting a straight curve on a plane: the band follows w = (1 − (d/W)²)², the distance is
// the distance to the line, emboss and engrave move points by ±w·Depth along the normal; the
// band does not jump to a parallel sheet closer than W but not connected.
TEST(CurveImprint, BandOnAPlane)
{
  selfsim::TriangleMesh grid = selfsim::test::TriangularGrid(2.0, 0.02);
  selfsim::TriangleMesh sheets;
  sheets.Vertices.resize(2 * grid.Vertices.rows(), 3);
  sheets.Vertices << grid.Vertices, grid.Vertices;
  sheets.Vertices.bottomRows(grid.Vertices.rows()).col(2).setConstant(0.05);
  sheets.Faces.resize(2 * grid.Faces.rows(), 3);
  sheets.Faces << grid.Faces, grid.Faces.array() + static_cast<int>(grid.Vertices.rows());
  vtkSmartPointer<vtkPolyData> mesh = selfsim::test::ToPolyData(sheets);
  const vtkIdType lower = grid.Vertices.rows();
  vtkNew<vtkPolyData> curve;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdList> line;
  for (int i = 0; i <= 20; ++i)
  {
    line->InsertNextId(points->InsertNextPoint(-0.5 + 0.05 * i, 0.1, 0.0));
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(line);
  curve->SetPoints(points);
  curve->SetLines(lines);
  const double width = 0.1, depth = 0.02;
  auto imprint = [&](int mode)
  {
    vtkNew<vtkCurveImprint> filter;
    filter->SetInputData(mesh);
    filter->SetCurvesData(curve);
    filter->SetMode(mode);
    filter->SetBandWidth(width);
    filter->SetDepth(depth);
    filter->Update();
    return vtkSmartPointer<vtkCurveImprint>(filter);
  };
  vtkSmartPointer<vtkCurveImprint> attribute = imprint(vtkCurveImprint::Attribute);
  ASSERT_EQ(attribute->GetErrorCode(), 0u);
  vtkPolyData* out = attribute->GetOutput();
  vtkDataArray* band = out->GetPointData()->GetArray("CurveBand");
  vtkDataArray* distance = out->GetPointData()->GetArray("CurveDistance");
  vtkDataArray* index = out->GetPointData()->GetArray("CurveIndex");
  ASSERT_TRUE(band && distance && index);
  vtkIdType inside = 0;
  for (vtkIdType v = 0; v < mesh->GetNumberOfPoints(); ++v)
  {
    const Eigen::Vector3d x = PointOf(mesh, v);
    EXPECT_EQ(PointOf(out, v), x); // attributes only
    if (v >= lower)
    {
      EXPECT_EQ(band->GetComponent(v, 0), 0.0) << "the upper sheet is not connected";
      EXPECT_EQ(index->GetComponent(v, 0), -1);
      continue;
    }
    const double dx = x.x() < -0.5 ? -0.5 - x.x() : (x.x() > 0.5 ? x.x() - 0.5 : 0.0);
    const double d = std::hypot(dx, x.y() - 0.1);
    const double s = d / width;
    EXPECT_NEAR(band->GetComponent(v, 0), d < width ? (1 - s * s) * (1 - s * s) : 0.0, 1e-12);
    if (d < width)
    {
      EXPECT_NEAR(distance->GetComponent(v, 0), d, 1e-12);
      EXPECT_EQ(index->GetComponent(v, 0), 0);
      ++inside;
    }
  }
  EXPECT_GT(inside, 500);
  EXPECT_EQ(out->GetFieldData()->GetArray("CurveBandPoints")->GetComponent(0, 0), inside);
  // Emboss and engrave: z moves by ±w·depth (the grid's normals are ±z).
  vtkSmartPointer<vtkCurveImprint> emboss = imprint(vtkCurveImprint::Emboss);
  vtkPolyData* up = emboss->GetOutput();
  vtkSmartPointer<vtkCurveImprint> engrave = imprint(vtkCurveImprint::Engrave);
  vtkPolyData* down = engrave->GetOutput();
  for (vtkIdType v = 0; v < lower; ++v)
  {
    const double w = band->GetComponent(v, 0);
    EXPECT_NEAR(std::abs(PointOf(up, v).z()), w * depth, 1e-12);
    EXPECT_NEAR(PointOf(up, v).z(), -PointOf(down, v).z(), 1e-12);
    EXPECT_EQ(PointOf(up, v).head<2>(), PointOf(mesh, v).head<2>());
  }
  // Curves that are not on the mesh: an empty band and a warning, no error.
  vtkNew<vtkPolyData> away;
  away->DeepCopy(curve);
  for (vtkIdType p = 0; p < away->GetNumberOfPoints(); ++p)
  {
    away->GetPoints()->SetPoint(p, 0.0, 0.0, 5.0);
  }
  vtkNew<vtkCurveImprint> none;
  none->SetInputData(mesh);
  none->SetCurvesData(away);
  none->Update();
  EXPECT_EQ(none->GetErrorCode(), 0u);
  EXPECT_EQ(none->GetOutput()->GetFieldData()->GetArray("CurveBandPoints")->GetComponent(0, 0), 0);
}

// PSB hand 181 (shared data, skipped without it): a ring around finger1 with k = 4; at least 3
// suggestions land on distinct other fingers or the thumb, ≥ 80% of their points on it.
TEST(CurvePropagation, RingAroundAPSBFinger)
{
  vtkSmartPointer<vtkPolyData> hand;
  std::map<std::string, std::vector<vtkIdType>> labels;
  if (!selfsim::test::LoadPSB("181", "Hand", hand, labels))
  {
    GTEST_SKIP() << "PSB hand 181 is not in ../shared/data";
  }
  std::vector<std::string> partOfCell(static_cast<size_t>(hand->GetNumberOfCells()));
  for (const auto& [name, cells] : labels)
  {
    for (vtkIdType c : cells)
    {
      partOfCell[static_cast<size_t>(c)] = name;
    }
  }
  // The ring: finger1 cut by the plane through its centroid across its principal axis, the
  // crossing points ordered by angle around the axis, 30 of them.
  const std::vector<vtkIdType>& finger = labels.at("finger1");
  std::set<vtkIdType> fingerPoints;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c : finger)
  {
    hand->GetCellPoints(c, ids);
    fingerPoints.insert(ids->begin(), ids->end());
  }
  Eigen::MatrixXd X(static_cast<Eigen::Index>(fingerPoints.size()), 3);
  Eigen::Index row = 0;
  for (vtkIdType p : fingerPoints)
  {
    X.row(row++) = PointOf(hand, p).transpose();
  }
  const Eigen::Vector3d centre = X.colwise().mean().transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(
    (X.rowwise() - centre.transpose()).transpose() * (X.rowwise() - centre.transpose()));
  const Eigen::Vector3d axis = pca.eigenvectors().col(2);
  const Eigen::Vector3d u = pca.eigenvectors().col(0), w = axis.cross(u);
  std::map<double, Eigen::Vector3d> crossings;
  for (vtkIdType c : finger)
  {
    hand->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d a = PointOf(hand, ids->GetId(k)),
                            b = PointOf(hand, ids->GetId((k + 1) % 3));
      const double da = (a - centre).dot(axis), db = (b - centre).dot(axis);
      if ((da < 0) != (db < 0))
      {
        const Eigen::Vector3d x = a + da / (da - db) * (b - a);
        crossings[std::atan2((x - centre).dot(w), (x - centre).dot(u))] = x;
      }
    }
  }
  ASSERT_GE(crossings.size(), 12u);
  vtkNew<vtkPolyData> ring;
  vtkNew<vtkPoints> ringPoints;
  vtkNew<vtkIdList> line;
  for (int i = 0; i < 30; ++i)
  {
    auto it = crossings.lower_bound(-M_PI + 2 * M_PI * i / 30);
    if (it == crossings.end())
    {
      it = crossings.begin();
    }
    line->InsertNextId(ringPoints->InsertNextPoint(it->second.data()));
  }
  line->InsertNextId(0);
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(line);
  ring->SetPoints(ringPoints);
  ring->SetLines(lines);

  vtkNew<vtkSmoothShapeDiameterSignature> ssds;
  ssds->SetInputData(hand);
  vtkNew<vtkCurvePropagation> propagation;
  propagation->SetInputConnection(ssds->GetOutputPort());
  propagation->SetCurveData(ring);
  propagation->SetNumberOfSuggestions(4);
  propagation->Update();
  ASSERT_EQ(propagation->GetErrorCode(), 0u);
  vtkPolyData* out = propagation->GetOutput();
  vtkDataArray* faces = out->GetPointData()->GetArray("FaceId");
  std::set<std::string> landed;
  int good = 0;
  for (const std::vector<vtkIdType>& curve : Lines(out))
  {
    std::map<std::string, int> count;
    for (size_t i = 0; i + 1 < curve.size(); ++i) // closed: the last id repeats the first
    {
      ++count[partOfCell[static_cast<size_t>(faces->GetComponent(curve[i], 0))]];
    }
    const auto best = std::max_element(
      count.begin(), count.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    const double share = best->second / static_cast<double>(curve.size() - 1);
    std::printf("  %s: %.0f%% of the points\n", best->first.c_str(), 100 * share);
    if (share >= 0.8 && best->first != "finger1" && best->first != "hand" &&
      landed.insert(best->first).second)
    {
      ++good;
    }
  }
  EXPECT_GE(good, 3);

  // Rings on fingers (Figure 2): a torus around the source ring, copied by the best fit, sits
  // centred on every suggestion (measured 0.03–0.04 ring radii; the first-point frame is off
  // by 0.16–0.75 here).
  vtkPolyData* source = propagation->GetOutput(1);
  auto centreOf = [](vtkPolyData* data, const std::vector<vtkIdType>& ids)
  {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (vtkIdType id : ids)
    {
      sum += PointOf(data, id);
    }
    return Eigen::Vector3d(sum / static_cast<double>(ids.size()));
  };
  std::vector<vtkIdType> sourceIds(static_cast<size_t>(source->GetNumberOfPoints()));
  std::iota(sourceIds.begin(), sourceIds.end(), 0);
  const Eigen::Vector3d ringCentre = centreOf(source, sourceIds);
  double radius = 0.0;
  for (vtkIdType id : sourceIds)
  {
    radius += (PointOf(source, id) - ringCentre).norm() / static_cast<double>(sourceIds.size());
  }
  selfsim::TriangleMesh torus = selfsim::test::Torus(24, 8, 1.15 * radius, 0.25 * radius);
  const Eigen::Matrix3d turn =
    Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
  for (Eigen::Index v = 0; v < torus.Vertices.rows(); ++v)
  {
    torus.Vertices.row(v) = (turn * torus.Vertices.row(v).transpose() + ringCentre).transpose();
  }
  vtkNew<vtkCurveGeometryTransfer> transfer;
  transfer->SetTemplateData(selfsim::test::ToPolyData(torus));
  transfer->SetSourceCurveConnection(propagation->GetOutputPort(1));
  transfer->SetTargetCurvesConnection(propagation->GetOutputPort(0));
  transfer->Update();
  ASSERT_EQ(transfer->GetErrorCode(), 0u);
  vtkPolyData* rings = transfer->GetOutput();
  const vtkIdType perRing = static_cast<vtkIdType>(torus.Vertices.rows());
  const std::vector<std::vector<vtkIdType>> curves = Lines(out);
  ASSERT_EQ(rings->GetNumberOfPoints(), perRing * static_cast<vtkIdType>(curves.size()));
  for (size_t c = 0; c < curves.size(); ++c)
  {
    std::vector<vtkIdType> copy(static_cast<size_t>(perRing));
    std::iota(copy.begin(), copy.end(), static_cast<vtkIdType>(c) * perRing);
    const std::vector<vtkIdType> target(curves[c].begin(), curves[c].end() - 1);
    EXPECT_LE((centreOf(rings, copy) - centreOf(out, target)).norm(), 0.1 * radius) << c;
  }
}
