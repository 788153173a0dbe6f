# SPDX-License-Identifier: MIT
# Google Benchmark cases: never assertions. `cmake --build build --target bench` builds and runs them.
find_package(benchmark REQUIRED)

add_executable(quadrature_bench quadrature_bench.cpp)
target_link_libraries(quadrature_bench PRIVATE brdfbake_core benchmark::benchmark)
add_executable(monte_carlo_bench monte_carlo_bench.cpp)
target_link_libraries(monte_carlo_bench PRIVATE brdfbake_core benchmark::benchmark)
# Sheen and g1 per level: ms per texel, true error against the references, estimate (a plain program).
add_executable(sheen_g1_bench sheen_g1_bench.cpp)
target_link_libraries(sheen_g1_bench PRIVATE brdfbake_core)
# g1 per level on the default recipe's table: us per texel, true error, estimate (a plain program).
add_executable(g1_bench g1_bench.cpp)
target_link_libraries(g1_bench PRIVATE brdfbake_core)
add_executable(glass_bench glass_bench.cpp)
target_link_libraries(glass_bench PRIVATE brdfbake_core benchmark::benchmark)

add_custom_target(bench
  COMMAND quadrature_bench
  COMMAND monte_carlo_bench --benchmark_min_time=0.2
  DEPENDS quadrature_bench monte_carlo_bench
  USES_TERMINAL)
