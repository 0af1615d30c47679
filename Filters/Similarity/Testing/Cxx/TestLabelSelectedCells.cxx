// SPDX-License-Identifier: GPL-3.0-or-later
// vtkLabelSelectedCells: cell-id, point-id and threshold selections, chaining (similar then
// dissimilar), the bundled creature labeled by part as the ParaView plugin test labels it,
// qualifiers, no selection, and the error paths.
#include "selfsimTestMeshes.h"
#include "vtkLabelSelectedCells.h"
#include "vtkMeshReader.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSelection.h>
#include <vtkSelectionNode.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

namespace
{
using selfsim::test::CellsOf;
using selfsim::test::IdList;

vtkSmartPointer<vtkPolyData> Sphere()
{
  return selfsim::test::ToPolyData(selfsim::test::Icosphere(2));
}

// A selection of the given element ids (cells or points).
vtkSmartPointer<vtkSelection> IdSelection(int field, const std::vector<vtkIdType>& ids)
{
  vtkNew<vtkIdTypeArray> list;
  for (vtkIdType id : ids)
  {
    list->InsertNextValue(id);
  }
  vtkNew<vtkSelectionNode> node;
  node->SetFieldType(field);
  node->SetContentType(vtkSelectionNode::INDICES);
  node->SetSelectionList(list);
  auto selection = vtkSmartPointer<vtkSelection>::New();
  selection->AddNode(node);
  return selection;
}

// The points whose array `name` lies in [low, high].
vtkSmartPointer<vtkSelection> PointThreshold(const char* name, double low, double high)
{
  vtkNew<vtkDoubleArray> range;
  range->SetName(name);
  range->SetNumberOfComponents(2);
  range->InsertNextTuple2(low, high);
  vtkNew<vtkSelectionNode> node;
  node->SetFieldType(vtkSelectionNode::POINT);
  node->SetContentType(vtkSelectionNode::THRESHOLDS);
  node->SetSelectionList(range);
  auto selection = vtkSmartPointer<vtkSelection>::New();
  selection->AddNode(node);
  return selection;
}

std::vector<int> Labels(vtkPolyData* mesh, const char* name = "Label")
{
  std::vector<int> labels;
  vtkDataArray* array = mesh->GetCellData()->GetArray(name);
  for (vtkIdType c = 0; array && c < array->GetNumberOfTuples(); ++c)
  {
    labels.push_back(static_cast<int>(array->GetTuple1(c)));
  }
  return labels;
}

vtkIdType Count(vtkPolyData* mesh)
{
  vtkDataArray* count = mesh->GetFieldData()->GetArray("LabeledCellCount");
  return count ? static_cast<vtkIdType>(count->GetTuple1(0)) : -1;
}
} // namespace

TEST(LabelSelectedCells, CellIds)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere();
  vtkNew<vtkLabelSelectedCells> label;
  label->SetInputData(sphere);
  label->SetSelectionData(IdSelection(vtkSelectionNode::CELL, { 0, 5, 7 }));
  label->Update();
  ASSERT_EQ(label->GetErrorCode(), 0u);
  vtkPolyData* output = label->GetOutput();
  const std::vector<int> labels = Labels(output);
  ASSERT_EQ(labels.size(), static_cast<size_t>(sphere->GetNumberOfCells()));
  for (size_t c = 0; c < labels.size(); ++c)
  {
    EXPECT_EQ(labels[c], (c == 0 || c == 5 || c == 7) ? 1 : 0) << "cell " << c;
  }
  EXPECT_EQ(Count(output), 3);
  EXPECT_EQ(output->GetNumberOfPoints(), sphere->GetNumberOfPoints());
  EXPECT_EQ(sphere->GetCellData()->GetArray("Label"), nullptr); // the input is untouched
  EXPECT_STREQ(output->GetCellData()->GetArray("Label")->GetClassName(), "vtkUnsignedCharArray");
}

// Similar first, dissimilar over part of it: the later label wins where they overlap, the
// earlier stays elsewhere; value 0 erases.
TEST(LabelSelectedCells, Chained)
{
  vtkNew<vtkLabelSelectedCells> similar;
  similar->SetInputData(Sphere());
  similar->SetSelectionData(IdSelection(vtkSelectionNode::CELL, { 1, 2, 3 }));
  vtkNew<vtkLabelSelectedCells> dissimilar;
  dissimilar->SetInputConnection(similar->GetOutputPort());
  dissimilar->SetSelectionData(IdSelection(vtkSelectionNode::CELL, { 3, 4 }));
  dissimilar->SetLabelValue(2);
  vtkNew<vtkLabelSelectedCells> erase;
  erase->SetInputConnection(dissimilar->GetOutputPort());
  erase->SetSelectionData(IdSelection(vtkSelectionNode::CELL, { 1 }));
  erase->SetLabelValue(0);
  erase->Update();
  const std::vector<int> labels = Labels(erase->GetOutput());
  EXPECT_EQ(labels[0], 0);
  EXPECT_EQ(labels[1], 0);
  EXPECT_EQ(labels[2], 1);
  EXPECT_EQ(labels[3], 2);
  EXPECT_EQ(labels[4], 2);
  EXPECT_EQ(labels[5], 0);
  EXPECT_EQ(Count(erase->GetOutput()), 1);
  // The clamp of LabelValue.
  erase->SetLabelValue(300);
  EXPECT_EQ(erase->GetLabelValue(), 255);
}

