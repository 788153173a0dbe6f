// SPDX-License-Identifier: MIT
// The module's functions (image_module/abi.h says what each does), one source file per part:
// oiio_io.cpp reads and writes files' bytes, oiio_draw.cpp draws text and colour maps.
#pragma once

#include <string>

#include "image_module/abi.h"

namespace brdfbake::oiio {

int decode(const void* bytes, size_t size, const char* name, const brdfbake_image_sink* sink, char* error, size_t error_size);
int encode(const brdfbake_image_request* request, const brdfbake_byte_sink* out, char* error, size_t error_size);

int text_box(const char* text, int pixel_size, int box[4], char* error, size_t error_size);
int draw_text(brdfbake_canvas* canvas, int x, int y, const char* text, int pixel_size, const float rgba[4], int vertical,
              char* error, size_t error_size);
int colour_map(const char* name, const float* values, size_t count, float* rgb, char* error, size_t error_size);

/// Copies `message` into error (error_size bytes, NUL-terminated) and returns 1: `return fail(...)`.
int fail(const std::string& message, char* error, size_t error_size);

}  // namespace brdfbake::oiio
