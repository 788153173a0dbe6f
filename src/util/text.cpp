// SPDX-License-Identifier: MIT
#include "brdfbake/util/text.h"

#include <cstdio>

namespace brdfbake {

std::string one_line(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c >= 0x20 && c != 0x7f) out += static_cast<char>(c);
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else {
      static const char hex[] = "0123456789abcdef";
      out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
  }
  return out;
}

std::string format_number(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string size_text(std::span<const int> sizes, std::string_view separator) {
  std::string s;
  for (int n : sizes) {
    if (!s.empty()) s += separator;
    s += std::to_string(n);
  }
  return s;
}

}  // namespace brdfbake
