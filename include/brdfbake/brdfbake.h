// SPDX-License-Identifier: MIT
// brdfbake as a library: the headers an engine tool needs to bake tables in-process.
//
//   brdfbake::Recipe r = brdfbake::load_recipe("tables.toml");      // or fill a Job
//   for (const brdfbake::TableJob& job : r.tables) {
//     brdfbake::Table t = brdfbake::bake(job);                       // values, axes, error report
//     brdfbake::write_table(t, brdfbake::output_of(job), "out");     // the recipe's formats
//   }
//   brdfbake::Table golden = brdfbake::read_table("golden/dfg.exr");  // EXR or KTX2
//   bool same = brdfbake::diff_tables(golden, t, {}).equal();
//   brdfbake::BakeReport b = brdfbake::bake_recipe(r, {});          // what `brdfbake bake` does
#pragma once

#include "brdfbake/errors.h"
#include "brdfbake/io/diff.h"
#include "brdfbake/io/reader.h"
#include "brdfbake/io/writer.h"
#include "brdfbake/pipeline.h"
#include "brdfbake/recipe/recipe.h"
#include "brdfbake/tables/bake.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"
#include "brdfbake/version.h"
