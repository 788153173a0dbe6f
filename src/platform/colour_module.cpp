// SPDX-License-Identifier: MIT
#include "platform/colour_module.h"

#include "platform/atomic_file.h"
#include "platform/module_loader.h"

namespace brdfbake {

namespace {

constexpr ModuleSpec spec{"libbrdfbake_ocio.so", "BRDFBAKE_COLOUR_MODULE", BRDFBAKE_BUILD_COLOUR_MODULE,
                          BRDFBAKE_COLOUR_MODULE_SYMBOL, BRDFBAKE_COLOUR_MODULE_ABI};

}  // namespace

const brdfbake_colour_module& colour_module(const std::string& needed_for) {
  const auto& l = loaded_module<brdfbake_colour_module>(spec);
  if (l.table) return *l.table;
  throw OutputError(needed_for + " needs brdfbake's OpenColorIO module, which is not available (" + l.problem +
                    "): install OpenColorIO (apt install libopencolorio-dev) and rebuild brdfbake");
}

}  // namespace brdfbake
