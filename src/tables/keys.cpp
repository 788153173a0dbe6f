// SPDX-License-Identifier: MIT
#include "tables/keys.h"

namespace brdfbake {

namespace {

std::string joined(const std::vector<std::string>& items, const char* last) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) s += (i == 0 ? "" : i + 1 == items.size() ? last : ", ") + items[i];
  return s;
}

}  // namespace

std::string KeySource::one_of(const std::vector<std::string>& allowed) { return joined(allowed, " or "); }

std::string KeySource::all_of(const std::vector<std::string>& items) { return joined(items, " and "); }

std::string KeySource::comma_list(const std::vector<std::string>& items) { return joined(items, ", "); }

}  // namespace brdfbake
