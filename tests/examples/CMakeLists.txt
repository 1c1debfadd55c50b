# Tests of examples/: the base adapter's conversion, its timeout, and its LCM side on memq://.
include(GoogleTest)
add_executable(cov_examples_tests BaseAdapterTest.cpp)
cov_target_settings(cov_examples_tests)
target_include_directories(cov_examples_tests PRIVATE ${COV_TESTS_DIR})
target_link_libraries(cov_examples_tests PRIVATE cov::base_adapter GTest::gtest_main)
target_compile_definitions(cov_examples_tests PRIVATE
  COV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
gtest_discover_tests(cov_examples_tests TEST_PREFIX examples. DISCOVERY_TIMEOUT 60)

# The program as a user runs it: its errors, and its lines while no command comes.
add_test(NAME examples.base_adapter_cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/base_adapter_cli.sh
                 $<TARGET_FILE:cov-base-adapter> ${PROJECT_SOURCE_DIR}/scenarios/paper-sim1.ini
                 ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(examples.base_adapter_cli PROPERTIES TIMEOUT 60)

# The adapter beside a real team in a network namespace (root; skipped without).
add_test(NAME examples.base_adapter_team
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/base_adapter_team.sh
                 $<TARGET_FILE_DIR:cov-launch> ${PROJECT_SOURCE_DIR}/scenarios/paper-sim1.ini
                 ${CMAKE_CURRENT_BINARY_DIR}/team)
set_tests_properties(examples.base_adapter_team PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77
                                                          LABELS "lcm;multiprocess")

# The agent's safe stop reaching the wheels: cov-sim frozen, the adapter's own timeout longer.
add_test(NAME examples.base_adapter_safe_stop
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/base_adapter_safe_stop.sh
                 $<TARGET_FILE_DIR:cov-launch> ${PROJECT_SOURCE_DIR}/scenarios/paper-sim1.ini
                 ${CMAKE_CURRENT_BINARY_DIR}/safe_stop)
set_tests_properties(examples.base_adapter_safe_stop PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77
                                                               LABELS "lcm;multiprocess")
