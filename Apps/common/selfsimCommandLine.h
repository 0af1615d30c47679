// SPDX-License-Identifier: GPL-3.0-or-later
// What the two programs (selfsim and selfsim-studio) share about talking to a user: VTK's
// diagnostics as one "PROGRAM: error: ..." line each, and the refusal to write over an input.
#ifndef selfsimCommandLine_h
#define selfsimCommandLine_h

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace selfsim
{
namespace cli
{
/// Restarts the program (execv of /proc/self/exe, same arguments, same process) with glibc's
/// malloc asked for transparent huge pages (GLIBC_TUNABLES=glibc.malloc.hugetlb=1). Skipped when
/// GLIBC_TUNABLES already sets it, SELFSIM_HUGE_PAGES=0, after one restart (SELFSIM_RESTARTED),
/// under a debugger or valgrind, when /proc/self/exe is not this program (started through
/// ld.so) and when transparent huge pages are off. Large meshes are bound by TLB misses: the
/// min-cut kernel at 1.2M vertices takes 0.86 s instead of 1.48 s (Performance.md). Call first
/// thing in main; when the restart fails the program just goes on.
void UseHugePages(char** argv);

/// Routes VTK's error and warning messages to stderr as "PROGRAM: error: ..." and
/// "PROGRAM: warning: ..." lines (warnings and text dropped when quiet); turns VTK's own
/// coloured log off. program must outlive the process (a literal).
void InstallOutputWindow(const char* program, bool quiet);

/// The message of a VTK diagnostic without its file, line and object prefix.
std::string DiagnosticText(const char* text);

/// Prints "PROGRAM: error: MESSAGE" to stderr.
void PrintError(const char* program, const std::string& message);

/// Checks the outputs of the parsed command line (its chosen subcommands included) before any
/// work; 0 when all is well, else prints which option is wrong and returns 2. A long run thus
/// never ends in "cannot write", and SelfSim never writes over what it reads (a failed or killed
/// run would lose the input, a successful one would replace a mesh by a different one under its
/// name). Every output file must be a regular file or not exist yet (not a folder, device or
/// pipe: a finished output is renamed over it), its folder must exist and take files (found by
/// making one), and it may not name an input. Inputs are the options MESH, MESHES, IN, MANIFEST,
/// --manifest, --labels, --curve, --apply, --classifier, --template, --points, --pipeline,
/// --segments (labels:FILE), --semantic-labels, --play and --model; outputs are --output, OUT,
/// --fit, --csv, --chart, --source, --save, --screenshot and --transfer, and two folders: the
/// studio's --output-dir (must exist and take files) and batch's --output (made with its
/// parents: the nearest existing one must take files). --model is also written back by
/// --commit, on purpose.
int CheckOutputs(const CLI::App& app, const char* program);

/// Runs a command and returns its exit code; a memory allocation that fails (std::bad_alloc,
/// or std::length_error for a size no container can hold) becomes one "out of memory" error
/// line and exit code 1 instead of an abort, and so does any other exception that reaches it.
/// Allocations inside a parallel loop still abort: exceptions cannot leave OpenMP regions.
int RunGuarded(const char* program, const std::function<int()>& command);
} // namespace cli
} // namespace selfsim

#endif
