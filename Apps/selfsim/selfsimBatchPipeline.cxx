// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim batch: the manifest, the pipeline, one subject's run and record, the cohort reduction.
#include "selfsimApp.h"
#include "selfsimBatch.h"

#include "selfsimError.h"
#include "selfsimFiles.h"

#include <vtkCallbackCommand.h>
#include <vtkCohortReduction.h>
#include <vtkDataArray.h>
#include <vtkDescriptorReduction.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkFreeSurferAnnotationReader.h>
#include <vtkFreeSurferMorphometryReader.h>
#include <vtkGIfTIDataReader.h>
#include <vtkHeatKernelSignature.h>
#include <vtkLaplaceBeltramiEigenpairs.h>
#include <vtkMeshReader.h>
#include <vtkMeshValidator.h>
#include <vtkMeshWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkShapeDiameterFunction.h>
#include <vtkSmartPointer.h>
#include <vtkSmoothShapeDiameterSignature.h>
#include <vtkWaveKernelSignature.h>
#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <cstdint>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace selfsim
{
namespace batch
{
namespace
{

bool IsSafeId(const std::string& id)
{
  if (id.empty() || id[0] == '.')
  {
    return false;
  }
  for (char c : id)
  {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
    {
      return false;
    }
  }
  return true;
}

std::string Fnv1a(const std::string& text)
{
  std::uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : text)
  {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  std::ostringstream out;
  out << std::hex << hash;
  return out.str();
}

// The options each step accepts, with their JSON types.
const std::map<std::string, std::map<std::string, nlohmann::json::value_t>>& StepOptions()
{
  using t = nlohmann::json::value_t;
  static const std::map<std::string, std::map<std::string, t>> options = {
    { "sdf", { { "rays", t::number_unsigned }, { "cone", t::number_float } } },
    { "ssds",
      { { "rays", t::number_unsigned }, { "cone", t::number_float },
        { "scales", t::number_unsigned } } },
    { "eigen", { { "eigenpairs", t::number_unsigned } } },
    { "hks", { { "eigenpairs", t::number_unsigned }, { "scales", t::number_unsigned } } },
    { "wks", { { "eigenpairs", t::number_unsigned }, { "scales", t::number_unsigned } } },
  };
  return options;
}

bool TypeMatches(const nlohmann::json& value, nlohmann::json::value_t type)
{
  if (type == nlohmann::json::value_t::number_float)
  {
    return value.is_number();
  }
  if (type == nlohmann::json::value_t::number_unsigned)
  {
    return value.is_number_integer() && value.get<long long>() > 0;
  }
  return value.type() == type;
}

// Collects the error messages of the algorithms it observes (instead of printing them).
struct ErrorCollector
{
  std::string Messages;
  static void Collect(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ErrorCollector*>(clientData);
    const std::string message = app::DiagnosticText(static_cast<const char*>(callData));
    if (message.find("returned failure") == std::string::npos)
    {
      self->Messages += (self->Messages.empty() ? "" : "; ") + message;
    }
  }
};

struct Observed
{
  ErrorCollector Errors;
  vtkNew<vtkCallbackCommand> OnError;
  vtkNew<vtkCallbackCommand> OnProgress;
  std::function<void()> Poll;

  static void Progress(vtkObject*, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<Observed*>(clientData);
    if (self->Poll)
    {
      self->Poll();
    }
  }

  explicit Observed(std::function<void()> poll)
    : Poll(std::move(poll))
  {
    this->OnError->SetCallback(&ErrorCollector::Collect);
    this->OnError->SetClientData(&this->Errors);
    this->OnProgress->SetCallback(&Observed::Progress);
    this->OnProgress->SetClientData(this);
  }

  // Updates algorithm; throws with what it said when it fails.
  void Run(vtkAlgorithm* algorithm, const std::string& what)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this->OnError);
    algorithm->AddObserver(vtkCommand::ProgressEvent, this->OnProgress);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->OnError);
    this->Errors.Messages.clear();
    const int ok = algorithm->GetExecutive()->Update();
    if (!ok || algorithm->GetErrorCode() != vtkErrorCode::NoError)
    {
      throw Error(what + ": " +
        (this->Errors.Messages.empty() ? std::string("failed") : this->Errors.Messages));
    }
  }
};

