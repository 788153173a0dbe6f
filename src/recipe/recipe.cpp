// SPDX-License-Identifier: MIT
#include "brdfbake/recipe/recipe.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "platform/input_file.h"
#include "brdfbake/tables/kind.h"
#include "recipe/keys.h"
#include "recipe/table_keys.h"

namespace brdfbake {

namespace {

/// Recipes are a few kB (the largest preset is 2 kB); the recipe fuzzer runs inputs up to this size.
constexpr size_t max_recipe_bytes = 65536;
/// Keys, tables and arrays nest a few levels in a recipe ([[table.channel]] is 2); toml++ recurses
/// once per level, and 40 000 (an 80 kB dotted key or table header) overflowed its stack.
constexpr int max_recipe_nesting = 32;

/// Edit distance, for "did you mean".
size_t distance(const std::string& a, const std::string& b) {
  std::vector<size_t> d(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = d[0];
    d[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return d[b.size()];
}

/// The index of the character that ends the string starting at text[at] (a quote): TOML's basic
/// ("...", escapes) and literal ('...') strings, and their multi-line forms ("""...""", '''...''');
/// text.size() if it never ends. An unterminated one-line string ends before its line's newline.
size_t string_end(std::string_view text, size_t at) {
  const char quote = text[at];
  const std::string triple(3, quote);
  const bool basic = quote == '"', multi_line = text.substr(at, 3) == triple;
  for (size_t i = at + (multi_line ? 3 : 1); i < text.size(); ++i) {
    if (basic && text[i] == '\\') {
      ++i;  // the escaped character, a quote included
    } else if (!multi_line) {
      if (text[i] == quote) return i;
      if (text[i] == '\n') return i - 1;  // unterminated: toml++ reports it
    } else if (text.substr(i, 3) == triple) {
      // Up to two more quotes belong to the string ("""a""""" is a"): it ends at the last.
      size_t end = i + 2;
      while (end + 1 < text.size() && end < i + 4 && text[end + 1] == quote) ++end;
      return end;
    }
  }
  return text.size();
}

/// The line on which `text` first nests deeper than `limit`, or 0 if it never does. Outside strings
/// and comments, the depth is the open brackets ([ and {: tables, arrays, inline tables) plus the
/// dots of the dotted key each of them and the current line are in: at least toml++'s depth (a
/// float's point counts too, which only overstates it by one).
int line_nested_beyond(std::string_view text, int limit) {
  std::vector<int> saved_dots;  // per open bracket, the dots of the key it opened in
  int outer = 0, dots = 0, line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"' || c == '\'') {
      const size_t end = std::min(string_end(text, i), text.size() - 1);
      line += static_cast<int>(std::count(text.begin() + i, text.begin() + end + 1, '\n'));
      i = end;
    } else if (c == '#') {
      i = std::min(text.find('\n', i), text.size()) - 1;  // the newline ends the comment
    } else if (c == '\n' || c == ',') {
      line += c == '\n';
      dots = 0;
    } else if (c == '.') {
      ++dots;
    } else if (c == '[' || c == '{') {
      saved_dots.push_back(dots);
      outer += dots + 1, dots = 0;
    } else if ((c == ']' || c == '}') && !saved_dots.empty()) {
      dots = saved_dots.back();
      outer -= dots + 1;
      saved_dots.pop_back();
    }
    if (outer + dots > limit) return line;
  }
  return 0;
}

/// Refuses, before toml++ parses it, a recipe larger or deeper than any recipe is.
void check_recipe_limits(std::string_view text, const std::string& path) {
  if (text.size() > max_recipe_bytes) {
    throw RecipeError(one_line(path + ": " + std::to_string(text.size()) + " bytes, more than the " +
                               std::to_string(max_recipe_bytes) + " a recipe may hold"));
  }
  if (const int line = line_nested_beyond(text, max_recipe_nesting)) {
    throw RecipeError(one_line(path + ":" + std::to_string(line) + ": keys, tables and arrays nest more than " +
                               std::to_string(max_recipe_nesting) + " levels deep"));
  }
}

/// Reads one recipe, keeping the file name and the line of every message.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const toml::node* at, const std::string& what) const {
    if (const auto it = origin_.find(at); it != origin_.end()) at = it->second;  // a merged channel's key
    const int line = at ? static_cast<int>(at->source().begin.line) : 0;
    throw RecipeError(one_line(path_ + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what));
  }

  KeyReader keys(const toml::table& t, const std::string& where) const {
    return KeyReader(t, where, [this](const toml::node* at, const std::string& what) { fail(at, what); });
  }

