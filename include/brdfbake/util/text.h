// SPDX-License-Identifier: MIT
// Text for messages and attributes.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace brdfbake {

/// `s` on one line, for error messages that quote what a user or a file wrote: control
/// characters (a quoted TOML key may hold a newline; so may an EXR channel name) as \n, \t, \xHH.
std::string one_line(const std::string& s);

/// "%.*g" of a double, for attributes and messages.
std::string format_number(double v, int digits = 6);

/// A table size as people write it: "128x128", "32", "16x16x16" (or "128 x 128" with separator " x ").
std::string size_text(std::span<const int> sizes, std::string_view separator = "x");

}  // namespace brdfbake