// nlohmann writes NaN and infinities as null: read null back as NaN.
double Number(const nlohmann::json& value)
{
  return value.is_null() ? std::numeric_limits<double>::quiet_NaN() : value.get<double>();
}

// What a subject's outputs are made from: its manifest row and each input file's size and
// modification time. A record made from other inputs is not complete.
std::string InputStamp(const Subject& subject)
{
  std::ostringstream stamp;
  auto file = [&stamp](const std::string& path)
  {
    struct stat info;
    stamp << path << '\n';
    if (::stat(path.c_str(), &info) == 0)
    {
      stamp << info.st_size << ' ' << info.st_mtim.tv_sec << '.' << info.st_mtim.tv_nsec << '\n';
    }
  };
  stamp << subject.Id << '\n';
  file(subject.Mesh);
  for (const auto& data : subject.Data)
  {
    stamp << data.first << '\n';
    file(data.second);
  }
  return Fnv1a(stamp.str());
}

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

vtkSmartPointer<vtkAlgorithm> MakeStep(const Step& step)
{
  const nlohmann::json& o = step.Options;
  if (step.Name == "sdf" || step.Name == "ssds")
  {
    vtkSmartPointer<vtkShapeDiameterFunction> sdf;
    vtkSmartPointer<vtkAlgorithm> result;
    if (step.Name == "sdf")
    {
      sdf = vtkSmartPointer<vtkShapeDiameterFunction>::New();
      result = sdf;
    }
    else
    {
      auto ssds = vtkSmartPointer<vtkSmoothShapeDiameterSignature>::New();
      if (o.contains("scales"))
      {
        ssds->SetNumberOfScales(o["scales"].get<int>());
      }
      sdf = ssds->GetShapeDiameterFunction();
      result = ssds;
    }
    if (o.contains("rays"))
    {
      sdf->SetNumberOfRays(o["rays"].get<int>());
    }
    if (o.contains("cone"))
    {
      sdf->SetConeAngle(o["cone"].get<double>());
    }
    return result;
  }
  if (step.Name == "eigen")
  {
    auto eigen = vtkSmartPointer<vtkLaplaceBeltramiEigenpairs>::New();
    if (o.contains("eigenpairs"))
    {
      eigen->SetNumberOfEigenpairs(o["eigenpairs"].get<int>());
    }
    return eigen;
  }
  vtkSmartPointer<vtkSpectralSignature> spectral;
  if (step.Name == "hks")
  {
    spectral = vtkSmartPointer<vtkHeatKernelSignature>::New();
  }
  else
  {
    spectral = vtkSmartPointer<vtkWaveKernelSignature>::New();
  }
  if (o.contains("eigenpairs"))
  {
    spectral->GetEigenpairs()->SetNumberOfEigenpairs(o["eigenpairs"].get<int>());
  }
  if (o.contains("scales"))
  {
    spectral->SetNumberOfScales(o["scales"].get<int>());
  }
  return spectral;
}

long long FileSize(const std::string& path)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  return in ? static_cast<long long>(in.tellg()) : -1;
}

void WriteStepFile(vtkPolyData* mesh, const std::string& folder, const std::string& relative,
  Record& record, Observed& observed)
{
  vtkNew<vtkMeshWriter> writer;
  writer->SetInputData(mesh);
  const std::string path = folder + "/" + relative;
  writer->SetFileName(path.c_str());
  writer->AddObserver(vtkCommand::ErrorEvent, observed.OnError);
  observed.Errors.Messages.clear();
  if (writer->Write() == 0 || writer->GetErrorCode() != vtkErrorCode::NoError)
  {
    throw Error("writing " + relative + ": " + observed.Errors.Messages);
  }
  record.Outputs.emplace_back(relative, FileSize(path));
}

} // namespace

