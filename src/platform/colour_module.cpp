// SPDX-License-Identifier: MIT
#include "platform/colour_module.h"

#include "platform/atomic_file.h"
#include "platform/module_loader.h"

namespace brdfbake {

namespace {

constexpr ModuleSpec spec{"libbrdfbake_ocio.so", "BRDFBAKE_COLOUR_MODULE", BRDFBAKE_BUILD_COLOUR_MODULE,
                          BRDFBAKE_COLOUR_MODULE_SYMBOL, BRDFBAKE_COLOUR_MODULE_ABI, "OpenColorIO", "libopencolorio-dev"};

}  // namespace

const brdfbake_colour_module& colour_module(const std::string& needed_for) {
  return required_module<brdfbake_colour_module, OutputError>(spec, needed_for);
}

}  // namespace brdfbake
