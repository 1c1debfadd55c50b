# cov-run and cov-merge end to end, as a user runs them.
find_package(nlohmann_json 3 REQUIRED)
add_executable(cov_run_tests CovRunTest.cpp)
cov_target_settings(cov_run_tests)
target_link_libraries(cov_run_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(cov_run_tests PRIVATE
  COV_RUN_EXE="$<TARGET_FILE:cov-run>"
  COV_MERGE_EXE="$<TARGET_FILE:cov-merge>"
  COV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  COV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
add_dependencies(cov_run_tests cov-run cov-merge)
gtest_discover_tests(cov_run_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
