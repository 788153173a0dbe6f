// SPDX-License-Identifier: MIT
// The registry: every kind brdfbake bakes. A kind is its file under src/kinds/, which defines
// `const KindInfo NAME_kind`, and its entry in the one line below; nothing else names it.
#include <stdexcept>

#include "brdfbake/tables/kind.h"

#define BRDFBAKE_KINDS(X) X(dfg) X(energy) X(eavg) X(g1) X(sheen) X(diffuse) X(favg) X(glass) X(glass_eavg)

namespace brdfbake {

#define BRDFBAKE_DECLARE_KIND(name) extern const KindInfo name##_kind;
BRDFBAKE_KINDS(BRDFBAKE_DECLARE_KIND)
#define BRDFBAKE_KIND_ADDRESS(name) &name##_kind,

std::span<const KindInfo* const> kinds() {
  static const KindInfo* const all[] = {BRDFBAKE_KINDS(BRDFBAKE_KIND_ADDRESS)};
  return all;
}

const KindInfo* find_kind(std::string_view name) {
  for (const KindInfo* k : kinds()) {
    if (k->name == name) return k;
  }
  return nullptr;
}

const KindInfo& kind_named(std::string_view name) {
  if (const KindInfo* k = find_kind(name)) return *k;
  throw std::invalid_argument("no table kind '" + std::string(name) + "'");
}

std::vector<std::string> kind_names(const std::function<bool(const KindInfo&)>& taking) {
  std::vector<std::string> names;
  for (const KindInfo* k : kinds()) {
    if (!taking || taking(*k)) names.emplace_back(k->name);
  }
  return names;
}

}  // namespace brdfbake