// A point selection labels the faces all of whose points are selected.
TEST(LabelSelectedCells, PointIds)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere();
  vtkNew<vtkIdList> face;
  sphere->GetCellPoints(0, face);
  std::vector<vtkIdType> points(face->begin(), face->end());
  vtkNew<vtkLabelSelectedCells> label;
  label->SetInputData(sphere);
  label->SetSelectionData(IdSelection(vtkSelectionNode::POINT, points));
  label->Update();
  const std::vector<int> labels = Labels(label->GetOutput());
  std::set<vtkIdType> expected;
  for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c)
  {
    sphere->GetCellPoints(c, face);
    bool all = true;
    for (vtkIdType p : *face)
    {
      all &= std::find(points.begin(), points.end(), p) != points.end();
    }
    if (all)
    {
      expected.insert(c);
    }
  }
  ASSERT_EQ(expected.size(), 1u); // only face 0 has all three points
  for (size_t c = 0; c < labels.size(); ++c)
  {
    EXPECT_EQ(labels[c], expected.count(static_cast<vtkIdType>(c)) ? 1 : 0) << "cell " << c;
  }
}

// The bundled creature labeled through threshold selections of its Part array: the same faces
// as labeling by part directly (finger 1 similar, toe 5 dissimilar; the map on such labels is
// tested in TestSimilarityMap and, through ParaView, in paraview.plugin).
TEST(LabelSelectedCells, CreatureByThreshold)
{
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(selfsim::test::DataFile("creature.vtp").c_str());
  reader->Update();
  vtkPolyData* creature = reader->GetOutput();
  ASSERT_GT(creature->GetNumberOfCells(), 0);
  vtkDataArray* partArray = creature->GetPointData()->GetArray("Part");
  ASSERT_NE(partArray, nullptr);
  std::vector<int> part(static_cast<size_t>(creature->GetNumberOfPoints()));
  for (vtkIdType v = 0; v < creature->GetNumberOfPoints(); ++v)
  {
    part[static_cast<size_t>(v)] = static_cast<int>(partArray->GetTuple1(v));
  }

  vtkNew<vtkLabelSelectedCells> finger;
  finger->SetInputData(creature);
  finger->SetSelectionData(PointThreshold("Part", 0.5, 1.5));
  vtkNew<vtkLabelSelectedCells> toe;
  toe->SetInputConnection(finger->GetOutputPort());
  toe->SetSelectionData(PointThreshold("Part", 4.5, 5.5));
  toe->SetLabelValue(2);
  toe->Update();
  ASSERT_EQ(toe->GetErrorCode(), 0u);
  const std::vector<int> labels = Labels(toe->GetOutput());
  const std::vector<vtkIdType> fingerCells = CellsOf(creature, part, 1);
  const std::vector<vtkIdType> toeCells = CellsOf(creature, part, 5);
  ASSERT_GT(fingerCells.size(), 100u);
  ASSERT_GT(toeCells.size(), 100u);
  std::vector<int> expected(labels.size(), 0);
  for (vtkIdType c : fingerCells)
  {
    expected[static_cast<size_t>(c)] = 1;
  }
  for (vtkIdType c : toeCells)
  {
    expected[static_cast<size_t>(c)] = 2;
  }
  EXPECT_EQ(labels, expected);
  EXPECT_EQ(Count(toe->GetOutput()), static_cast<vtkIdType>(toeCells.size()));
}

// No selection: the labels pass (an existing array kept, none made of zeros), with a warning;
// an empty selection likewise.
TEST(LabelSelectedCells, NoSelection)
{
  vtkNew<vtkLabelSelectedCells> first;
  first->SetInputData(Sphere());
  first->SetSelectionData(IdSelection(vtkSelectionNode::CELL, { 2 }));
  vtkNew<vtkLabelSelectedCells> none;
  none->SetInputConnection(first->GetOutputPort());
  none->SetGlobalWarningDisplay(0);
  none->Update();
  EXPECT_EQ(none->GetErrorCode(), 0u);
  std::vector<int> labels = Labels(none->GetOutput());
  ASSERT_FALSE(labels.empty());
  EXPECT_EQ(labels[2], 1);
  EXPECT_EQ(Count(none->GetOutput()), 0);
  none->SetSelectionData(vtkNew<vtkSelection>());
  none->Update();
  labels = Labels(none->GetOutput());
  EXPECT_EQ(labels[2], 1);
  none->SetGlobalWarningDisplay(1);
}

