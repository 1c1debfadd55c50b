# Command-line tools over libcov.

# The reports every tool writes (summary.json, CSVs, gnuplot pictures): one implementation
# shared by cov-run, cov-launch and cov-analyze.
find_package(nlohmann_json 3 REQUIRED)
add_library(cov_report STATIC report/Summary.cpp report/OutputFiles.cpp report/Plots.cpp)
add_library(cov::report ALIAS cov_report)
cov_target_settings(cov_report)
target_include_directories(cov_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cov_report PUBLIC cov::cov PRIVATE nlohmann_json::nlohmann_json)


# The team over LCM: what cov-launch and the memq in-process run share (the metrics
# collector, the outputs, runMemqMission), and cov-launch.
add_library(cov_team STATIC launch/RunCollector.cpp launch/RunOutputs.cpp launch/MemqMission.cpp
                            launch/ChildProcess.cpp)
add_library(cov::team ALIAS cov_team)
cov_target_settings(cov_team)
target_include_directories(cov_team PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/launch)
target_link_libraries(cov_team PUBLIC cov::report cov::sim_node cov::agent_node
                                      cov::coordinator_node)

add_executable(cov-launch launch/main.cpp)
cov_target_settings(cov-launch)
target_link_libraries(cov-launch PRIVATE cov::team)

# cov-run: in-process runs and studies (library transport, or the node classes over memq).
find_package(Threads REQUIRED)
add_executable(cov-run run/main.cpp run/Experiment.cpp run/Progress.cpp)
cov_target_settings(cov-run)
target_link_libraries(cov-run PRIVATE cov::report cov::team Threads::Threads)

# Logs and the live view: the mission rebuilt from its messages (a log file or a
# live bus), shared by cov-analyze and cov-view.
add_library(cov_analysis STATIC analyze/TeamView.cpp analyze/MissionAnalysis.cpp
                                analyze/LogReader.cpp)
add_library(cov::analysis ALIAS cov_analysis)
cov_target_settings(cov_analysis)
target_include_directories(cov_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/analyze)
target_link_libraries(cov_analysis PUBLIC cov::team)

add_executable(cov-analyze analyze/main.cpp)
cov_target_settings(cov-analyze)
target_link_libraries(cov-analyze PRIVATE cov::analysis nlohmann_json::nlohmann_json)

add_subdirectory(view)