std::vector<Subject> ReadManifest(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw Error("cannot read the manifest " + path);
  }
  if (in.peek() == 0xEF) // a UTF-8 byte order mark (spreadsheets write one)
  {
    char bom[3];
    in.read(bom, 3);
    if (!(bom[1] == static_cast<char>(0xBB) && bom[2] == static_cast<char>(0xBF)))
    {
      in.seekg(0);
    }
  }
  const std::vector<app::CsvRow> rows = app::ReadCsvRows(in);
  if (rows.empty() || rows[0].Fields.size() < 2 || rows[0].Fields[0] != "subject" ||
    rows[0].Fields[1] != "mesh")
  {
    throw Error(path + ": the first line must be the header subject,mesh[,ARRAY…]");
  }
  const std::vector<std::string>& header = rows[0].Fields;
  std::set<std::string> names(header.begin() + 2, header.end());
  if (names.size() != header.size() - 2)
  {
    throw Error(path + ": two data columns have the same name");
  }
  const std::string folder = vtksys::SystemTools::GetFilenamePath(path);
  std::vector<Subject> subjects;
  std::set<std::string> ids;
  for (size_t r = 1; r < rows.size(); ++r)
  {
    const app::CsvRow& row = rows[r];
    const std::string where = path + " line " + std::to_string(row.Line) + ": ";
    if (row.Fields.size() > header.size() || row.Fields.size() < 2)
    {
      throw Error(where + "expected " + std::to_string(header.size()) + " fields, found " +
        std::to_string(row.Fields.size()));
    }
    Subject subject;
    subject.Id = row.Fields[0];
    if (!IsSafeId(subject.Id))
    {
      throw Error(where + "subject id '" + subject.Id +
        "' is not a file name (use letters, digits, '-', '_', '.')");
    }
    if (subject.Id == "pipeline.json" || subject.Id == "reduction.json" ||
      subject.Id.rfind("summary", 0) == 0)
    {
      throw Error(where + "subject id '" + subject.Id +
        "' is the name of one of the batch's own files (pipeline.json, reduction.json, summary*)");
    }
    if (!ids.insert(subject.Id).second)
    {
      throw Error(where + "subject '" + subject.Id + "' appears twice");
    }
    subject.Mesh = app::ResolveInFolder(folder, row.Fields[1]);
    for (size_t c = 2; c < row.Fields.size(); ++c)
    {
      if (!row.Fields[c].empty())
      {
        subject.Data.emplace_back(header[c], app::ResolveInFolder(folder, row.Fields[c]));
      }
    }
    subjects.push_back(subject);
  }
  if (subjects.empty())
  {
    throw Error(path + " lists no subjects");
  }
  return subjects;
}

