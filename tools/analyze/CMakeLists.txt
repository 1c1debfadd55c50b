# cov-analyze: a recorded (or live) mission's reports, channel table and map frames.
find_package(nlohmann_json 3 REQUIRED)
add_executable(cov-analyze main.cpp Analyzer.cpp)
cov_target_settings(cov-analyze)
target_link_libraries(cov-analyze PRIVATE cov::analysis cov::process nlohmann_json::nlohmann_json)
