// SPDX-License-Identifier: MIT
// An engine tool using brdfbake as a library: bakes the recipe's tables in memory and checks that
// the files the build step wrote hold the same values. Usage: engine_tool RECIPE DIR
#include <brdfbake/brdfbake.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: engine_tool RECIPE DIR\n");
    return 2;
  }
  try {
    const brdfbake::Recipe recipe = brdfbake::load_recipe(argv[1]);
    bool all_equal = true;
    for (const brdfbake::TableJob& job : recipe.tables) {
      const brdfbake::TableOutput& spec = brdfbake::output_of(job);
      const brdfbake::Table baked = brdfbake::bake(job);
      const brdfbake::Table file = brdfbake::read_table(std::string(argv[2]) + "/" + spec.name + ".exr");
      brdfbake::DiffTolerance exact;
      exact.ulps = 0;  // the same recipe gives the same bits, in-process or from the tool
      const brdfbake::TableDiff d = brdfbake::diff_tables(file, baked, exact);
      std::printf("%s: %dx%d, max error estimate %.3g, %s\n", spec.name.c_str(), baked.width(), baked.height(),
                  baked.max_error(), d.equal() ? "equal to the build step's file" : "DIFFERENT");
      all_equal = all_equal && d.equal();
    }
    return all_equal ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "engine_tool: %s\n", e.what());
    return 2;
  }
}