Pipeline ParsePipeline(const nlohmann::json& json)
{
  if (!json.is_object())
  {
    throw Error("the pipeline must be a JSON object");
  }
  Pipeline pipeline;
  for (const auto& entry : json.items())
  {
    if (entry.key() != "repair" && entry.key() != "steps" && entry.key() != "reduction")
    {
      throw Error("unknown pipeline key '" + entry.key() + "' (repair, steps, reduction)");
    }
  }
  if (json.contains("repair"))
  {
    const nlohmann::json& repair = json["repair"];
    if (repair.is_boolean())
    {
      pipeline.Repair = repair.get<bool>();
    }
    else if (repair.is_object())
    {
      pipeline.Repair = true;
      for (const auto& entry : repair.items())
      {
        if (entry.key() != "largest_component" || !entry.value().is_boolean())
        {
          throw Error("unknown repair option '" + entry.key() + "' (largest_component: bool)");
        }
        pipeline.LargestComponent = entry.value().get<bool>();
      }
    }
    else
    {
      throw Error("repair must be true, false or {\"largest_component\": true}");
    }
  }
  if (json.contains("steps"))
  {
    if (!json["steps"].is_array())
    {
      throw Error("steps must be an array of objects such as {\"step\": \"ssds\"}");
    }
    for (const nlohmann::json& item : json["steps"])
    {
      if (!item.is_object() || !item.contains("step") || !item["step"].is_string())
      {
        throw Error("every step must be an object with a \"step\" name");
      }
      Step step;
      step.Name = item["step"].get<std::string>();
      const auto known = StepOptions().find(step.Name);
      if (known == StepOptions().end())
      {
        throw Error("unknown step '" + step.Name + "' (sdf, ssds, eigen, hks, wks)");
      }
      for (const auto& entry : item.items())
      {
        if (entry.key() == "step")
        {
          continue;
        }
        const auto option = known->second.find(entry.key());
        if (option == known->second.end())
        {
          throw Error("step " + step.Name + " has no option '" + entry.key() + "'");
        }
        if (!TypeMatches(entry.value(), option->second))
        {
          throw Error("step " + step.Name + ": " + entry.key() + " must be a positive " +
            (option->second == nlohmann::json::value_t::number_float ? "number" : "integer"));
        }
        step.Options[entry.key()] = entry.value();
      }
      pipeline.Steps.push_back(step);
    }
  }
  if (json.contains("reduction"))
  {
    const nlohmann::json& reduction = json["reduction"];
    if (!reduction.is_object() || !reduction.contains("array") || !reduction["array"].is_string())
    {
      throw Error("reduction must be an object with the \"array\" to reduce");
    }
    for (const auto& entry : reduction.items())
    {
      if (entry.key() == "array")
      {
        pipeline.ReduceArray = entry.value().get<std::string>();
      }
      else if (entry.key() == "components" && entry.value().is_number_integer() &&
        entry.value().get<int>() > 0)
      {
        pipeline.ReduceComponents = entry.value().get<int>();
      }
      else if (entry.key() == "keep_fraction" && entry.value().is_number() &&
        entry.value().get<double>() >= 0.0 && entry.value().get<double>() <= 1.0)
      {
        pipeline.ReduceKeepFraction = entry.value().get<double>();
      }
      else
      {
        throw Error("reduction option '" + entry.key() +
          "' is unknown or out of range (array, components > 0, keep_fraction in [0, 1])");
      }
    }
  }
  if (pipeline.Steps.empty() && !pipeline.Repair)
  {
    throw Error("the pipeline has nothing to do (no repair and no steps)");
  }
  pipeline.Json = json;
  // What a subject's outputs depend on: the repair, the steps and the reduced array (its
  // moments); not the reduction's component count, which only the cohort fit uses.
  nlohmann::json subjectPart = json;
  subjectPart.erase("reduction");
  subjectPart["reduce"] = pipeline.ReduceArray;
  pipeline.Hash = Fnv1a(subjectPart.dump());
  return pipeline;
}

nlohmann::json Record::ToJson() const
{
  nlohmann::json json;
  json["subject"] = this->Subject;
  json["status"] = this->Status;
  json["error"] = this->Error;
  json["vertices"] = this->Vertices;
  json["faces"] = this->Faces;
  json["components"] = this->Components;
  json["boundary_edges"] = this->BoundaryEdges;
  json["non_manifold_edges"] = this->NonManifoldEdges;
  json["genus"] = this->Genus;
  json["seconds"] = nlohmann::json::array();
  for (const auto& entry : this->Seconds)
  {
    json["seconds"].push_back({ entry.first, entry.second });
  }
  json["outputs"] = nlohmann::json::array();
  for (const auto& entry : this->Outputs)
  {
    json["outputs"].push_back({ entry.first, entry.second });
  }
  json["statistics"] = nlohmann::json::array();
  for (const auto& entry : this->Statistics)
  {
    json["statistics"].push_back(
      { entry.first, entry.second[0], entry.second[1], entry.second[2] });
  }
  json["non_finite"] = this->NonFinite;
  json["count"] = this->Count;
  json["sum"] = this->Sum;
  json["products"] = this->Products;
  return json;
}

