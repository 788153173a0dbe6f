// SPDX-License-Identifier: MIT
#include "platform/module_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include "platform/install_location.h"

namespace brdfbake {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> candidates(const ModuleSpec& spec) {
  const char* env = std::getenv(spec.env_variable);
  if (env && *env) return std::string(env) == "none" ? std::vector<std::string>{} : std::vector<std::string>{env};
  std::vector<std::string> paths;
  const std::string exe = executable_path();
  // BRDFBAKE_MODULE_FROM_BIN: the install's LIBDIR/brdfbake relative to its BINDIR (CMake).
  if (!exe.empty()) paths.push_back((fs::path(exe).parent_path() / BRDFBAKE_MODULE_FROM_BIN / spec.file).lexically_normal().string());
  paths.push_back(spec.build_path);
  // A program linking the installed library: the install prefix brdfbake was configured with.
  paths.push_back((fs::path(BRDFBAKE_INSTALLED_MODULE_DIR) / spec.file).string());
  return paths;
}

bool is_file(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

}  // namespace

ModuleEntry find_module_entry(const ModuleSpec& spec) {
  ModuleEntry e;
  const std::vector<std::string> paths = candidates(spec);
  if (paths.empty()) e.problem = std::string(spec.env_variable) + "=none";
  for (const std::string& path : paths) {
    if (!is_file(path)) {
      e.problem += (e.problem.empty() ? "" : "; ") + ("no " + path);
      continue;
    }
    // RTLD_LOCAL: the dependency's symbols stay the module's; RTLD_NOW: a missing library fails here.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      e.problem = path + " does not load (" + (why ? why : "unknown reason") + ")";
      return e;
    }
    // Never unloaded: the libraries keep threads and caches for the process's life.
    e.function = dlsym(handle, spec.entry_symbol);
    e.path = path;
    if (!e.function) e.problem = path + " has no " + spec.entry_symbol;
    return e;
  }
  return e;
}

}  // namespace brdfbake
