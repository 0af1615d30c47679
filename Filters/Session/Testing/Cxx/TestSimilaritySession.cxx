// SPDX-License-Identifier: GPL-3.0-or-later
// vtkSimilaritySession: the workflow of the studio, the command line and Python in one object.
#include "selfsimTestMeshes.h"
#include "vtkCurvePropagation.h"
#include "vtkSimilarityMap.h"
#include "vtkSimilarityModel.h"
#include "vtkSimilaritySession.h"

#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

namespace
{
using selfsim::test::CellsOf;
using selfsim::test::IdList;

const std::vector<int> Fingers = { 1, 2, 3, 4 }, Toes = { 5, 6, 7, 8 };

vtkSmartPointer<vtkPolyData> Copy(vtkPolyData* mesh)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(mesh);
  return copy;
}

std::vector<double> Scores(vtkPolyData* map)
{
  vtkDataArray* score = map->GetPointData()->GetArray("SimilarityScore");
  std::vector<double> values;
  for (vtkIdType v = 0; v < score->GetNumberOfTuples(); ++v)
  {
    values.push_back(score->GetComponent(v, 0));
  }
  return values;
}
} // namespace

// Scenarios A and B through the session: labels with undo, queries, commit, the model file,
// segments.
TEST(SimilaritySession, ScenariosWithUndoCommitAndModelFile)
{
  static const selfsim::test::Creature creature = selfsim::test::MakeCreature();
  vtkSmartPointer<vtkPolyData> signed_ = selfsim::test::WithSSDS(creature.Mesh);
  vtkNew<vtkSimilaritySession> session;
  session->SetMesh(Copy(signed_));
  EXPECT_EQ(session->Query(), 0); // nothing labeled: no map, no error
  EXPECT_EQ(session->GetSimilarityMap(), nullptr);

  const std::vector<vtkIdType> finger = CellsOf(signed_, creature.Part, 1);
  ASSERT_EQ(session->Label(IdList(finger), 1), static_cast<int>(finger.size()));
  EXPECT_EQ(session->GetNumberOfLabeledCells(1), static_cast<vtkIdType>(finger.size()));
  ASSERT_EQ(session->Query(), 1);
  const std::vector<double> fingerOnly = Scores(session->GetSimilarityMap());
  // One finger finds the fingers and the toes (they look alike), as vtkSimilarityMap does.
  EXPECT_GE(
    std::max(selfsim::test::IoU(session->GetSimilarityMap(), creature.Part, Fingers),
      selfsim::test::IoU(session->GetSimilarityMap(), creature.Part, { 1, 2, 3, 4, 5, 6, 7, 8 })),
    0.85);
  EXPECT_GT(session->GetNumberOfSimilarPoints(), static_cast<vtkIdType>(finger.size()));

  // A toe dissimilar, then undone: exactly the first map again.
  session->Label(IdList(CellsOf(signed_, creature.Part, 5)), 2);
  EXPECT_EQ(session->GetSimilarityMap(), nullptr); // not current any more
  ASSERT_EQ(session->Query(), 1);
  EXPECT_LT(
    selfsim::test::LargestShare(session->GetSimilarityMap(), creature.Part, { 6, 7, 8 }), 0.1);
  EXPECT_EQ(session->GetNumberOfUndoSteps(), 2);
  ASSERT_TRUE(session->Undo());
  EXPECT_EQ(session->GetNumberOfLabeledCells(2), 0);
  ASSERT_EQ(session->Query(), 1);
  EXPECT_EQ(Scores(session->GetSimilarityMap()), fingerOnly);
  session->Label(IdList(CellsOf(signed_, creature.Part, 5)), 2);
  ASSERT_EQ(session->Query(), 1);

  // Segments of the map.
  ASSERT_EQ(session->Segment(), 1);
  EXPECT_GE(session->GetNumberOfSegments(), 4);

  // Commit: the labels start over, the set stays (scenario B keeps the toes out).
  ASSERT_EQ(session->Commit(), 1);
  EXPECT_EQ(session->GetNumberOfCommittedSets(), 1);
  EXPECT_EQ(session->GetNumberOfLabeledCells(1) + session->GetNumberOfLabeledCells(2), 0);
  EXPECT_EQ(session->GetNumberOfUndoSteps(), 0);
  EXPECT_EQ(session->GetSegments(), nullptr);
  session->Label(IdList(CellsOf(signed_, creature.Part, 3)), 1);
  ASSERT_EQ(session->Query(), 1);
  EXPECT_LT(selfsim::test::LargestShare(session->GetSimilarityMap(), creature.Part, Toes), 0.1);
  const std::vector<double> scenarioB = Scores(session->GetSimilarityMap());

  // The model file: a new session on a fresh copy gets the labels and the set back.
  const std::string path = selfsim::test::ScratchFile("session_model.json");
  ASSERT_EQ(session->SaveModel(path.c_str()), 1);
  vtkNew<vtkSimilaritySession> restored;
  restored->SetMesh(Copy(signed_));
  ASSERT_EQ(restored->LoadModel(path.c_str()), 1);
  EXPECT_EQ(restored->GetNumberOfCommittedSets(), 1);
  EXPECT_EQ(restored->GetNumberOfLabeledCells(1), session->GetNumberOfLabeledCells(1));
  EXPECT_EQ(restored->GetModel()->GetNumberOfRegions(), 0); // labels live in the Label array
  ASSERT_EQ(restored->Query(), 1);
  EXPECT_EQ(Scores(restored->GetSimilarityMap()), scenarioB);
  EXPECT_EQ(restored->GetNumberOfUndoSteps(), 1); // loading the labels is one step

  // Committing with the labels kept (the CLI's rounds): the set is added, the labels stay.
  const vtkIdType similarBefore = restored->GetNumberOfLabeledCells(1);
  restored->KeepLabelsOnCommitOn();
  ASSERT_EQ(restored->Commit(), 1);
  EXPECT_EQ(restored->GetNumberOfCommittedSets(), 2);
  EXPECT_EQ(restored->GetNumberOfLabeledCells(1), similarBefore);
  EXPECT_EQ(restored->GetNumberOfUndoSteps(), 0);
  EXPECT_EQ(restored->GetSimilarityMap(), nullptr);
}