// Qualifiers and odd ids: INVERSE labels every other face, CONTAINING_CELLS every face around
// the selected point, ids beyond the mesh select nothing; the input selection is not changed.
TEST(LabelSelectedCells, QualifiersAndOddIds)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere();
  const vtkIdType faces = sphere->GetNumberOfCells();
  vtkNew<vtkLabelSelectedCells> label;
  label->SetInputData(sphere);
  vtkSmartPointer<vtkSelection> inverse = IdSelection(vtkSelectionNode::CELL, { 0, 1 });
  inverse->GetNode(0)->GetProperties()->Set(vtkSelectionNode::INVERSE(), 1);
  label->SetSelectionData(inverse);
  label->Update();
  std::vector<int> labels = Labels(label->GetOutput());
  EXPECT_EQ(labels[0], 0);
  EXPECT_EQ(labels[1], 0);
  EXPECT_EQ(Count(label->GetOutput()), faces - 2);
  EXPECT_EQ(inverse->GetNumberOfNodes(), 1u);

  vtkSmartPointer<vtkSelection> around = IdSelection(vtkSelectionNode::POINT, { 0 });
  around->GetNode(0)->GetProperties()->Set(vtkSelectionNode::CONTAINING_CELLS(), 1);
  label->SetSelectionData(around);
  label->Update();
  sphere->BuildLinks();
  vtkNew<vtkIdList> ring;
  sphere->GetPointCells(0, ring);
  ASSERT_GE(ring->GetNumberOfIds(), 5);
  EXPECT_EQ(Count(label->GetOutput()), ring->GetNumberOfIds());
  labels = Labels(label->GetOutput());
  for (vtkIdType c : *ring)
  {
    EXPECT_EQ(labels[static_cast<size_t>(c)], 1) << "face " << c;
  }

  label->SetGlobalWarningDisplay(0);
  label->SetSelectionData(IdSelection(vtkSelectionNode::CELL, { 3, faces, faces + 100, -5 }));
  label->Update();
  EXPECT_EQ(label->GetErrorCode(), 0u);
  EXPECT_EQ(Count(label->GetOutput()), 1);
  label->SetSelectionData(IdSelection(vtkSelectionNode::CELL, { faces + 1 }));
  label->Update();
  EXPECT_EQ(label->GetErrorCode(), 0u);
  EXPECT_EQ(Count(label->GetOutput()), 0);
  label->SetGlobalWarningDisplay(1);
}

TEST(LabelSelectedCells, ErrorPaths)
{
  vtkSmartPointer<vtkPolyData> sphere = Sphere();
  vtkNew<vtkLabelSelectedCells> label;
  label->SetGlobalWarningDisplay(0);
  label->SetInputData(sphere);
  label->SetSelectionData(IdSelection(vtkSelectionNode::CELL, { 0 }));
  // No array name.
  label->SetLabelArrayName("");
  label->Update();
  EXPECT_NE(label->GetErrorCode(), 0u);
  EXPECT_EQ(label->GetOutput()->GetNumberOfPoints(), 0); // no half-filled output
  // A label array of several components.
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetName("Label");
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(sphere->GetNumberOfCells());
  vectors->Fill(0.0);
  vtkNew<vtkPolyData> withVectors;
  withVectors->ShallowCopy(sphere);
  withVectors->GetCellData()->AddArray(vectors);
  label->SetInputData(withVectors);
  label->SetLabelArrayName("Label");
  label->Update();
  EXPECT_NE(label->GetErrorCode(), 0u);
  EXPECT_EQ(label->GetOutput()->GetNumberOfCells(), 0);
  // A selection mixing a point node and a cell node; one of rows.
  vtkSmartPointer<vtkSelection> mixed = IdSelection(vtkSelectionNode::CELL, { 0 });
  mixed->AddNode(IdSelection(vtkSelectionNode::POINT, { 0 })->GetNode(0));
  label->SetInputData(sphere);
  label->SetSelectionData(mixed);
  label->Update();
  EXPECT_NE(label->GetErrorCode(), 0u);
  EXPECT_EQ(label->GetOutput()->GetNumberOfCells(), 0);
  label->SetSelectionData(IdSelection(vtkSelectionNode::ROW, { 0 }));
  label->Update();
  EXPECT_NE(label->GetErrorCode(), 0u);
  label->SetGlobalWarningDisplay(1);
  std::ostringstream printed;
  label->Print(printed);
  EXPECT_NE(printed.str().find("LabelValue: 1"), std::string::npos);
}
