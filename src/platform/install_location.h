// SPDX-License-Identifier: MIT
// Where the running binary is, and the data an installation puts beside it.
#pragma once

#include <string>

namespace brdfbake {

/// The path of the running executable (/proc/self/exe), or "" if unknown.
std::string executable_path();

/// PREFIX/share/brdfbake for an installed binary `executable` (PREFIX/bin/brdfbake) whose data
/// directory exists, else "" (a build-tree binary).
std::string installed_data_directory(const std::string& executable);

}  // namespace brdfbake