// Curve suggestions: accept and reject label the covers (and the source's) as one step each,
// undo takes a decision back, the next suggestions avoid decided faces, export writes files.
TEST(SimilaritySession, SuggestionsAcceptRejectAndExport)
{
  vtkNew<vtkSimilaritySession> session;
  session->SetMesh(Copy(selfsim::test::JackWithRadius()));
  session->SetSignatureArrayName("Radius");
  EXPECT_EQ(session->Suggest(), -1); // no curve yet
  session->SetCurve(selfsim::test::JackRingPolyline(true));
  session->GetPropagation()->SetNumberOfSuggestions(3);
  ASSERT_EQ(session->Suggest(), 3);
  EXPECT_EQ(session->GetDecision(0), vtkSimilaritySession::Undecided);
  vtkNew<vtkIdList> source, first, second;
  vtkPolyData* covers = session->GetPropagation()->GetOutput(2);
  vtkCurvePropagation::CoverFaces(covers, -1, source);
  vtkCurvePropagation::CoverFaces(covers, 0, first);
  vtkCurvePropagation::CoverFaces(covers, 1, second);
  ASSERT_GT(source->GetNumberOfIds(), 0);
  ASSERT_EQ(session->Accept(0), 1);
  ASSERT_EQ(session->Reject(1), 1);
  EXPECT_EQ(session->Accept(7), 0);
  EXPECT_EQ(session->GetDecision(0), vtkSimilaritySession::Accepted);
  EXPECT_EQ(session->GetDecision(1), vtkSimilaritySession::Rejected);
  vtkDataArray* labels = session->GetMesh()->GetCellData()->GetArray("Label");
  ASSERT_NE(labels, nullptr);
  for (vtkIdType c : *source)
  {
    EXPECT_EQ(labels->GetComponent(c, 0), 1.0) << c;
  }
  for (vtkIdType c : *first)
  {
    EXPECT_EQ(labels->GetComponent(c, 0), 1.0) << c;
  }
  for (vtkIdType c : *second)
  {
    EXPECT_EQ(labels->GetComponent(c, 0), 2.0) << c;
  }
  EXPECT_EQ(session->GetNumberOfUndoSteps(), 2);
  ASSERT_TRUE(session->Undo()); // the rejection
  for (vtkIdType c : *second)
  {
    EXPECT_EQ(labels->GetComponent(c, 0), 0.0) << c;
  }
  EXPECT_EQ(session->GetDecision(1), vtkSimilaritySession::Undecided);
  EXPECT_EQ(session->GetDecision(0), vtkSimilaritySession::Accepted);
  // Rejecting again and undoing again leaves it undecided again (the tag of the new step).
  ASSERT_EQ(session->Reject(1), 1);
  ASSERT_TRUE(session->Undo());
  EXPECT_EQ(session->GetDecision(1), vtkSimilaritySession::Undecided);
  vtkNew<vtkPolyData> accepted;
  ASSERT_TRUE(session->GetAcceptedCurves(accepted));
  EXPECT_EQ(accepted->GetNumberOfLines(), 1);

  // A change made elsewhere (a brush stroke) joins the same history.
  vtkNew<vtkIdList> stroke;
  stroke->InsertNextId(0);
  vtkNew<vtkDoubleArray> before;
  before->InsertNextValue(labels->GetComponent(0, 0));
  labels->SetComponent(0, 0, 2.0);
  session->AdoptLabelChange(stroke, before);
  EXPECT_EQ(session->GetNumberOfUndoSteps(), 2);
  {
    // A cell that is not the mesh's is refused and records nothing.
    vtkNew<vtkIdList> outside;
    outside->InsertNextId(labels->GetNumberOfTuples());
    vtkNew<vtkDoubleArray> outsideBefore;
    outsideBefore->InsertNextValue(0.0);
    session->AdoptLabelChange(outside, outsideBefore); // reports an error
    EXPECT_EQ(session->GetNumberOfUndoSteps(), 2);
  }
  ASSERT_TRUE(session->Undo());
  EXPECT_EQ(labels->GetComponent(0, 0), before->GetValue(0));

  // Export: the labeled mesh and the accepted curve.
  const std::string base = selfsim::test::ScratchFile("session_export");
  vtkNew<vtkStringArray> written;
  ASSERT_EQ(session->Export(base.c_str(), written), 2);
  for (vtkIdType i = 0; i < written->GetNumberOfValues(); ++i)
  {
    EXPECT_TRUE(vtksys::SystemTools::FileExists(written->GetValue(i), true))
      << written->GetValue(i);
  }

  // The next suggestions cover no labeled face.
  ASSERT_GE(session->Suggest(), 1);
  EXPECT_EQ(session->GetDecision(0), vtkSimilaritySession::Undecided);
  std::set<vtkIdType> labeled;
  for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
  {
    if (labels->GetComponent(c, 0) != 0.0)
    {
      labeled.insert(c);
    }
  }
  vtkNew<vtkIdList> cover;
  for (int i = 0; i < session->GetNumberOfSuggestions(); ++i)
  {
    vtkCurvePropagation::CoverFaces(session->GetPropagation()->GetOutput(2), i, cover);
    for (vtkIdType c : *cover)
    {
      EXPECT_EQ(labeled.count(c), 0u) << c;
    }
  }
}

