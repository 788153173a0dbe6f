// SPDX-License-Identifier: MIT
// Recipes: TOML files (toml++) that list the tables to bake. Parsing validates everything and
// yields explicit jobs (tables/job.h); any problem is one RecipeError naming the file, line and key.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "brdfbake/errors.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/kind.h"

namespace brdfbake {

/// A malformed recipe: the message is one line, "FILE:LINE: what is wrong".
struct RecipeError : UserError {
  using UserError::UserError;
};

struct Recipe {
  std::string path;
  std::string output_dir = "out";  ///< relative to the current directory
  std::vector<TableJob> tables;
};

/// Parses and validates a recipe file.
Recipe load_recipe(const std::string& path);

/// Parses and validates recipe text; `path` names it in messages.
Recipe parse_recipe(const std::string& text, const std::string& path);

/// The edit (Levenshtein) distance between a and b, for "did you mean" hints.
size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace brdfbake
