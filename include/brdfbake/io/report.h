// SPDX-License-Identifier: MIT
// What a bake did, per table: the terminal summary and the --report JSON.
#pragma once

#include <string>
#include <vector>

#include "brdfbake/tables/table.h"

namespace brdfbake {

struct TableReport {
  std::string name;
  std::string kind;
  std::string size;  ///< every axis: "128x128", "32" or "16x16x16"
  std::string method;
  double error_estimate = 0;
  double integration_ms = 0;
};

TableReport report_of(const Table& t);

/// The summary table printed after a bake, and (given `output_dir`) a last line saying where the
/// files went.
std::string summary_text(const std::vector<TableReport>& tables, const std::string& output_dir = "");

/// {"tables": [{"name", "kind", "size", "method", "error_estimate", "integration_ms"}]}
std::string report_json(const std::vector<TableReport>& tables);

}  // namespace brdfbake
