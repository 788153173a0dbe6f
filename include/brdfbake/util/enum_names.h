// SPDX-License-Identifier: MIT
// One table per enum of the spellings recipes and files use: the parser and every name() read the
// same table, so no enum is ever made from a position in a list of strings.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace brdfbake {

template <class E, size_t N>
struct EnumNames {
  std::array<std::pair<E, std::string_view>, N> entries;

  /// The spelling of `value` ("?" for a value the table lacks: a bug the tests catch).
  constexpr std::string_view operator()(E value) const {
    for (const auto& [e, name] : entries) {
      if (e == value) return name;
    }
    return "?";
  }

  /// The value spelled `name`, if any.
  constexpr std::optional<E> parse(std::string_view name) const {
    for (const auto& [e, n] : entries) {
      if (n == name) return e;
    }
    return std::nullopt;
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& entry : entries) out.emplace_back(entry.second);
    return out;
  }
};

template <class E, class... Entries>
EnumNames(std::pair<E, std::string_view>, Entries...) -> EnumNames<E, 1 + sizeof...(Entries)>;

}  // namespace brdfbake
