// SPDX-License-Identifier: MIT
// diff's options for the NEW file (--channels, --transpose, --flip-y, --srgb): a third-party LUT
// read in the layout of the golden one (brdfbake/io/diff.h).
#include <algorithm>
#include <cctype>
#include <string>
#include <utility>
#include <vector>

#include "brdfbake/io/diff.h"
#include "brdfbake/util/text.h"

namespace brdfbake {

namespace {

/// Channel `token` of `t`: the file's channel name, the table's, a letter R, G, B, A, or an index; -1 if none.
int channel_index(const Table& t, const std::string& token, const std::vector<std::string>& file) {
  for (size_t i = 0; i < file.size(); ++i) {
    if (file[i] == token) return static_cast<int>(i);
  }
  for (int i = 0; i < t.channel_count(); ++i) {
    if (t.channels[i].name == token) return i;
  }
  const std::string letters = "RGBA";
  int i = -1;
  if (token.size() == 1 && letters.find(char(std::toupper(static_cast<unsigned char>(token[0])))) != std::string::npos) {
    i = static_cast<int>(letters.find(char(std::toupper(static_cast<unsigned char>(token[0])))));
  } else if (!token.empty() && token.size() < 4 && std::all_of(token.begin(), token.end(), [](unsigned char c) { return std::isdigit(c); })) {
    i = std::stoi(token);
  }
  return i < t.channel_count() ? i : -1;
}

/// `t` with its values (and estimates) rearranged onto `axes`: new texel (x, y) of slice z takes
/// old texel from(x, y) of slice z, channel pick[c].
template <class From>
Table rearranged(const Table& t, std::vector<Axis> axes, std::vector<int> pick, From from) {
  Table n = t;
  n.axes = std::move(axes);
  n.channels.clear();
  for (int c : pick) n.channels.push_back(t.channels[c]);
  n.values.assign(t.values.size() / t.channel_count() * pick.size(), 0.0);
  n.error.assign(n.values.size(), 0.0);
  for (int z = 0; z < n.depth(); ++z) {
    for (int y = 0; y < n.height(); ++y) {
      for (int x = 0; x < n.width(); ++x) {
        const auto [ox, oy] = from(x, y);
        for (size_t c = 0; c < pick.size(); ++c) {
          n.values[n.index(x, y, z, int(c))] = t.values[t.index(ox, oy, z, pick[c])];
          n.error[n.index(x, y, z, int(c))] = t.error[t.index(ox, oy, z, pick[c])];
        }
      }
    }
  }
  return n;
}

std::vector<int> all_channels(const Table& t) {
  std::vector<int> all(size_t(t.channel_count()));
  for (size_t c = 0; c < all.size(); ++c) all[c] = int(c);
  return all;
}

}  // namespace

Table map_candidate(Table t, const CandidateMapping& m, const std::vector<std::string>& file_channels, const std::string& path) {
  if (!m.channels.empty()) {
    std::vector<int> pick;
    for (const std::string& token : m.channels) {
      const int c = channel_index(t, token, file_channels);
      if (c < 0) {
        std::string names;
        for (const Channel& ch : t.channels) names += (names.empty() ? "" : ", ") + ch.name;
        throw ReadError(one_line(path + ": --channels " + token + ": the file has no such channel (its channels: " + names + ")"));
      }
      pick.push_back(c);
    }
    t = rearranged(t, t.axes, pick, [](int x, int y) { return std::pair{x, y}; });
  }
  if ((m.transpose || m.flip_y) && t.dimensions() < 2) {
    throw ReadError(path + ": --transpose and --flip-y need a 2-D table; the file holds a 1-D one");
  }
  if (m.transpose) t = transposed(t);
  if (m.flip_y) {
    std::vector<Axis> axes = t.axes;
    axes[1].flipped = !axes[1].flipped;  // the rows now run the other way
    const int h = t.height();
    t = rearranged(t, axes, all_channels(t), [h](int x, int y) { return std::pair{x, h - 1 - y}; });
  }
  if (m.srgb) {
    for (double& v : t.values) v = srgb_to_linear(v);
  }
  return t;
}

}  // namespace brdfbake
