# SPDX-License-Identifier: MIT
# Preview tests (owned by the preview work): NAME.preview.png against OpenColorIO's own processor,
# with the project's config and the second config beside this file. Tests are named preview.*.
add_executable(preview_test ${PROJECT_SOURCE_DIR}/tests/io/preview_test.cpp png_reader.cpp)
target_link_libraries(preview_test PRIVATE brdfbake_core GTest::gtest_main PkgConfig::OCIO PkgConfig::PNG)
target_compile_definitions(preview_test PRIVATE BRDFBAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           BRDFBAKE_PREVIEW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(preview_test TEST_PREFIX "preview." DISCOVERY_TIMEOUT 60)

# Sheets and diff heatmaps (NAME.sheet.png, diff --heatmap) read back against their layout, the
# colour map and the tables; value scales. They draw through the image module: it is built first.
add_executable(sheet_test sheet_test.cpp png_reader.cpp)
target_link_libraries(sheet_test PRIVATE brdfbake_core GTest::gtest_main PkgConfig::PNG)
target_include_directories(sheet_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
if(TARGET brdfbake_oiio)
  add_dependencies(sheet_test brdfbake_oiio)
endif()
gtest_discover_tests(sheet_test TEST_PREFIX "preview." DISCOVERY_TIMEOUT 60)
