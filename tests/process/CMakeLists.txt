# Unit tests of cov::process: starting a program (fork/exec) and what the parent learns.
include(GoogleTest)
add_executable(cov_process_tests SpawnTest.cpp)
cov_target_settings(cov_process_tests)
target_link_libraries(cov_process_tests PRIVATE cov::process GTest::gtest_main)
target_compile_definitions(cov_process_tests PRIVATE
  COV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
gtest_discover_tests(cov_process_tests DISCOVERY_TIMEOUT 60)
