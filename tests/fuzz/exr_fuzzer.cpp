// SPDX-License-Identifier: MIT
// libFuzzer target: any bytes as an EXR file (through read_table, as inspect and diff read it)
// give a table or one ReadError line, never a crash.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "brdfbake/io/reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // OpenEXR reads files: one per process, rewritten for every input.
  static const std::string path = "/tmp/brdfbake-exr-fuzz-" + std::to_string(getpid()) + ".exr";
  static const struct Cleanup {
    ~Cleanup() { std::remove(path.c_str()); }
  } cleanup;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    brdfbake::read_table(path);
  } catch (const brdfbake::ReadError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) std::abort();
  }
  return 0;
}
