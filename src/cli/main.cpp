// SPDX-License-Identifier: MIT
// brdfbake's command line: CLI11 fills the options and calls the verbs (commands.h). No globals.
#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>

#include "brdfbake/integrate/cancel.h"
#include "brdfbake/io/atomic_file.h"
#include "brdfbake/io/reader.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/version.h"
#include "commands.h"

using namespace brdfbake::cli;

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
  } catch (const brdfbake::cli::UsageError& e) {
    std::cerr << "brdfbake " << verb << ": " << brdfbake::one_line(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "brdfbake " << verb << ": internal error: " << brdfbake::one_line(e.what()) << "\n";
    return 1;
  }
}
