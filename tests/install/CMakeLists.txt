# SPDX-License-Identifier: MIT
# The installed package, used by the README's consumer project (examples/consumer) from a temporary prefix.
add_test(NAME install.consumer
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/consumer)
set_tests_properties(install.consumer PROPERTIES TIMEOUT 600)
# The same project baking without the library's dependencies; COMPONENTS cli looks for none.
add_test(NAME install.bake_only
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bake_only_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/bake_only)
set_tests_properties(install.bake_only PROPERTIES TIMEOUT 600)
# The installed binary runs on its installed default recipe, presets and chart script.
add_test(NAME install.cli
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(install.cli PROPERTIES TIMEOUT 600)
# The README's library example (examples/library): the same text, built against the installed
# package, run, its DFG values checked against tests/data/oracles.csv.
add_test(NAME install.library
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/library_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/library)
set_tests_properties(install.library PROPERTIES TIMEOUT 600)
