// SPDX-License-Identifier: MIT
// The verbs of brdfbake's command line: each fills its options from CLI11 (main.cpp) and runs in a
// file of its own (bake_command.cpp, diff_command.cpp, chart_command.cpp, file_commands.cpp).
#pragma once

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "brdfbake/errors.h"
#include "brdfbake/io/diff.h"
#include "brdfbake/io/preview.h"

namespace brdfbake::cli {

/// Bad input: the message is printed as one line and the exit code is 2.
struct UsageError : UserError {
  using UserError::UserError;
};

struct BakeOptions {
  std::string recipe = "configs/default.toml";
  std::string preset;  ///< NAME of configs/presets/NAME.toml, or "list"
  std::string check;   ///< --check DIR: diff against golden files instead of writing
  bool update = false;        ///< --update (with --check DIR): write the bake's files into DIR
  bool list_outputs = false;  ///< --list-outputs: print the files the bake would write, bake nothing
  DiffTolerance tolerance;
  std::string output_dir;  ///< overrides the recipe's [output] dir
  int threads = 0;         ///< 0: all cores
  std::vector<std::string> only;
  bool quiet = false;
  std::string report;
  PreviewOptions preview;
};

struct InspectOptions {
  std::string file;
  bool json = false;
};

struct PreviewCommand {
  std::string file;
  std::string output;  ///< default: FILE's stem + ".preview.png" beside it
  PreviewOptions preview;
};

struct ChartCommand {
  std::string output_dir = "out/chart";
  bool quick = false;
  bool plot = true;
  double budget_ms = 3000;
  int repeats = 0;  ///< bakes per point; 0: default_repeats(quick)
  int threads = 0;
  bool quiet = false;
};

/// diff GOLDEN NEW: the tolerances and the report's forms.
struct DiffCommand {
  std::string golden, candidate;
  DiffTolerance tolerance;
  CandidateMapping mapping;  ///< --channels, --transpose, --flip-y, --srgb: the NEW file only
  bool json = false;
  std::string heatmap;
};

int run_bake(const BakeOptions& o, CLI::App* command);
int run_diff(const DiffCommand& o);
int run_chart(const ChartCommand& o);
int run_inspect(const InspectOptions& o);
int run_preview(const PreviewCommand& o);

/// --abs-tol, --rel-tol, --ulps (diff and bake --check).
void add_tolerance_options(CLI::App* cmd, DiffTolerance& t);
/// --ocio, --display, --view (bake and preview).
void add_colour_options(CLI::App* cmd, PreviewOptions& p);
/// --channels, --transpose, --flip-y, --srgb (diff): how to read the NEW file.
void add_mapping_options(CLI::App* cmd, CandidateMapping& m);
/// Prints the report; the exit code: 0 equal within tolerance, 1 different.
int report_diff(const PathDiff& d, bool json);

}  // namespace brdfbake::cli
