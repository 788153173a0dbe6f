// SPDX-License-Identifier: MIT
#include "platform/image_module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <vector>

#include "brdfbake/errors.h"
#include "platform/install_location.h"

namespace brdfbake {

namespace {

namespace fs = std::filesystem;

constexpr char module_file[] = "libbrdfbake_oiio.so";

std::vector<std::string> candidates() {
  const char* env = std::getenv("BRDFBAKE_IMAGE_MODULE");
  if (env && *env) return std::string(env) == "none" ? std::vector<std::string>{} : std::vector<std::string>{env};
  std::vector<std::string> paths;
  const std::string exe = executable_path();
  // BRDFBAKE_MODULE_FROM_BIN: the install's LIBDIR/brdfbake relative to its BINDIR (CMake).
  if (!exe.empty()) paths.push_back((fs::path(exe).parent_path() / BRDFBAKE_MODULE_FROM_BIN / module_file).lexically_normal().string());
  paths.push_back(BRDFBAKE_BUILD_MODULE);  // the build tree's
  return paths;
}

struct Loaded {
  const brdfbake_image_module* module = nullptr;
  std::string problem;  ///< why there is none
};

Loaded load() {
  Loaded l;
  const std::vector<std::string> paths = candidates();
  if (paths.empty()) l.problem = "BRDFBAKE_IMAGE_MODULE=none";
  for (const std::string& path : paths) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      l.problem += (l.problem.empty() ? "" : "; ") + ("no " + path);
      continue;
    }
    // RTLD_LOCAL: OpenImageIO's symbols stay the module's; RTLD_NOW: a missing library fails here.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      l.problem = path + " does not load (" + (why ? why : "unknown reason") + ")";
      return l;
    }
    auto entry = reinterpret_cast<brdfbake_image_module_entry>(dlsym(handle, BRDFBAKE_IMAGE_MODULE_SYMBOL));
    const brdfbake_image_module* m = entry ? entry() : nullptr;
    if (!m || m->abi != BRDFBAKE_IMAGE_MODULE_ABI) {
      l.problem = path + " is not a brdfbake image module of interface version " + std::to_string(BRDFBAKE_IMAGE_MODULE_ABI);
      return l;
    }
    l.module = m;  // never unloaded: OpenImageIO keeps threads and caches for the process's life
    return l;
  }
  return l;
}

const Loaded& loaded() {
  static const Loaded l = load();
  return l;
}

}  // namespace

const brdfbake_image_module& image_module(const std::string& needed_for) {
  const Loaded& l = loaded();
  if (l.module) return *l.module;
  throw UserError(needed_for + " needs brdfbake's OpenImageIO module, which is not available (" + l.problem +
                  "): install OpenImageIO (apt install libopenimageio-dev) and rebuild brdfbake");
}

bool image_module_available() { return loaded().module != nullptr; }

std::string image_module_path() {
  for (const std::string& path : candidates()) {
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) return path;
  }
  return "";
}

void throw_module_error(const std::string& what, const char* message) {
  throw UserError(what + ": " + (message && *message ? message : "OpenImageIO failed without a message"));
}

}  // namespace brdfbake
