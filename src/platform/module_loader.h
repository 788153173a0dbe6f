// SPDX-License-Identifier: MIT
// Loading brdfbake's optional modules: shared libraries that hold a heavy dependency (OpenImageIO,
// OpenColorIO) behind a small C table of functions, dlopen()ed the first time a command needs one,
// so that a command that does not never pays for loading it.
//
// Where a module FILE is looked for, first found wins:
//   $ENV_VARIABLE                  a path to the module; "none" behaves as if it were not installed
//   BIN/../LIB/brdfbake/FILE       beside an installed brdfbake (LIB as installed)
//   the build tree's FILE          (a build-tree binary, or a program linking the library)
//   PREFIX/LIB/brdfbake/FILE       the configured install prefix (a program linking the installed
//                                  library once the build tree is gone)
// Nothing else (no current directory, no LD_LIBRARY_PATH search for the module itself).
#pragma once

#include <string>

#include "brdfbake/errors.h"

namespace brdfbake {

/// One module: its file name, the variable that overrides where it is, its build-tree path, the
/// exported function returning its table, the interface version that table must start with, and
/// for the message when it is missing the library it wraps and the Debian package to install.
struct ModuleSpec {
  const char* file;
  const char* env_variable;
  const char* build_path;
  const char* entry_symbol;
  int abi;
  const char* library;
  const char* package;
};

/// A module's table (nullptr if there is none) and, if none, why: what was tried.
template <class Table>
struct LoadedModule {
  const Table* table = nullptr;
  std::string problem;
};

/// A loaded module's entry function (not yet called) and its path, or nullptr and why not.
struct ModuleEntry {
  void* function = nullptr;
  std::string path, problem;
};

/// Looks for the module, loads it (RTLD_NOW | RTLD_LOCAL; never unloaded) and finds its entry.
ModuleEntry find_module_entry(const ModuleSpec& spec);

/// The module's table of type Table, whose first member is its `int abi`, checked against
/// spec.abi. The entry is called through its own type, `const Table* (*)()`.
template <class Table>
LoadedModule<Table> load_module(const ModuleSpec& spec) {
  const ModuleEntry e = find_module_entry(spec);
  if (!e.function) return {nullptr, e.problem};
  const Table* table = reinterpret_cast<const Table* (*)()>(e.function)();
  if (!table || table->abi != spec.abi) {
    return {nullptr, e.path + " is not a brdfbake module of interface version " + std::to_string(spec.abi) + " (" +
                         spec.entry_symbol + ")"};
  }
  return {table, ""};
}

/// load_module<Table>(spec) once per process (thread-safe), on the first call: each table type
/// belongs to one module.
template <class Table>
const LoadedModule<Table>& loaded_module(const ModuleSpec& spec) {
  static const LoadedModule<Table> l = load_module<Table>(spec);
  return l;
}

/// The module's table, loaded on the first call, or Error (exit 2) naming what needed it
/// (`needed_for`), what was tried and what to install.
template <class Table, class Error = UserError>
const Table& required_module(const ModuleSpec& spec, const std::string& needed_for) {
  const LoadedModule<Table>& l = loaded_module<Table>(spec);
  if (l.table) return *l.table;
  throw Error(needed_for + " needs brdfbake's " + spec.library + " module, which is not available (" + l.problem +
              "): install " + spec.library + " (apt install " + spec.package + ") and rebuild brdfbake");
}

}  // namespace brdfbake
