// SPDX-License-Identifier: MIT
// brdfbake's command line: CLI11 fills the options and calls the library. No globals.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <csignal>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <tbb/global_control.h>

#include "brdfbake/chart/tradeoff.h"
#include "brdfbake/integrate/cancel.h"
#include "brdfbake/io/atomic_file.h"
#include "brdfbake/io/diff.h"
#include "brdfbake/io/inspect.h"
#include "brdfbake/io/reader.h"
#include "brdfbake/io/manifest.h"
#include "brdfbake/io/report.h"
#include "brdfbake/io/writer.h"
#include "brdfbake/recipe/presets.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/version.h"

namespace {

using namespace brdfbake;

/// Bad input: the message is printed as one line and the exit code is 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct BakeOptions {
  std::string recipe = "configs/default.toml";
  std::string preset;  ///< NAME of configs/presets/NAME.toml, or "list"
  std::string check;   ///< --check DIR: diff against golden files instead of writing
  DiffTolerance tolerance;
  std::string output_dir;  ///< overrides the recipe's [output] dir
  int threads = 0;         ///< 0: all cores
  std::vector<std::string> only;
  bool quiet = false;
  std::string report;
  PreviewOptions preview;
};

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
  int threads = 0;
  bool quiet = false;
};

/// Limits oneTBB to `threads` workers for the lifetime of the returned object (0: all cores).
std::unique_ptr<tbb::global_control> thread_limit(int threads) {
  if (threads < 0) throw UsageError("-j must be >= 1");
  if (threads == 0) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
}

int run_chart(const ChartCommand& o) {
  const auto threads = thread_limit(o.threads);
  ChartOptions options;
  options.quick = o.quick;
  options.budget_ms = o.budget_ms;
  if (!o.quiet) options.log = [](const std::string& m) { std::cerr << "brdfbake chart: " << m << "\n"; };
  const ChartResult r = run_chart(options);
  ensure_directory(o.output_dir);
  write_text_file(o.output_dir + "/tradeoff.csv", tradeoff_csv(r.points));
  for (const ErrorMap& m : r.maps) write_text_file(o.output_dir + "/" + file_stem(m) + ".csv", error_map_csv(m));
  std::cout << tradeoff_summary(r.points) << "\n" << r.comparison;
  if (!o.plot) return 0;
  const char* env = std::getenv("BRDFBAKE_CHART_SCRIPT");
  const std::string script = env && *env ? env : BRDFBAKE_CHART_SCRIPT;
  // Debian's own interpreter, where apt installs matplotlib, even if another python3 comes first.
  const std::string python = std::system("test -x /usr/bin/python3") == 0 ? "/usr/bin/python3" : "python3";
  const std::string command = python + " '" + script + "' '" + o.output_dir + "'";
  if (std::system(command.c_str()) != 0) {
    throw UsageError("drawing the chart failed (" + command + "): python3 with matplotlib is needed; the CSV is in " +
                     o.output_dir);
  }
  if (!o.quiet) std::cerr << "brdfbake chart: wrote " << o.output_dir << "/tradeoff.{csv,png,svg} and heatmaps\n";
  return 0;
}

int run_inspect(const InspectOptions& o) {
  const Table t = read_table(o.file);
  const std::string format = file_format(o.file);
  std::cout << (o.json ? inspect_json(t, o.file, format) : inspect_text(t, o.file, format));
  return 0;
}

int run_preview(const PreviewCommand& o) {
  const std::filesystem::path in(o.file);
  const std::string out = o.output.empty() ? (in.parent_path() / (in.stem().string() + ".preview.png")).string() : o.output;
  const std::string suffix = ".preview.png";
  if (out.size() < suffix.size() || out.compare(out.size() - suffix.size(), suffix.size(), suffix) != 0) {
    throw UsageError("-o " + out + ": a preview's name must end in .preview.png, so that it is never taken for data");
  }
  write_preview(read_table(o.file), out, o.preview);
  return 0;
}

/// --ocio, --display, --view.
void add_colour_options(CLI::App* cmd, PreviewOptions& p) {
  cmd->add_option("--ocio", p.config, "OpenColorIO config (default: $OCIO, else configs/ocio/config.ocio)")->type_name("FILE");
  cmd->add_option("--display", p.display, "OCIO display (default: the config's)");
  cmd->add_option("--view", p.view, "OCIO view (default: the display's)");
}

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

/// diff GOLDEN NEW: the tolerances and the report's forms.
struct DiffCommand {
  std::string golden, candidate;
  DiffTolerance tolerance;
  bool json = false;
  std::string heatmap;
};

/// --abs-tol, --rel-tol, --ulps.
void add_tolerance_options(CLI::App* cmd, DiffTolerance& t) {
  cmd->add_option_function<double>("--abs-tol", [&t](double v) { t.abs = v; }, "Absolute tolerance")->check(CLI::NonNegativeNumber);
  cmd->add_option_function<double>("--rel-tol", [&t](double v) { t.rel = v; }, "Relative tolerance")->check(CLI::NonNegativeNumber);
  cmd->add_option_function<int64_t>("--ulps", [&t](int64_t v) { t.ulps = v; }, "Tolerance in units in the last place of the storage precision")
      ->check(CLI::NonNegativeNumber);
}

/// Prints the report; the exit code: 0 equal within tolerance, 1 different.
int report_diff(const PathDiff& d, bool json) {
  std::cout << (json ? diff_json(d).dump(2) + "\n" : diff_text(d));
  return d.equal() ? 0 : 1;
}

