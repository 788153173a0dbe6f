// SPDX-License-Identifier: MIT
// Running brdfbake as a user does, for the command-line tests.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BRDFBAKE_TEST_ASAN 1  // clang's spelling; GCC defines __SANITIZE_ADDRESS__
#endif
#endif

namespace brdfbake::cli_test {

/// Whether this test (and so the brdfbake it runs, built alike) is under AddressSanitizer
/// (scripts/sanitize): ~5x slower, and its shadow memory cannot live under `ulimit -v`.
#if defined(__SANITIZE_ADDRESS__) || defined(BRDFBAKE_TEST_ASAN)
inline constexpr bool under_asan = true;
#else
inline constexpr bool under_asan = false;
#endif

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out;  ///< stdout and stderr
};

/// Runs a shell command, capturing stdout and stderr.
inline Result shell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

/// Runs brdfbake with `args`.
inline Result run(const std::string& args) { return shell(std::string(BRDFBAKE_BINARY) + " " + args); }

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// An empty scratch directory path (removed if it exists; not created), named for this process:
/// two suites on one machine (the plain and the sanitised build of scripts/setup, say) must not
/// meet in one directory, where the output lock would refuse one of them.
inline fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("brdfbake_cli_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

inline const std::string default_recipe = std::string(BRDFBAKE_SOURCE_DIR) + "/configs/default.toml";

}  // namespace brdfbake::cli_test
