# SPDX-License-Identifier: MIT
# The README's library example (its "Library" section shows main.cpp), built against an installed brdfbake:
#   cmake -S examples/library -B build-library -DCMAKE_PREFIX_PATH=/where/brdfbake/is/installed
#   cmake --build build-library && build-library/bake_example examples/library/tables.toml tables
cmake_minimum_required(VERSION 3.25)
project(brdfbake_library_example LANGUAGES CXX)

find_package(brdfbake 0.1 REQUIRED)
add_executable(bake_example main.cpp)
target_link_libraries(bake_example PRIVATE brdfbake::brdfbake)
