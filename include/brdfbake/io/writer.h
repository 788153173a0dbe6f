// SPDX-License-Identifier: MIT
// Writes a table in every format its spec lists.
#pragma once

#include <string>
#include <vector>

#include "brdfbake/io/preview.h"
#include "brdfbake/tables/job.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// dir/NAME.EXT, where write_table writes `spec`'s format `f`.
std::string output_path(const TableOutput& spec, Format f, const std::string& dir);

/// Writes dir/NAME.EXT for each format of `spec` (previews with `preview`); returns the paths written.
std::vector<std::string> write_table(const Table& t, const TableOutput& spec, const std::string& dir,
                                     const PreviewOptions& preview = {});

/// write_table into `dir` as it is: a directory that has gone (removed during a bake) is an
/// OutputError, not created again.
std::vector<std::string> write_table_into(const Table& t, const TableOutput& spec, const std::string& dir,
                                          const PreviewOptions& preview = {});

}  // namespace brdfbake
