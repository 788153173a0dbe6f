// SPDX-License-Identifier: MIT
// Reading and writing images' bytes with OpenImageIO (a stub until it is written).
#include "image_module/parts.h"

namespace brdfbake::oiio {

int decode(const void*, size_t, const char*, const brdfbake_image_sink*, char* error, size_t error_size) {
  return fail("decode is not written yet", error, error_size);
}

int encode(const brdfbake_image_request*, const brdfbake_byte_sink*, char* error, size_t error_size) {
  return fail("encode is not written yet", error, error_size);
}

}  // namespace brdfbake::oiio