Record Record::FromJson(const nlohmann::json& json)
{
  Record record;
  record.Subject = json.at("subject").get<std::string>();
  record.Status = json.at("status").get<std::string>();
  record.Error = json.at("error").get<std::string>();
  record.Vertices = json.at("vertices").get<long long>();
  record.Faces = json.at("faces").get<long long>();
  record.Components = json.at("components").get<long long>();
  record.BoundaryEdges = json.at("boundary_edges").get<long long>();
  record.NonManifoldEdges = json.at("non_manifold_edges").get<long long>();
  record.Genus = json.at("genus").get<long long>();
  for (const auto& entry : json.at("seconds"))
  {
    record.Seconds.emplace_back(entry.at(0).get<std::string>(), Number(entry.at(1)));
  }
  for (const auto& entry : json.at("outputs"))
  {
    record.Outputs.emplace_back(entry.at(0).get<std::string>(), entry.at(1).get<long long>());
  }
  for (const auto& entry : json.at("statistics"))
  {
    record.Statistics.push_back({ entry.at(0).get<std::string>(),
      { { Number(entry.at(1)), Number(entry.at(2)), Number(entry.at(3)) } } });
  }
  record.NonFinite = json.value("non_finite", 0LL);
  record.Count = json.at("count").get<long long>();
  record.Sum = json.at("sum").get<std::vector<double>>();
  record.Products = json.at("products").get<std::vector<double>>();
  return record;
}

