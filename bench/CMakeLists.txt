# Google Benchmark programs (not tests: run them by hand, docs/verification.md).
add_executable(bench_effects bench_effects.cpp)
target_link_libraries(bench_effects PRIVATE veridem_core benchmark::benchmark)
veridem_precompile(bench_effects NUMERIC)
add_executable(bench_steps bench_steps.cpp)
target_link_libraries(bench_steps PRIVATE veridem_core benchmark::benchmark)
veridem_precompile(bench_steps NUMERIC)
