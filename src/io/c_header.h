// SPDX-License-Identifier: MIT
// Tables for engines that embed them: a self-contained C++ header, or the bare include form.
#pragma once

#include <string>

#include "brdfbake/tables/table.h"

namespace brdfbake {

/// The text of NAME.h: the values (IEEE half bits as uint16_t for half storage, float otherwise),
/// dimensions, channel order and axis conventions as constexpr values, and a comment block with
/// the self-description.
std::string c_header(const Table& t);

/// The text of NAME.inc: only the comma-separated values (Filament's form), after a comment line.
std::string c_include(const Table& t);

}  // namespace brdfbake