Record ProcessSubject(const Subject& subject, const Pipeline& pipeline, const std::string& folder,
  const std::function<void()>& poll)
{
  Record record;
  record.Subject = subject.Id;
  Observed observed(poll);
  const std::string subjectFolder = folder + "/" + subject.Id;
  try
  {
    if (!vtksys::SystemTools::MakeDirectory(subjectFolder))
    {
      throw Error("cannot create the folder " + subjectFolder);
    }
    // The record goes first: until the new one is written, the subject is not complete.
    vtksys::SystemTools::RemoveFile(subjectFolder + "/record.json");
    // Temporary files of a run that was killed while writing: never complete, always removable.
    vtksys::Directory listing;
    if (listing.Load(subjectFolder))
    {
      for (unsigned long f = 0; f < listing.GetNumberOfFiles(); ++f)
      {
        const std::string name = listing.GetFile(f);
        if (name.find(".tmp.") != std::string::npos)
        {
          vtksys::SystemTools::RemoveFile(subjectFolder + "/" + name);
        }
      }
    }
    auto start = std::chrono::steady_clock::now();
    vtkNew<vtkMeshReader> reader;
    reader->SetFileName(subject.Mesh.c_str());
    observed.Run(reader, "reading " + subject.Mesh);
    vtkSmartPointer<vtkPolyData> mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->ShallowCopy(reader->GetOutput());
    for (const auto& data : subject.Data)
    {
      vtkSmartPointer<vtkPolyDataAlgorithm> attach;
      const std::string lower = vtksys::SystemTools::LowerCase(data.second);
      if (vtksys::SystemTools::StringEndsWith(lower, ".gii") ||
        vtksys::SystemTools::StringEndsWith(lower, ".gii.gz"))
      {
        auto gifti = vtkSmartPointer<vtkGIfTIDataReader>::New();
        gifti->SetFileName(data.second.c_str());
        gifti->SetArrayName(data.first.c_str());
        attach = gifti;
      }
      else if (vtksys::SystemTools::StringEndsWith(lower, ".annot"))
      {
        auto annotation = vtkSmartPointer<vtkFreeSurferAnnotationReader>::New();
        annotation->SetFileName(data.second.c_str());
        annotation->SetArrayName(data.first.c_str());
        attach = annotation;
      }
      else
      {
        auto morphometry = vtkSmartPointer<vtkFreeSurferMorphometryReader>::New();
        morphometry->SetFileName(data.second.c_str());
        morphometry->SetArrayName(data.first.c_str());
        attach = morphometry;
      }
      attach->SetInputData(mesh);
      observed.Run(attach, "reading " + data.second);
      mesh = vtkSmartPointer<vtkPolyData>::New();
      mesh->ShallowCopy(attach->GetOutput());
    }
    record.Seconds.emplace_back("read", Seconds(start));

    start = std::chrono::steady_clock::now();
    vtkNew<vtkMeshValidator> validator;
    validator->SetInputData(mesh);
    validator->SetRepair(pipeline.Repair);
    validator->SetKeepLargestComponent(pipeline.LargestComponent);
    observed.Run(validator, "validating");
    vtkFieldData* report = validator->GetOutput()->GetFieldData();
    auto count = [report](const char* name)
    {
      vtkDataArray* array = report->GetArray(name);
      return array ? static_cast<long long>(array->GetTuple1(0)) : 0;
    };
    record.Components = count("NumberOfComponents");
    record.BoundaryEdges = count("NumberOfBoundaryEdges");
    record.NonManifoldEdges = count("NumberOfNonManifoldEdges");
    record.Genus = count("Genus");
    vtkSmartPointer<vtkPolyData> current = vtkSmartPointer<vtkPolyData>::New();
    current->ShallowCopy(
      pipeline.Repair || pipeline.LargestComponent ? validator->GetOutput() : mesh.GetPointer());
    if (pipeline.Repair || pipeline.LargestComponent)
    {
      WriteStepFile(current, folder, subject.Id + "/repair.vtp", record, observed);
      record.Seconds.emplace_back("repair", Seconds(start));
    }
    std::map<std::string, int> seen;
    for (const Step& step : pipeline.Steps)
    {
      start = std::chrono::steady_clock::now();
      vtkSmartPointer<vtkAlgorithm> filter = MakeStep(step);
      filter->SetInputDataObject(current);
      observed.Run(filter, step.Name);
      current = vtkSmartPointer<vtkPolyData>::New();
      current->ShallowCopy(vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0)));
      const int repeat = ++seen[step.Name];
      const std::string name = step.Name + (repeat > 1 ? std::to_string(repeat) : "");
      WriteStepFile(current, folder, subject.Id + "/" + name + ".vtp", record, observed);
      record.Seconds.emplace_back(name, Seconds(start));
    }
    record.Vertices = current->GetNumberOfPoints();
    record.Faces = current->GetNumberOfPolys();
    vtkPointData* pointData = current->GetPointData();
    for (int a = 0; a < pointData->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = pointData->GetArray(a);
      if (!array || !array->GetName() || array->GetNumberOfValues() == 0)
      {
        continue;
      }
      // Over the finite values; NaN and infinities (masked vertices of a .func.gii) are counted.
      double low = std::numeric_limits<double>::infinity(), high = -low, sum = 0.0;
      vtkIdType finite = 0;
      for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
      {
        const double value = array->GetVariantValue(i).ToDouble();
        if (!std::isfinite(value))
        {
          ++record.NonFinite;
          continue;
        }
        low = std::min(low, value);
        high = std::max(high, value);
        sum += value;
        ++finite;
      }
      const double nan = std::numeric_limits<double>::quiet_NaN();
      record.Statistics.push_back({ array->GetName(),
        { { finite ? low : nan, finite ? sum / static_cast<double>(finite) : nan,
          finite ? high : nan } } });
    }
    if (!pipeline.ReduceArray.empty())
    {
      vtkNew<vtkDoubleArray> sum;
      vtkNew<vtkDoubleArray> products;
      const vtkIdType rows =
        vtkCohortReduction::ComputeMoments(current, pipeline.ReduceArray.c_str(), sum, products);
      if (rows < 0)
      {
        throw Error("the reduction's array " + pipeline.ReduceArray +
          " is not in the output of the pipeline, or has values that are not finite");
      }
      record.Count = rows;
      record.Sum.assign(sum->GetPointer(0), sum->GetPointer(0) + sum->GetNumberOfValues());
      record.Products.assign(
        products->GetPointer(0), products->GetPointer(0) + products->GetNumberOfValues());
    }
    record.Status = "ok";
  }
  catch (const std::exception& error)
  {
    record.Status = "failed";
    record.Error = error.what();
  }
  nlohmann::json json = record.ToJson();
  json["pipeline"] = pipeline.Hash;
  json["inputs"] = InputStamp(subject);
  try
  {
    vtksys::SystemTools::MakeDirectory(subjectFolder);
    WriteTextAtomically(subjectFolder + "/record.json",
      json.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  }
  catch (const std::exception& error)
  {
    if (record.Status == "ok")
    {
      record.Status = "failed";
      record.Error = error.what();
    }
  }
  return record;
}

