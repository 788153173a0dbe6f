# SPDX-License-Identifier: MIT
# KTX2 tests (owned by the KTX2 work), all named ktx2.*:
#   ktx2.<Suite>.<Test>  GoogleTest (tests/io/ktx2_test.cpp): structure, round trip, bad files
#   ktx2.npm_ci          fixture: installs ktx-parse (package-lock.json) in a copy under the build tree
#   ktx2.samples         fixture: ktx2_samples writes the 41 sample files (the ue4 preset's among them) and expected.json
#   ktx2.ktx_parse       node reads them back with ktx-parse (check_ktx2.mjs)

add_executable(ktx2_test ${PROJECT_SOURCE_DIR}/tests/io/ktx2_test.cpp)
target_include_directories(ktx2_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ktx2_test PRIVATE brdfbake_core GTest::gtest_main PkgConfig::OPENEXR)
gtest_discover_tests(ktx2_test TEST_PREFIX "ktx2." DISCOVERY_TIMEOUT 60)

add_executable(ktx2_samples ktx2_samples.cpp)
target_link_libraries(ktx2_samples PRIVATE brdfbake_core nlohmann_json::nlohmann_json)
target_compile_definitions(ktx2_samples PRIVATE BRDFBAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # the ue4 preset

# node resolves ktx-parse from the script's own folder, so the script and the package files are
# copied together; node_modules is created there, never in the source tree.
set(node_dir ${CMAKE_CURRENT_BINARY_DIR}/node)
set(samples_dir ${CMAKE_CURRENT_BINARY_DIR}/samples)
foreach(file package.json package-lock.json check_ktx2.mjs)
  configure_file(${file} ${node_dir}/${file} COPYONLY)
endforeach()
find_program(NODE_EXECUTABLE node)
find_program(NPM_EXECUTABLE npm)
if(NOT NODE_EXECUTABLE OR NOT NPM_EXECUTABLE)
  message(WARNING "node or npm not found: ktx2.npm_ci and ktx2.ktx_parse will fail (scripts/setup installs both)")
endif()

add_test(NAME ktx2.npm_ci COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund WORKING_DIRECTORY ${node_dir})
set_tests_properties(ktx2.npm_ci PROPERTIES FIXTURES_SETUP ktx2_node)
add_test(NAME ktx2.samples COMMAND ktx2_samples ${samples_dir})
set_tests_properties(ktx2.samples PROPERTIES FIXTURES_SETUP ktx2_samples)
add_test(NAME ktx2.ktx_parse COMMAND ${NODE_EXECUTABLE} ${node_dir}/check_ktx2.mjs ${samples_dir})
set_tests_properties(ktx2.ktx_parse PROPERTIES FIXTURES_REQUIRED "ktx2_node;ktx2_samples")
