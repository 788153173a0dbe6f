/* SPDX-License-Identifier: MIT */
/* The C interface between brdfbake and its OpenColorIO module, libbrdfbake_ocio.so.
 *
 * Why a module: OpenColorIO and what it pulls in (yaml-cpp, expat, pystring) are a third of the
 * dynamic linking every brdfbake process would do before main, and only pictures for people (the
 * preview, the sheet, the diff heatmap) use it. platform/colour_module.h dlopen()s the module the
 * first time a picture needs it; a bake of EXR, KTX2 or headers never loads it.
 *
 * One conversion: scene-linear RGB to a display and view of a config file. The module reads the
 * config itself (OpenColorIO resolves the LUT files a config names relative to it); the caller
 * checks first that the path is a regular file. Errors: functions returning int return 0 on
 * success, else write a one-line message (NUL-terminated, at most error_size bytes) into `error`. */
#ifndef BRDFBAKE_COLOUR_MODULE_ABI_H
#define BRDFBAKE_COLOUR_MODULE_ABI_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bumped on any change to the structs below; the loader refuses a module of another version. */
#define BRDFBAKE_COLOUR_MODULE_ABI 1
#define BRDFBAKE_COLOUR_MODULE_SYMBOL "brdfbake_colour_module_v1"

typedef struct brdfbake_colour_conversion brdfbake_colour_conversion; /* opaque */

/* What open() says of the conversion it made. */
typedef struct brdfbake_colour_info {
  int srgb;          /* 1: the display is sRGB-encoded (tag the PNG sRGB) */
  char colour[512];  /* what is done, for brdfbake:colour: config name, file name, display, view, tag */
} brdfbake_colour_info;

/* Why open() failed: the config cannot be read, or it lacks what is asked for. */
enum { BRDFBAKE_COLOUR_UNREADABLE = 1, BRDFBAKE_COLOUR_UNUSABLE = 2 };

typedef struct brdfbake_colour_module {
  int abi;             /* BRDFBAKE_COLOUR_MODULE_ABI */
  const char* library; /* "OpenColorIO 2.1.1" */
  /* The conversion from the config's scene_linear role to `display` and `view` (empty: the
   * config's default display, the display's default view). On failure *problem is one of the
   * enum above and `error` says what (UNUSABLE: "no display 'X' (displays: ...)", ...). */
  int (*open)(const char* config_file, const char* display, const char* view, brdfbake_colour_conversion** out,
              brdfbake_colour_info* info, int* problem, char* error, size_t error_size);
  /* Converts width * height interleaved RGB floats in place. */
  void (*apply)(const brdfbake_colour_conversion* conversion, float* rgb, int width, int height);
  void (*close)(brdfbake_colour_conversion* conversion);
} brdfbake_colour_module;

typedef const brdfbake_colour_module* (*brdfbake_colour_module_entry)(void);

#ifdef __cplusplus
}
#endif

#endif