  /// Rejects keys outside `known`, suggesting the nearest one.
  template <class Set>
  void check_keys(const toml::table& t, const Set& known, const std::string& where) const {
    for (const auto& [key, node] : t) {
      const std::string k(key.str());
      if (known.count(k)) continue;
      std::string hint;
      for (const std::string& candidate : known) {
        if (distance(k, candidate) <= 2) hint = " (did you mean '" + candidate + "'?)";
      }
      fail(&node, "unknown key '" + k + "' in " + where + hint);
    }
  }

  /// A single-kind entry (or a merged channel, labelled).
  Job table(const toml::table& t, int index, const std::string& label = "") const {
    check_keys(t, known_keys(), label.empty() ? "table #" + std::to_string(index + 1) : label);
    KeyReader r = keys(t, label.empty() ? "table #" + std::to_string(index + 1) : label);
    Job s = read_job(r, label.empty());
    std::ostringstream entry;
    entry << toml::toml_formatter(t, toml::format_flags::none);
    s.recipe_entry = entry.str();
    return s;
  }

  /// One [[table.channel]] entry as a table of its own: the table's keys (but its name and
  /// formats), overridden by the channel's; the channel's nodes keep their lines for messages.
  /// Messages about `m` and its keys name the lines of the recipe's own nodes (copies have none).
  toml::table merged(const toml::table& t, const toml::table& c) const {
    toml::table m;
    for (const auto& [key, node] : t) {
      if (key != "channel" && key != "formats" && key != "name" && key != "ktx2_format" && key != "ktx2_1d") m.insert(key, node);
    }
    for (const auto& [key, node] : c) {
      if (key != "channel" && key != "name") m.insert_or_assign(key, node);
    }
    return m;
  }

  void remember_origins(const toml::table& m, const toml::table& t, const toml::table& c) const {
    origin_[&m] = &c;
    for (const auto& [key, node] : m) origin_[&node] = c.get(key.str()) ? c.get(key.str()) : t.get(key.str());
  }

  /// The source of one channel: its kind's job, the channel it takes and the name it gets.
  ChannelSource channel_source(const toml::table& t, const toml::table& c, const std::string& table_name, int number) const {
    std::string where = "channel #" + std::to_string(number) + " of table '" + table_name + "'";
    for (const auto& [key, node] : c) {
      if (shared_keys().count(key.str())) {
        fail(&node, "key '" + std::string(key.str()) + "' in " + where + " belongs to the table: all its channels share one set of axes");
      }
    }
    std::set<std::string, std::less<>> keys = known_keys();
    for (const std::string& k : shared_keys()) keys.erase(k);
    for (const char* k : {"formats", "lookup_tolerance", "lookup_min_nov"}) keys.erase(k);
    keys.insert("channel");
    check_keys(c, keys, where);
    KeyReader r = this->keys(c, where);
    if (!r.has("kind")) r.fail_entry(where + " needs a key 'kind'");
    if (!r.has("channel")) r.fail_entry(where + " needs a key 'channel' (the channel of its kind)");
    const std::string channel = r.text("channel").value();
    const std::string as = r.text("name").value_or(channel);
    toml::table m = merged(t, c);
    m.insert_or_assign("name", table_name + "." + as);
    remember_origins(m, t, c);
    ChannelSource source{table(m, number - 1, where), channel, as};
    origin_.clear();
    const std::vector<std::string> names = source.job.kind->channels(source.job);
    if (std::find(names.begin(), names.end(), channel) == names.end()) {
      r.fail("channel", r.key_in("channel") + " is '" + channel + "', but kind " + std::string(source.job.kind->name) + " has channels " +
                            KeySource::one_of(names));
    }
    if (as.empty() || as.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
      r.fail("name", r.key_in("name") + " must be a channel name of letters, digits and '_'");
    }
    return source;
  }

