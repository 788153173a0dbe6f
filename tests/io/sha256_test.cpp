// SPDX-License-Identifier: MIT
#include "io/sha256.h"

#include <gtest/gtest.h>

namespace brdfbake {
namespace {

std::vector<uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

TEST(Sha256, MatchesTheFipsExamples) {
  // FIPS 180-4 / NIST CSRC example values, and the two-block message of 56 bytes.
  EXPECT_EQ(sha256_hex(bytes("")), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex(bytes("abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(bytes("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::vector<uint8_t>(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, TheShaExtensionsGiveThePortableDigestForEveryLength) {
  if (!sha256_hardware_available()) GTEST_SKIP() << "this processor has no SHA extensions";
  std::vector<uint8_t> data;
  uint32_t x = 12345;
  for (size_t n = 0; n <= 1100; ++n) {  // every padding case, up to 17 blocks
    EXPECT_EQ(sha256_hex(data, true), sha256_hex(data, false)) << n << " bytes";
    x = x * 1664525u + 1013904223u;
    data.push_back(static_cast<uint8_t>(x >> 24));
  }
  EXPECT_EQ(sha256_hex(std::vector<uint8_t>(1000000, 'a'), true),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

}  // namespace
}  // namespace brdfbake
