// SPDX-License-Identifier: MIT
// The bake pipeline: a recipe's tables selected, baked and written together with the manifest
// (or compared with golden copies), and the report. `brdfbake bake` is this and its printing.
//
// Before baking, every precondition of the writing is checked (no two outputs are one file, the
// previews' colour config, no file to replace is read-only, a link or named too long); the output
// directory is then locked until the commit. Every file is written to a temporary and all are
// renamed into place together at the end: a failed or interrupted bake changes none of them.
#pragma once


#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "brdfbake/errors.h"
#include "brdfbake/integrate/parallel.h"
#include "brdfbake/io/diff.h"
#include "brdfbake/io/preview.h"
#include "brdfbake/io/report.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

struct BakeReport;

/// What a running bake tells its caller (`brdfbake bake` prints it); each may be left empty.
struct PipelineObserver {
  /// The progress reporter of one stage: a table (`label` its name, `when_done` "") or one bake of
  /// a size = "auto" search (`label` "NAME (size = auto, trial 64x64)", `when_done` "measuring").
  std::function<ProgressFn(const std::string& label, const std::string& when_done)> stage;
  /// A line for a person: each size a size = "auto" search measured ("table 'NAME': size = auto:
  /// ..."), and a stop while baking.
  std::function<void(const std::string& line)> note;
  /// A warning of a baked table (a clamped value, a tolerance it missed).
  std::function<void(const std::string& table, const std::string& warning)> warning;
  /// A bake that writes: called once every file is complete in its temporary, before the first is
  /// renamed into place. If it throws (a summary that stdout cannot take), no file is replaced.
  std::function<void(const BakeReport& report)> before_commit;
};

struct PipelineOptions {
  std::optional<std::string> output_dir;  ///< instead of the recipe's [output] dir; must not be empty
  std::vector<std::string> only;          ///< the tables to bake, by name; empty: every table
  std::string check;                      ///< a directory of golden files: compare with them, write no table
  DiffTolerance tolerance;                ///< of the comparison with `check`
  std::optional<std::string> report;      ///< a JSON file: the summary (with `check`: the comparison)
  PreviewOptions preview;                 ///< the colour config of `png` previews
  int threads = 0;                        ///< worker threads; 0: all cores
  std::string preset;                     ///< the manifest names the recipe as this preset
  bool installed_recipe = false;          ///< the manifest names the recipe as the installed default
  /// With `check`: after comparing, write every file of the selected tables into the golden
  /// directory (created if missing) as a bake would, renamed into place together; no manifest.
  bool update = false;
  PipelineObserver observer;
};

/// One table of a bake.
struct BakedTable {
  Table table;                     ///< values, axes, error estimates, self-description
  TableReport summary;             ///< its line of the summary and of the report
  std::vector<std::string> files;  ///< the files written, in the order of its formats (none for a check)
};

/// One golden file of a check with `update`, and what the update did to it.
struct GoldenUpdate {
  std::string path;
  /// "created"; "unchanged" (the same bytes); or "updated: " and how the values differed
  /// ("A: 3 values beyond tolerance, max |difference| 2.4e-04; B: within tolerance, ...").
  std::string change;
};

/// What a bake wrote or compared.
struct BakeReport {
  std::string output_dir;          ///< where the files went ("" for a check, the golden directory for an update)
  std::vector<BakedTable> tables;  ///< in the recipe's order
  std::string manifest;            ///< OUTPUT_DIR/manifest.json ("" for a check)
  std::string report;              ///< the report file written, or ""
  std::optional<PathDiff> check;   ///< the comparison with the golden files, for a check
  std::vector<GoldenUpdate> updates;  ///< a check with `update`: each golden file, in the tables' order
  int exit_status = 0;             ///< 0: written (or updated), or equal within tolerance; 1: a check found differences

  std::vector<TableReport> summaries() const;
};

/// Bakes the tables of `recipe` that `options.only` names (all without it) and writes them, the
/// manifest and the report into the output directory, all renamed into place together; with
/// `options.check`, compares them with the golden files instead and writes only the report.
/// Throws UserError for bad options (exit code 2), OutputError, ReadError (a golden file),
/// Interrupted (SIGINT, SIGTERM; nothing is replaced) and InternalError.
BakeReport bake_recipe(const Recipe& recipe, const PipelineOptions& options = {});

/// The files bake_recipe(recipe, options) would write, without baking: each selected table's
/// files in the order of its formats, then the manifest and the report (a check: only the report;
/// an update: the golden files). Build systems declare them as the bake's outputs.
std::vector<std::string> planned_outputs(const Recipe& recipe, const PipelineOptions& options = {});

/// Limits the bake to `threads` workers while the returned object lives (0: all cores, no limit;
/// see WorkerLimit); throws UserError for a negative count.
std::unique_ptr<WorkerLimit> thread_limit(int threads);

}  // namespace brdfbake
