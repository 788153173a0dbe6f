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
  bake->add_option("-j,--threads", bake_options.threads, "Worker threads (0, the default: all cores)");
  // One name per --only, so that `--only dfg RECIPE` leaves RECIPE the recipe.
  bake->add_option("--only", bake_options.only, "Bake only the table NAME (repeatable: --only a --only b)")
      ->type_name("NAME")
      ->allow_extra_args(false);
  bake->add_flag("-q,--quiet", bake_options.quiet, "No progress line and no summary");
  bake->add_option("--report", bake_options.report, "Write a JSON report of the bake to FILE")->type_name("FILE");
  bake->add_option("--check", bake_options.check, "Bake in memory and diff against the golden files in DIR (exit 0 equal, 1 different)")
      ->type_name("DIR");
  bake->add_flag("--update", bake_options.update,
                  "With --check DIR: write this bake's files into DIR (created if missing), saying how each changed");
  bake->add_flag("--list-outputs", bake_options.list_outputs, "Print the files this bake would write, one a line, and bake nothing");
  add_tolerance_options(bake, bake_options.tolerance);
  add_colour_options(bake, bake_options.preview);
  InspectOptions inspect_options;
  CLI::App* inspect = app.add_subcommand("inspect", "Print what a table file holds (EXR, KTX2; PNG, TIFF, HDR, DDS, ... through OpenImageIO)");
  inspect->add_option("file", inspect_options.file, "EXR or KTX2 file, or any image OpenImageIO reads")->required();
  inspect->add_flag("--json", inspect_options.json, "Print JSON");
  PreviewCommand preview_options;
  CLI::App* preview = app.add_subcommand("preview", "Write a colour-managed PNG preview of a table file");
  preview->add_option("file", preview_options.file, "EXR or KTX2 file")->required();
  preview->add_option("-o,--output", preview_options.output, "Output PNG (must end in .preview.png)");
  add_colour_options(preview, preview_options.preview);
  DiffCommand diff_options;
  CLI::App* diff = app.add_subcommand("diff", "Compare table files (EXR, KTX2; PNG, TIFF, HDR, DDS, ... through OpenImageIO) or directories with golden copies");
  diff->add_option("golden", diff_options.golden, "Golden file or directory")->required();
  diff->add_option("new", diff_options.candidate, "New file or directory")->required();
  add_tolerance_options(diff, diff_options.tolerance);
  add_mapping_options(diff, diff_options.mapping);
  diff->add_flag("--json", diff_options.json, "Print the report as JSON");
  diff->add_option("--heatmap", diff_options.heatmap, "Write a colour-managed heatmap of |difference| (red: beyond tolerance)")
      ->type_name("OUT.png");
  ChartCommand chart_options;
  CLI::App* chart = app.add_subcommand("chart", "Chart speed against accuracy for every integration method");
  chart->add_option("-o,--output", chart_options.output_dir, "Output directory")->capture_default_str();
  chart->add_option("-j,--threads", chart_options.threads, "Worker threads (0, the default: all cores)");
  chart->add_option("--budget-ms", chart_options.budget_ms, "Skip ladder steps predicted to take longer")->capture_default_str();
  chart->add_flag("--quick", chart_options.quick, "Small tables and short ladders");
  chart->add_option("--repeats", chart_options.repeats, "Bakes per point: the chart shows their median time and range (default 5, 3 with --quick)")
      ->check(CLI::Range(1, 1000));
  chart->add_flag_callback("--no-plot", [&] { chart_options.plot = false; }, "Do not draw the PNG/SVG chart (write the CSV only)");
  chart->add_flag("-q,--quiet", chart_options.quiet, "No progress messages");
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
    const int code = bake->parsed()      ? run_bake(bake_options, bake)
                     : inspect->parsed() ? run_inspect(inspect_options)
                     : preview->parsed() ? run_preview(preview_options)
                     : diff->parsed()    ? run_diff(diff_options)
                                         : run_chart(chart_options);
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
