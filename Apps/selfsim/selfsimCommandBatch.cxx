// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim batch MANIFEST -o OUT: a cohort through one pipeline, resumable, over MPI ranks or
// shards (README "Cohorts", Documentation/Algorithms.md §12.4–12.5).
#include "selfsimApp.h"
#include "selfsimBatch.h"

#include "selfsimError.h"
#include "selfsimFiles.h"

#include <vtkMeshReader.h>
#include <vtkNew.h>
#include <vtkSmoothShapeDiameterSignature.h>
#include <vtksys/SystemTools.hxx>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace selfsim
{
namespace app
{
namespace
{
struct BatchOptions
{
  std::string Manifest, Output, PipelineFile, Shard, Steps, Reduce;
  bool Repair = false;
  bool LargestComponent = false;
  int Rays = 0, Scales = 0, Eigenpairs = 0, Components = 0;
  bool Quiet = false;
};

// The pipeline from --pipeline, or from the options that stand for one.
nlohmann::json PipelineJson(const BatchOptions& options)
{
  if (!options.PipelineFile.empty())
  {
    std::ifstream in(options.PipelineFile);
    if (!in)
    {
      throw Error("cannot read the pipeline " + options.PipelineFile);
    }
    try
    {
      return nlohmann::json::parse(in);
    }
    catch (const nlohmann::json::exception& error)
    {
      throw Error(options.PipelineFile + " is not JSON: " + error.what());
    }
  }
  nlohmann::json json;
  if (options.Repair || options.LargestComponent)
  {
    json["repair"] = options.LargestComponent ? nlohmann::json{ { "largest_component", true } }
                                              : nlohmann::json(true);
  }
  json["steps"] = nlohmann::json::array();
  std::stringstream steps(options.Steps);
  std::string name;
  while (std::getline(steps, name, ','))
  {
    nlohmann::json step{ { "step", name } };
    if (options.Rays > 0 && (name == "sdf" || name == "ssds"))
    {
      step["rays"] = options.Rays;
    }
    if (options.Scales > 0 && (name == "ssds" || name == "hks" || name == "wks"))
    {
      step["scales"] = options.Scales;
    }
    if (options.Eigenpairs > 0 && (name == "eigen" || name == "hks" || name == "wks"))
    {
      step["eigenpairs"] = options.Eigenpairs;
    }
    json["steps"].push_back(step);
  }
  if (!options.Reduce.empty())
  {
    json["reduction"] = { { "array", options.Reduce } };
    if (options.Components > 0)
    {
      json["reduction"]["components"] = options.Components;
    }
  }
  return json;
}

// A task's result as a record; one that did not arrive intact is the subject's failure.
batch::Record RecordOf(const nlohmann::json& result, const std::string& subject)
{
  try
  {
    if (!result.contains("transfer_error"))
    {
      return batch::Record::FromJson(result);
    }
  }
  catch (const std::exception&)
  {
  }
  batch::Record failed;
  failed.Subject = subject;
  failed.Status = "failed";
  failed.Error = result.is_object() && result.contains("transfer_error")
    ? result["transfer_error"].get<std::string>()
    : std::string("its result could not be read");
  return failed;
}

std::string Clock(double seconds)
{
  const long long s = static_cast<long long>(seconds + 0.5);
  std::ostringstream out;
  out << s / 60 << ":" << std::setw(2) << std::setfill('0') << s % 60;
  return out.str();
}

std::string CsvField(std::string text)
{
  for (char& c : text)
  {
    if (c == ',' || c == '\n' || c == '\r')
    {
      c = c == ',' ? ';' : ' ';
    }
  }
  return text;
}

// summary.csv: one row per subject, the columns the union over the records, in order.
std::string Summary(const std::vector<batch::Record>& records)
{
  std::vector<std::string> steps, arrays;
  auto add = [](std::vector<std::string>& list, const std::string& name)
  {
    if (std::find(list.begin(), list.end(), name) == list.end())
    {
      list.push_back(name);
    }
  };
  for (const batch::Record& record : records)
  {
    for (const auto& entry : record.Seconds)
    {
      add(steps, entry.first);
    }
    for (const auto& entry : record.Statistics)
    {
      add(arrays, entry.first);
    }
  }
  std::ostringstream out;
  out << std::setprecision(9);
  out << "subject,status,resumed,vertices,faces,components,boundary_edges,non_manifold_edges,"
         "genus,non_finite_values,seconds";
  for (const std::string& step : steps)
  {
    out << "," << step << "_seconds";
  }
  for (const std::string& array : arrays)
  {
    out << "," << array << "_min," << array << "_mean," << array << "_max";
  }
  out << ",error\n";
  for (const batch::Record& record : records)
  {
    double total = 0.0;
    for (const auto& entry : record.Seconds)
    {
      total += entry.second;
    }
    out << record.Subject << "," << record.Status << "," << (record.Resumed ? 1 : 0) << ","
        << record.Vertices << "," << record.Faces << "," << record.Components << ","
        << record.BoundaryEdges << "," << record.NonManifoldEdges << "," << record.Genus << ","
        << record.NonFinite << "," << std::fixed << std::setprecision(3) << total
        << std::defaultfloat << std::setprecision(9);
    for (const std::string& step : steps)
    {
      out << ",";
      for (const auto& entry : record.Seconds)
      {
        if (entry.first == step)
        {
          out << std::fixed << std::setprecision(3) << entry.second << std::defaultfloat
              << std::setprecision(9);
        }
      }
    }
    for (const std::string& array : arrays)
    {
      bool found = false;
      for (const auto& entry : record.Statistics)
      {
        if (entry.first == array)
        {
          out << "," << entry.second[0] << "," << entry.second[1] << "," << entry.second[2];
          found = true;
        }
      }
      if (!found)
      {
        out << ",,,";
      }
    }
    out << "," << CsvField(record.Error) << "\n";
  }
  return out.str();
}

// Progress on rank 0: a line per subject, or one line rewritten on a terminal; with an ETA.
class Progress
{
public:
  Progress(size_t total, size_t resumed, bool quiet)
    : Total(total)
    , Done(resumed)
    , Quiet(quiet)
    , Terminal(::isatty(2) != 0)
    , Start(std::chrono::steady_clock::now())
  {
  }

  void Report(const batch::Record& record)
  {
    ++this->Done;
    ++this->Computed;
    if (record.Status != "ok")
    {
      ++this->Failed;
      std::cerr << (this->Terminal && !this->Quiet ? "\r" : "")
                << "selfsim: error: " << record.Subject << ": " << record.Error << "\n";
    }
    if (this->Quiet)
    {
      return;
    }
    const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
    const double eta =
      elapsed / static_cast<double>(this->Computed) * static_cast<double>(this->Total - this->Done);
    std::ostringstream line;
    line << "selfsim batch: " << this->Done << "/" << this->Total << " subjects";
    if (this->Failed)
    {
      line << " (" << this->Failed << " failed)";
    }
    line << ", " << record.Subject << " " << record.Status;
    if (this->Done < this->Total)
    {
      line << ", ETA " << Clock(eta);
    }
    if (this->Terminal)
    {
      std::cerr << "\r" << line.str() << "   " << std::flush;
      if (this->Done == this->Total)
      {
        std::cerr << "\n";
      }
    }
    else
    {
      std::cerr << line.str() << "\n";
    }
  }

private:
  size_t Total, Done, Computed = 0, Failed = 0;
  bool Quiet, Terminal;
  std::chrono::steady_clock::time_point Start;
};

int RunBatch(const BatchOptions& options, int* argc, char*** argv)
{
  batch::Scheduler scheduler(argc, argv);
  const bool root = scheduler.Rank() == 0;
  std::vector<batch::Subject> subjects;
  batch::Pipeline pipeline;
  int shard = 0, shards = 1;
  try
  {
    subjects = batch::ReadManifest(options.Manifest);
    pipeline = batch::ParsePipeline(PipelineJson(options));
    if (!options.Shard.empty())
    {
      char slash = 0;
      std::istringstream in(options.Shard);
      if (!(in >> shard >> slash >> shards) || slash != '/' || shards < 1 || shard < 0 ||
        shard >= shards || !in.eof())
      {
        throw Error("--shard must be I/N with 0 <= I < N (e.g. 0/4 … 3/4)");
      }
    }
    if (!vtksys::SystemTools::MakeDirectory(options.Output))
    {
      throw Error("cannot create the output folder " + options.Output);
    }
  }
  catch (const std::exception& error)
  {
    if (root)
    {
      PrintError(error.what());
    }
    return 2;
  }
  // This run's subjects (its shard), and among them those not complete yet: decided on rank 0
  // and sent to all, so that every rank agrees on the task list.
  std::vector<size_t> mine;
  for (size_t s = 0; s < subjects.size(); ++s)
  {
    if (static_cast<int>(s % static_cast<size_t>(shards)) == shard)
    {
      mine.push_back(s);
    }
  }
  std::vector<batch::Record> records(subjects.size());
  std::vector<char> complete(subjects.size(), 0);
  nlohmann::json pending = nlohmann::json::array();
  std::string fatal;
  if (root)
  {
    try
    {
      WriteTextAtomically(options.Output + "/pipeline.json", pipeline.Json.dump(2) + "\n");
    }
    catch (const std::exception& error)
    {
      fatal = error.what();
    }
    for (size_t s : mine)
    {
      if (batch::ReadCompleteRecord(subjects[s], pipeline, options.Output, records[s]))
      {
        complete[s] = 1;
      }
      else
      {
        pending.push_back(s);
      }
    }
  }
  const nlohmann::json plan = nlohmann::json::parse(
    scheduler.Broadcast(nlohmann::json{ { "pending", pending }, { "fatal", fatal } }.dump()));
  pending = plan["pending"];
  if (!plan["fatal"].get<std::string>().empty())
  {
    if (root)
    {
      PrintError(plan["fatal"].get<std::string>());
    }
    return 1;
  }
  std::unique_ptr<Progress> progress;
  if (root)
  {
    progress = std::make_unique<Progress>(mine.size(), mine.size() - pending.size(), options.Quiet);
    if (!options.Quiet && pending.size() < mine.size())
    {
      std::cerr << "selfsim batch: " << mine.size() - pending.size()
                << " subjects complete from an earlier run, " << pending.size() << " to do\n";
    }
  }
  const std::function<void()> poll = [&scheduler]() { scheduler.Poll(); };
  const std::vector<nlohmann::json> results = scheduler.Run(
    pending.size(),
    [&](size_t task)
    {
      const size_t s = pending[task].get<size_t>();
      return batch::ProcessSubject(subjects[s], pipeline, options.Output, poll).ToJson();
    },
    [&](size_t task, const nlohmann::json& result)
    { progress->Report(RecordOf(result, subjects[pending[task].get<size_t>()].Id)); });
  if (root)
  {
    for (size_t task = 0; task < pending.size(); ++task)
    {
      const size_t s = pending[task].get<size_t>();
      records[s] = RecordOf(results[task], subjects[s].Id);
    }
  }

  // The cohort reduction: fitted from every subject's moments (manifest order), applied to each.
  std::string reductionNote;
  bool reductionFailed = false;
  if (!pipeline.ReduceArray.empty())
  {
    if (shards > 1)
    {
      reductionNote = "the cohort reduction is fitted when every shard is done: run the same "
                      "command without --shard";
    }
    else
    {
      std::string fitted = "ok";
      if (root)
      {
        try
        {
          batch::FitCohortReduction(records, pipeline, options.Output);
        }
        catch (const std::exception& error)
        {
          fitted = error.what();
        }
      }
      fitted = scheduler.Broadcast(fitted);
      if (fitted != "ok")
      {
        reductionNote = "the cohort reduction was not fitted: " + fitted;
        reductionFailed = true;
        if (root)
        {
          vtksys::SystemTools::RemoveFile(options.Output + "/reduction.json"); // not a stale one
        }
      }
      nlohmann::json reducible = nlohmann::json::array();
      for (size_t s = 0; s < subjects.size() && root && !reductionFailed; ++s)
      {
        if (records[s].Status == "ok")
        {
          reducible.push_back(s);
        }
      }
      reducible = nlohmann::json::parse(scheduler.Broadcast(reducible.dump()));
      const std::vector<nlohmann::json> applied = scheduler.Run(
        reducible.size(),
        [&](size_t task)
        {
          const size_t s = reducible[task].get<size_t>();
          batch::Record record;
          nlohmann::json result;
          if (!batch::ReadCompleteRecord(subjects[s], pipeline, options.Output, record))
          {
            result["error"] = "its record is missing";
            return result;
          }
          result["error"] =
            batch::ApplyCohortReduction(subjects[s], pipeline, options.Output, poll, record);
          result["output"] = record.Outputs.back().first;
          result["size"] = record.Outputs.back().second;
          return result;
        },
        [](size_t, const nlohmann::json&) {});
      if (root)
      {
        for (size_t task = 0; task < reducible.size(); ++task)
        {
          batch::Record& record = records[reducible[task].get<size_t>()];
          const nlohmann::json& result = applied[task];
          std::string error = result.contains("transfer_error")
            ? result["transfer_error"].get<std::string>()
            : result.value("error", "");
          if (error.empty() && !(result.contains("output") && result.contains("size")))
          {
            error = "its result could not be read";
          }
          if (!error.empty())
          {
            record.Status = "failed";
            record.Error = "reduction: " + error;
            std::cerr << "selfsim: error: " << record.Subject << ": " << record.Error << "\n";
          }
          else
          {
            record.Outputs.emplace_back(
              applied[task]["output"].get<std::string>(), applied[task]["size"].get<long long>());
          }
        }
      }
    }
  }
  if (!root)
  {
    return 0;
  }
  std::vector<batch::Record> rows;
  size_t failed = 0;
  for (size_t s : mine)
  {
    rows.push_back(records[s]);
    failed += records[s].Status == "ok" ? 0 : 1;
  }
  const std::string summary = shards > 1 ? options.Output + "/summary.shard" +
      std::to_string(shard) + "of" + std::to_string(shards) + ".csv"
                                         : options.Output + "/summary.csv";
  try
  {
    WriteTextAtomically(summary, Summary(rows));
  }
  catch (const std::exception& error)
  {
    PrintError(error.what());
    return 1;
  }
  if (reductionFailed)
  {
    PrintError(reductionNote);
  }
  if (!options.Quiet)
  {
    std::cerr << "selfsim: wrote " << summary << "\n";
    if (!reductionNote.empty() && !reductionFailed)
    {
      std::cerr << "selfsim batch: " << reductionNote << "\n";
    }
  }
  if (reductionFailed && !failed)
  {
    return 3;
  }
  if (failed)
  {
    std::cerr << "selfsim: error: " << failed << " of " << rows.size() << " subjects failed (see "
              << summary << ")\n";
    return 3;
  }
  return 0;
}
} // namespace

Runner AddBatchCommand(CLI::App& parent, int* argc, char*** argv)
{
  auto options = std::make_shared<BatchOptions>();
  CLI::App* command = parent.add_subcommand("batch",
    "Run a cohort through one pipeline: resumable, one subject failing never stops the others; "
    "under mpirun the subjects are shared among the ranks");
  command
    ->add_option("MANIFEST", options->Manifest,
      "CSV with the header subject,mesh[,ARRAY…]: an id, a mesh and per-vertex data files "
      "(.gii, FreeSurfer morphometry or .annot) per line; paths relative to the manifest")
    ->required();
  command->add_option("-o,--output", options->Output, "Output folder")->required();
  command->add_option("--pipeline", options->PipelineFile,
    "Pipeline JSON (repair, steps, reduction: README \"Cohorts\"); instead of the options "
    "below");
  command->add_option("--steps", options->Steps,
    "Comma-separated steps: sdf, ssds, eigen, hks, wks (each writes OUT/<subject>/<step>.vtp)");
  command->add_flag("--repair", options->Repair,
    "Merge duplicates, drop unreferenced points and degenerate faces, orient (repair.vtp)");
  command->add_flag("--largest-component", options->LargestComponent,
    "Also keep only the largest connected component");
  command->add_option("--rays", options->Rays, "Rays of sdf and ssds")->check(CLI::Range(1, 10000));
  command->add_option("--scales", options->Scales, "Scales of ssds, hks and wks")
    ->check(CLI::Range(1, 10000));
  command->add_option("--eigenpairs", options->Eigenpairs, "Eigenpairs of eigen, hks and wks")
    ->check(CLI::Range(1, 100000));
  command->add_option("--reduce", options->Reduce,
    "Point array to reduce by one PCA fitted on the whole cohort (e.g. SSDS): reduced.vtp");
  command->add_option("--components", options->Components, "Components the reduction keeps")
    ->check(CLI::Range(1, 10000));
  command->add_option("--shard", options->Shard,
    "I/N: only subjects I, I+N, I+2N, … (0 <= I < N), for independent jobs such as job arrays");
  command->add_flag("-q,--quiet", options->Quiet, "No progress, no messages on success");
  return [options, argc, argv]()
  {
    if (options->PipelineFile.empty() && options->Steps.empty() && !options->Repair &&
      !options->LargestComponent)
    {
      PrintError("give --pipeline FILE, or --steps and/or --repair");
      return 2;
    }
    return RunBatch(*options, argc, argv);
  };
}
} // namespace app
} // namespace selfsim