  /// A [[table]] with [[table.channel]] entries: one texture holding channels of several kinds.
  CombinedJob combined(const toml::table& t, int index) const {
    KeyReader r = keys(t, "table #" + std::to_string(index + 1));
    CombinedJob s;
    if (!r.has("name")) r.fail_entry(r.where() + " needs a key 'name'");
    s.name = r.text("name").value();
    r.set_where("table '" + s.name + "'");
    if (r.has("kind")) r.fail("kind", r.key_in("kind") + ": a table with [[table.channel]] entries takes its kinds from them");
    const toml::array* list = r.node("channel")->as_array();
    if (!list || !list->is_array_of_tables() || list->empty()) r.fail("channel", "'channel' in " + r.where() + " must be [[table.channel]] entries");
    if (list->size() > static_cast<size_t>(max_combined_channels)) {
      fail(list->at(max_combined_channels).as_table(), r.where() + " has " + std::to_string(list->size()) + " channels; a texel holds at most " +
                                                           std::to_string(max_combined_channels));
    }
    for (size_t i = 0; i < list->size(); ++i) {
      const toml::table& c = *list->at(i).as_table();
      const std::string label = "channel #" + std::to_string(i + 1) + " of " + r.where();
      const KindInfo* kind = c.get("kind") && c.get("kind")->is_string() ? find_kind(c.get("kind")->value<std::string>().value()) : nullptr;
      if (i > 0 && kind && kind->axes_text != s.channels.front().job.kind->axes_text) {
        const ChannelSource& first = s.channels.front();
        fail(c.get("kind"), label + " (kind " + std::string(kind->name) + ") is " + std::string(kind->axes_text) + ", channel '" + first.as +
                                "' (kind " + std::string(first.job.kind->name) + ") is " + std::string(first.job.kind->axes_text) +
                                ": the channels of a table share its axes");
      }
      ChannelSource source = channel_source(t, c, s.name, static_cast<int>(i + 1));
      const toml::node* at = c.get("name") ? c.get("name") : c.get("channel");
      for (const ChannelSource& other : s.channels) {
        if (other.as == source.as) fail(at, r.where() + " has two channels named '" + source.as + "': give one a key 'name'");
      }
      if (source.job.auto_size) r.fail("size", r.key_in("size") + ": size = \"auto\" serves single-kind tables");
      s.channels.push_back(std::move(source));
    }
    const Job& first = s.channels.front().job;
    s.precision = first.precision;
    s.formats = read_formats(r);
    if (s.channels.size() == 4 && std::count(s.formats.begin(), s.formats.end(), Format::png)) {
      r.fail("formats", r.key_in("formats") + " lists 'png': a preview shows at most 3 channels, the table has 4");
    }
    if (first.size.size() == 3 && std::count(s.formats.begin(), s.formats.end(), Format::png16)) {
      r.fail("formats", r.key_in("formats") + " lists 'png16': a data PNG holds 1-D and 2-D tables");
    }
    refuse_unstorable_images(r, s.formats, static_cast<int>(first.size.size()), static_cast<int>(s.channels.size()));
    bool auto_precision = false;
    read_ktx2_format(r, s, auto_precision, static_cast<int>(s.channels.size()));
    read_ktx2_1d(r, s, static_cast<int>(first.size.size()));
    for (const ChannelSource& c : s.channels) refuse_unbounded_unorm(r, s.precision, c.job, {c.channel});
    std::ostringstream entry;
    entry << toml::toml_formatter(t, toml::format_flags::none);
    s.recipe_entry = entry.str();
    return s;
  }

  Recipe recipe(const toml::table& root) const {
    check_keys(root, std::set<std::string>{"output", "table"}, "the recipe");
    Recipe r;
    r.path = path_;
    if (const toml::node* out = root.get("output")) {
      const toml::table* o = out->as_table();
      if (!o) fail(out, "'output' must be a table");
      check_keys(*o, std::set<std::string>{"dir"}, "[output]");
      KeyReader keys = this->keys(*o, "[output]");
      r.output_dir = keys.text("dir").value_or("out");
      if (r.output_dir.empty()) keys.fail("dir", "key 'dir' in [output] must not be empty");
    }
    const toml::node* tables = root.get("table");
    if (!tables) fail(nullptr, "the recipe has no [[table]] entries");
    const toml::array* a = tables->as_array();
    if (!a || !a->is_array_of_tables()) fail(tables, "'table' must be an array of tables: [[table]]");
    std::set<std::string> names;
    for (size_t i = 0; i < a->size(); ++i) {
      const toml::table& entry = *a->at(i).as_table();
      TableJob job = entry.get("channel") ? TableJob(combined(entry, static_cast<int>(i))) : TableJob(table(entry, static_cast<int>(i)));
      const std::string& name = output_of(job).name;
      if (!names.insert(name).second) fail(entry.get("name"), "table name '" + name + "' is used twice");
      r.tables.push_back(std::move(job));
    }
    return r;
  }

 private:
  std::string path_;
  /// Nodes of a merged channel table -> the recipe's nodes they copy (for the lines in messages).
  mutable std::map<const toml::node*, const toml::node*> origin_;
};

}  // namespace

Recipe parse_recipe(const std::string& text, const std::string& path) {
  check_recipe_limits(text, path);
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw RecipeError(one_line(path + ":" + std::to_string(e.source().begin.line) + ": invalid TOML: " +
                               std::string(e.description())));
  }
  return Reader(path).recipe(root);
}

Recipe load_recipe(const std::string& path) {
  std::string text;
  try {
    text = read_input(path, max_recipe_bytes, "the recipe file");  // /dev/zero stops here
  } catch (const InputError& e) {
    throw RecipeError(e.what());
  }
  return parse_recipe(text, path);
}

size_t edit_distance(const std::string& a, const std::string& b) { return distance(a, b); }

}  // namespace brdfbake
