# SPDX-License-Identifier: MIT
# brdfbake_add_tables(TARGET name (RECIPE file | PRESET name) OUTPUT_DIR dir [GOLDEN dir])
#
# Adds the target `name` (built by `all`) that bakes RECIPE (or the installed engine preset NAME,
# as `brdfbake bake --preset NAME`) into OUTPUT_DIR with brdfbake::cli. Every file the bake writes
# (each table's files and manifest.json) is a declared output, asked of the tool at configure time
# (`brdfbake bake ... --list-outputs`): the bake reruns when the recipe or the brdfbake executable
# changes or one of its files is missing, and a change of the recipe reruns the configure step.
# With GOLDEN:
#   - a ctest test `name.golden` runs `brdfbake bake RECIPE --check GOLDEN`: it passes while a fresh
#     bake matches the golden files within their stated error, and fails (exit 1) when it does not,
#     printing the command that updates them. Testing is enabled for it (enable_testing() in this
#     directory and every one above it) unless the project set BUILD_TESTING OFF;
#   - a target `name_update_golden` (not in `all`) runs `brdfbake bake RECIPE --check GOLDEN
#     --update`: it writes the bake's files into GOLDEN (created if missing), renamed into place
#     together, and prints per file whether it was created, updated (and by how much) or unchanged.
# RECIPE and GOLDEN are relative to the current source directory, OUTPUT_DIR to the current
# binary directory.
function(brdfbake_add_tables)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "" "TARGET;RECIPE;PRESET;OUTPUT_DIR;GOLDEN" "")
  foreach(required TARGET OUTPUT_DIR)
    if(NOT ARG_${required})
      message(FATAL_ERROR "brdfbake_add_tables: ${required} is required")
    endif()
  endforeach()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "brdfbake_add_tables(${ARG_TARGET}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if((ARG_RECIPE AND ARG_PRESET) OR NOT (ARG_RECIPE OR ARG_PRESET))
    message(FATAL_ERROR "brdfbake_add_tables(${ARG_TARGET}): give RECIPE file or PRESET name (one of them)")
  endif()
  _brdfbake_recipe(source recipe)
  cmake_path(ABSOLUTE_PATH ARG_OUTPUT_DIR BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" OUTPUT_VARIABLE out)
  _brdfbake_outputs(outputs "${source}" "${recipe}" "${out}")
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND brdfbake::cli bake ${source} -o "${out}" -q
    DEPENDS "${recipe}" "$<TARGET_FILE:brdfbake::cli>"
    COMMENT "brdfbake: baking ${ARG_TARGET} from ${what}"
    VERBATIM)
  add_custom_target(${ARG_TARGET} ALL DEPENDS ${outputs})
  set_target_properties(${ARG_TARGET} PROPERTIES BRDFBAKE_OUTPUT_DIR "${out}" BRDFBAKE_MANIFEST "${out}/manifest.json"
                                                 BRDFBAKE_OUTPUTS "${outputs}")
  if(ARG_GOLDEN)
    _brdfbake_golden("${source}")
  endif()
endfunction()

# `source_var`: the recipe as the tool's arguments (the file, or --preset NAME); `recipe_var`: the
# file it reads; `what`: the recipe in words. An installed brdfbake reads its presets from PREFIX/share/brdfbake/presets, beside
# PREFIX/bin/brdfbake (platform/install_location.cpp), as the build step's bake will.
macro(_brdfbake_recipe source_var recipe_var)
  if(ARG_PRESET)
    get_target_property(_brdfbake_exe brdfbake::cli LOCATION)
    cmake_path(GET _brdfbake_exe PARENT_PATH _brdfbake_bin)
    set(${recipe_var} "${_brdfbake_bin}/../share/brdfbake/presets/${ARG_PRESET}.toml")
    cmake_path(NORMAL_PATH ${recipe_var})
    set(${source_var} --preset "${ARG_PRESET}")
    set(what "the preset ${ARG_PRESET}")
  else()
    cmake_path(ABSOLUTE_PATH ARG_RECIPE BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" OUTPUT_VARIABLE ${recipe_var})
    set(${source_var} "${${recipe_var}}")
    set(what "${ARG_RECIPE}")
  endif()
endmacro()

# The files `brdfbake bake SOURCE -o OUT` writes, asked of the tool itself (an unknown preset or a
# bad recipe stops the configure step with the tool's one-line message). The configure step reruns
# when the recipe or the tool changes, so the list follows the recipe.
function(_brdfbake_outputs result source recipe out)
  get_target_property(exe brdfbake::cli LOCATION)
  execute_process(COMMAND "${exe}" bake ${source} -o "${out}" --list-outputs
                  RESULT_VARIABLE code OUTPUT_VARIABLE listed ERROR_VARIABLE error)
  if(NOT code EQUAL 0)
    string(STRIP "${error}" error)
    message(FATAL_ERROR "brdfbake_add_tables(${ARG_TARGET}): ${error}")
  endif()
  string(STRIP "${listed}" listed)
  string(REPLACE "\n" ";" listed "${listed}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${recipe}" "${exe}")
  set(${result} ${listed} PARENT_SCOPE)
endfunction()

# The golden test, the update target, and testing enabled for the test.
function(_brdfbake_golden source)
  cmake_path(ABSOLUTE_PATH ARG_GOLDEN BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" OUTPUT_VARIABLE golden)
  add_custom_target(${ARG_TARGET}_update_golden
    COMMAND brdfbake::cli bake ${source} --check "${golden}" --update
    COMMENT "brdfbake: writing the golden files of ${ARG_TARGET} into ${golden}"
    VERBATIM USES_TERMINAL)
  if(DEFINED BUILD_TESTING AND NOT BUILD_TESTING)
    message(STATUS "brdfbake_add_tables(${ARG_TARGET}): BUILD_TESTING is OFF, so no test ${ARG_TARGET}.golden")
    return()
  endif()
  if(NOT CMAKE_TESTING_ENABLED)
    message(STATUS "brdfbake_add_tables(${ARG_TARGET}): enabling testing for its golden test ${ARG_TARGET}.golden (run: ctest)")
  endif()
  # enable_testing() inside a function ends with it; deferred, it runs in each directory itself.
  # ctest starts at the top-level build directory and needs testing enabled on the way down.
  set(dir "${CMAKE_CURRENT_SOURCE_DIR}")
  while(dir)
    cmake_language(DEFER DIRECTORY "${dir}" CALL enable_testing)
    get_directory_property(dir DIRECTORY "${dir}" PARENT_DIRECTORY)
  endwhile()
  add_test(NAME ${ARG_TARGET}.golden COMMAND brdfbake::cli bake ${source} --check "${golden}" -q)
endfunction()
