// SPDX-License-Identifier: MIT
// Bakes RECIPE into DIR as `brdfbake bake RECIPE -o DIR` does (every file and the manifest, renamed
// into place together), then prints the middle texel of each (2-D) table. Usage: bake_example RECIPE DIR
#include <brdfbake/brdfbake.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: bake_example RECIPE DIR\n"), 2;
  try {
    brdfbake::PipelineOptions options;
    options.output_dir = argv[2];  // instead of the recipe's [output] dir
    const brdfbake::BakeReport report = brdfbake::bake_recipe(brdfbake::load_recipe(argv[1]), options);
    for (const brdfbake::BakedTable& baked : report.tables) {
      const brdfbake::Table& t = baked.table;
      const int x = t.width() / 2, y = t.height() / 2;
      const double mu = t.axes[0].parameter_at(x), alpha = t.axes[1].parameter_at(y);
      for (int c = 0; c < t.channel_count(); ++c) {
        std::printf("%s %s(mu=%g, alpha=%g) = %.15g +- %.1e\n", t.name.c_str(), t.channels[c].name.c_str(), mu, alpha,
                    t.at(x, y, c), t.error[t.index(x, y, 0, c)]);
      }
    }
    std::printf("wrote %zu table(s) and %s\n", report.tables.size(), report.manifest.c_str());
    return 0;
  } catch (const brdfbake::UserError& e) {  // a bad recipe, an unwritable directory, ...: exit 2
    std::fprintf(stderr, "bake_example: %s\n", e.what());
    return e.exit_code();
  }
}
