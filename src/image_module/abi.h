/* SPDX-License-Identifier: MIT */
/* The C interface between brdfbake and its OpenImageIO module, libbrdfbake_oiio.so.
 *
 * Why a module: Debian's OpenImageIO pulls in ~260 shared libraries (0.4 s and 130 MB before
 * main), so linking it would make every bake pay for it. Everything OpenImageIO does for brdfbake
 * (reading foreign images, writing TIFF and HDR, text and colour maps for the sheets) is behind
 * this table of functions; platform/image_module.h dlopen()s the module the first time a command
 * needs it, and a command that does not need it never loads it.
 *
 * Memory: the module never hands out memory it owns. What it produces goes to callbacks the caller
 * passes (image sinks, byte sinks), so no allocator crosses the boundary. Errors: every function
 * returns 0 on success, else writes a one-line message (NUL-terminated, at most error_size bytes)
 * into `error`. Nothing here touches the file system: bytes in, bytes out (the caller reads and
 * writes files itself, exclusively and atomically: platform/atomic_file.h, input_file.h). */
#ifndef BRDFBAKE_IMAGE_MODULE_ABI_H
#define BRDFBAKE_IMAGE_MODULE_ABI_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped on any change to the structs below; the loader refuses a module of another version. */
#define BRDFBAKE_IMAGE_MODULE_ABI 1
#define BRDFBAKE_IMAGE_MODULE_SYMBOL "brdfbake_image_module_v1"

/* What a decoded file is, as the file itself says it. */
typedef struct brdfbake_image_info {
  int width, height, depth, channels;
  char format[32];      /* OpenImageIO's format name: "png", "tiff", "hdr", "dds", "jpeg", ... */
  char sample_type[16]; /* how the file stores a sample: "uint8", "uint16", "half", "float",
                           "uint32", ...; Radiance HDR: "rgbe" (8-bit mantissas, shared exponent) */
  int srgb;             /* 1 if the file says its values are sRGB-encoded (a colour space or chunk) */
} brdfbake_image_info;

/* Where decode() puts an image. pixels() is called once, after the header is read and before any
 * pixel is: it returns room for width * height * depth * channels floats (row 0 = the file's first
 * row, channels interleaved), or NULL to refuse (too large: the caller checks the sizes), and the
 * module then fails with an error. channel_name() and attribute() may be called any number of
 * times before or after; attribute values that are not strings arrive as text. */
typedef struct brdfbake_image_sink {
  void* context;
  float* (*pixels)(void* context, const brdfbake_image_info* info);
  void (*channel_name)(void* context, int channel, const char* name);
  void (*attribute)(void* context, const char* key, const char* value);
} brdfbake_image_sink;

/* Where encode() puts the file's bytes (any number of calls, in order). */
typedef struct brdfbake_byte_sink {
  void* context;
  void (*write)(void* context, const void* data, size_t size);
} brdfbake_byte_sink;

/* What encode() writes. pixels: width * height * channels floats, row 0 first, interleaved. */
typedef struct brdfbake_image_request {
  const char* format;      /* "png", "tiff", "hdr" */
  const char* sample_type; /* "uint8", "uint16", "half", "float" (HDR: ignored, always RGBE) */
  int width, height, channels;
  const float* pixels;
  int srgb;                /* tag the file as sRGB-encoded (the values are already encoded) */
  const char* const* keys; /* attribute_count key/value pairs of text metadata */
  const char* const* values;
  int attribute_count;
} brdfbake_image_request;

/* A caller-owned picture the module draws into: 4 floats per pixel (RGBA), row 0 at the top. */
typedef struct brdfbake_canvas {
  float* rgba;
  int width, height;
} brdfbake_canvas;

typedef struct brdfbake_image_module {
  int abi;                     /* BRDFBAKE_IMAGE_MODULE_ABI */
  const char* library_version; /* e.g. "OpenImageIO 2.4.7" */

  /* Decodes a file held in memory; `name` is for messages and for choosing a reader by its
   * extension (the content decides when the extension does not). */
  int (*decode)(const void* bytes, size_t size, const char* name, const brdfbake_image_sink* sink,
                char* error, size_t error_size);
  /* Encodes an image into a file's bytes. */
  int (*encode)(const brdfbake_image_request* request, const brdfbake_byte_sink* out, char* error,
                size_t error_size);

  /* The box (x0, y0, x1, y1; pixels, y down, relative to the text's origin on its baseline) that
   * `text` covers at `pixel_size` in the module's font (DejaVu Sans, fonts-dejavu-core). */
  int (*text_box)(const char* text, int pixel_size, int box[4], char* error, size_t error_size);
  /* Draws `text` with its origin at (x, y) in `rgba`, alpha-blended. vertical = 1: rotated a
   * quarter turn anticlockwise (reads bottom to top), the origin then on its left edge's baseline. */
  int (*draw_text)(brdfbake_canvas* canvas, int x, int y, const char* text, int pixel_size,
                   const float rgba[4], int vertical, char* error, size_t error_size);
  /* Colour map `name` ("viridis", "magma", "inferno", "plasma", "turbo") at `count` values in
   * [0, 1] into `count` RGB triples, as OpenImageIO 2.4 gives them: linear values
   * (viridis(0) = 0.058, 0.0004, 0.089), which io/canvas.h treats as scene-linear. */
  int (*colour_map)(const char* name, const float* values, size_t count, float* rgb, char* error,
                    size_t error_size);
} brdfbake_image_module;

/* The one symbol the module exports. */
typedef const brdfbake_image_module* (*brdfbake_image_module_entry)(void);

#ifdef __cplusplus
}
#endif

#endif
