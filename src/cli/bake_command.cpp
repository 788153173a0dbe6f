// SPDX-License-Identifier: MIT
// `brdfbake bake`: recipe -> specs -> tables -> files (or, with --check, a comparison).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>

#include "brdfbake/integrate/cancel.h"
#include "brdfbake/io/atomic_file.h"
#include "brdfbake/io/check.h"
#include "brdfbake/io/input_file.h"
#include "brdfbake/io/manifest.h"
#include "brdfbake/io/output_dir.h"
#include "brdfbake/io/reader.h"
#include "brdfbake/io/report.h"
#include "brdfbake/io/writer.h"
#include "brdfbake/recipe/presets.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/bake.h"
#include "commands.h"
#include "progress.h"

namespace brdfbake::cli {

namespace {

/// `--preset list`: the names, one a line, each followed (in one aligned column) by the first line
/// of the preset's comment.
int list_presets(const std::vector<std::string>& dirs) {
  const std::vector<std::string> names = preset_names(dirs);
  size_t width = 0;
  for (const std::string& name : names) width = std::max(width, name.size());
  for (const std::string& name : names) {
    // Through the capped reader: a preset directory may hold a FIFO or a huge file named *.toml.
    const std::string text = read_input(preset_path(name, dirs), 65536, "the preset file");
    const std::string line = text.substr(0, text.find('\n'));
    const std::string what = line.rfind("# ", 0) == 0 ? line.substr(2) : "";
    std::cout << (what.empty() ? name : name + std::string(width - name.size() + 2, ' ') + what) << "\n";
  }
  return 0;
}

/// What a bake will write, and what writes each: the tables' files, the manifest, the report.
std::vector<PlannedFile> planned_files(const std::string& dir, const std::vector<const TableJob*>& specs,
                                       const std::string& manifest, const std::string& report) {
  std::vector<PlannedFile> files;
  for (const TableJob* job : specs) {
    const TableOutput& spec = output_of(*job);
    for (Format f : spec.formats) files.push_back({output_path(spec, f, dir), "table '" + spec.name + "' (" + name(f) + ")"});
  }
  files.push_back({manifest, "the manifest"});
  if (!report.empty()) files.push_back({report, "--report"});
  return files;
}

bool makes_preview(const TableJob* job) {
  const TableOutput& spec = output_of(*job);
  return std::count(spec.formats.begin(), spec.formats.end(), Format::png) > 0;
}

/// Every precondition of the writing, checked before baking (found now, not after a long bake):
/// no two outputs are one file, the previews' colour config, display and view exist, and no file
/// the bake would replace is read-only, a link or named too long (all before anything is created);
/// then the output directory exists, is locked for this bake until the commit and takes files;
/// last, with the lock held, the temporaries of a killed bake are removed.
std::unique_ptr<DirectoryLock> prepare_output(const std::string& dir, const std::vector<const TableJob*>& specs,
                                              const std::string& manifest, const std::string& report,
                                              const PreviewOptions& preview) {
  const std::vector<PlannedFile> files = planned_files(dir, specs, manifest, report);
  check_distinct(files);
  if (std::any_of(specs.begin(), specs.end(), makes_preview)) check_preview_options(preview);
  for (const PlannedFile& f : files) check_replaceable(f.path);  // again at the commit
  ensure_directory(dir);
  auto lock = std::make_unique<DirectoryLock>(dir);
  check_writable_directory(dir);
  if (!report.empty()) {
    const std::string report_dir = std::filesystem::path(report).parent_path().string();
    check_writable_directory(report_dir.empty() ? "." : report_dir);
  }
  remove_stale_temporaries(dir);
  return lock;
}

/// bake --check: what must hold before baking. The previews' colour config (previews are compared
/// byte for byte); a --report FILE is writable and none of the golden files (it would replace one).
void prepare_check(const BakeOptions& o, const std::vector<const TableJob*>& specs) {
  if (std::any_of(specs.begin(), specs.end(), makes_preview)) check_preview_options(o.preview);
  if (o.report.empty()) return;
  std::error_code ec;
  const std::filesystem::path report = std::filesystem::weakly_canonical(o.report, ec);
  for (const TableJob* job : specs) {
    const TableOutput& spec = output_of(*job);
    for (Format f : spec.formats) {
      const std::string golden = output_path(spec, f, o.check);
      if (!ec && report == std::filesystem::weakly_canonical(golden, ec)) {
        throw UsageError("--report " + o.report + ": is the golden file " + golden + " that --check compares");
      }
    }
  }
  check_replaceable(o.report);
  const std::string report_dir = std::filesystem::path(o.report).parent_path().string();
  check_writable_directory(report_dir.empty() ? "." : report_dir);
}

/// bake --check: the comparison on stdout and, with --report FILE, as JSON in FILE; 0 equal, 1 different.
int finish_check(const PathDiff& check, const BakeOptions& o, OutputBatch& batch) {
  require_comparison(check, o.check);
  if (!o.report.empty()) {
    write_text_file(o.report, diff_json(check).dump(2) + "\n");
    throw_if_stopped();
    batch.commit();
  }
  return report_diff(check, false);
}

/// The summary on stdout; a stdout that cannot take it (a full disk, /dev/full) is an error.
void print_summary(const std::string& text) {
  std::cout << text << std::flush;
  if (!std::cout) throw OutputError(std::string("cannot write the summary to standard output: ") + std::strerror(errno));
}

/// The recipe a bake reads: RECIPE as given, the preset, or, for an installed binary run where
/// there is no configs/default.toml, its PREFIX/share/brdfbake/default.toml (and it says so).
RecipeSource chosen_recipe(const BakeOptions& o, CLI::App* command) {
  const bool given = command->get_option("recipe")->count() > 0;
  if (!o.preset.empty()) {
    if (given) throw UsageError("give a recipe or --preset, not both");
    return {preset_path(o.preset, preset_directories(executable_path())), o.preset, false};
  }
  std::error_code ec;
  if (given || std::filesystem::exists(o.recipe, ec)) return {o.recipe, "", false};
  const std::string installed = installed_data_directory(executable_path());
  const std::string fallback = installed + "/default.toml";
  if (installed.empty() || !std::filesystem::is_regular_file(fallback, ec)) return {o.recipe, "", false};
  if (!o.quiet) std::cerr << "brdfbake bake: no " << o.recipe << " here; baking the installed " << fallback << "\n";
  return {fallback, "", true};
}

}  // namespace

int run_bake(BakeOptions o, CLI::App* command) {
  if (o.preset == "list") return list_presets(preset_directories(executable_path()));
  const RecipeSource source = chosen_recipe(o, command);
  o.recipe = source.file;
  const Recipe recipe = load_recipe(o.recipe);
  const std::set<std::string> only(o.only.begin(), o.only.end());
  std::vector<const TableJob*> specs;  // the tables --only selects, or all of them
  for (const TableJob& s : recipe.tables) {
    if (only.empty() || only.count(output_of(s).name)) specs.push_back(&s);
  }
  for (const std::string& name : only) {
    const auto named = [&](const TableJob* s) { return output_of(*s).name == name; };
    if (std::none_of(specs.begin(), specs.end(), named)) throw UsageError("--only " + name + ": no table of that name in " + o.recipe);
  }
  if (command->get_option("--output")->count() > 0 && o.output_dir.empty()) throw UsageError("-o: the output directory must not be empty");
  if (command->get_option("--report")->count() > 0 && o.report.empty()) throw UsageError("--report: the file name must not be empty");
  const std::string dir = o.output_dir.empty() ? recipe.output_dir : o.output_dir;
  const auto threads = thread_limit(o.threads);
  if (!o.check.empty() && !std::filesystem::is_directory(o.check)) {
    throw UsageError("--check " + o.check + ": not a directory of golden tables");
  }
  const bool checking = !o.check.empty();
  PathDiff check;
  const std::string manifest_path = (std::filesystem::path(dir) / "manifest.json").string();
  if (checking) prepare_check(o, specs);
  const auto lock = checking ? nullptr : prepare_output(dir, specs, manifest_path, o.report, o.preview);
  OutputBatch batch;  // every file appears at the end, together, or none does
  std::vector<TableReport> reports;
  std::vector<Table> tables;
  std::vector<ManifestTable> manifest;
  tables.reserve(specs.size());  // the manifest points into it
  {
    ProgressLine progress(!o.quiet, checking ? "comparing" : "writing");
    for (const TableJob* s : specs) {
      const TableOutput& spec = output_of(*s);
      tables.push_back(bake_with_progress(*s, progress));
      const Table& table = tables.back();
      for (const std::string& w : table.warnings) std::cerr << "brdfbake bake: warning: table '" << table.name << "': " << w << "\n";
      if (checking) check_table(table, spec, o.check, o.tolerance, o.preview, check);
      else manifest.push_back({&table, &spec, write_table_into(table, spec, dir, o.preview)});
      reports.push_back(report_of(table));
    }
  }
  if (checking) return finish_check(check, o, batch);
  lock->check_in_place();  // the manifest reads the temporaries back: they must still be there
  write_text_file(manifest_path, manifest_json(source, dir, manifest));
  if (!o.report.empty()) write_text_file(o.report, report_json(reports));
  throw_if_stopped();
  if (!o.quiet) print_summary(summary_text(reports, dir));  // before the commit: a stdout that fails changes nothing
  lock->check_in_place();
  batch.commit();
  throw_if_stopped();  // a signal during the commit: the renames ran on, every file is new; still 130/143
  return 0;
}

}  // namespace brdfbake::cli
