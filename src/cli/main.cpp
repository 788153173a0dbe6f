// SPDX-License-Identifier: MIT
// brdfbake's command line: CLI11 fills the options and calls the verbs (commands.h). No globals.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <csignal>
#include <iostream>

#include "brdfbake/errors.h"
#include "platform/cancel.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/table.h"
#include "brdfbake/version.h"
#include "commands.h"

using namespace brdfbake::cli;

namespace {

/// "unknown command 'bakee'; did you mean 'bake'?" when the first argument is a word that names
/// no command (CLI11 would say only "A subcommand is required"), else "".
std::string unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-' || argv[1][0] == '\0') return "";
  const std::string word = argv[1];
  std::string closest, all;
  size_t best = std::string::npos;
  for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; })) {
    const std::string& name = c->get_name();
    if (name == word) return "";
    all += (all.empty() ? "" : ", ") + name;
    if (const size_t d = brdfbake::edit_distance(word, name); d < best) best = d, closest = name;
  }
  // A suggestion only where it is plausibly a typo: within a third of the word's letters (at least 2).
  const bool close = best <= std::max<size_t>(2, word.size() / 3);
  return "unknown command '" + brdfbake::one_line(word) + "'" + (close ? "; did you mean '" + closest + "'?" : "") +
         " (commands: " + all + "; see brdfbake --help)";
}

/// SIGINT / SIGTERM are recorded (integrate/cancel.h) and the work loops stop at their next check.
/// sigaction without SA_RESTART (std::signal restarts): a blocking open, read or poll (a FIFO, a
/// pipe, a terminal) returns EINTR, so the reader sees the stop instead of waiting on.
void catch_stop_signals() {
  struct sigaction stop {};
  stop.sa_handler = [](int s) { brdfbake::request_stop(s); };
  sigemptyset(&stop.sa_mask);
  stop.sa_flags = 0;
  for (int sig : {SIGINT, SIGTERM}) sigaction(sig, &stop, nullptr);
}

/// Every verb's options, filled by CLI11.
struct Options {
  BakeOptions bake;
  InspectOptions inspect;
  PreviewCommand preview;
  DiffCommand diff;
  ChartCommand chart;
};

void add_bake_options(CLI::App* bake, BakeOptions& o) {
  bake->add_option("recipe", o.recipe, "Recipe file (TOML)")->capture_default_str();
  bake->add_option("--preset", o.preset, "Bake the engine preset NAME (configs/presets/NAME.toml); 'list' lists them")
      ->type_name("NAME");
  bake->add_option("-o,--output", o.output_dir, "Output directory (overrides the recipe's [output] dir)");
  bake->add_option("-j,--threads", o.threads, "Worker threads (0, the default: all cores)");
  // One name per --only, so that `--only dfg RECIPE` leaves RECIPE the recipe.
  bake->add_option("--only", o.only, "Bake only the table NAME (repeatable: --only a --only b)")->type_name("NAME")->allow_extra_args(false);
  bake->add_flag("-q,--quiet", o.quiet, "No progress line and no summary");
  bake->add_option("--report", o.report, "Write a JSON report of the bake to FILE")->type_name("FILE");
  bake->add_option("--check", o.check, "Bake in memory and diff against the golden files in DIR (exit 0 equal, 1 different)")
      ->type_name("DIR");
  bake->add_flag("--update", o.update, "With --check DIR: write this bake's files into DIR (created if missing), saying how each changed");
  bake->add_flag("--list-outputs", o.list_outputs, "Print the files this bake would write, one a line, and bake nothing");
  add_tolerance_options(bake, o.tolerance);
  add_colour_options(bake, o.preview);
}

void add_inspect_options(CLI::App* inspect, InspectOptions& o) {
  inspect->add_option("file", o.file, "EXR or KTX2 file, or any image OpenImageIO reads")->required();
  inspect->add_flag("--json", o.json, "Print JSON");
}

void add_preview_options(CLI::App* preview, PreviewCommand& o) {
  preview->add_option("file", o.file, "EXR or KTX2 file")->required();
  preview->add_option("-o,--output", o.output, "Output PNG (must end in .preview.png)");
  add_colour_options(preview, o.preview);
}

void add_diff_options(CLI::App* diff, DiffCommand& o) {
  diff->add_option("golden", o.golden, "Golden file or directory")->required();
  diff->add_option("new", o.candidate, "New file or directory")->required();
  add_tolerance_options(diff, o.tolerance);
  add_mapping_options(diff, o.mapping);
  diff->add_flag("--json", o.json, "Print the report as JSON");
  diff->add_option("--heatmap", o.heatmap, "Write a colour-managed heatmap of |difference| (red: beyond tolerance)")->type_name("OUT.png");
}

