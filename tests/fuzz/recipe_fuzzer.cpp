// SPDX-License-Identifier: MIT
// libFuzzer target: any bytes as a recipe give a Recipe or one RecipeError line, never a crash.
// scripts/sanitize runs it with -max_len=65536, the most a recipe may hold (recipe.cpp's
// max_recipe_bytes): every input the loader takes, up to the nesting limit and past it (the seeds
// regression-deep-*.toml, 32 000 levels in 64 kB, crashed toml++ before the limit).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "brdfbake/recipe/recipe.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    brdfbake::parse_recipe(text, "fuzz.toml");
  } catch (const brdfbake::RecipeError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) std::abort();  // one line, always
  }
  return 0;
}
