// SPDX-License-Identifier: GPL-3.0-or-later
// vtkMeshValidator on real meshes (exact counts), repairs, and every error path.
#include "vtkMeshReader.h"
#include "vtkMeshValidator.h"

#include "selfsimPolyDataConversion.h"
#include "selfsimTestMeshes.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>

using selfsim::test::DataFile;

namespace
{
vtkSmartPointer<vtkPolyData> Read(const std::string& name)
{
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(DataFile(name).c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
  return mesh;
}

long long Field(vtkPolyData* output, const char* name)
{
  vtkDataArray* array = output->GetFieldData()->GetArray(name);
  EXPECT_NE(array, nullptr) << name;
  return array ? static_cast<long long>(array->GetTuple1(0)) : -999;
}

using Counts = std::map<std::string, long long>;

void ExpectCounts(vtkPolyData* output, const Counts& expected, const std::string& mesh)
{
  for (const auto& entry : expected)
  {
    EXPECT_EQ(Field(output, entry.first.c_str()), entry.second) << mesh << ": " << entry.first;
  }
}

/// Runs the validator on data; returns its output (empty on error) and the error code.
vtkSmartPointer<vtkPolyData> Validate(
  vtkPolyData* input, unsigned long* errorCode = nullptr, bool repair = false)
{
  vtkNew<vtkMeshValidator> validator;
  validator->SetInputData(input);
  validator->SetRepair(repair);
  validator->Update();
  if (errorCode)
  {
    *errorCode = validator->GetErrorCode();
  }
  vtkSmartPointer<vtkPolyData> output = validator->GetOutput();
  return output;
}
} // namespace

TEST(MeshValidator, CleanClosedMesh)
{
  auto mesh = Read("human_man.obj");
  auto output = Validate(mesh);
  ExpectCounts(output,
    { { "NumberOfVertices", 6890 }, { "NumberOfFaces", 13776 }, { "NumberOfEdges", 20664 },
      { "NumberOfComponents", 1 }, { "NumberOfBoundaryLoops", 0 }, { "NumberOfBoundaryEdges", 0 },
      { "NumberOfNonManifoldEdges", 0 }, { "NumberOfNonManifoldVertices", 0 },
      { "NumberOfDegenerateFaces", 0 }, { "NumberOfDuplicateVertices", 0 },
      { "NumberOfUnreferencedVertices", 0 }, { "NumberOfInconsistentEdges", 0 },
      { "EulerCharacteristic", 2 }, { "Genus", 0 }, { "OrientationConsistent", 1 },
      { "OutwardOriented", 1 } },
    "human_man");
  // Without repairs the output is the input's structure, untouched.
  EXPECT_EQ(output->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  EXPECT_EQ(output->GetPoints()->GetData(), mesh->GetPoints()->GetData());
  vtkStringArray* report =
    vtkStringArray::SafeDownCast(output->GetFieldData()->GetAbstractArray("ValidationReport"));
  ASSERT_NE(report, nullptr);
  EXPECT_NE(report->GetValue(0).find("genus                       0"), std::string::npos);
}

TEST(MeshValidator, GenusTwoOffFile)
{
  auto output = Validate(Read("joint.off"));
  ExpectCounts(output,
    { { "NumberOfVertices", 221 }, { "NumberOfFaces", 446 }, { "NumberOfComponents", 1 },
      { "EulerCharacteristic", -2 }, { "Genus", 2 }, { "NumberOfBoundaryLoops", 0 } },
    "joint");
}

TEST(MeshValidator, OpenMesh)
{
  auto output = Validate(Read("hand_lowres.obj"));
  ExpectCounts(output,
    { { "NumberOfVertices", 810 }, { "NumberOfFaces", 1602 }, { "NumberOfEdges", 2411 },
      { "NumberOfBoundaryLoops", 1 }, { "NumberOfBoundaryEdges", 16 }, { "EulerCharacteristic", 1 },
      { "Genus", 0 }, { "NumberOfNonManifoldEdges", 0 } },
    "hand_lowres");
}

TEST(MeshValidator, TriangleStripsGiveTheSameReport)
{
  auto strips = Read("hand_lowres_strips.vtp");
  ASSERT_EQ(strips->GetNumberOfStrips(), 340);
  ASSERT_EQ(strips->GetNumberOfPolys(), 0);
  auto output = Validate(strips);
  ExpectCounts(output,
    { { "NumberOfVertices", 810 }, { "NumberOfFaces", 1602 }, { "NumberOfEdges", 2411 },
      { "NumberOfBoundaryLoops", 1 }, { "NumberOfBoundaryEdges", 16 }, { "EulerCharacteristic", 1 },
      { "Genus", 0 }, { "OrientationConsistent", 1 }, { "OutwardOriented", 1 } },
    "hand_lowres_strips");
  // Repairing expands the strips into triangles that keep their strip's cell data.
  vtkNew<vtkIdTypeArray> stripIds;
  stripIds->SetName("StripId");
  for (vtkIdType c = 0; c < strips->GetNumberOfCells(); ++c)
  {
    stripIds->InsertNextValue(c);
  }
  strips->GetCellData()->AddArray(stripIds);
  auto repaired = Validate(strips, nullptr, true);
  EXPECT_EQ(repaired->GetNumberOfPolys(), 1602);
  EXPECT_EQ(repaired->GetNumberOfStrips(), 0);
  vtkDataArray* ids = repaired->GetCellData()->GetArray("StripId");
  ASSERT_NE(ids, nullptr);
  EXPECT_EQ(ids->GetRange()[1], 339);
}

// The studio's quick-start creature (marching cubes: closed, inward-wound like every
// marching-cubes surface here) with its Part array.
TEST(MeshValidator, BundledCreature)
{
  auto mesh = Read("creature.vtp");
  ASSERT_NE(mesh->GetPointData()->GetArray("Part"), nullptr);
  EXPECT_EQ(mesh->GetPointData()->GetArray("Part")->GetRange()[1], 8);
  auto output = Validate(mesh);
  ExpectCounts(output,
    { { "NumberOfVertices", 18630 }, { "NumberOfFaces", 37256 }, { "NumberOfComponents", 1 },
      { "EulerCharacteristic", 2 }, { "Genus", 0 }, { "NumberOfBoundaryLoops", 0 },
      { "NumberOfNonManifoldEdges", 0 }, { "OrientationConsistent", 1 } },
    "creature");
}

TEST(MeshValidator, MultiComponentMesh)
{
  auto output = Validate(Read("footbones.ply"));
  ExpectCounts(output,
    { { "NumberOfVertices", 2154 }, { "NumberOfFaces", 4204 }, { "NumberOfComponents", 26 },
      { "EulerCharacteristic", 52 }, { "Genus", 0 }, { "NumberOfBoundaryLoops", 0 } },
    "footbones");
}

TEST(MeshValidator, KeepLargestComponent)
{
  // The 26 foot bones: only the one with the most faces is kept, the others are removed with
  // their points, and the result is one closed component.
  vtkSmartPointer<vtkPolyData> bones = Read("footbones.ply");
  vtkNew<vtkMeshValidator> validator;
  validator->SetInputData(bones);
  validator->SetRepair(true);
  validator->KeepLargestComponentOn();
  validator->Update();
  ASSERT_EQ(validator->GetErrorCode(), 0u);
  vtkPolyData* output = validator->GetOutput();
  EXPECT_EQ(Field(output, "NumberOfRemovedComponents"), 25);
  auto again = Validate(output);
  ExpectCounts(again,
    { { "NumberOfComponents", 1 }, { "NumberOfBoundaryLoops", 0 },
      { "NumberOfUnreferencedVertices", 0 } },
    "largest foot bone");
  // It has the most faces: every other component is smaller (a validator per component would
  // say so; here: at least 1/26 of the faces, at most all but 25 triangles).
  EXPECT_GE(output->GetNumberOfPolys(), 4204 / 26);
  EXPECT_LE(output->GetNumberOfPolys(), 4204 - 25);
  // Alone (no other repair), the dropped components' points go too; nothing else changes.
  vtkNew<vtkMeshValidator> alone;
  alone->SetInputData(bones);
  alone->KeepLargestComponentOn();
  alone->Update();
  ASSERT_EQ(alone->GetErrorCode(), 0u);
  EXPECT_EQ(alone->GetOutput()->GetNumberOfPolys(), output->GetNumberOfPolys());
  ExpectCounts(Validate(alone->GetOutput()),
    { { "NumberOfComponents", 1 }, { "NumberOfUnreferencedVertices", 0 } }, "largest alone");
  // Off by default and not part of SetRepair().
  vtkNew<vtkMeshValidator> plain;
  plain->SetRepair(true);
  EXPECT_FALSE(plain->GetKeepLargestComponent());
}

TEST(MeshValidator, NonManifoldMesh)
{
  auto output = Validate(Read("nonmanifold_tetrahedra.off"));
  ExpectCounts(output,
    { { "NumberOfVertices", 9 }, { "NumberOfFaces", 12 }, { "NumberOfEdges", 17 },
      { "NumberOfComponents", 1 }, { "NumberOfNonManifoldEdges", 1 },
      { "NumberOfNonManifoldVertices", 3 }, { "EulerCharacteristic", 4 }, { "Genus", -1 },
      { "NumberOfBoundaryLoops", 0 } },
    "nonmanifold");
}

TEST(MeshValidator, RepairsDuplicatesUnreferencedDegenerateAndOrientation)
{
  // The unit sphere, every face reversed, plus: a duplicate of point 0 used by one face in
  // place of 0, an unreferenced point, and a zero-area face.
  selfsim::TriangleMesh sphere = selfsim::test::Icosphere(2);
  const int n = sphere.NumberOfVertices();
  sphere.Faces.col(1).swap(sphere.Faces.col(2));
  vtkSmartPointer<vtkPolyData> input = selfsim::test::ToPolyData(sphere);
  double p0[3];
  input->GetPoint(0, p0);
  input->GetPoints()->InsertNextPoint(p0);            // n: duplicate of 0
  input->GetPoints()->InsertNextPoint(7.0, 7.0, 7.0); // n + 1: unreferenced
  double p1[3], p2[3];
  input->GetPoint(1, p1);
  input->GetPoint(2, p2);
  input->GetPoints()->InsertNextPoint(0.5 * (p1[0] + p2[0]), 0.5 * (p1[1] + p2[1]),
    0.5 * (p1[2] + p2[2])); // n + 2: on segment 1-2
  vtkCellArray* polys = input->GetPolys();
  // Replace point 0 by its duplicate in the first face that uses it.
  vtkNew<vtkCellArray> edited;
  bool replaced = false;
  vtkIdType count;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    vtkIdType copy[3] = { ids[0], ids[1], ids[2] };
    for (auto& id : copy)
    {
      if (id == 0 && !replaced)
      {
        id = n;
        replaced = true;
      }
    }
    edited->InsertNextCell(3, copy);
  }
  const vtkIdType sliver[3] = { 1, 2, n + 2 };
  edited->InsertNextCell(3, sliver);
  input->SetPolys(edited);
  vtkNew<vtkFloatArray> marker;
  marker->SetName("Marker");
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    marker->InsertNextValue(static_cast<float>(p));
  }
  input->GetPointData()->AddArray(marker);

