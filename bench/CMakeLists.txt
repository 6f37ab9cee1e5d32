# Benchmarks (never tests): run by scripts/bench.
# The unbonded pair pass and the gather alone, in and out of the cache (docs/performance.md
# round 14).
add_executable(mhdem_pair_pass_bench pair_pass.cpp)
target_link_libraries(mhdem_pair_pass_bench PRIVATE mhdem_core)
