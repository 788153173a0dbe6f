// SPDX-License-Identifier: MIT
#include "recipe/keys.h"

#include <cmath>
#include <stdexcept>

namespace brdfbake {

const toml::node* KeyReader::node(std::string_view key) {
  read_.emplace(key);
  return table_.get(key);
}

void KeyReader::fail(std::string_view key, const std::string& what) {
  const toml::node* at = table_.get(key);
  fail_at_(at ? at : &table_, what);
  throw std::logic_error("FailAt returned");  // it throws
}

void KeyReader::fail_entry(const std::string& what) {
  fail_at_(&table_, what);
  throw std::logic_error("FailAt returned");
}

std::optional<std::string> KeyReader::text(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_string()) fail(key, key_in(key) + " must be a string");
  return n->value<std::string>().value();
}

std::optional<double> KeyReader::number(std::string_view key, const std::string& form) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_number()) fail(key, form.empty() ? key_in(key) + " must be a number" : form);
  return n->value<double>().value();
}

std::optional<std::pair<double, double>> KeyReader::number_pair(std::string_view key, const std::string& form) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 2 || !a->at(0).is_number() || !a->at(1).is_number()) fail(key, form);
  return std::pair{a->at(0).value<double>().value(), a->at(1).value<double>().value()};
}

std::optional<bool> KeyReader::boolean(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_boolean()) fail(key, key_in(key) + " must be true or false");
  return n->value<bool>().value();
}

std::optional<int64_t> KeyReader::integer(std::string_view key, int64_t lo, int64_t hi) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_integer()) fail(key, key_in(key) + " must be an integer");
  const int64_t v = n->value<int64_t>().value();
  if (v < lo || v > hi) {
    fail(key, key_in(key) + " is " + std::to_string(v) + ", outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

std::optional<double> KeyReader::positive(std::string_view key) {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_number()) fail(key, key_in(key) + " must be a number");
  const double v = n->value<double>().value();
  if (!std::isfinite(v) || v <= 0) fail(key, key_in(key) + " must be a finite number > 0");
  return v;
}

std::vector<std::string> KeyReader::unread() const {
  std::vector<std::string> out;
  for (const auto& [key, node] : table_) {
    if (!read_.count(key.str())) out.emplace_back(key.str());
  }
  return out;
}

void KeyRecorder::fail(std::string_view key, const std::string& what) {
  throw std::logic_error("a kind's option reader failed on no keys at all (key '" + std::string(key) + "'): " + what);
}

}  // namespace brdfbake
