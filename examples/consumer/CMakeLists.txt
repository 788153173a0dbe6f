# SPDX-License-Identifier: MIT
# CMakeLists.txt
cmake_minimum_required(VERSION 3.25)
project(my_engine LANGUAGES CXX)

find_package(brdfbake 0.1 REQUIRED)  # configure with -DCMAKE_PREFIX_PATH=PREFIX

# Bakes tables.toml into build/tables/. The ctest test tables.golden bakes it again and compares
# with golden/; the target tables_update_golden creates or updates golden/ from a fresh bake.
brdfbake_add_tables(TARGET tables RECIPE tables.toml OUTPUT_DIR tables GOLDEN golden)

# Engine code with the baked table compiled in (tables/dfg.h needs C++17).
add_executable(my_engine my_engine.cpp)
target_include_directories(my_engine PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/tables)
target_compile_features(my_engine PRIVATE cxx_std_17)
add_dependencies(my_engine tables)

# A tool that bakes in-process with the library (my_tool.cpp: the example under "Library").
# A project that only bakes leaves these two lines out.
add_executable(my_tool my_tool.cpp)
target_link_libraries(my_tool PRIVATE brdfbake::brdfbake)
