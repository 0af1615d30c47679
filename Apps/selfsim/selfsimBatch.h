// SPDX-License-Identifier: GPL-3.0-or-later
// selfsim batch: a cohort of subjects through one pipeline (README "Cohorts", Algorithms.md
// §12.4–12.5). The
// manifest and pipeline, one subject's run and its record, the cohort reduction, and the
// scheduler (serial, shards, or MPI ranks with rank 0 handing out subjects).
#ifndef selfsimBatch_h
#define selfsimBatch_h

#include <nlohmann/json.hpp>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace selfsim
{
namespace batch
{
/// One row of the manifest: an id (used in file names), a mesh, and per-vertex data files
/// (GIfTI data, FreeSurfer morphometry or annotation), each named by its column.
struct Subject
{
  std::string Id;
  std::string Mesh;
  std::vector<std::pair<std::string, std::string>> Data;
};

/// Reads the manifest (CSV with the header `subject,mesh[,NAME…]`; paths relative to its
/// folder). Throws selfsim::Error with the line and what is wrong.
std::vector<Subject> ReadManifest(const std::string& path);

/// One step of the pipeline, as its JSON object ({"step": "ssds", "scales": 20, …}).
struct Step
{
  std::string Name;
  nlohmann::json Options;
};

struct Pipeline
{
  /// Repair before the steps: the cleaning repairs of vtkMeshValidator, and optionally only the
  /// largest component.
  bool Repair = false;
  bool LargestComponent = false;
  std::vector<Step> Steps;
  /// The cohort reduction: the point array it reduces ("" for none) and its component count
  /// (0: keep components down to KeepFraction of the first eigenvalue).
  std::string ReduceArray;
  int ReduceComponents = 0;
  double ReduceKeepFraction = 0.1;
  /// The pipeline as normalised JSON, and the FNV-1a hash of what a subject's outputs depend on
  /// (repair, steps, the reduced array; outputs of another pipeline are computed again).
  nlohmann::json Json;
  std::string Hash;
};

/// Parses and checks a pipeline object (unknown steps or keys are errors). Throws
/// selfsim::Error.
Pipeline ParsePipeline(const nlohmann::json& json);

/// What one subject's run left: written as OUT/<id>/record.json, last and atomically.
struct Record
{
  std::string Subject;
  std::string Status; // "ok" or "failed"
  std::string Error;
  bool Resumed = false;
  long long Vertices = 0, Faces = 0, Components = 0, BoundaryEdges = 0, NonManifoldEdges = 0,
            Genus = 0;
  /// Seconds per step ("read", "repair", then each step).
  std::vector<std::pair<std::string, double>> Seconds;
  /// Output files (relative to the output folder) and their sizes in bytes.
  std::vector<std::pair<std::string, long long>> Outputs;
  /// Per point array of the last output: minimum, mean and maximum over its finite values (NaN
  /// when it has none).
  std::vector<std::pair<std::string, std::array<double, 3>>> Statistics;
  /// Values of the last output's point arrays that are NaN or infinite.
  long long NonFinite = 0;
  /// For the cohort reduction: the vertex count, Σx (d) and Σxxᵀ (d×d, row by row) of the
  /// reduced array.
  long long Count = 0;
  std::vector<double> Sum, Products;

  nlohmann::json ToJson() const;
  static Record FromJson(const nlohmann::json& json);
};

/// Runs the pipeline on one subject and writes its outputs and record into folder/<id>/.
/// Never throws: a failure is a record with Status "failed" and the error.
Record ProcessSubject(const Subject& subject, const Pipeline& pipeline, const std::string& folder,
  const std::function<void()>& poll);

/// The record of a subject when its outputs are complete for this pipeline (resumable), else
/// false.
bool ReadCompleteRecord(
  const Subject& subject, const Pipeline& pipeline, const std::string& folder, Record& record);

/// Fits the cohort PCA from the records' sums (in their order: deterministic) and saves it
/// as a descriptor transform (folder/reduction.json). Throws selfsim::Error.
void FitCohortReduction(
  const std::vector<Record>& records, const Pipeline& pipeline, const std::string& folder);

/// Applies folder/reduction.json to the subject's last output (folder/<id>/reduced.vtp);
/// resumable. Returns "" or the error.
std::string ApplyCohortReduction(const Subject& subject, const Pipeline& pipeline,
  const std::string& folder, const std::function<void()>& poll, Record& record);

/// Distributes tasks 0..n-1: serially, or over MPI ranks with rank 0 handing them out one at a
/// time (a worker asks for the next when it is done, so slow subjects never stall a rank).
/// run(i) returns the task's record as JSON; every rank returns, on rank 0, all results by task
/// index (others get an empty vector). poll() serves the other ranks while rank 0 works.
class Scheduler
{
public:
  Scheduler(int* argc, char*** argv);
  ~Scheduler();
  int Rank() const { return this->RankId; }
  int Size() const { return this->Ranks; }
  std::vector<nlohmann::json> Run(size_t n, const std::function<nlohmann::json(size_t)>& run,
    const std::function<void(size_t, const nlohmann::json&)>& done);
  /// Serves pending requests of other ranks (rank 0, during its own tasks).
  void Poll();
  /// Sends rank 0's text to every rank.
  std::string Broadcast(const std::string& text);
  void Barrier();

private:
  struct Implementation;
  Implementation* Internal = nullptr;
  int RankId = 0;
  int Ranks = 1;
};
} // namespace batch
} // namespace selfsim

#endif
