include(GoogleTest)

# One executable for the unit tests of libcov (one file per class, tests/<area>/<Name>Test.cpp):
# a single link keeps the build short on 2 cores.
file(GLOB_RECURSE COV_UNIT_TESTS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*Test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/action/*Test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/motion/*Test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/objectives/*Test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/metrics/*Test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/scenario/*Test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/mission/*Test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/report/*Test.cpp)

add_executable(cov_unit_tests ${COV_UNIT_TESTS})
cov_target_settings(cov_unit_tests)
target_include_directories(cov_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cov_unit_tests PRIVATE cov::cov cov::report GTest::gtest_main opencv_core
                                             opencv_imgproc opencv_imgcodecs)
# Test data is found through compile definitions, never through the working directory.
target_compile_definitions(cov_unit_tests PRIVATE
  COV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  COV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
gtest_discover_tests(cov_unit_tests DISCOVERY_TIMEOUT 60)

# cov-run end to end, as a user runs it.
find_package(nlohmann_json 3 REQUIRED)
add_executable(cov_run_tests tools/CovRunTest.cpp)
cov_target_settings(cov_run_tests)
target_link_libraries(cov_run_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(cov_run_tests PRIVATE
  COV_RUN_EXE="$<TARGET_FILE:cov-run>"
  COV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  COV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(cov_run_tests cov-run)
gtest_discover_tests(cov_run_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The team rebuilt from its messages (cov::analysis).
add_subdirectory(analysis)
