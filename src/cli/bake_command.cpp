// SPDX-License-Identifier: MIT
// `brdfbake bake`: the command line's options -> the pipeline (brdfbake/pipeline.h) -> what it prints.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>

#include "platform/atomic_file.h"
#include "platform/input_file.h"
#include "io/manifest.h"
#include "brdfbake/pipeline.h"
#include "brdfbake/recipe/presets.h"
#include "platform/install_location.h"
#include "brdfbake/recipe/recipe.h"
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

/// The pipeline's options from the command line's; what it reports goes to `progress` and stdout.
PipelineOptions pipeline_options(const BakeOptions& o, CLI::App* command, const RecipeSource& source,
                                 std::optional<ProgressLine>& progress) {
  PipelineOptions p;
  if (command->get_option("--output")->count() > 0) p.output_dir = o.output_dir;
  if (command->get_option("--report")->count() > 0) p.report = o.report;
  p.only = o.only;
  p.check = o.check;
  p.update = o.update;
  p.tolerance = o.tolerance;
  p.preview = o.preview;
  p.threads = o.threads;
  p.preset = source.preset;
  p.installed_recipe = source.installed;
  p.observer.stage = [&progress](const std::string& label, const std::string& when_done) { return progress->reporter(label, when_done); };
  p.observer.note = [&progress](const std::string& line) { progress->note("brdfbake bake: " + line); };
  p.observer.warning = [](const std::string& table, const std::string& w) {
    std::cerr << "brdfbake bake: warning: table '" << table << "': " << w << "\n";
  };
  p.observer.before_commit = [&progress, quiet = o.quiet](const BakeReport& r) {
    progress.reset();
    if (!quiet) print_summary(summary_text(r.summaries(), r.output_dir));  // a stdout that fails changes nothing
  };
  return p;
}

/// `word` as one shell word: as it is if it holds only characters no shell treats specially.
std::string shell_word(const std::string& word) {
  const auto plain = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_-./=:,+@%", c); };
  if (!word.empty() && std::all_of(word.begin(), word.end(), plain)) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// The command that makes this check's bake the golden files: the same recipe (or preset) and
/// tables, `--check DIR --update`, runnable as printed.
std::string update_command(const BakeOptions& o, const RecipeSource& source) {
  const std::string exe = executable_path();
  std::string c = shell_word(exe.empty() ? "brdfbake" : exe) + " bake ";
  c += source.preset.empty() ? shell_word(source.file) : "--preset " + shell_word(source.preset);
  for (const std::string& name : o.only) c += " --only " + shell_word(name);
  return c + " --check " + shell_word(o.check) + " --update";
}

/// --update: one line per golden file (its path and what changed), then how many changed.
int report_updates(const BakeReport& r) {
  size_t changed = 0;
  for (const GoldenUpdate& u : r.updates) {
    std::cout << u.path << ": " << u.change << "\n";
    changed += u.change != "unchanged";
  }
  const std::string all = std::to_string(r.updates.size());
  std::cout << "brdfbake bake: " << (changed ? "wrote " + std::to_string(changed) + " of the " + all + " golden files in "
                                             : "the " + all + " golden files already held this bake in ")
            << r.output_dir << "\n";
  return 0;
}

/// A check: the comparison, and when it failed, how to accept the bake as the new golden files.
int report_check(const BakeReport& r, const BakeOptions& o, const RecipeSource& source) {
  const int code = report_diff(*r.check, false);
  if (code != 0) {
    std::cout << "brdfbake bake: if the new tables are right, make them the golden files with:\n  " << update_command(o, source) << "\n";
  }
  return code;
}

}  // namespace

int run_bake(const BakeOptions& o, CLI::App* command) {
  if (o.preset == "list") return list_presets(preset_directories(executable_path()));
  const RecipeSource source = chosen_recipe(o, command);
  const Recipe recipe = load_recipe(source.file);
  std::optional<ProgressLine> progress(std::in_place, !o.quiet && !o.list_outputs, o.check.empty() || o.update ? "writing" : "comparing");
  const PipelineOptions options = pipeline_options(o, command, source, progress);
  if (o.list_outputs) {
    for (const std::string& path : planned_outputs(recipe, options)) std::cout << path << "\n";
    return 0;
  }
  const BakeReport r = bake_recipe(recipe, options);
  progress.reset();
  if (o.update) return report_updates(r);
  return r.check ? report_check(r, o, source) : r.exit_status;
}

}  // namespace brdfbake::cli
