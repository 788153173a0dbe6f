// SPDX-License-Identifier: MIT
#include "platform/colour_module.h"

#include "platform/atomic_file.h"
#include "platform/module_loader.h"

namespace brdfbake {

namespace {

constexpr ModuleSpec spec{"libbrdfbake_ocio.so", "BRDFBAKE_COLOUR_MODULE", BRDFBAKE_BUILD_COLOUR_MODULE,
                          BRDFBAKE_COLOUR_MODULE_SYMBOL, BRDFBAKE_COLOUR_MODULE_ABI};

const LoadedModule& loaded() {
  static const LoadedModule l = load_module<brdfbake_colour_module>(spec);
  return l;
}

}  // namespace

const brdfbake_colour_module& colour_module(const std::string& needed_for) {
  const LoadedModule& l = loaded();
  if (l.table) return *static_cast<const brdfbake_colour_module*>(l.table);
  throw OutputError(needed_for + " needs brdfbake's OpenColorIO module, which is not available (" + l.problem +
                    "): install OpenColorIO (apt install libopencolorio-dev) and rebuild brdfbake");
}

std::string colour_module_path() { return module_path(spec); }

}  // namespace brdfbake
