// SPDX-License-Identifier: MIT
// `brdfbake inspect`: what a table file holds, for people and for scripts.
#pragma once

#include <string>

#include "brdfbake/io/reader.h"
#include "brdfbake/tables/table.h"

namespace brdfbake {

/// Dimensions, channels (with min/max), axes, conventions, method, error estimate and the rest
/// of the self-description of `t`, read from `path`; `facts` as read_table found them (a foreign
/// image: its format, sample type, sRGB tag, size and channels, and a hint when tagged sRGB).
std::string inspect_text(const Table& t, const std::string& path, const ReadFacts& facts);

/// The same as JSON.
std::string inspect_json(const Table& t, const std::string& path, const ReadFacts& facts);

}  // namespace brdfbake
