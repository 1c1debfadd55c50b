# Messaging tests. tests/README.md says what each checks.
include(GoogleTest)

# In-process, no network: the LCM boundary on memq://, the node classes and the memq
# mission: every *Test.cpp of this folder (a new one cannot be forgotten).
file(GLOB COV_LCM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
add_executable(cov_lcm_tests ${COV_LCM_TEST_SOURCES})
cov_target_settings(cov_lcm_tests)
target_include_directories(cov_lcm_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(cov_lcm_tests PRIVATE cov::team GTest::gtest_main opencv_core opencv_imgcodecs)
target_compile_definitions(cov_lcm_tests PRIVATE COV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
gtest_discover_tests(cov_lcm_tests TEST_PREFIX "lcm." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS lcm)

# The in-process reference series of the multi-process tests.
add_executable(cov_lcm_reference ReferenceSeries.cpp)
cov_target_settings(cov_lcm_reference)
target_link_libraries(cov_lcm_reference PRIVATE cov::cov)

# An attacker without the key on a keyed bus (keyed_bus.sh): replays, strips, flips.
add_executable(cov_lcm_forger Forger.cpp)
cov_target_settings(cov_lcm_forger)
target_link_libraries(cov_lcm_forger PRIVATE cov::net)

# Multi-process tests: each creates its own network namespace (root and iproute2 needed) and
# deletes it on exit. They share the binaries' folder: the targets below are all in bin/.
set(COV_LCM_BIN $<TARGET_FILE_DIR:cov-launch>)
set(COV_LCM_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(COV_SIM1 ${PROJECT_SOURCE_DIR}/scenarios/paper-sim1.ini)
add_test(NAME lcm.multiprocess.lockstep_equals_inprocess
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lockstep_equals_inprocess.sh ${COV_LCM_BIN}
                 ${COV_SIM1} ${COV_LCM_WORK}/lockstep)
# The same with differential-drive robots: cov-sim's exact unicycle step of the agents' (v, ω).
add_test(NAME lcm.multiprocess.lockstep_equals_inprocess_unicycle
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lockstep_equals_inprocess.sh ${COV_LCM_BIN}
                 ${COV_SIM1} ${COV_LCM_WORK}/lockstep_unicycle --set robot.kinematics=unicycle
                 --set robot.offset=0.5 --set robot.omega_max=2)
# The same among walls (docs/MODEL.md §10): the agents' geodesic guides and wall guard.
add_test(NAME lcm.multiprocess.lockstep_equals_inprocess_office
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lockstep_equals_inprocess.sh ${COV_LCM_BIN}
                 ${PROJECT_SOURCE_DIR}/scenarios/office.ini ${COV_LCM_WORK}/lockstep_office)
set_tests_properties(lcm.multiprocess.lockstep_equals_inprocess
                     lcm.multiprocess.lockstep_equals_inprocess_unicycle
                     lcm.multiprocess.lockstep_equals_inprocess_office PROPERTIES TIMEOUT 120
                     SKIP_RETURN_CODE 77 LABELS "lcm;multiprocess")
# The same with the safety filter on: 20 robots on 50 × 50 that meet, 30 time units.
add_test(NAME lcm.multiprocess.lockstep_equals_inprocess_safety
         COMMAND ${CMAKE_COMMAND} -E env COV_AGENTS=20
                 ${CMAKE_CURRENT_SOURCE_DIR}/lockstep_equals_inprocess.sh ${COV_LCM_BIN}
                 ${PROJECT_SOURCE_DIR}/scenarios/crowd-20.ini ${COV_LCM_WORK}/lockstep_safety
                 --set mission.duration=30)
set_tests_properties(lcm.multiprocess.lockstep_equals_inprocess_safety PROPERTIES TIMEOUT 120
                     SKIP_RETURN_CODE 77 LABELS "lcm;multiprocess")
foreach(t realtime_completes late_agent other_mission sigint_stops_children child_dies
          absent_agent_recovers hosts_lockstep hosts_realtime hosts_lockstep_loss hosts_partition
          lossy_truth_report agent_restart coordinator_restart sim_restart launch_restarts
          lossy_lockstep lossy_realtime hosts_lossy_realtime keyed_bus pose_timeout
          measured_poses)
  add_test(NAME lcm.multiprocess.${t}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh ${COV_LCM_BIN} ${COV_SIM1}
                   ${COV_LCM_WORK}/${t})
  set_tests_properties(lcm.multiprocess.${t} PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77
                                                 LABELS "lcm;multiprocess")
endforeach()
# These run on the wall clock (realtime mode, or a process frozen for 3 s that must catch up):
# alone, so that another test's load on the 2 cores does not starve them into missing their
# bounds (late_agent failed once beside the unit tests under ctest -j2).
set_tests_properties(lcm.multiprocess.absent_agent_recovers lcm.multiprocess.realtime_completes
                     lcm.multiprocess.late_agent lcm.multiprocess.hosts_realtime
                     lcm.multiprocess.hosts_partition
                     lcm.multiprocess.lossy_truth_report
                     lcm.multiprocess.agent_restart lcm.multiprocess.coordinator_restart
                     lcm.multiprocess.sim_restart lcm.multiprocess.launch_restarts
                     lcm.multiprocess.lossy_lockstep lcm.multiprocess.lossy_realtime
                     lcm.multiprocess.hosts_lossy_realtime lcm.multiprocess.pose_timeout
                     lcm.multiprocess.measured_poses
                     PROPERTIES RUN_SERIAL TRUE)
