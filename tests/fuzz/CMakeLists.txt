# Fuzzing (tests/README.md "Fuzzing"): the drivers, their short run in ctest, the long run
# (cov_fuzz, a program: not a test) and, with COV_FUZZ=ON and clang, libFuzzer targets.
add_library(cov_fuzz_drivers STATIC Drivers.cpp Mutator.cpp)
cov_target_settings(cov_fuzz_drivers)
target_include_directories(cov_fuzz_drivers PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(cov_fuzz_drivers PUBLIC cov::team)

add_executable(cov_fuzz_tests FuzzTest.cpp)
cov_target_settings(cov_fuzz_tests)
target_link_libraries(cov_fuzz_tests PRIVATE cov_fuzz_drivers GTest::gtest_main)
gtest_discover_tests(cov_fuzz_tests TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS fuzz)

add_executable(cov_fuzz cov_fuzz.cpp)
cov_target_settings(cov_fuzz)
target_link_libraries(cov_fuzz PRIVATE cov_fuzz_drivers)

# libFuzzer: one target per message type, the same drivers (LibFuzzer.cpp).
if(COV_FUZZ)
  foreach(type tick_t command_t coverage_delta_t objectives_t map_tile_t metrics_t status_t
               repair_t)
    add_executable(cov_fuzz_${type} LibFuzzer.cpp)
    cov_target_settings(cov_fuzz_${type})
    target_compile_definitions(cov_fuzz_${type} PRIVATE COV_FUZZ_TYPE="${type}")
    target_link_libraries(cov_fuzz_${type} PRIVATE cov_fuzz_drivers)
    target_link_options(cov_fuzz_${type} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
