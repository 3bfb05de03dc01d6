# Google Benchmark: the fixed-size core beside the same math written naively (dynamic Eigen,
# std::vector, std::map). toolchain/main.sh runs fidseek_benchmarks.
add_library(fidseek_bench_naive STATIC naive_reference.cpp)
target_link_libraries(fidseek_bench_naive PUBLIC fidseek_search fidseek_estimation PRIVATE fidseek::warnings)

add_executable(fidseek_benchmarks core_benchmarks.cpp)
target_link_libraries(fidseek_benchmarks PRIVATE fidseek_bench_naive
  benchmark::benchmark benchmark::benchmark_main fidseek::warnings)

# The naive rendering must compute what the core computes, or the ratio means nothing.
fidseek_add_test(NAME benchmark_reference_tests SOURCES naive_reference_test.cpp
  LIBS fidseek_bench_naive)

# The kinematic planner inside a plan, and the paper's whole experiment (host-only: the world).
add_executable(fidseek_simulation_benchmarks simulation_benchmarks.cpp)
target_link_libraries(fidseek_simulation_benchmarks PRIVATE fidseek_experiment
  benchmark::benchmark benchmark::benchmark_main fidseek::warnings)
