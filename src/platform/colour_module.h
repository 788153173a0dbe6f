// SPDX-License-Identifier: MIT
// The OpenColorIO module (colour_module/abi.h), libbrdfbake_ocio.so, loaded the first time a
// picture for people needs it, from $BRDFBAKE_COLOUR_MODULE ("none": not installed), beside an
// installed brdfbake or from the build tree (platform/module_loader.h).
#pragma once

#include <string>

#include "colour_module/abi.h"

namespace brdfbake {

/// The module, loaded (once per process, thread-safe) on the first call. `needed_for` says what
/// needs it ("the preview of table 'dfg'"): without the module the OutputError (exit 2) names it,
/// what was tried and what to install.
const brdfbake_colour_module& colour_module(const std::string& needed_for);

}  // namespace brdfbake