  auto report = Validate(input);
  ExpectCounts(report,
    { { "NumberOfVertices", n + 3 }, { "NumberOfDuplicateVertices", 1 },
      { "NumberOfNearDuplicateVertices", 1 }, { "NumberOfUnreferencedVertices", 1 },
      { "NumberOfDegenerateFaces", 1 }, { "NumberOfBoundaryLoops", 2 } },
    "damaged sphere");

  vtkNew<vtkMeshValidator> validator;
  validator->SetInputData(input);
  validator->SetRepair(true);
  validator->PassInputIdsOn();
  validator->Update();
  vtkPolyData* repaired = validator->GetOutput();
  // The duplicate is merged, the sliver removed, and then both n + 1 and n + 2 are unused.
  EXPECT_EQ(repaired->GetNumberOfPoints(), n);
  ExpectCounts(repaired,
    { { "NumberOfMergedVertices", 1 }, { "NumberOfRemovedVertices", 3 },
      { "NumberOfRemovedFaces", 1 }, { "NumberOfFlippedFaces", sphere.NumberOfFaces() } },
    "repair");
  // Validating the repaired mesh finds nothing left to repair.
  auto again = Validate(repaired);
  ExpectCounts(again,
    { { "NumberOfDuplicateVertices", 0 }, { "NumberOfUnreferencedVertices", 0 },
      { "NumberOfDegenerateFaces", 0 }, { "OrientationConsistent", 1 }, { "OutwardOriented", 1 },
      { "Genus", 0 }, { "NumberOfFaces", sphere.NumberOfFaces() } },
    "repaired sphere");
  // Point data follows the points; InputPointIds maps back.
  vtkDataArray* markers = repaired->GetPointData()->GetArray("Marker");
  vtkDataArray* inputIds = repaired->GetPointData()->GetArray("InputPointIds");
  ASSERT_NE(markers, nullptr);
  ASSERT_NE(inputIds, nullptr);
  for (vtkIdType p = 0; p < repaired->GetNumberOfPoints(); ++p)
  {
    EXPECT_EQ(markers->GetTuple1(p), inputIds->GetTuple1(p));
  }
  ASSERT_NE(repaired->GetCellData()->GetArray("InputCellIds"), nullptr);
  // The input was not modified.
  EXPECT_EQ(input->GetNumberOfPoints(), n + 3);
  EXPECT_EQ(input->GetNumberOfPolys(), sphere.NumberOfFaces() + 1);
}

