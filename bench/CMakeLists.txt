# Google Benchmark programs (speed is measured here, never asserted in tests).
add_executable(cov-bench MissionBench.cpp AuthBench.cpp)
cov_target_settings(cov-bench)
target_link_libraries(cov-bench PRIVATE cov::cov cov::net benchmark::benchmark)
# The office preset's walls (BM_OfficeStep), found through a compile definition.
target_compile_definitions(cov-bench PRIVATE COV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
