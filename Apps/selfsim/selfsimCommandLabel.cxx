// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim label train|infer|evaluate: the semantic labeling of segmented meshes (Léon et al.
// 2016, §4): a classifier trained on labeled meshes, the most probable labeling of a new mesh's
// segments, and its accuracy (on a test manifest, or leave-one-out per category).
#include "selfsimApp.h"

#include "vtkMeshReader.h"
#include "vtkSemanticClassifier.h"
#include "vtkSemanticLabelReader.h"
#include "vtkSemanticLabeling.h"

#include <vtkCellData.h>
#include <vtkPolygon.h>
#include <vtkTriangle.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <sys/stat.h>

namespace selfsim
{
namespace app
{
namespace
{
struct ManifestEntry
{
  std::string Mesh, Labels, Category;
};

struct TrainingOptions
{
  std::string Mode = "forest";
  int Trees = -1, Depth = -1;
  bool Geometric = false, ExcludeOwn = false;
  unsigned int Seed = 0;
};

struct LabelOptions
{
  std::string Manifest, Output, Classifier, Mesh, Segments, Csv;
  TrainingOptions Training;
  bool LeaveOneOut = false, Exhaustive = false, Quiet = false;
  double NodeLimit = 0.0, CheckExhaustive = 0.0;
};

bool IsFile(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

std::string FolderOf(const std::string& path)
{
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

// Lines "mesh,labels[,category]"; paths relative to the manifest; '#' comments, blank lines and
// a header line starting with "mesh" skipped. labels: a labels file, or else a cell array of the
// mesh. Category: the third field, else the labels file's folder name.
bool ReadManifest(const std::string& path, std::vector<ManifestEntry>& entries)
{
  std::ifstream in(path);
  if (!in)
  {
    PrintError(path + ": cannot open the manifest");
    return false;
  }
  const std::string folder = FolderOf(path);
  bool first = true; // the first row may be a header
  for (const CsvRow& row : ReadCsvRows(in))
  {
    const std::vector<std::string>& fields = row.Fields;
    const int number = row.Line;
    const bool header = first && !fields.empty() && fields[0] == "mesh";
    first = false;
    if (header)
    {
      continue;
    }
    if (fields.size() < 2 || fields.size() > 3 || fields[0].empty() || fields[1].empty())
    {
      PrintError(
        path + ":" + std::to_string(number) + ": expected 'mesh,labels' or 'mesh,labels,category'");
      return false;
    }
    ManifestEntry entry;
    entry.Mesh = ResolveInFolder(folder, fields[0]);
    const std::string labelsPath = ResolveInFolder(folder, fields[1]);
    entry.Labels = IsFile(labelsPath) ? labelsPath : fields[1];
    if (fields.size() == 3)
    {
      entry.Category = fields[2];
    }
    else if (IsFile(labelsPath))
    {
      const std::string labelsFolder = FolderOf(labelsPath);
      const std::string trimmed = labelsFolder.substr(0, labelsFolder.size() - 1);
      entry.Category = trimmed.substr(trimmed.find_last_of('/') + 1);
    }
    entries.push_back(entry);
  }
  if (entries.empty())
  {
    PrintError(path + ": the manifest lists no mesh");
    return false;
  }
  return true;
}

// The mesh with its ground-truth labels as cell SemanticLabel + field SemanticLabelNames.
vtkSmartPointer<vtkPolyData> ReadLabeled(const ManifestEntry& entry)
{
  vtkNew<vtkMeshReader> reader;
  reader->SetFileName(entry.Mesh.c_str());
  if (IsFile(entry.Labels))
  {
    vtkNew<vtkSemanticLabelReader> labels;
    labels->SetInputConnection(reader->GetOutputPort());
    labels->SetFileName(entry.Labels.c_str());
    if (!Run(labels))
    {
      return nullptr;
    }
    return labels->GetOutput();
  }
  if (!Run(reader))
  {
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
  vtkDataArray* array = mesh->GetCellData()->GetArray(entry.Labels.c_str());
  if (!array)
  {
    PrintError(entry.Mesh + ": '" + entry.Labels +
      "' is neither a labels file nor a cell array of the mesh");
    return nullptr;
  }
  if (entry.Labels != "SemanticLabel")
  {
    vtkSmartPointer<vtkDataArray> copy;
    copy.TakeReference(array->NewInstance());
    copy->DeepCopy(array);
    copy->SetName("SemanticLabel");
    mesh->GetCellData()->AddArray(copy);
  }
  return mesh;
}

void AddTrainingOptions(CLI::App* command, TrainingOptions& options)
{
  vtkNew<vtkSemanticClassifier> defaults;
  command->add_option("--mode", options.Mode, "forest (a random forest) or boosted trees")
    ->check(CLI::IsMember({ "forest", "boosted" }))
    ->capture_default_str();
  command->add_option("--trees", options.Trees,
    "Trees per label (forest) or boosting rounds " + DefaultText(defaults->GetNumberOfTrees()));
  command->add_option(
    "--depth", options.Depth, "Tree depth limit " + DefaultText(defaults->GetMaximumDepth()));
  command->add_flag("--geometric", options.Geometric,
    "Add geometric features: area fraction, shape diameter and shape index moments");
  command->add_flag("--exclude-own", options.ExcludeOwn,
    "A segment's distances to its own label leave its own samples out");
  command->add_option("--seed", options.Seed, "Seed of the samples and the trees (default 0)");
}

void Configure(vtkSemanticClassifier* classifier, const TrainingOptions& options)
{
  classifier->SetMode(options.Mode == "boosted" ? vtkSemanticClassifier::Boosted
                                                : vtkSemanticClassifier::RandomForest);
  if (options.Trees > 0)
  {
    classifier->SetNumberOfTrees(options.Trees);
  }
  if (options.Depth > 0)
  {
    classifier->SetMaximumDepth(options.Depth);
  }
  classifier->SetGeometricFeatures(options.Geometric);
  classifier->SetIncludeOwnSegment(!options.ExcludeOwn);
  classifier->SetSeed(options.Seed);
}

bool AddAll(
  vtkSemanticClassifier* classifier, const std::vector<ManifestEntry>& entries, bool quiet)
{
  for (size_t e = 0; e < entries.size(); ++e)
  {
    if (!quiet)
    {
      std::cerr << "selfsim: measuring " << e + 1 << "/" << entries.size() << " " << entries[e].Mesh
                << "\n";
    }
    vtkSmartPointer<vtkPolyData> mesh = ReadLabeled(entries[e]);
    if (!mesh || !classifier->AddTrainingMesh(mesh, entries[e].Mesh.c_str()))
    {
      return false;
    }
  }
  return true;
}

// A face's area by VTK's own cell measure (0 for cells that are not triangles or polygons).
double CellArea(vtkPolyData* mesh, vtkIdType cell)
{
  vtkCell* shape = mesh->GetCell(cell);
  if (auto* triangle = vtkTriangle::SafeDownCast(shape))
  {
    return triangle->ComputeArea();
  }
  if (auto* polygon = vtkPolygon::SafeDownCast(shape))
  {
    return polygon->ComputeArea();
  }
  return 0.0;
}

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return std::nan("");
  }
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

struct ModelResult
{
  std::string Category, Mesh;
  double Faces = 0.0, Area = 0.0, Seconds = 0.0, TrainingSeconds = 0.0;
  int Segments = 0;
  long long Nodes = 0;
  int Complete = 1, Exhaustive = -1;
};

int Report(const std::vector<ModelResult>& results, const std::string& csv)
{
  std::map<std::string, std::vector<const ModelResult*>> byCategory;
  for (const ModelResult& r : results)
  {
    byCategory[r.Category].push_back(&r);
  }
  std::printf("%-12s %6s %9s %9s %10s %10s %10s %s\n", "category", "models", "faces %", "area %",
    "train s", "infer med", "infer max", "exhaustive");
  double sumFaces = 0.0, sumArea = 0.0;
  std::vector<double> allSeconds;
  for (const auto& entry : byCategory)
  {
    double faces = 0.0, area = 0.0, training = 0.0, slowest = 0.0;
    std::vector<double> seconds;
    int checked = 0, agreed = 0;
    for (const ModelResult* r : entry.second)
    {
      faces += r->Faces;
      area += r->Area;
      training = std::max(training, r->TrainingSeconds);
      seconds.push_back(r->Seconds);
      allSeconds.push_back(r->Seconds);
      slowest = std::max(slowest, r->Seconds);
      checked += r->Exhaustive >= 0;
      agreed += r->Exhaustive == 1;
    }
    const double n = static_cast<double>(entry.second.size());
    sumFaces += faces / n;
    sumArea += area / n;
    std::printf("%-12s %6zu %9.1f %9.1f %10.2f %10.3f %10.3f %d/%d\n", entry.first.c_str(),
      entry.second.size(), faces / n, area / n, training, Median(seconds), slowest, agreed,
      checked);
  }
  const double categories = static_cast<double>(byCategory.size());
  std::printf("%-12s %6zu %9.1f %9.1f %10s %10.3f %10.3f\n", "average", results.size(),
    sumFaces / categories, sumArea / categories, "", Median(allSeconds),
    allSeconds.empty() ? 0.0 : *std::max_element(allSeconds.begin(), allSeconds.end()));
  if (!csv.empty())
  {
    std::ostringstream out;
    out << "category,mesh,segments,face_accuracy,area_accuracy,infer_seconds,train_seconds,"
           "search_nodes,search_complete,exhaustive_agrees\n";
    for (const ModelResult& r : results)
    {
      out << r.Category << "," << r.Mesh << "," << r.Segments << "," << r.Faces << "," << r.Area
          << "," << r.Seconds << "," << r.TrainingSeconds << "," << r.Nodes << "," << r.Complete
          << "," << r.Exhaustive << "\n";
    }
    if (const int failed = WriteTextFile(csv, out.str()))
    {
      return failed;
    }
  }
  return 0;
}

int RunLeaveOneOut(const LabelOptions& options, const std::vector<ManifestEntry>& entries)
{
  std::map<std::string, std::vector<ManifestEntry>> byCategory;
  for (const ManifestEntry& e : entries)
  {
    byCategory[e.Category].push_back(e);
  }
  std::vector<ModelResult> results;
  for (const auto& category : byCategory)
  {
    if (category.second.size() < 2)
    {
      // Nothing to train on when its one model is left out: say so, evaluate the others.
      PrintError("category '" + category.first +
        "' is skipped: leave-one-out needs at least two training meshes per category");
      continue;
    }
    vtkNew<vtkSemanticClassifier> classifier;
    Configure(classifier, options.Training);
    if (!AddAll(classifier, category.second, options.Quiet))
    {
      return 1;
    }
    if (!options.Quiet)
    {
      std::cerr << "selfsim: leave-one-out on " << category.first << " (" << category.second.size()
                << " models)\n";
    }
    if (!classifier->EvaluateLeaveOneOut(options.CheckExhaustive, options.NodeLimit))
    {
      return 1;
    }
    for (int m = 0; m < classifier->GetNumberOfTrainingMeshes(); ++m)
    {
      ModelResult r;
      r.Category = category.first;
      r.Mesh = classifier->GetTrainingMeshName(m);
      r.Faces = classifier->GetLeaveOneOutFaceAccuracy(m);
      r.Area = classifier->GetLeaveOneOutAreaAccuracy(m);
      r.Seconds = classifier->GetLeaveOneOutSeconds(m);
      r.TrainingSeconds = classifier->GetLeaveOneOutTrainingSeconds(m);
      r.Segments = classifier->GetLeaveOneOutSegments(m);
      r.Nodes = classifier->GetLeaveOneOutSearchNodes(m);
      r.Complete = classifier->GetLeaveOneOutSearchComplete(m);
      r.Exhaustive = classifier->GetLeaveOneOutExhaustiveAgrees(m);
      results.push_back(r);
    }
  }
  if (results.empty())
  {
    PrintError("no category was evaluated");
    return 1;
  }
  return Report(results, options.Csv);
}

int RunEvaluate(const LabelOptions& options, const std::vector<ManifestEntry>& entries)
{
  vtkNew<vtkSemanticClassifier> classifier;
  if (!classifier->Read(options.Classifier.c_str()))
  {
    return 1;
  }
  std::vector<ModelResult> results;
  for (const ManifestEntry& entry : entries)
  {
    vtkSmartPointer<vtkPolyData> mesh = ReadLabeled(entry);
    if (!mesh)
    {
      return 1;
    }
    auto* truthNames =
      vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("SemanticLabelNames"));
    vtkDataArray* truth = mesh->GetCellData()->GetArray("SemanticLabel");
    if (!truthNames || !truth)
    {
      PrintError(entry.Mesh + ": no SemanticLabelNames naming the ground-truth labels");
      return 1;
    }
    // The ground truth's labels against the classifier's: none in common is a classifier for
    // another label set (every face would count as wrong); some unknown ones are only warned of.
    std::set<std::string> known, used, unknown;
    for (int l = 0; l < classifier->GetNumberOfLabels(); ++l)
    {
      known.insert(classifier->GetLabelName(l));
    }
    for (vtkIdType c = 0; c < truth->GetNumberOfTuples(); ++c)
    {
      const int t = static_cast<int>(truth->GetComponent(c, 0));
      if (t >= 0 && t < truthNames->GetNumberOfValues())
      {
        used.insert(truthNames->GetValue(t));
      }
    }
    std::string usedList, unknownList;
    for (const std::string& name : used)
    {
      usedList += (usedList.empty() ? "" : ", ") + name;
      if (!known.count(name))
      {
        unknownList += (unknownList.empty() ? "" : ", ") + name;
        unknown.insert(name);
      }
    }
    if (!used.empty() && unknown.size() == used.size())
    {
      std::string knownList;
      for (const std::string& name : known)
      {
        knownList += (knownList.empty() ? "" : ", ") + name;
      }
      PrintError(entry.Mesh + ": none of its labels (" + usedList +
        ") is one of the classifier's (" + knownList +
        "): the classifier was trained for another label set");
      return 1;
    }
    if (!unknown.empty())
    {
      std::fprintf(stderr,
        "selfsim: warning: %s: the classifier does not know the labels %s; "
        "their faces count as wrong\n",
        entry.Mesh.c_str(), unknownList.c_str());
    }
    vtkNew<vtkSemanticLabeling> labeling;
    labeling->SetInputData(mesh);
    labeling->SetClassifier(classifier);
    labeling->SetSegmentArrayName("SemanticLabel");
    labeling->SetSearchNodeLimit(options.NodeLimit);
    const auto start = std::chrono::steady_clock::now();
    if (!Run(labeling))
    {
      return 1;
    }
    ModelResult r;
    r.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.Category = entry.Category;
    r.Mesh = entry.Mesh;
    vtkPolyData* out = labeling->GetOutput();
    vtkDataArray* found = out->GetCellData()->GetArray("SemanticLabel");
    double right = 0.0, total = 0.0, rightArea = 0.0, totalArea = 0.0;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      const int t = static_cast<int>(truth->GetComponent(c, 0));
      const int l = static_cast<int>(found->GetComponent(c, 0));
      if (t < 0 || t >= truthNames->GetNumberOfValues())
      {
        continue; // unlabeled (the labels reader has checked the range)
      }
      const double area = CellArea(out, c);
      const bool ok = l >= 0 && truthNames->GetValue(t) == classifier->GetLabelName(l);
      total += 1.0;
      totalArea += area;
      right += ok;
      rightArea += ok ? area : 0.0;
    }
    r.Faces = total > 0.0 ? 100.0 * right / total : 0.0;
    r.Area = totalArea > 0.0 ? 100.0 * rightArea / totalArea : 0.0;
    r.Nodes = static_cast<long long>(
      out->GetFieldData()->GetArray("SemanticSearchNodes")->GetComponent(0, 0));
    r.Complete =
      static_cast<int>(out->GetFieldData()->GetArray("SemanticSearchComplete")->GetComponent(0, 0));
    r.Segments = static_cast<int>(
      out->GetFieldData()->GetArray("SemanticSegmentProbabilities")->GetNumberOfTuples());
    results.push_back(r);
  }
  return Report(results, options.Csv);
}
} // namespace

Runner AddLabelCommand(CLI::App& parent)
{
  auto options = std::make_shared<LabelOptions>();
  CLI::App* command = parent.add_subcommand(
    "label", "Semantic labeling of segmented meshes: train a classifier, label, evaluate");
  command->require_subcommand(1);

  CLI::App* train = command->add_subcommand("train", "Train a classifier on labeled meshes");
  train
    ->add_option("--manifest", options->Manifest,
      "CSV lines mesh,labels[,category]: labels a labels file (a name line, then its 1-based "
      "face ids) or a cell array of the mesh")
    ->required()
    ->check(CLI::ExistingFile);
  train->add_option("-o,--output", options->Output, "The classifier file (JSON)")->required();
  AddTrainingOptions(train, options->Training);
  train->add_flag("-q,--quiet", options->Quiet, "No progress messages");

  CLI::App* infer = command->add_subcommand("infer", "Label a segmented mesh");
  infer->add_option("MESH", options->Mesh, "Input mesh")->required();
  infer
    ->add_option("--segments", options->Segments,
      "labels:FILE (the segments of a labels file) or the name of a cell array of segment ids")
    ->required();
  infer->add_option("--classifier", options->Classifier, "A classifier file")
    ->required()
    ->check(CLI::ExistingFile);
  infer->add_option("-o,--output", options->Output, "Output mesh (.vtp keeps every array)")
    ->required();
  infer->add_flag("--exhaustive", options->Exhaustive, "Enumerate every labeling");
  infer->add_option("--node-limit", options->NodeLimit, "Stop the search after this many nodes");
  infer->add_flag("-q,--quiet", options->Quiet, "No progress bar, no messages on success");

  CLI::App* evaluate = command->add_subcommand(
    "evaluate", "Accuracy (% of faces and of area labeled as the ground truth) on labeled meshes");
  evaluate->add_option("--manifest", options->Manifest, "CSV lines mesh,labels[,category]")
    ->required()
    ->check(CLI::ExistingFile);
  auto* classifierOption =
    evaluate->add_option("--classifier", options->Classifier, "A classifier file")
      ->check(CLI::ExistingFile);
  evaluate
    ->add_flag("--leave-one-out", options->LeaveOneOut,
      "Per category, label each mesh with a classifier trained on the others")
    ->excludes(classifierOption);
  AddTrainingOptions(evaluate, options->Training);
  evaluate->add_option("--check-exhaustive", options->CheckExhaustive,
    "With --leave-one-out: also enumerate every labeling where |L|^m is at most this, and "
    "report whether the maxima agree");
  evaluate->add_option(
    "--node-limit", options->NodeLimit, "Stop each search after this many nodes");
  evaluate->add_option("--csv", options->Csv, "Also write the per-model results here");
  evaluate->add_flag("-q,--quiet", options->Quiet, "No progress messages");

  return [options, train, infer, evaluate]()
  {
    if (train->parsed())
    {
      std::vector<ManifestEntry> entries;
      if (!ReadManifest(options->Manifest, entries))
      {
        return 2;
      }
      vtkNew<vtkSemanticClassifier> classifier;
      Configure(classifier, options->Training);
      if (!AddAll(classifier, entries, options->Quiet) || !classifier->Train() ||
        !classifier->Write(options->Output.c_str()))
      {
        return 1;
      }
      if (!options->Quiet)
      {
        std::cerr << "selfsim: wrote " << options->Output << " (" << classifier->GetNumberOfLabels()
                  << " labels, " << classifier->GetNumberOfTrainingSegments()
                  << " training segments)\n";
      }
      return 0;
    }
    if (infer->parsed())
    {
      if (!CheckOutputExtension(options->Output))
      {
        return 2;
      }
      vtkNew<vtkSemanticClassifier> classifier;
      if (!classifier->Read(options->Classifier.c_str()))
      {
        return 1;
      }
      vtkNew<vtkMeshReader> reader;
      reader->SetFileName(options->Mesh.c_str());
      vtkNew<vtkSemanticLabelReader> labels;
      vtkNew<vtkSemanticLabeling> labeling;
      labeling->SetClassifier(classifier);
      const std::string prefix = "labels:";
      if (options->Segments.rfind(prefix, 0) == 0)
      {
        labels->SetInputConnection(reader->GetOutputPort());
        labels->SetFileName(options->Segments.substr(prefix.size()).c_str());
        labeling->SetInputConnection(labels->GetOutputPort());
        labeling->SetSegmentArrayName("SemanticLabel");
      }
      else
      {
        labeling->SetInputConnection(reader->GetOutputPort());
        labeling->SetSegmentArrayName(options->Segments.c_str());
      }
      labeling->SetExhaustive(options->Exhaustive);
      labeling->SetSearchNodeLimit(options->NodeLimit);
      ShowProgress(labeling, "label", options->Quiet);
      if (!Run(labeling))
      {
        return 1;
      }
      return WriteMesh(labeling, options->Output, options->Quiet);
    }
    std::vector<ManifestEntry> entries;
    if (!ReadManifest(options->Manifest, entries))
    {
      return 2;
    }
    if (options->LeaveOneOut)
    {
      return RunLeaveOneOut(*options, entries);
    }
    if (options->Classifier.empty())
    {
      PrintError("evaluate needs --classifier FILE or --leave-one-out");
      return 2;
    }
    return RunEvaluate(*options, entries);
  };
}
} // namespace app
} // namespace selfsim
