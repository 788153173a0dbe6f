// SPDX-License-Identifier: MIT
// Text for messages and attributes.
#pragma once

#include <string>

namespace brdfbake {

/// `s` on one line, for error messages that quote what a user or a file wrote: control
/// characters (a quoted TOML key may hold a newline; so may an EXR channel name) as \n, \t, \xHH.
std::string one_line(const std::string& s);

/// "%.*g" of a double, for attributes and messages.
std::string format_number(double v, int digits = 6);

}  // namespace brdfbake
