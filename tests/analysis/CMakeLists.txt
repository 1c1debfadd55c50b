# Unit tests of cov::analysis: the team's view rebuilt from messages fed by hand.
include(GoogleTest)
add_executable(cov_analysis_tests TeamViewTest.cpp ChannelTableTest.cpp)
cov_target_settings(cov_analysis_tests)
target_link_libraries(cov_analysis_tests PRIVATE cov::analysis GTest::gtest_main)
gtest_discover_tests(cov_analysis_tests DISCOVERY_TIMEOUT 60)
