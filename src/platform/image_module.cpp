// SPDX-License-Identifier: MIT
#include "platform/image_module.h"

#include "brdfbake/errors.h"
#include "platform/module_loader.h"

namespace brdfbake {

namespace {

constexpr ModuleSpec spec{"libbrdfbake_oiio.so", "BRDFBAKE_IMAGE_MODULE", BRDFBAKE_BUILD_MODULE,
                          BRDFBAKE_IMAGE_MODULE_SYMBOL, BRDFBAKE_IMAGE_MODULE_ABI};

}  // namespace

const brdfbake_image_module& image_module(const std::string& needed_for) {
  const auto& l = loaded_module<brdfbake_image_module>(spec);
  if (l.table) return *l.table;
  throw UserError(needed_for + " needs brdfbake's OpenImageIO module, which is not available (" + l.problem +
                  "): install OpenImageIO (apt install libopenimageio-dev) and rebuild brdfbake");
}

bool image_module_available() { return loaded_module<brdfbake_image_module>(spec).table != nullptr; }

std::string image_module_path() { return module_path(spec); }

void throw_module_error(const std::string& what, const char* message) {
  throw UserError(what + ": " + (message && *message ? message : "OpenImageIO failed without a message"));
}

}  // namespace brdfbake