TEST(MeshValidator, InwardClosedMeshIsReported)
{
  selfsim::TriangleMesh sphere = selfsim::test::Icosphere(2);
  sphere.Faces.col(1).swap(sphere.Faces.col(2));
  auto report = Validate(selfsim::test::ToPolyData(sphere));
  ExpectCounts(report, { { "OrientationConsistent", 1 }, { "OutwardOriented", 0 } }, "inward");
  auto repaired = Validate(selfsim::test::ToPolyData(sphere), nullptr, true);
  ExpectCounts(repaired, { { "NumberOfFlippedFaces", sphere.NumberOfFaces() } }, "turned");
  auto again = Validate(repaired);
  ExpectCounts(again, { { "OutwardOriented", 1 } }, "outward");
}

TEST(MeshValidator, NearDuplicatesWithinTolerance)
{
  selfsim::TriangleMesh grid = selfsim::test::Grid(4);
  vtkSmartPointer<vtkPolyData> input = selfsim::test::ToPolyData(grid);
  double p[3];
  input->GetPoint(6, p);
  input->GetPoints()->InsertNextPoint(p[0] + 1e-9, p[1], p[2]);
  const vtkIdType face[3] = { 6, 7, 25 }; // uses the near duplicate
  input->GetPolys()->InsertNextCell(3, face);
  auto report = Validate(input);
  ExpectCounts(report,
    { { "NumberOfDuplicateVertices", 0 }, { "NumberOfNearDuplicateVertices", 1 } },
    "near duplicate");
  vtkNew<vtkMeshValidator> merge;
  merge->SetInputData(input);
  merge->MergeDuplicatePointsOn();
  merge->Update();
  EXPECT_EQ(merge->GetOutput()->GetNumberOfPoints(), 25);
  // The face 6-7-25 collapsed onto 6-7-6 and is removed.
  EXPECT_EQ(merge->GetOutput()->GetNumberOfPolys(), 32);
  merge->SetDuplicateTolerance(0.0);
  merge->Update();
  EXPECT_EQ(merge->GetOutput()->GetNumberOfPoints(), 26);
}

