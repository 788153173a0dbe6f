// SPDX-License-Identifier: MIT
// toml++'s implementation, compiled once into the library (every other file includes its headers
// with TOML_HEADER_ONLY=0): see CMakeLists.txt for why it is not linked as a shared library.
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
