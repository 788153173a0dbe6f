// SPDX-License-Identifier: MIT
// The OpenImageIO module (image_module/abi.h), loaded the first time a command needs it.
//
// Where it is looked for, first found wins:
//   $BRDFBAKE_IMAGE_MODULE   a path to the module; "none" behaves as if it were not installed
//   BIN/../LIB/brdfbake/libbrdfbake_oiio.so   beside an installed brdfbake (LIB as installed)
//   the build tree's libbrdfbake_oiio.so      (a build-tree binary, or a program linking the library)
// Nothing else (no current directory, no LD_LIBRARY_PATH search for the module itself).
#pragma once

#include <string>

#include "image_module/abi.h"

namespace brdfbake {

/// The module, loaded (once per process, thread-safe) on the first call. `needed_for` says what
/// needs it ("reading brdfLUT.png", "the sheet format"): without the module the UserError (exit 2)
/// names it, what was tried and what to install.
const brdfbake_image_module& image_module(const std::string& needed_for);

/// Whether image_module() would succeed (loads the module if it can).
bool image_module_available();

/// The path the module would be loaded from, or "" when there is none; loads nothing.
std::string image_module_path();

[[noreturn]] void throw_module_error(const std::string& what, const char* message);

/// Calls a module function f(args..., error, error_size) and throws UserError("what: message")
/// when it fails.
template <class F, class... Args>
void call_module(const std::string& what, F f, Args... args) {
  char error[512] = "";
  if (f(args..., error, sizeof error) != 0) throw_module_error(what, error);
}

}  // namespace brdfbake