int run_diff(const DiffCommand& o) {
  const PathDiff d = diff_paths(o.golden, o.candidate, o.tolerance);
  if (!o.heatmap.empty()) {
    if (d.tables.size() != 1 || !d.tables[0].mismatches.empty()) {
      throw UsageError("--heatmap " + o.heatmap + ": needs one pair of tables of the same shape");
    }
    write_diff_heatmap(d.tables[0], o.heatmap);
  }
  return report_diff(d, o.json);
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"brdfbake: bakes BRDF lookup tables (split-sum DFG, energy compensation, Smith masking)"};
  app.set_version_flag("--version", std::string("brdfbake ") + brdfbake::version);
  app.require_subcommand(1);
  BakeOptions bake_options;
  CLI::App* bake = app.add_subcommand("bake", "Bake the tables of a recipe into image files");
  bake->add_option("recipe", bake_options.recipe, "Recipe file (TOML)")->capture_default_str();
  bake->add_option("--preset", bake_options.preset, "Bake the engine preset NAME (configs/presets/NAME.toml); 'list' lists them")
      ->type_name("NAME");
  bake->add_option("-o,--output", bake_options.output_dir, "Output directory (overrides the recipe's [output] dir)");
  bake->add_option("-j,--threads", bake_options.threads, "Worker threads (default: all cores)");
  bake->add_option("--only", bake_options.only, "Bake only the table NAME (repeatable)")->type_name("NAME");
  bake->add_flag("-q,--quiet", bake_options.quiet, "No progress line and no summary");
  bake->add_option("--report", bake_options.report, "Write a JSON report of the bake to FILE")->type_name("FILE");
  bake->add_option("--check", bake_options.check, "Bake in memory and diff against the golden files in DIR (exit 0 equal, 1 different)")
      ->type_name("DIR");
  add_tolerance_options(bake, bake_options.tolerance);
  add_colour_options(bake, bake_options.preview);
  InspectOptions inspect_options;
  CLI::App* inspect = app.add_subcommand("inspect", "Print what an EXR or KTX2 table file holds");
  inspect->add_option("file", inspect_options.file, "EXR or KTX2 file")->required();
  inspect->add_flag("--json", inspect_options.json, "Print JSON");
  PreviewCommand preview_options;
  CLI::App* preview = app.add_subcommand("preview", "Write a colour-managed PNG preview of a table file");
  preview->add_option("file", preview_options.file, "EXR or KTX2 file")->required();
  preview->add_option("-o,--output", preview_options.output, "Output PNG (must end in .preview.png)");
  add_colour_options(preview, preview_options.preview);
  DiffCommand diff_options;
  CLI::App* diff = app.add_subcommand("diff", "Compare table files (EXR, KTX2) or directories with golden copies");
  diff->add_option("golden", diff_options.golden, "Golden file or directory")->required();
  diff->add_option("new", diff_options.candidate, "New file or directory")->required();
  add_tolerance_options(diff, diff_options.tolerance);
  diff->add_flag("--json", diff_options.json, "Print the report as JSON");
  diff->add_option("--heatmap", diff_options.heatmap, "Write a colour-managed heatmap of |difference| (red: beyond tolerance)")
      ->type_name("OUT.png");
  ChartCommand chart_options;
  CLI::App* chart = app.add_subcommand("chart", "Chart speed against accuracy for every integration method");
  chart->add_option("-o,--output", chart_options.output_dir, "Output directory")->capture_default_str();
  chart->add_option("-j,--threads", chart_options.threads, "Worker threads (default: all cores)");
  chart->add_option("--budget-ms", chart_options.budget_ms, "Skip ladder steps predicted to take longer")->capture_default_str();
  chart->add_flag("--quick", chart_options.quick, "Small tables and short ladders");
  chart->add_flag("!--plot", chart_options.plot, "Do not draw the PNG/SVG chart (write the CSV only)");
  chart->add_flag("-q,--quiet", chart_options.quiet, "No progress messages");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "brdfbake: " << e.what() << " (see brdfbake --help)\n";
    return 2;
  }
  const std::string verb = app.get_subcommands().front()->get_name();
  // SIGINT / SIGTERM: the work loops stop at the next item and the output files unwind (cancel.h).
  for (int sig : {SIGINT, SIGTERM}) std::signal(sig, [](int s) { brdfbake::request_stop(s); });
  // A file-size limit (ulimit -f) then fails the write like a full disk, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    if (bake->parsed()) return run_bake(bake_options, bake);
    if (inspect->parsed()) return run_inspect(inspect_options);
    if (preview->parsed()) return run_preview(preview_options);
    if (diff->parsed()) return run_diff(diff_options);
    return run_chart(chart_options);
  } catch (const brdfbake::Interrupted& e) {
    std::cerr << "brdfbake " << verb << ": " << e.what() << ": stopped; finished files are complete, no partial file remains\n";
    return 128 + e.signal;
  } catch (const brdfbake::RecipeError& e) {
    std::cerr << "brdfbake " << verb << ": " << brdfbake::one_line(e.what()) << "\n";
    return 2;
  } catch (const brdfbake::OutputError& e) {
    std::cerr << "brdfbake " << verb << ": " << brdfbake::one_line(e.what()) << "\n";
    return 2;
  } catch (const brdfbake::ReadError& e) {
    std::cerr << "brdfbake " << verb << ": " << brdfbake::one_line(e.what()) << "\n";
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "brdfbake " << verb << ": " << brdfbake::one_line(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "brdfbake " << verb << ": internal error: " << brdfbake::one_line(e.what()) << "\n";
    return 1;
  }
}
