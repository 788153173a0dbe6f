// SPDX-License-Identifier: MIT
// The accuracy ladder's levels, from the cheapest rule to the most accurate. Every quadrature
// states its orders at each level in a PerLevel table, whose constructor takes exactly one entry
// per level: a table that forgets a level, or a level added without its entries, does not compile.
// method = "auto" climbs the levels until the table's own estimate meets the tolerance.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "brdfbake/util/enum_names.h"

namespace brdfbake {

/// Named for how fine the rule is, not for a storage precision.
enum class Level { draft, coarse, medium, fine, production, finest };

inline constexpr EnumNames level_names{std::pair{Level::draft, std::string_view("draft")},
                                       std::pair{Level::coarse, std::string_view("coarse")},
                                       std::pair{Level::medium, std::string_view("medium")},
                                       std::pair{Level::fine, std::string_view("fine")},
                                       std::pair{Level::production, std::string_view("production")},
                                       std::pair{Level::finest, std::string_view("finest")}};

inline constexpr size_t level_count = level_names.entries.size();
static_assert(static_cast<size_t>(Level::finest) + 1 == level_count, "level_names lists every Level");

/// The levels, cheapest first.
inline constexpr std::array<Level, level_count> all_levels{Level::draft, Level::coarse, Level::medium,
                                                           Level::fine, Level::production, Level::finest};

/// method = "quadrature" bakes at this level unless one is asked for.
inline constexpr Level production_level = Level::production;

inline std::string name(Level l) { return std::string(level_names(l)); }

/// One T per level.
template <class T>
class PerLevel {
 public:
  constexpr PerLevel(T draft, T coarse, T medium, T fine, T production, T finest)
      : at_{draft, coarse, medium, fine, production, finest} {}
  constexpr const T& operator[](Level l) const { return at_[static_cast<size_t>(l)]; }

 private:
  std::array<T, level_count> at_;
};

/// PerLevel{f(draft), ..., f(finest)}.
template <class F>
auto per_level(F f) -> PerLevel<decltype(f(Level::draft))> {
  return {f(Level::draft), f(Level::coarse), f(Level::medium), f(Level::fine), f(Level::production), f(Level::finest)};
}

}  // namespace brdfbake
