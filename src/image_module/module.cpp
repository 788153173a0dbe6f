// SPDX-License-Identifier: MIT
// libbrdfbake_oiio.so: the one exported symbol, the function table of image_module/abi.h.
#include <OpenImageIO/oiioversion.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "image_module/parts.h"

namespace brdfbake::oiio {

int fail(const std::string& message, char* error, size_t error_size) {
  if (error && error_size) {
    const size_t n = std::min(message.size(), error_size - 1);
    std::memcpy(error, message.data(), n);
    error[n] = '\0';
  }
  return 1;
}

}  // namespace brdfbake::oiio

extern "C" __attribute__((visibility("default"))) const brdfbake_image_module* brdfbake_image_module_v1(void) {
  using namespace brdfbake::oiio;
  static const brdfbake_image_module table = {
      BRDFBAKE_IMAGE_MODULE_ABI, "OpenImageIO " OIIO_VERSION_STRING, decode, encode, text_box, draw_text, colour_map};
  return &table;
}
