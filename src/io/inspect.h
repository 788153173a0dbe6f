// SPDX-License-Identifier: MIT
// `brdfbake inspect`: what a table file holds, for people and for scripts.
#pragma once

#include <string>

#include "brdfbake/tables/table.h"

namespace brdfbake {

/// Dimensions, channels (with min/max), axes, conventions, method, error estimate and the rest
/// of the self-description of `t`, read from `path` in `format`.
std::string inspect_text(const Table& t, const std::string& path, const std::string& format);

/// The same as JSON.
std::string inspect_json(const Table& t, const std::string& path, const std::string& format);

}  // namespace brdfbake
