# Log tests: included by tests/CMakeLists.txt, like every area of tests/. tests/README.md
# says what each checks. One mission is recorded by a real lcm-logger in a network namespace (fixture
# logs.record); the others analyse that log, damaged copies of it, and a replay.
set(COV_LOGS_DIR ${CMAKE_CURRENT_LIST_DIR})
set(COV_LOGS_WORK ${PROJECT_BINARY_DIR}/tests/logs/work)

add_executable(cov_log_edit ${COV_LOGS_DIR}/LogEdit.cpp)
cov_target_settings(cov_log_edit)
target_link_libraries(cov_log_edit PRIVATE PkgConfig::LCM)

set(COV_LOGS_BIN $<TARGET_FILE_DIR:cov-analyze>)
set(COV_LOGS_SIM1 ${PROJECT_SOURCE_DIR}/scenarios/paper-sim1.ini)
add_test(NAME logs.record
         COMMAND ${COV_LOGS_DIR}/record.sh ${COV_LOGS_BIN} ${COV_LOGS_SIM1} ${COV_LOGS_WORK})
set_tests_properties(logs.record PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77
                     FIXTURES_SETUP cov_log RUN_SERIAL TRUE
                     LABELS "logs;multiprocess")
foreach(t analyze_equals_mission cut_log corrupt_message deltas_only replay_live bad_lengths
          lost_metrics)
  add_test(NAME logs.${t}
           COMMAND ${COV_LOGS_DIR}/${t}.sh ${COV_LOGS_BIN} ${COV_LOGS_SIM1} ${COV_LOGS_WORK})
  set_tests_properties(logs.${t} PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77
                       FIXTURES_REQUIRED cov_log LABELS logs)
endforeach()
set_tests_properties(logs.replay_live PROPERTIES LABELS "logs;multiprocess")
add_test(NAME logs.logger_killed
         COMMAND ${COV_LOGS_DIR}/logger_killed.sh ${COV_LOGS_BIN} ${COV_LOGS_SIM1} ${COV_LOGS_WORK})
set_tests_properties(logs.logger_killed PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
                     LABELS "logs;multiprocess")
