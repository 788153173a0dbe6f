// SPDX-License-Identifier: MIT
// SHA-256 (FIPS 180-4), for the manifest's file hashes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace brdfbake {

/// Lower-case hex SHA-256 of `bytes`.
std::string sha256_hex(const std::vector<uint8_t>& bytes);

/// Lower-case hex SHA-256 of a file's contents; throws std::runtime_error if it cannot be read.
std::string sha256_file(const std::string& path, uint64_t* size = nullptr);

}  // namespace brdfbake
