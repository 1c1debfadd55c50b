# Command-line tools over libcov.

# The reports every tool writes (summary.json, CSVs, gnuplot pictures): one implementation
# shared by cov-run, cov-launch and cov-analyze.
find_package(nlohmann_json 3 REQUIRED)
add_library(cov_report STATIC report/Summary.cpp report/OutputFiles.cpp report/Plots.cpp)
add_library(cov::report ALIAS cov_report)
cov_target_settings(cov_report)
target_include_directories(cov_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cov_report PUBLIC cov::cov PRIVATE nlohmann_json::nlohmann_json)

find_package(Threads REQUIRED)
add_executable(cov-run run/main.cpp run/Experiment.cpp run/Progress.cpp)
cov_target_settings(cov-run)
target_link_libraries(cov-run PRIVATE cov::report Threads::Threads)
