// SPDX-License-Identifier: MIT
// The keys of one recipe entry as a kind's option reader sees them (src/kinds/ reads through
// this; recipe/keys.h implements it over TOML with the file and line of every message). A key a
// reader asks for counts as known; the keys nobody asked for are refused by name.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "brdfbake/util/enum_names.h"

namespace brdfbake {

class KeySource {
 public:
  virtual ~KeySource() = default;

  /// Whether the entry has `key` (asking marks it known).
  virtual bool has(std::string_view key) = 0;
  /// A string key, or nullopt if absent; refuses a non-string.
  virtual std::optional<std::string> text(std::string_view key) = 0;
  /// A number key (integer or float), or nullopt if absent; refuses a non-number with `form`
  /// ("" for "KEY in WHERE must be a number").
  virtual std::optional<double> number(std::string_view key, const std::string& form) = 0;
  /// A pair [lo, hi] of numbers, or nullopt if absent; refuses any other shape with `form`.
  virtual std::optional<std::pair<double, double>> number_pair(std::string_view key, const std::string& form) = 0;
  /// Fails naming `key` (its line) and the entry: "KEY in WHERE " is not prefixed, `what` is whole.
  [[noreturn]] virtual void fail(std::string_view key, const std::string& what) = 0;
  /// "table 'name'" or "channel #2 of table 'name'", for messages.
  virtual const std::string& where() const = 0;

  /// "key 'KEY' in WHERE": how every message about a key begins.
  std::string key_in(std::string_view key) const { return "key '" + std::string(key) + "' in " + where(); }

  /// A key whose value must be one of `names`' spellings.
  template <class E, size_t N>
  E choice(std::string_view key, const EnumNames<E, N>& names, E fallback) {
    const std::optional<std::string> v = text(key);
    if (!v) return fallback;
    const std::optional<E> e = names.parse(*v);
    if (!e) fail(key, key_in(key) + " is '" + *v + "', expected " + one_of(names.names()));
    return *e;
  }

  /// "a, b or c".
  static std::string one_of(const std::vector<std::string>& allowed);
  /// "a, b and c".
  static std::string all_of(const std::vector<std::string>& items);
  /// "a, b, c".
  static std::string comma_list(const std::vector<std::string>& items);
};

}  // namespace brdfbake
