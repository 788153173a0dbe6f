// SPDX-License-Identifier: MIT
// `brdfbake bake`: recipe -> specs -> tables -> files (or, with --check, a comparison).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "brdfbake/integrate/cancel.h"
#include "brdfbake/io/atomic_file.h"
#include "brdfbake/io/manifest.h"
#include "brdfbake/io/reader.h"
#include "brdfbake/io/report.h"
#include "brdfbake/io/writer.h"
#include "brdfbake/recipe/presets.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/bake.h"
#include "commands.h"

namespace brdfbake::cli {

namespace {

/// A duration as a person reads it: "42 s", "7 min 05 s", "52 h 38 min".
std::string human_duration(double seconds) {
  const long s = std::lround(seconds);
  char buf[48];
  if (s < 60) std::snprintf(buf, sizeof buf, "%ld s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, s / 60 % 60);
  return buf;
}

/// The progress line on stderr: only on a terminal, only once a table has baked for a second.
/// The ETA is the table's own: its elapsed time scaled by the fraction still to do.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}
  ~ProgressLine() {
    if (shown_) std::fputs("\n", stderr);
  }
  ProgressFn reporter(const std::string& table) {
    if (!enabled_) return {};
    const auto start = std::chrono::steady_clock::now();
    return [this, table, start, last = 0.0](double fraction) mutable {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (t < 1.0 || (t - last < 0.1 && fraction < 1)) return;
      last = t;
      shown_ = true;
      const std::string eta = fraction > 0 ? "about " + human_duration(t * (1 - fraction) / fraction) + " to go" : "";
      std::fprintf(stderr, "\rbrdfbake: %s %*.*f%%  %s, %s   ", table.c_str(), 6, fraction < 0.01 ? 3 : 1, 100 * fraction,
                   human_duration(t).c_str(), eta.c_str());
      std::fflush(stderr);
    };
  }

 private:
  bool enabled_;
  bool shown_ = false;
};

/// `--preset list`: the names, one a line, with the first line of each preset's comment.
int list_presets(const std::vector<std::string>& dirs) {
  for (const std::string& name : preset_names(dirs)) {
    std::ifstream in(preset_path(name, dirs));
    std::string line;
    std::getline(in, line);
    std::cout << name << (line.rfind("# ", 0) == 0 ? "  " + line.substr(2) : "") << "\n";
  }
  return 0;
}

/// bake --check DIR: each table file the recipe would write (EXR, KTX2) against DIR's copy.
void check_table(const Table& t, const TableSpec& spec, const std::string& golden_dir, const DiffTolerance& tol, PathDiff& out) {
  const Table stored = as_stored(t);  // what the files would hold
  for (Format f : spec.formats) {
    if (f != Format::exr && f != Format::ktx2) continue;
    const std::string name = spec.name + extension(f);
    const std::string golden = (std::filesystem::path(golden_dir) / name).string();
    if (!std::filesystem::exists(golden)) {
      out.one_sided.push_back("only in the bake: " + name + " (no " + golden + ")");
      continue;
    }
    TableDiff d = diff_tables(read_table(golden), stored, tol);
    d.golden = golden, d.candidate = "the bake's " + name;
    out.tables.push_back(std::move(d));
  }
}

/// Before baking: the output directory exists and takes files, the temporaries of a killed bake
/// are gone, and no file the bake would replace is read-only (found now, not after a long bake).
void prepare_output(const std::string& dir, const std::vector<const TableSpec*>& specs, const std::string& manifest,
                    const std::string& report) {
  ensure_directory(dir);
  check_writable_directory(dir);
  remove_stale_temporaries(dir);
  for (const TableSpec* spec : specs) {
    for (Format f : spec->formats) check_replaceable(output_path(*spec, f, dir));
  }
  check_replaceable(manifest);
  if (report.empty()) return;
  check_replaceable(report);
  const std::string report_dir = std::filesystem::path(report).parent_path().string();
  check_writable_directory(report_dir.empty() ? "." : report_dir);
}

}  // namespace

int run_bake(BakeOptions o, CLI::App* command) {
  if (!o.preset.empty()) {
    const auto dirs = preset_directories(executable_path());
    if (o.preset == "list") return list_presets(dirs);
    if (command->get_option("recipe")->count() > 0) throw UsageError("give a recipe or --preset, not both");
    o.recipe = preset_path(o.preset, dirs);
  }
  const Recipe recipe = load_recipe(o.recipe);
  const std::set<std::string> only(o.only.begin(), o.only.end());
  std::vector<const TableSpec*> specs;  // the tables --only selects, or all of them
  for (const TableSpec& s : recipe.tables) {
    if (only.empty() || only.count(s.name)) specs.push_back(&s);
  }
  for (const std::string& name : only) {
    const auto named = [&](const TableSpec* s) { return s->name == name; };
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
  if (!checking) prepare_output(dir, specs, manifest_path, o.report);
  OutputBatch batch;  // every file appears at the end, together, or none does
  std::vector<TableReport> reports;
  std::vector<Table> tables;
  std::vector<ManifestTable> manifest;
  tables.reserve(specs.size());  // the manifest points into it
  {
    ProgressLine progress(!o.quiet);
    for (const TableSpec* s : specs) {
      const TableSpec& spec = *s;
      tables.push_back(bake(spec, progress.reporter(spec.name)));
      const Table& table = tables.back();
      for (const std::string& w : table.warnings) std::cerr << "brdfbake bake: warning: table '" << table.name << "': " << w << "\n";
      if (checking) check_table(table, spec, o.check, o.tolerance, check);
      else manifest.push_back({&table, &spec, write_table(table, spec, dir, o.preview)});
      reports.push_back(report_of(table));
    }
  }
  if (checking) return report_diff(check, false);
  write_text_file(manifest_path, manifest_json(o.recipe, dir, manifest));
  if (!o.report.empty()) write_text_file(o.report, report_json(reports));
  throw_if_stopped();
  batch.commit();
  if (!o.quiet) std::cout << summary_text(reports);
  return 0;
}


}  // namespace brdfbake::cli
