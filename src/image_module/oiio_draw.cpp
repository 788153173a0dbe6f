// SPDX-License-Identifier: MIT
// Text and colour maps with OpenImageIO (a stub until it is written).
#include "image_module/parts.h"

namespace brdfbake::oiio {

int text_box(const char*, int, int[4], char* error, size_t error_size) { return fail("text_box is not written yet", error, error_size); }

int draw_text(brdfbake_canvas*, int, int, const char*, int, const float[4], int, char* error, size_t error_size) {
  return fail("draw_text is not written yet", error, error_size);
}

int colour_map(const char*, const float*, size_t, float*, char* error, size_t error_size) {
  return fail("colour_map is not written yet", error, error_size);
}

}  // namespace brdfbake::oiio
