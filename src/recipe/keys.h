// SPDX-License-Identifier: MIT
// KeyReader: one recipe entry's TOML table as a KeySource (tables/keys.h). Every message names the
// file, the line of the key (or of the entry) and the entry; the keys asked for are recorded, so
// that the ones nobody asked for can be refused by name (refuse_unread).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <toml++/toml.h>

#include "tables/keys.h"

namespace brdfbake {

/// Fails at a node of the recipe (nullptr: the file), "FILE:LINE: what".
using FailAt = std::function<void(const toml::node* at, const std::string& what)>;

class KeyReader : public KeySource {
 public:
  KeyReader(const toml::table& table, std::string where, FailAt fail_at)
      : table_(table), where_(std::move(where)), fail_at_(std::move(fail_at)) {}

  bool has(std::string_view key) override { return node(key) != nullptr; }
  std::optional<std::string> text(std::string_view key) override;
  std::optional<double> number(std::string_view key, const std::string& form) override;
  std::optional<std::pair<double, double>> number_pair(std::string_view key, const std::string& form) override;
  [[noreturn]] void fail(std::string_view key, const std::string& what) override;
  const std::string& where() const override { return where_; }

  /// The node of `key` (asking marks it read), or nullptr.
  const toml::node* node(std::string_view key);
  std::optional<bool> boolean(std::string_view key);
  /// An integer in [lo, hi].
  std::optional<int64_t> integer(std::string_view key, int64_t lo, int64_t hi);
  /// A finite number > 0.
  std::optional<double> positive(std::string_view key);
  /// Fails at the entry itself ("table 'x' needs a key 'size'").
  [[noreturn]] void fail_entry(const std::string& what);
  void set_where(std::string where) { where_ = std::move(where); }

  /// The keys of the entry nobody asked for.
  std::vector<std::string> unread() const;

 private:
  const toml::table& table_;
  std::string where_;
  FailAt fail_at_;
  std::set<std::string, std::less<>> read_;
};

/// A KeySource over no keys at all that records what a reader asks for: the keys a kind's option
/// reader knows, learnt by running it (so a kind declares its keys only by reading them).
class KeyRecorder : public KeySource {
 public:
  bool has(std::string_view key) override { return asked(key), false; }
  std::optional<std::string> text(std::string_view key) override { return asked(key), std::nullopt; }
  std::optional<double> number(std::string_view key, const std::string&) override { return asked(key), std::nullopt; }
  std::optional<std::pair<double, double>> number_pair(std::string_view key, const std::string&) override {
    return asked(key), std::nullopt;
  }
  [[noreturn]] void fail(std::string_view key, const std::string& what) override;
  const std::string& where() const override { return where_; }

  const std::set<std::string, std::less<>>& keys() const { return keys_; }

 private:
  void asked(std::string_view key) { keys_.emplace(key); }
  std::string where_ = "the key survey";
  std::set<std::string, std::less<>> keys_;
};

}  // namespace brdfbake
