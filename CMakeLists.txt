# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(brdfbake VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Reproducible numerics: no fast-math, no FMA contraction (the same bits on every x86-64 machine
# and for every vector width the integrators are cloned for). -fno-math-errno and
# -fno-trapping-math change no result; they let sqrt and min/max vectorise.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-math-errno -fno-trapping-math)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
# pkg-config avoids two Debian quirks: OpenColorIO's CMake config is not on the search path and
# OpenImageIO's exported target names a missing OpenCV include directory.
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
# OpenImageIO is optional: only the image module (src/image_module) links it, and the tool loads
# that with dlopen when a command needs it (platform/image_module.h).
pkg_check_modules(OIIO IMPORTED_TARGET OpenImageIO)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(brdfbake_core
  src/integrate/gauss_legendre.cpp
  src/integrate/half_vector_quadrature.cpp
  src/integrate/smith_lambda.cpp
  src/integrate/parallel.cpp
  src/util/text.cpp
  src/platform/cancel.cpp
  src/platform/install_location.cpp
  src/integrate/point_sets.cpp
  src/integrate/monte_carlo.cpp
  src/tables/axis.cpp
  src/tables/table.cpp
  src/tables/job.cpp
  src/tables/keys.cpp
  src/kinds/registry.cpp
  src/kinds/reflection.cpp
  src/kinds/dfg.cpp
  src/kinds/energy.cpp
  src/kinds/eavg.cpp
  src/kinds/g1.cpp
  src/kinds/sheen.cpp
  src/kinds/diffuse.cpp
  src/kinds/favg.cpp
  src/kinds/ior_keys.cpp
  src/kinds/glass.cpp
  src/bake/bake.cpp
  src/bake/combine.cpp
  src/bake/auto_size.cpp
  src/bake/stated_lookup_error.cpp
  src/recipe/keys.cpp
  src/recipe/table_keys.cpp
  src/recipe/recipe.cpp
  src/recipe/presets.cpp
  src/recipe/toml_library.cpp
  src/platform/atomic_file.cpp
  src/platform/output_dir.cpp
  src/io/description.cpp
  src/io/exr.cpp
  src/io/ktx2.cpp
  src/io/c_header.cpp
  src/io/preview.cpp
  src/io/display_png.cpp
  src/io/value_scale.cpp
  src/io/canvas.cpp
  src/io/diff_heatmap.cpp
  src/io/data_png.cpp
  src/io/shader_code.cpp
  src/io/shader_apply.cpp
  src/io/reader.cpp
  src/platform/input_file.cpp
  src/io/sha256.cpp
  src/io/manifest.cpp
  src/io/inspect.cpp
  src/io/diff.cpp
  src/io/candidate_mapping.cpp
  src/io/check.cpp
  src/io/report.cpp
  src/io/writer.cpp
  src/io/image_file.cpp
  src/io/foreign_image.cpp
  src/io/sheet.cpp
  src/platform/image_module.cpp
  src/platform/colour_module.cpp
  src/platform/module_loader.cpp
  src/pipeline/bake_recipe.cpp
)
add_library(brdfbake::brdfbake ALIAS brdfbake_core)
target_include_directories(brdfbake_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>  # the private headers: kinds/, ..., for the tests
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
# The public headers use C++20 (defaulted operator==, std::span): consumers get the standard from
# the target, not from a CMAKE_CXX_STANDARD of their own (examples/ set none, and build).
target_compile_features(brdfbake_core PUBLIC cxx_std_20)
target_link_libraries(brdfbake_core
  PRIVATE PkgConfig::OPENEXR PkgConfig::PNG nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# toml++ compiled into the library (src/recipe/toml_library.cpp) from its headers, not linked as
# Debian's libtomlplusplus.so: loading that costs every run ~0.3M instructions of symbol binding,
# and the installed library then needs no toml++ of its consumers.
set(BRDFBAKE_TOML_INCLUDE $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_include_directories(brdfbake_core PRIVATE ${BRDFBAKE_TOML_INCLUDE})
target_compile_definitions(brdfbake_core PRIVATE TOML_HEADER_ONLY=0)
# toml++ 3.3's formatter sizes an inline number by casting log10(|v|) to size_t, -inf for 0
# (toml_formatter.inl:94): undefined behaviour UBSan reports, here where brdfbake compiles it.
# Not our code to change; on x86-64 the cast gives the same number whoever compiles it.
set_source_files_properties(src/recipe/toml_library.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=float-cast-overflow)
# Imath's half converts to float arithmetically, not through its table in libImath: one shared
# C++ library fewer to load.
target_compile_definitions(brdfbake_core PRIVATE IMATH_HALF_NO_LOOKUP_TABLE)
configure_file(src/version.h.in ${PROJECT_BINARY_DIR}/generated/brdfbake/version.h @ONLY)
# Where the project's own files live until `cmake --install` puts them elsewhere.
target_compile_definitions(brdfbake_core PRIVATE BRDFBAKE_DEFAULT_OCIO="${PROJECT_SOURCE_DIR}/configs/ocio/config.ocio")

# The modules: OpenColorIO and OpenImageIO, each behind a small C table of functions, so that a
# process that needs neither (an EXR bake) never loads them.
set(BRDFBAKE_MODULE_LIBDIR ${CMAKE_INSTALL_LIBDIR}/brdfbake)
file(RELATIVE_PATH BRDFBAKE_MODULE_FROM_BIN ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${BRDFBAKE_MODULE_LIBDIR})
target_compile_definitions(brdfbake_core PRIVATE BRDFBAKE_MODULE_FROM_BIN="${BRDFBAKE_MODULE_FROM_BIN}"
  BRDFBAKE_BUILD_MODULE="${PROJECT_BINARY_DIR}/libbrdfbake_oiio.so"
  BRDFBAKE_BUILD_COLOUR_MODULE="${PROJECT_BINARY_DIR}/libbrdfbake_ocio.so"
  BRDFBAKE_BUILD_PARALLEL_MODULE="${PROJECT_BINARY_DIR}/libbrdfbake_tbb.so"
  BRDFBAKE_INSTALLED_MODULE_DIR="${CMAKE_INSTALL_PREFIX}/${BRDFBAKE_MODULE_LIBDIR}")
# A module: a shared library the tool dlopen()s (platform/module_loader.h), built into the build
# tree beside the tool and installed as LIBDIR/brdfbake/lib<name>.so.
function(brdfbake_module name)
  add_library(${name} MODULE ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  set_target_properties(${name} PROPERTIES PREFIX lib LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  install(TARGETS ${name} LIBRARY DESTINATION ${BRDFBAKE_MODULE_LIBDIR})
endfunction()
# The oneTBB module (integrate/parallel.cpp: work shared between threads), always built.
brdfbake_module(brdfbake_tbb src/parallel_module/tbb_pool.cpp)
target_link_libraries(brdfbake_tbb PRIVATE TBB::tbb)
add_dependencies(brdfbake_core brdfbake_tbb)
# The OpenColorIO module (platform/colour_module.h: previews, sheets, heatmaps), always built;
# anything linking the library gets it built first.
brdfbake_module(brdfbake_ocio src/colour_module/ocio_display.cpp)
target_link_libraries(brdfbake_ocio PRIVATE PkgConfig::OCIO)
add_dependencies(brdfbake_core brdfbake_ocio)
# The OpenImageIO module (platform/image_module.h), optional.
if(OIIO_FOUND)
  brdfbake_module(brdfbake_oiio src/image_module/module.cpp src/image_module/oiio_io.cpp src/image_module/oiio_draw.cpp)
  target_link_libraries(brdfbake_oiio PRIVATE PkgConfig::OIIO)
else()
  message(STATUS "OpenImageIO not found: no image module (sheets, TIFF/HDR and foreign images need it)")
endif()

# The speed/accuracy chart (`brdfbake chart`): a tool of its own, not part of the installed library.
add_library(brdfbake_chart STATIC tools/chart/tradeoff.cpp tools/chart/machine.cpp)
target_include_directories(brdfbake_chart PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(brdfbake_chart PUBLIC brdfbake_core)

add_executable(brdfbake src/cli/main.cpp src/cli/bake_command.cpp src/cli/diff_command.cpp src/cli/chart_command.cpp
  src/cli/file_commands.cpp src/cli/progress.cpp)
target_link_libraries(brdfbake PRIVATE brdfbake_core brdfbake_chart CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(brdfbake PRIVATE ${BRDFBAKE_TOML_INCLUDE})
target_compile_definitions(brdfbake PRIVATE TOML_HEADER_ONLY=0)
target_compile_definitions(brdfbake PRIVATE BRDFBAKE_CHART_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/chart.py")
set_target_properties(brdfbake PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The tool links no shared C++ library (oneTBB, OpenColorIO and OpenImageIO are modules behind C
# interfaces, OpenEXR is used through its C core), so its C++ runtime can be static: loading
# libstdc++.so costs every run ~1.6M instructions of symbol binding, about a third of a 2x2 bake.
# Not under the sanitisers (clang, their own runtime) or when asked not to.
option(BRDFBAKE_STATIC_CXX_RUNTIME "Link the brdfbake tool with a static libstdc++ and libgcc" ON)
if(BRDFBAKE_STATIC_CXX_RUNTIME AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_link_options(brdfbake PRIVATE -static-libstdc++ -static-libgcc)
endif()
if(TARGET brdfbake_oiio)
  add_dependencies(brdfbake brdfbake_oiio)  # `--target brdfbake` builds the module too
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
option(BRDFBAKE_BENCH "Build the Google Benchmark cases in bench/" ON)
if(BRDFBAKE_BENCH)
  add_subdirectory(bench)
endif()

# cmake --install: the tool, the library and its public headers, the configs (recipes, presets,
# the OCIO config) and a CMake package: find_package(brdfbake) gives brdfbake::brdfbake,
# brdfbake::cli and brdfbake_add_tables() (cmake/BrdfbakeTables.cmake). The tool and the library
# are two export sets: a project that only bakes loads the tool's, which needs no dependency.
include(CMakePackageConfigHelpers)
set(BRDFBAKE_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/brdfbake)
set(BRDFBAKE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/brdfbake)
set_target_properties(brdfbake_core PROPERTIES EXPORT_NAME brdfbake)
set_target_properties(brdfbake PROPERTIES EXPORT_NAME cli)
target_include_directories(brdfbake_core PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS brdfbake_core EXPORT brdfbakeTargets)
install(TARGETS brdfbake EXPORT brdfbakeCliTargets)
install(DIRECTORY include/brdfbake DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/generated/brdfbake/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brdfbake)
install(DIRECTORY configs/ DESTINATION ${BRDFBAKE_INSTALL_DATADIR})
# An installed binary finds these beside itself (PREFIX/bin/../share/brdfbake): default.toml when
# the current directory has no configs/default.toml, presets/, ocio/ and scripts/chart.py.
install(FILES scripts/chart.py DESTINATION ${BRDFBAKE_INSTALL_DATADIR}/scripts)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(EXPORT brdfbakeTargets NAMESPACE brdfbake:: DESTINATION ${BRDFBAKE_INSTALL_CMAKEDIR})
install(EXPORT brdfbakeCliTargets NAMESPACE brdfbake:: DESTINATION ${BRDFBAKE_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/brdfbakeConfig.cmake.in ${PROJECT_BINARY_DIR}/brdfbakeConfig.cmake
  INSTALL_DESTINATION ${BRDFBAKE_INSTALL_CMAKEDIR} PATH_VARS BRDFBAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/brdfbakeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/brdfbakeConfig.cmake ${PROJECT_BINARY_DIR}/brdfbakeConfigVersion.cmake
  cmake/BrdfbakeTables.cmake DESTINATION ${BRDFBAKE_INSTALL_CMAKEDIR})

# libFuzzer targets (scripts/sanitize builds them with clang).
option(BRDFBAKE_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
if(BRDFBAKE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
