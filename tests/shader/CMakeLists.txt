# SPDX-License-Identifier: MIT
# Shader code tests (formats glsl and hlsl), all named shader.*:
#   shader.<Suite>.<Test>  GoogleTest (shader_code_test.cpp): the lookup's texture coordinates and the text
#   shader.samples         fixture: shader_samples bakes kinds.toml and every preset small, writes
#                          NAME.glsl / NAME.hlsl and the wrappers that call every function
#   shader.compile         compile_shaders.py: glslangValidator (GLSL ES 3.00, GLSL 4.50 -> SPIR-V,
#                          HLSL -> SPIR-V) and spirv-cross --msl on each
#   shader.apply           apply_functions.py: the generated GLSL run on the CPU (textureLod emulated):
#                          lookups at every stored sample, apply functions against identities and closed forms

add_executable(shader_test shader_code_test.cpp)
target_link_libraries(shader_test PRIVATE brdfbake_core GTest::gtest_main)
gtest_discover_tests(shader_test TEST_PREFIX "shader." DISCOVERY_TIMEOUT 60)

add_executable(shader_samples shader_samples.cpp)
target_link_libraries(shader_samples PRIVATE brdfbake_core nlohmann_json::nlohmann_json)

set(samples_dir ${CMAKE_CURRENT_BINARY_DIR}/samples)
file(GLOB preset_recipes ${PROJECT_SOURCE_DIR}/configs/presets/*.toml)
add_test(NAME shader.samples COMMAND shader_samples ${samples_dir} ${CMAKE_CURRENT_SOURCE_DIR}/kinds.toml ${preset_recipes})
set_tests_properties(shader.samples PROPERTIES FIXTURES_SETUP shader_samples)
add_test(NAME shader.apply COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/apply_functions.py ${samples_dir})
set_tests_properties(shader.apply PROPERTIES FIXTURES_REQUIRED shader_samples)

find_program(GLSLANG_VALIDATOR glslangValidator)
find_program(SPIRV_CROSS spirv-cross)
if(GLSLANG_VALIDATOR AND SPIRV_CROSS)
  add_test(NAME shader.compile COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/compile_shaders.py ${GLSLANG_VALIDATOR}
                                       ${SPIRV_CROSS} ${samples_dir})
else()
  # The test exists and fails, saying what to install, rather than vanishing.
  add_test(NAME shader.compile COMMAND ${CMAKE_COMMAND} -E echo
           "shader.compile needs glslangValidator (Debian package glslang-tools) and spirv-cross (Debian package spirv-cross)")
  set_tests_properties(shader.compile PROPERTIES WILL_FAIL TRUE)
endif()
set_tests_properties(shader.compile PROPERTIES FIXTURES_REQUIRED shader_samples)