void add_chart_options(CLI::App* chart, ChartCommand& o) {
  chart->add_option("-o,--output", o.output_dir, "Output directory")->capture_default_str();
  chart->add_option("-j,--threads", o.threads, "Worker threads (0, the default: all cores)");
  chart->add_option("--budget-ms", o.budget_ms, "Skip ladder steps predicted to take longer")->capture_default_str();
  chart->add_flag("--quick", o.quick, "Small tables and short ladders");
  chart->add_option("--repeats", o.repeats, "Bakes per point: the chart shows their median time and range (default 5, 3 with --quick)")
      ->check(CLI::Range(1, 1000));
  chart->add_flag_callback("--no-plot", [&o] { o.plot = false; }, "Do not draw the PNG/SVG chart (write the CSV only)");
  chart->add_flag("-q,--quiet", o.quiet, "No progress messages");
}

/// The verbs, each with the function that gives it its options.
struct Verb {
  const char* name;
  const char* description;
  void (*add_options)(CLI::App*, Options&);
};

const Verb verbs[] = {
    {"bake", "Bake the tables of a recipe into image files", [](CLI::App* c, Options& o) { add_bake_options(c, o.bake); }},
    {"inspect", "Print what a table file holds (EXR, KTX2; PNG, TIFF, HDR, DDS, ... through OpenImageIO)",
     [](CLI::App* c, Options& o) { add_inspect_options(c, o.inspect); }},
    {"preview", "Write a colour-managed PNG preview of a table file", [](CLI::App* c, Options& o) { add_preview_options(c, o.preview); }},
    {"diff", "Compare table files (EXR, KTX2; PNG, TIFF, HDR, DDS, ... through OpenImageIO) or directories with golden copies",
     [](CLI::App* c, Options& o) { add_diff_options(c, o.diff); }},
    {"chart", "Chart speed against accuracy for every integration method", [](CLI::App* c, Options& o) { add_chart_options(c, o.chart); }},
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"brdfbake: bakes BRDF lookup tables (split-sum DFG, energy compensation, Smith masking)"};
  app.set_version_flag("--version", std::string("brdfbake ") + brdfbake::version);
  app.require_subcommand(1);
  // Only the verb named first gets its options (CLI11 spends ~10k instructions on each, a tenth of
  // a small bake's start-up); every verb gets them when the first argument names none (--help).
  Options options;
  const bool named = argc > 1 && std::any_of(std::begin(verbs), std::end(verbs), [&](const Verb& v) { return argv[1] == std::string(v.name); });
  CLI::App* sub[std::size(verbs)];
  for (size_t v = 0; v < std::size(verbs); ++v) {
    sub[v] = app.add_subcommand(verbs[v].name, verbs[v].description);
    if (!named || argv[1] == std::string(verbs[v].name)) verbs[v].add_options(sub[v], options);
  }
  CLI::App *bake = sub[0], *inspect = sub[1], *preview = sub[2], *diff = sub[3];
  if (const std::string unknown = unknown_command(app, argc, argv); !unknown.empty()) {
    std::cerr << "brdfbake: " << unknown << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "brdfbake: " << e.what() << " (see brdfbake --help)\n";
    return 2;
  }
  const std::string verb = app.get_subcommands().front()->get_name();
  catch_stop_signals();
  // A file-size limit (ulimit -f) then fails the write like a full disk, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    const int code = bake->parsed()      ? run_bake(options.bake, bake)
                     : inspect->parsed() ? run_inspect(options.inspect)
                     : preview->parsed() ? run_preview(options.preview)
                     : diff->parsed()    ? run_diff(options.diff)
                                         : run_chart(options.chart);
    // A stop the verb did not check for (it came after its last check) still ends the process as
    // the signal asked: its result is not what was asked for.
    brdfbake::throw_if_stopped();
    return code;
  } catch (const brdfbake::Interrupted& e) {
    std::cerr << "brdfbake " << verb << ": " << e.what() << ": stopped; no file was left half-written\n";
    return 128 + e.signal;
  } catch (const brdfbake::UserError& e) {  // bad input of any kind (recipe, option, file, output): one line
    std::cerr << "brdfbake " << verb << ": " << brdfbake::one_line(e.what()) << "\n";
    return e.exit_code();
  } catch (const std::exception& e) {
    std::cerr << "brdfbake " << verb << ": internal error: " << brdfbake::one_line(e.what()) << "\n";
    return 1;
  }
}