TEST(SimilaritySession, ErrorPaths)
{
  vtkNew<vtkSimilaritySession> session;
  EXPECT_EQ(session->Label(IdList({ 0 }), 1), -1); // no mesh
  EXPECT_EQ(session->Export("x"), -1);
  vtkSmartPointer<vtkPolyData> sphere =
    Copy(selfsim::test::ToPolyData(selfsim::test::Icosphere(2)));
  session->SetMesh(sphere);
  EXPECT_EQ(session->Label(IdList({ 0 }), 3), -1);
  EXPECT_EQ(session->Label(IdList({ 100000 }), 1), -1);
  EXPECT_FALSE(session->Undo());
  EXPECT_EQ(session->Commit(), 0);
  EXPECT_EQ(session->Segment(), 0);
  EXPECT_EQ(session->SaveModel(selfsim::test::ScratchFile("none.json").c_str()), 0);
  EXPECT_EQ(session->LoadModel(selfsim::test::ScratchFile("missing.json").c_str()), 0);
  // A label without a signature: the map fails, the session reports no map.
  ASSERT_EQ(session->Label(IdList({ 0, 1 }), 1), 2);
  EXPECT_EQ(session->Query(), 0);
  EXPECT_EQ(session->GetSimilarityMap(), nullptr);
  EXPECT_EQ(session->Accept(0), 0);
  std::ostringstream printed;
  session->Print(printed);
  for (const char* name : { "NumberOfUndoSteps", "Map", "Segments", "NumberOfSuggestions" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }
}
