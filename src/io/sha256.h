// SPDX-License-Identifier: MIT
// SHA-256 (FIPS 180-4), for the manifest's file hashes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace brdfbake {

/// Lower-case hex SHA-256 of `bytes`, with the processor's SHA extensions where it has them.
std::string sha256_hex(const std::vector<uint8_t>& bytes);

/// The same, choosing the implementation: the SHA extensions (only if sha256_hardware_available())
/// or the portable one. Both give the same digest; the tests hold them to each other.
std::string sha256_hex(const std::vector<uint8_t>& bytes, bool hardware);
bool sha256_hardware_available();

/// Lower-case hex SHA-256 of a file's contents; throws std::runtime_error if it cannot be read.
std::string sha256_file(const std::string& path, uint64_t* size = nullptr);

}  // namespace brdfbake
