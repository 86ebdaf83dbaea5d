# Micro-benchmarks (Google Benchmark); not tests. The whole-run benchmark is tools/bench_speed.
add_executable(sim_micro_benchmarks micro_benchmarks.cpp)
target_link_libraries(sim_micro_benchmarks PRIVATE stresswave_sim benchmark::benchmark)