TEST(MeshValidator, QuadsAreTriangulated)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  points->InsertNextPoint(0.5, 0.3, 0); // makes the pentagon below non-convex
  points->InsertNextPoint(0, 1, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType pentagon[5] = { 0, 1, 2, 3, 4 };
  polys->InsertNextCell(5, pentagon);
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetPolys(polys);
  vtkNew<vtkMeshValidator> validator;
  validator->SetInputData(input);
  validator->RemoveDegenerateFacesOn();
  validator->Update();
  vtkPolyData* output = validator->GetOutput();
  EXPECT_EQ(Field(output, "NumberOfFaces"), 3);
  EXPECT_EQ(Field(output, "NumberOfDegenerateFaces"), 0);
  EXPECT_EQ(Field(output, "NumberOfBoundaryLoops"), 1);
  EXPECT_EQ(Field(output, "OrientationConsistent"), 1);
  EXPECT_EQ(output->GetNumberOfPolys(), 3);
}

// --- Error paths: a clear error, an error code, and no output. --------------------------------

TEST(MeshValidatorErrors, EmptyInput)
{
  vtkNew<vtkPolyData> empty;
  unsigned long code = 0;
  auto output = Validate(empty, &code);
  EXPECT_EQ(code, static_cast<unsigned long>(vtkMeshValidator::EmptyInputError));
  EXPECT_EQ(output->GetNumberOfPoints(), 0);
  EXPECT_EQ(output->GetFieldData()->GetNumberOfArrays(), 0);
}

