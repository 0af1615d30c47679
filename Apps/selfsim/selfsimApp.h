// SPDX-License-Identifier: GPL-3.0-or-later
// The selfsim command line: shared declarations of the subcommands.
#ifndef selfsimApp_h
#define selfsimApp_h

#include <CLI/CLI.hpp>

#include <functional>
#include <istream>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>
#include <vtkType.h>

class vtkAlgorithm;
class vtkIdList;
class vtkMeshReader;
class vtkSimilarityMap;

namespace selfsim
{
namespace app
{
/// A subcommand registers its options on the parser and returns the function that runs it
/// (its exit code: 0 on success).
using Runner = std::function<int()>;

Runner AddInfoCommand(CLI::App& parent);
Runner AddConvertCommand(CLI::App& parent);
Runner AddShapeDiameterCommand(CLI::App& parent);
Runner AddSmoothShapeDiameterCommand(CLI::App& parent);
Runner AddEigenpairsCommand(CLI::App& parent);
Runner AddHeatKernelCommand(CLI::App& parent);
Runner AddWaveKernelCommand(CLI::App& parent);
Runner AddSimilarCommand(CLI::App& parent);
Runner AddSegmentCommand(CLI::App& parent);
Runner AddRingsCommand(CLI::App& parent);
Runner AddReduceCommand(CLI::App& parent);
Runner AddStudyCommand(CLI::App& parent);
Runner AddCurvesCommand(CLI::App& parent);
Runner AddFansCommand(CLI::App& parent);
Runner AddEditCommand(CLI::App& parent);
Runner AddSemanticCommand(CLI::App& parent);
Runner AddLabelCommand(CLI::App& parent);
/// selfsim batch needs argc/argv for MPI.
Runner AddBatchCommand(CLI::App& parent, int* argc, char*** argv);

/// What a similarity map is made from on the command line (shared by similar and segment).
struct SimilarityInput
{
  std::string Mesh, Labels, Signature, Model, Rule, Method;
};

/// Registers MESH, --labels, --signature, --rule and --method (each command adds its own --model
/// help).
void AddSimilarityOptions(CLI::App* command, SimilarityInput& input);

/// Sets up reader (MESH) and map (signature, rule, the model if its file exists, the labels
/// from a file or a cell array). Returns 0, or the exit code after printing why.
int ConfigureSimilarity(const SimilarityInput& input, vtkMeshReader* reader, vtkSimilarityMap* map);

/// Shows the algorithm's progress as a bar on stderr while it updates, when stderr is a
/// terminal and quiet is false; prints nothing otherwise.
void ShowProgress(vtkAlgorithm* algorithm, const std::string& label, bool quiet);

/// "(default V)" for a help text, V read from a filter's getter: the defaults live in the
/// filters, the help only repeats them.
/// An id list of the values (face or point ids, ranks from the command line).
vtkSmartPointer<vtkIdList> ToIdList(const std::vector<int>& values);
vtkSmartPointer<vtkIdList> ToIdList(const std::vector<vtkIdType>& values);

/// path as given when absolute or when folder is empty, else folder/path (paths in a file are
/// relative to the file's folder).
std::string ResolveInFolder(const std::string& folder, const std::string& path);

std::string DefaultText(double value);
std::string DefaultText(const char* value);

/// True if OUT has an extension the mesh writer knows; else prints why and returns false.
bool CheckOutputExtension(const std::string& out);

/// Reads MESH, runs filter on it, writes OUT; returns the exit code. Shared by the
/// signature commands.
int ReadRunWrite(const std::string& mesh, vtkAlgorithm* filter, const std::string& out,
  const std::string& label, bool quiet);

/// Writes source's output to OUT (binary unless told otherwise) and says so unless quiet;
/// returns the exit code.
int WriteMesh(vtkAlgorithm* source, const std::string& out, bool quiet, bool binary = true);

/// Writes text to path atomically (a complete file or none, never the half of one); returns the
/// exit code after printing why it could not.
int WriteTextFile(const std::string& path, const std::string& text);

/// The message of a VTK diagnostic without its file, line and object prefix.
std::string DiagnosticText(const char* text);

/// Routes VTK's error and warning messages to stderr as "selfsim: error: ..." lines.
void InstallOutputWindow(bool quiet);

/// A grouped bar chart: one bar per category in each series (Values[series][category]).
struct BarChart
{
  std::string Title, ValueTitle;
  std::vector<std::string> Categories, Series;
  std::vector<std::vector<double>> Values;
  int Width = 1200, Height = 700;
};

/// Renders chart off screen (needs an X display, e.g. xvfb-run) into a PNG; "" or why not.
std::string WriteBarChart(const std::string& path, const BarChart& chart);

/// A row of a CSV file: its 1-based line number and its fields, trimmed.
struct CsvRow
{
  int Line = 0;
  std::vector<std::string> Fields;
};

/// The rows of a CSV stream: fields split at commas and trimmed of spaces, tabs and carriage
/// returns; blank lines and '#' comments left out (no quoting: SelfSim's CSVs hold paths, ids
/// and names).
std::vector<CsvRow> ReadCsvRows(std::istream& in);

/// Prints an error to stderr.
void PrintError(const std::string& message);

/// Updates an algorithm; false (after VTK printed why) when it failed.
bool Run(vtkAlgorithm* algorithm);
} // namespace app
} // namespace selfsim

#endif
