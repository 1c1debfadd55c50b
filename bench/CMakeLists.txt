# Google Benchmark programs (speed is measured here, never asserted in tests).
add_executable(cov-bench MissionBench.cpp AuthBench.cpp)
cov_target_settings(cov-bench)
target_link_libraries(cov-bench PRIVATE cov::cov cov::net benchmark::benchmark)
