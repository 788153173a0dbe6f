// SPDX-License-Identifier: MIT
#include "brdfbake/pipeline.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "brdfbake/integrate/parallel.h"
#include "platform/cancel.h"
#include "platform/atomic_file.h"
#include "io/check.h"
#include "io/manifest.h"
#include "platform/output_dir.h"
#include "brdfbake/io/reader.h"
#include "brdfbake/io/writer.h"
#include "platform/image_module.h"
#include "tables/auto_size.h"
#include "brdfbake/tables/bake.h"

namespace brdfbake {

namespace {

using Specs = std::vector<const TableJob*>;

/// The tables `names` selects, in the recipe's order, or all of them.
Specs select_tables(const Recipe& recipe, const std::vector<std::string>& names) {
  const std::set<std::string> only(names.begin(), names.end());
  Specs specs;
  for (const TableJob& s : recipe.tables) {
    if (only.empty() || only.count(output_of(s).name)) specs.push_back(&s);
  }
  for (const std::string& name : only) {
    const auto named = [&](const TableJob* s) { return output_of(*s).name == name; };
    if (std::none_of(specs.begin(), specs.end(), named)) throw UserError("--only " + name + ": no table of that name in " + recipe.path);
  }
  return specs;
}

/// Where a bake writes: its output directory and manifest; an update the golden directory and no
/// manifest; a plain check neither (only the report).
BakeReport planned_report(const Recipe& recipe, const PipelineOptions& o) {
  BakeReport r;
  r.report = o.report.value_or("");
  if (o.check.empty()) {
    r.output_dir = o.output_dir.value_or(recipe.output_dir);
    r.manifest = (std::filesystem::path(r.output_dir) / "manifest.json").string();
  } else if (o.update) {
    r.output_dir = o.check;
  }
  return r;
}

/// What a bake will write, and what writes each: the tables' files, the manifest, the report.
std::vector<PlannedFile> planned_files(const BakeReport& r, const Specs& specs) {
  std::vector<PlannedFile> files;
  for (const TableJob* job : r.output_dir.empty() ? Specs{} : specs) {
    const TableOutput& spec = output_of(*job);
    for (Format f : spec.formats) files.push_back({output_path(spec, f, r.output_dir), "table '" + spec.name + "' (" + name(f) + ")"});
  }
  if (!r.manifest.empty()) files.push_back({r.manifest, "the manifest"});
  if (!r.report.empty()) files.push_back({r.report, "--report"});
  return files;
}

/// Whether the table's outputs go through the colour config: previews and sheets.
bool makes_preview(const TableJob* job) {
  const std::vector<Format>& formats = output_of(*job).formats;
  return std::count(formats.begin(), formats.end(), Format::png) + std::count(formats.begin(), formats.end(), Format::sheet) > 0;
}

/// The OpenImageIO module, loaded now if a table's formats need it: without it the bake stops
/// before baking, naming the first table and format that needs it.
void check_image_module(const Specs& specs) {
  for (const TableJob* job : specs) {
    const TableOutput& spec = output_of(*job);
    for (Format f : spec.formats) {
      if (needs_image_module(f)) image_module("table '" + spec.name + "': format '" + name(f) + "'");
    }
  }
}

void check_report_directory(const std::string& report) {
  const std::string report_dir = std::filesystem::path(report).parent_path().string();
  check_writable_directory(report_dir.empty() ? "." : report_dir);
}

/// Every precondition of the writing, checked before baking (found now, not after a long bake):
/// no two outputs are one file, the previews' colour config, display and view exist, and no file
/// the bake would replace is read-only, a link or named too long (all before anything is created);
/// then the output directory exists, is locked for this bake until the commit and takes files;
/// last, with the lock held, the temporaries of a killed bake are removed.
std::unique_ptr<DirectoryLock> prepare_output(const BakeReport& r, const Specs& specs, const PreviewOptions& preview) {
  const std::vector<PlannedFile> files = planned_files(r, specs);
  check_distinct(files);
  if (std::any_of(specs.begin(), specs.end(), makes_preview)) check_preview_options(preview);
  check_image_module(specs);
  for (const PlannedFile& f : files) check_replaceable(f.path);  // again at the commit
  ensure_directory(r.output_dir);
  auto lock = std::make_unique<DirectoryLock>(r.output_dir);
  check_writable_directory(r.output_dir);
  if (!r.report.empty()) check_report_directory(r.report);
  remove_stale_temporaries(r.output_dir);
  return lock;
}

/// A check: what must hold before baking. The previews' colour config (previews are compared
/// byte for byte); a report file is writable and none of the golden files (it would replace one).
void prepare_check(const BakeReport& r, const Specs& specs, const PipelineOptions& o) {
  if (std::any_of(specs.begin(), specs.end(), makes_preview)) check_preview_options(o.preview);
  check_image_module(specs);
  if (r.report.empty()) return;
  std::error_code ec;
  const std::filesystem::path report = std::filesystem::weakly_canonical(r.report, ec);
  for (const TableJob* job : specs) {
    const TableOutput& spec = output_of(*job);
    for (Format f : spec.formats) {
      const std::string golden = output_path(spec, f, o.check);
      if (!ec && report == std::filesystem::weakly_canonical(golden, ec)) {
        throw UserError("--report " + r.report + ": is the golden file " + golden + " that --check compares");
      }
    }
  }
  check_replaceable(r.report);
  check_report_directory(r.report);
}

/// Bakes `spec`, telling `observer` its progress and the notes of a size = "auto" search. A stop
/// while baking is noted (every file of a bake appears at its end, so none is kept) and rethrown.
Table bake_observed(const TableJob& job, const PipelineObserver& observer) {
  const std::string& table = output_of(job).name;
  const Job* single = std::get_if<Job>(&job);
  const auto stage = [&](const std::string& label, const std::string& when_done) {
    return observer.stage ? observer.stage(label, when_done) : ProgressFn{};
  };
  const auto note = [&](const std::string& line) {
    if (observer.note) observer.note(line);
  };
  try {
    if (!single || !single->auto_size) return bake(job, stage(table, ""));
    AutoSizeObserver search;
    search.stage = [&](const std::string& s) { return stage(table + " (size = auto, " + s + ")", "measuring"); };
    search.log = [&](const std::string& line) { note("table '" + table + "': size = auto: " + line); };
    return bake_auto_size(*single, {}, search);  // what bake() does for it, observed
  } catch (const Interrupted&) {
    note("stopped while baking table '" + table + "'; nothing of this bake was written, the output directory is as it was");
    throw;
  }
}

/// A check compares `table` with its golden files; an update, which replaces them, one at a time,
/// so that a golden file that cannot be read is replaced and the others still compared.
void compare_with_golden(const Table& table, const TableOutput& spec, const PipelineOptions& o, PathDiff& out) {
  if (!o.update) return check_table(table, spec, o.check, o.tolerance, o.preview, out);
  for (Format f : spec.formats) {
    TableOutput one = spec;
    one.formats = {f};
    try {
      check_table(table, one, o.check, o.tolerance, o.preview, out);
    } catch (const ReadError&) {  // golden_updates: "its golden copy could not be read"
    }
  }
}

/// Bakes each table and writes it into the output directory (to temporaries: the current
/// OutputBatch renames them) or, for a check, compares it with its golden files.
void bake_tables(const Specs& specs, const PipelineOptions& o, BakeReport& r) {
  for (const TableJob* job : specs) {
    const TableOutput& spec = output_of(*job);
    Table table = bake_observed(*job, o.observer);
    for (const std::string& w : table.warnings) {
      if (o.observer.warning) o.observer.warning(table.name, w);
    }
    std::vector<std::string> files;
    if (r.check) compare_with_golden(table, spec, o, *r.check);
    if (!r.check || o.update) files = write_table_into(table, spec, r.output_dir, o.preview);
    TableReport summary = report_of(table);
    r.tables.push_back({std::move(table), std::move(summary), std::move(files)});
  }
}

/// A check: the tables compared, then the comparison as JSON in the report file, if one is asked for.
BakeReport check_recipe(const Specs& specs, const PipelineOptions& o, BakeReport r) {
  prepare_check(r, specs, o);
  r.check.emplace();
  bake_tables(specs, o, r);
  require_comparison(*r.check, o.check);
  if (!r.report.empty()) {
    OutputBatch batch;
    write_text_file(r.report, diff_json(*r.check).dump(2) + "\n");
    throw_if_stopped();
    batch.commit();
  }
  r.exit_status = r.check->equal() ? 0 : 1;
  return r;
}

std::vector<ManifestTable> manifest_tables(const Specs& specs, const BakeReport& r) {
  std::vector<ManifestTable> tables;
  for (size_t i = 0; i < specs.size(); ++i) tables.push_back({&r.tables[i].table, &output_of(*specs[i]), r.tables[i].files});
  return tables;
}

/// Whether the file at `a` holds the same bytes as the file at `b`.
bool same_bytes(const std::string& a, const std::string& b) {
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  return std::equal(std::istreambuf_iterator<char>(fa), {}, std::istreambuf_iterator<char>(fb), {});
}

/// What an update does to each golden file: its bake, written to a temporary, against the file.
std::vector<GoldenUpdate> golden_updates(const BakeReport& r) {
  std::vector<GoldenUpdate> updates;
  for (const BakedTable& t : r.tables) {
    for (const std::string& path : t.files) {
      const auto compared_with = [&](const TableDiff& d) { return d.golden == path; };
      const auto compared = std::find_if(r.check->tables.begin(), r.check->tables.end(), compared_with);
      if (!std::filesystem::exists(path)) updates.push_back({path, "created"});
      else if (compared == r.check->tables.end()) updates.push_back({path, "updated: its golden copy could not be read"});
      else if (same_bytes(current_location(path), path)) updates.push_back({path, "unchanged"});
      else updates.push_back({path, "updated: " + change_summary(*compared)});
    }
  }
  return updates;
}

/// A check with update: the comparison as a check makes it, then every file written into the
/// golden directory as a bake writes it (no manifest), renamed into place together.
BakeReport update_recipe(const Specs& specs, const PipelineOptions& o, BakeReport r) {
  if (!r.report.empty()) throw UserError("--update: --report is not taken with it (the update says what it changed)");
  const std::unique_ptr<DirectoryLock> lock = prepare_output(r, specs, o.preview);
  OutputBatch batch;
  r.check.emplace();
  bake_tables(specs, o, r);
  lock->check_in_place();
  r.updates = golden_updates(r);
  throw_if_stopped();
  batch.commit();
  throw_if_stopped();
  return r;
}

/// A bake that writes: the tables, the manifest and the report, renamed into place together.
BakeReport write_recipe(const Recipe& recipe, const Specs& specs, const PipelineOptions& o, BakeReport r) {
  const std::unique_ptr<DirectoryLock> lock = prepare_output(r, specs, o.preview);
  OutputBatch batch;  // every file appears at the end, together, or none does
  bake_tables(specs, o, r);
  lock->check_in_place();  // the manifest reads the temporaries back: they must still be there
  const RecipeSource source{recipe.path, o.preset, o.installed_recipe};
  write_text_file(r.manifest, manifest_json(source, r.output_dir, manifest_tables(specs, r)));
  if (!r.report.empty()) write_text_file(r.report, report_json(r.summaries()));
  throw_if_stopped();
  if (o.observer.before_commit) o.observer.before_commit(r);  // before the commit: a failure here changes nothing
  lock->check_in_place();
  batch.commit();
  throw_if_stopped();  // a signal during the commit: the renames ran on, every file is new; still Interrupted
  return r;
}

}  // namespace

std::vector<TableReport> BakeReport::summaries() const {
  std::vector<TableReport> s;
  for (const BakedTable& t : tables) s.push_back(t.summary);
  return s;
}

namespace {

/// Whether a bake is big enough to start the pool before its first table: 4096 texels or more
/// (a 64 x 64 table of the cheapest kind is ~2 ms of work; the pool takes ~4 ms of CPU to start,
/// on the core that is idle while the recipe and the output directory are prepared). Combined
/// and auto-sized tables count as big. A smaller bake starts it only if its pace calls for it
/// (parallel_items).
bool worth_a_pool(const Specs& specs) {
  int64_t texels = 0;
  for (const TableJob* job : specs) {
    const Job* single = std::get_if<Job>(job);
    if (!single || single->auto_size || single->size.empty()) return true;
    int64_t n = 1;
    for (int s : single->size) n *= s;
    texels += n;
  }
  return texels >= 4096;
}

}  // namespace

BakeReport bake_recipe(const Recipe& recipe, const PipelineOptions& o) {
  const Specs specs = select_tables(recipe, o.only);
  if (o.output_dir && o.output_dir->empty()) throw UserError("-o: the output directory must not be empty");
  if (o.report && o.report->empty()) throw UserError("--report: the file name must not be empty");
  const auto threads = thread_limit(o.threads);
  const EarlyPoolStart pool(worth_a_pool(specs));
  if (o.update && o.check.empty()) throw UserError("--update: needs --check DIR, the golden directory it writes");
  if (!o.check.empty() && !o.update && !std::filesystem::is_directory(o.check)) {
    throw UserError("--check " + o.check + ": not a directory of golden tables (--update creates it)");
  }
  BakeReport r = planned_report(recipe, o);
  if (o.update) return update_recipe(specs, o, std::move(r));
  return o.check.empty() ? write_recipe(recipe, specs, o, std::move(r)) : check_recipe(specs, o, std::move(r));
}

std::vector<std::string> planned_outputs(const Recipe& recipe, const PipelineOptions& o) {
  std::vector<std::string> paths;
  for (const PlannedFile& f : planned_files(planned_report(recipe, o), select_tables(recipe, o.only))) paths.push_back(f.path);
  return paths;
}

std::unique_ptr<WorkerLimit> thread_limit(int threads) {
  if (threads < 0) throw UserError("-j " + std::to_string(threads) + ": the thread count must be 0 (all cores) or more");
  return threads == 0 ? nullptr : std::make_unique<WorkerLimit>(threads);
}

}  // namespace brdfbake
