// SPDX-License-Identifier: MIT
#include "brdfbake/io/report.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace brdfbake {

TableReport report_of(const Table& t) {
  TableReport r;
  r.name = t.name;
  r.kind = t.kind;
  for (const Axis& a : t.axes) {  // every axis, 3-D too
    if (!r.size.empty()) r.size += 'x';
    r.size += std::to_string(a.size);
  }
  r.method = t.method;
  r.error_estimate = t.max_error();
  r.integration_ms = t.integration_ms;
  return r;
}

std::string summary_text(const std::vector<TableReport>& tables, const std::string& output_dir) {
  size_t wn = 5, wk = 4, ws = 4, wm = 6;
  for (const TableReport& r : tables) {
    wn = std::max(wn, r.name.size()), wk = std::max(wk, r.kind.size());
    ws = std::max(ws, r.size.size()), wm = std::max(wm, r.method.size());
  }
  char line[512];
  std::snprintf(line, sizeof line, "%-*s  %-*s  %-*s  %-*s  %14s  %14s\n", int(wn), "table", int(wk),
                "kind", int(ws), "size", int(wm), "method", "max error est.", "integration ms");
  std::string out = line;
  for (const TableReport& r : tables) {
    std::snprintf(line, sizeof line, "%-*s  %-*s  %-*s  %-*s  %14.2e  %14.1f\n", int(wn),
                  r.name.c_str(), int(wk), r.kind.c_str(), int(ws), r.size.c_str(), int(wm),
                  r.method.c_str(), r.error_estimate, r.integration_ms);
    out += line;
  }
  if (output_dir.empty()) return out;
  const std::string dir = output_dir.back() == '/' ? output_dir : output_dir + "/";
  return out + "wrote " + std::to_string(tables.size()) + (tables.size() == 1 ? " table" : " tables") + " and manifest.json to " +
         dir + "\n";
}

std::string report_json(const std::vector<TableReport>& tables) {
  nlohmann::ordered_json j;
  j["tables"] = nlohmann::ordered_json::array();
  for (const TableReport& r : tables) {
    j["tables"].push_back({{"name", r.name},
                           {"kind", r.kind},
                           {"size", r.size},
                           {"method", r.method},
                           {"error_estimate", r.error_estimate},
                           {"integration_ms", r.integration_ms}});
  }
  return j.dump(2) + "\n";
}

}  // namespace brdfbake
