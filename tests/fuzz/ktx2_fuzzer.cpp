// SPDX-License-Identifier: MIT
// libFuzzer target: any bytes as a KTX2 file give a table or one ReadError line, never a crash
// and never an allocation larger than the file justifies.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "io/ktx2.h"
#include "brdfbake/io/reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  try {
    brdfbake::decode_ktx2(bytes, "fuzz.ktx2");
  } catch (const brdfbake::ReadError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) std::abort();
  }
  return 0;
}