TEST(MeshValidatorErrors, NaNCoordinates)
{
  vtkSmartPointer<vtkPolyData> input = selfsim::test::ToPolyData(selfsim::test::Grid(3));
  input->GetPoints()->SetPoint(5, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  unsigned long code = 0;
  auto output = Validate(input, &code, true);
  EXPECT_EQ(code, static_cast<unsigned long>(vtkMeshValidator::NonFiniteCoordinatesError));
  EXPECT_EQ(output->GetNumberOfPoints(), 0);
  EXPECT_EQ(output->GetFieldData()->GetNumberOfArrays(), 0);
}

TEST(MeshValidatorErrors, RepeatedPointIds)
{
  vtkSmartPointer<vtkPolyData> input = selfsim::test::ToPolyData(selfsim::test::Grid(3));
  const vtkIdType bad[4] = { 0, 1, 1, 5 };
  input->GetPolys()->InsertNextCell(4, bad);
  unsigned long code = 0;
  auto output = Validate(input, &code);
  EXPECT_EQ(code, static_cast<unsigned long>(vtkMeshValidator::RepeatedPointIdsError));
  EXPECT_EQ(output->GetNumberOfPoints(), 0);
  // With RemoveDegenerateFaces the cell is dropped instead.
  vtkNew<vtkMeshValidator> validator;
  validator->SetInputData(input);
  validator->RemoveDegenerateFacesOn();
  validator->Update();
  EXPECT_EQ(validator->GetErrorCode(), 0u);
  EXPECT_EQ(validator->GetOutput()->GetNumberOfPolys(), 18);
  EXPECT_EQ(Field(validator->GetOutput(), "NumberOfRemovedFaces"), 1);
}

TEST(MeshValidatorErrors, LinesOnly)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[3] = { 0, 1, 2 };
  lines->InsertNextCell(3, line);
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetLines(lines);
  unsigned long code = 0;
  auto output = Validate(input, &code);
  EXPECT_EQ(code, static_cast<unsigned long>(vtkMeshValidator::NoPolygonsError));
  EXPECT_EQ(output->GetNumberOfPoints(), 0);
}

TEST(MeshValidatorErrors, InvalidPointIds)
{
  vtkSmartPointer<vtkPolyData> input = selfsim::test::ToPolyData(selfsim::test::Grid(2));
  const vtkIdType bad[3] = { 0, 1, 99 };
  input->GetPolys()->InsertNextCell(3, bad);
  unsigned long code = 0;
  auto output = Validate(input, &code);
  EXPECT_EQ(code, static_cast<unsigned long>(vtkMeshValidator::InvalidPointIdsError));
  EXPECT_EQ(output->GetNumberOfPoints(), 0);
}

// More points than the kernels' 32-bit indices allow: refused before the points are read (the
// array below is allocated but never touched, so the test stays light).
TEST(MeshValidatorErrors, TooLarge)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(selfsim::MaximumVertices) + 1);
  vtkNew<vtkCellArray> polys;
  const vtkIdType triangle[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, triangle);
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetPolys(polys);
  selfsim::TriangleMesh mesh;
  const selfsim::ConversionResult result = selfsim::PolyDataToTriangleMesh(input, false, mesh);
  EXPECT_EQ(result.Status, selfsim::ConversionStatus::TooLarge);
  EXPECT_NE(result.Message.find("too large"), std::string::npos) << result.Message;
  EXPECT_EQ(mesh.Vertices.rows(), 0);
  EXPECT_EQ(selfsim::ErrorCodeFor(result.Status),
    static_cast<unsigned long>(vtkMeshValidator::TooLargeError));
}

TEST(MeshValidator, ParametersAreClampedAndPrinted)
{
  vtkNew<vtkMeshValidator> validator;
  validator->SetDuplicateTolerance(5.0);
  EXPECT_EQ(validator->GetDuplicateTolerance(), 1.0);
  validator->SetDegenerateAreaTolerance(-1.0);
  EXPECT_EQ(validator->GetDegenerateAreaTolerance(), 0.0);
  std::ostringstream printed;
  validator->Print(printed);
  for (const char* name : { "DegenerateAreaTolerance", "DuplicateTolerance",
         "RemoveUnreferencedPoints", "MergeDuplicatePoints", "RemoveDegenerateFaces",
         "MakeOrientationConsistent", "PassInputIds" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }
}
