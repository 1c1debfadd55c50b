include(GoogleTest)

# Every folder of tests/ is built without being listed here, so a new one cannot be forgotten
# (inside an area with a build of its own, that build lists its files):
# - an area with a build of its own (a CMakeLists.txt, or a <Name>Tests.cmake that is
#   included) is added as it is;
# - every other *Test.cpp under tests/ is a unit test (one file per class), in cov_unit_tests;
# - the configure fails on any other file outside those areas (a script or a source that no
#   test would run), except headers and notes (helpers/, README.md).
set(COV_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

file(GLOB COV_TEST_OWN_BUILDS CONFIGURE_DEPENDS ${COV_TESTS_DIR}/*/CMakeLists.txt
     ${COV_TESTS_DIR}/*/*Tests.cmake)
set(COV_TEST_OWN_AREAS)
foreach(build_file ${COV_TEST_OWN_BUILDS})
  get_filename_component(area ${build_file} DIRECTORY)
  list(APPEND COV_TEST_OWN_AREAS ${area})
endforeach()

function(cov_in_own_area path out)
  set(${out} FALSE PARENT_SCOPE)
  foreach(area ${COV_TEST_OWN_AREAS})
    string(FIND "${path}" "${area}/" at)
    if(at EQUAL 0)
      set(${out} TRUE PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

# The unit tests, and the check that nothing else lies outside the areas of their own.
file(GLOB_RECURSE COV_TEST_FILES CONFIGURE_DEPENDS ${COV_TESTS_DIR}/*/*)
set(COV_UNIT_TESTS)
foreach(file ${COV_TEST_FILES})
  cov_in_own_area(${file} own)
  if(own)
    continue()
  endif()
  file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR} ${file})
  if(file MATCHES "Test\\.cpp$")
    list(APPEND COV_UNIT_TESTS ${file})
  elseif(NOT file MATCHES "\\.(h|md)$")
    message(FATAL_ERROR " ${name}: no test builds or runs it. Name a unit test <Class>Test.cpp, "
                        "or give its folder a CMakeLists.txt (tests/README.md)")
  endif()
endforeach()

# One executable for the unit tests of libcov and the reports: a single link keeps the build
# short on 2 cores.
add_executable(cov_unit_tests ${COV_UNIT_TESTS})
cov_target_settings(cov_unit_tests)
target_include_directories(cov_unit_tests PRIVATE ${COV_TESTS_DIR})
target_link_libraries(cov_unit_tests PRIVATE cov::cov cov::report GTest::gtest_main opencv_core
                                             opencv_imgproc opencv_imgcodecs)
# Test data is found through compile definitions, never through the working directory.
target_compile_definitions(cov_unit_tests PRIVATE
  COV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  COV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
gtest_discover_tests(cov_unit_tests DISCOVERY_TIMEOUT 60)

foreach(build_file ${COV_TEST_OWN_BUILDS})
  get_filename_component(area ${build_file} DIRECTORY)
  if(build_file MATCHES "CMakeLists\\.txt$")
    add_subdirectory(${area})
  else()
    include(${build_file})
  endif()
endforeach()
