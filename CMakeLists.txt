cmake_minimum_required(VERSION 3.22)
project(persistent_coverage VERSION 0.1.0 LANGUAGES CXX)

# OFF for users: a newer compiler's new warnings must not break their build. scripts/test.sh
# (and so CI) turns it ON.
option(COV_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(COV_BUILD_TESTS "Build the unit and integration tests" ON)
option(COV_BUILD_BENCH "Build the Google Benchmark programs" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Build out of the source tree: cmake -S . -B build")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(cmake/CovTargetSettings.cmake)
include(cmake/CovSanitizers.cmake)
include(cmake/CovAddNode.cmake)

include(GNUInstallDirs)
include(cmake/CovLibcovDependencies.cmake)
cov_find_libcov_dependencies(find_package REQUIRED)

add_subdirectory(libcov)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
add_subdirectory(lcmtypes)
add_subdirectory(net)
add_subdirectory(sim)
add_subdirectory(agent)
add_subdirectory(coordinator)
add_subdirectory(tools)
add_subdirectory(examples)

if(COV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)  # every area of tests/ (tests/CMakeLists.txt)
endif()

if(COV_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is skipped (apt-get install libbenchmark-dev)")
  endif()
endif()

include(cmake/CovInstall.cmake)
include(cmake/CovPackage.cmake)

message(STATUS "persistent_coverage ${PROJECT_VERSION}: build type ${CMAKE_BUILD_TYPE}, "
               "warnings as errors ${COV_WARNINGS_AS_ERRORS}, tests ${COV_BUILD_TESTS}, "
               "bench ${COV_BUILD_BENCH}, sanitizers '${COV_SANITIZE}', OpenCV ${OpenCV_VERSION}, MRPT ${mrpt-containers_VERSION}")