bool ReadCompleteRecord(
  const Subject& subject, const Pipeline& pipeline, const std::string& folder, Record& record)
{
  std::ifstream in(folder + "/" + subject.Id + "/record.json");
  if (!in)
  {
    return false;
  }
  try
  {
    const nlohmann::json json = nlohmann::json::parse(in);
    if (json.value("pipeline", "") != pipeline.Hash ||
      json.value("inputs", "") != InputStamp(subject))
    {
      return false;
    }
    Record read = Record::FromJson(json);
    if (read.Status != "ok")
    {
      return false;
    }
    for (const auto& output : read.Outputs)
    {
      if (FileSize(folder + "/" + output.first) != output.second)
      {
        return false;
      }
    }
    read.Resumed = true;
    record = read;
    return true;
  }
  catch (const std::exception&)
  {
    return false; // a damaged record: the subject runs again
  }
}

void FitCohortReduction(
  const std::vector<Record>& records, const Pipeline& pipeline, const std::string& folder)
{
  vtkNew<vtkCohortReduction> reduction;
  reduction->SetDescriptorArrayName(pipeline.ReduceArray.c_str());
  reduction->SetNumberOfComponents(pipeline.ReduceComponents);
  reduction->SetKeepFraction(pipeline.ReduceKeepFraction);
  Observed observed(nullptr);
  reduction->AddObserver(vtkCommand::ErrorEvent, observed.OnError);
  for (const Record& record : records)
  {
    if (record.Status != "ok")
    {
      continue;
    }
    vtkNew<vtkDoubleArray> sum;
    vtkNew<vtkDoubleArray> products;
    sum->SetNumberOfValues(static_cast<vtkIdType>(record.Sum.size()));
    std::copy(record.Sum.begin(), record.Sum.end(), sum->GetPointer(0));
    products->SetNumberOfValues(static_cast<vtkIdType>(record.Products.size()));
    std::copy(record.Products.begin(), record.Products.end(), products->GetPointer(0));
    if (!reduction->AddMoments(record.Count, sum, products))
    {
      throw Error("subject " + record.Subject + ": " + observed.Errors.Messages);
    }
  }
  if (!reduction->WriteTransform((folder + "/reduction.json").c_str()))
  {
    throw Error("the cohort reduction: " + observed.Errors.Messages);
  }
}

std::string ApplyCohortReduction(const Subject& subject, const Pipeline& pipeline,
  const std::string& folder, const std::function<void()>& poll, Record& record)
{
  Observed observed(poll);
  const std::string transform = folder + "/reduction.json";
  const std::string last = record.Outputs.empty() ? "" : folder + "/" + record.Outputs.back().first;
  const std::string relative = subject.Id + "/reduced.vtp";
  // Resumable: the reduced file records the transform it was made with.
  std::ifstream transformIn(transform, std::ios::binary);
  const std::string transformText(
    (std::istreambuf_iterator<char>(transformIn)), std::istreambuf_iterator<char>());
  const std::string stamp = Fnv1a(transformText + pipeline.Hash);
  const std::string stampPath = folder + "/" + subject.Id + "/reduced.stamp";
  {
    std::ifstream stampIn(stampPath);
    std::string stamped;
    long long size = -1;
    if (stampIn >> stamped >> size && stamped == stamp && FileSize(folder + "/" + relative) == size)
    {
      record.Outputs.emplace_back(relative, size);
      return "";
    }
  }
  try
  {
    vtkNew<vtkMeshReader> reader;
    reader->SetFileName(last.c_str());
    observed.Run(reader, "reading " + last);
    vtkNew<vtkDescriptorReduction> apply;
    apply->SetInputConnection(reader->GetOutputPort());
    apply->SetDescriptorArrayName(pipeline.ReduceArray.c_str());
    apply->SetMode(vtkDescriptorReduction::Apply);
    apply->SetTransformFileName(transform.c_str());
    observed.Run(apply, "reduction");
    WriteStepFile(apply->GetOutput(), folder, relative, record, observed);
    WriteTextAtomically(
      stampPath, stamp + " " + std::to_string(record.Outputs.back().second) + "\n");
  }
  catch (const std::exception& error)
  {
    return error.what();
  }
  return "";
}
} // namespace batch
} // namespace selfsim
