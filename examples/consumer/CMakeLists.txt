# SPDX-License-Identifier: MIT
# An engine-like project that uses an installed brdfbake:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/where/brdfbake/is/installed
#   cmake --build build-consumer && ctest --test-dir build-consumer
cmake_minimum_required(VERSION 3.25)
project(brdfbake_consumer LANGUAGES CXX)

find_package(brdfbake 0.1 REQUIRED)
enable_testing()

# The build step: tables/ is re-baked only when tables.toml or brdfbake changes; the ctest
# test tables.golden checks a fresh bake against the golden copies in golden/.
brdfbake_add_tables(TARGET tables RECIPE tables.toml OUTPUT_DIR tables GOLDEN golden)

# The engine tool: bakes in-process with the library and checks the build step's file.
add_executable(engine_tool main.cpp)
target_link_libraries(engine_tool PRIVATE brdfbake::brdfbake)
add_dependencies(engine_tool tables)
add_test(NAME engine_tool COMMAND engine_tool ${CMAKE_CURRENT_SOURCE_DIR}/tables.toml ${CMAKE_CURRENT_BINARY_DIR}/tables)
