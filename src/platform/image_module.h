// SPDX-License-Identifier: MIT
// The OpenImageIO module (image_module/abi.h), libbrdfbake_oiio.so, loaded the first time a command
// needs it, from $BRDFBAKE_IMAGE_MODULE ("none": not installed), beside an installed brdfbake or
// from the build tree (platform/module_loader.h).
#pragma once

#include <string>

#include "image_module/abi.h"

namespace brdfbake {

/// The module, loaded (once per process, thread-safe) on the first call. `needed_for` says what
/// needs it ("reading brdfLUT.png", "the sheet format"): without the module the UserError (exit 2)
/// names it, what was tried and what to install.
const brdfbake_image_module& image_module(const std::string& needed_for);

[[noreturn]] void throw_module_error(const std::string& what, const char* message);

/// Calls a module function f(args..., error, error_size) and throws UserError("what: message")
/// when it fails.
template <class F, class... Args>
void call_module(const std::string& what, F f, Args... args) {
  char error[512] = "";
  if (f(args..., error, sizeof error) != 0) throw_module_error(what, error);
}

}  // namespace brdfbake
