// SPDX-License-Identifier: MIT
#include "platform/image_module.h"

#include "brdfbake/errors.h"
#include "platform/module_loader.h"

namespace brdfbake {

namespace {

constexpr ModuleSpec spec{"libbrdfbake_oiio.so", "BRDFBAKE_IMAGE_MODULE", BRDFBAKE_BUILD_MODULE,
                          BRDFBAKE_IMAGE_MODULE_SYMBOL, BRDFBAKE_IMAGE_MODULE_ABI, "OpenImageIO", "libopenimageio-dev"};

}  // namespace

const brdfbake_image_module& image_module(const std::string& needed_for) {
  return required_module<brdfbake_image_module>(spec, needed_for);
}

void throw_module_error(const std::string& what, const char* message) {
  throw UserError(what + ": " + (message && *message ? message : "OpenImageIO failed without a message"));
}

}  // namespace brdfbake
