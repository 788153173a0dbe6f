# SPDX-License-Identifier: MIT
# The WebGL2 real-client test, all named webgl.*:
#   webgl.npm_ci   fixture: installs ktx-parse (package-lock.json) in a copy under the build tree
#   webgl.points   fixture: webgl_points bakes the default recipe, the presets and conventions.toml
#                  with formats ktx2 + glsl and writes the test points with their truth (points.json)
#   webgl.lookup   headless Chromium evaluates every generated NAME_lookup on the uploaded KTX2 at
#                  those points; each within the table's stated lookup error (run_webgl.mjs)
#   webgl.LookupError.*  GoogleTest (stated_lookup_error_test.cpp): the lookup the error is measured with

add_executable(webgl_points webgl_points.cpp)
target_include_directories(webgl_points PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(webgl_points PRIVATE brdfbake_core nlohmann_json::nlohmann_json)

add_executable(stated_lookup_error_test stated_lookup_error_test.cpp)
target_include_directories(stated_lookup_error_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(stated_lookup_error_test PRIVATE brdfbake_core GTest::gtest_main)
gtest_discover_tests(stated_lookup_error_test TEST_PREFIX "webgl." DISCOVERY_TIMEOUT 60)

set(node_dir ${CMAKE_CURRENT_BINARY_DIR}/node)
set(points_dir ${CMAKE_CURRENT_BINARY_DIR}/tables)
foreach(file package.json package-lock.json run_webgl.mjs page.html)
  configure_file(${file} ${node_dir}/${file} COPYONLY)
endforeach()
find_program(NODE_EXECUTABLE node)
find_program(NPM_EXECUTABLE npm)
find_program(CHROMIUM_EXECUTABLE chromium PATHS /usr/bin)
if(NOT NODE_EXECUTABLE OR NOT NPM_EXECUTABLE OR NOT CHROMIUM_EXECUTABLE)
  message(WARNING "node, npm or chromium not found: webgl.lookup will fail (Debian: nodejs npm chromium)")
endif()

# Every preset. The ones with a sheen channel (filament, filament_mobile, gltf, materialx) need
# their sheen truth at 4N + 1 nodes: ~10 min each for the 128 x 128 ones on 2 cores (the sheen
# quadrature near r = 0), so by default their tables are baked at 16 x 16 (layout, channels,
# storage and conventions as the preset has them; only the size differs), and at the presets'
# own sizes with BRDFBAKE_WEBGL_SHEEN_PRESETS=ON (~40 min).
option(BRDFBAKE_WEBGL_SHEEN_PRESETS "webgl.lookup bakes the presets with sheen channels at their own sizes (~40 min)" OFF)
set(presets cycles frostbite ue4 filament filament_mobile gltf materialx)
set(sheen_size 16)
if(BRDFBAKE_WEBGL_SHEEN_PRESETS)
  set(sheen_size 0)
endif()
set(recipes ${PROJECT_SOURCE_DIR}/configs/default.toml ${CMAKE_CURRENT_SOURCE_DIR}/conventions.toml)
foreach(p ${presets})
  list(APPEND recipes ${PROJECT_SOURCE_DIR}/configs/presets/${p}.toml)
endforeach()

add_test(NAME webgl.npm_ci COMMAND ${NPM_EXECUTABLE} ci --no-audit --no-fund WORKING_DIRECTORY ${node_dir})
set_tests_properties(webgl.npm_ci PROPERTIES FIXTURES_SETUP webgl_node)
# Cycles' 16^3 glass and the 8^3 glass of conventions.toml at 8^3: their truths 15^3 and 17^3 glass albedos.
add_test(NAME webgl.points COMMAND webgl_points --3d-size 8 --sheen-size ${sheen_size} ${points_dir} ${recipes})
set_tests_properties(webgl.points PROPERTIES FIXTURES_SETUP webgl_points COST 200 TIMEOUT 600)
add_test(NAME webgl.lookup COMMAND ${NODE_EXECUTABLE} ${node_dir}/run_webgl.mjs ${points_dir})
set_tests_properties(webgl.lookup PROPERTIES FIXTURES_REQUIRED "webgl_node;webgl_points" TIMEOUT 300)
