# cov::analysis: the mission rebuilt from its messages (a log file or a live bus), shared by
# cov-analyze and cov-view.
add_library(cov_analysis STATIC src/TeamView.cpp src/MissionAnalysis.cpp src/LogReader.cpp
                                src/AgentList.cpp)
add_library(cov::analysis ALIAS cov_analysis)
cov_target_settings(cov_analysis)
target_include_directories(cov_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cov_analysis PUBLIC cov::team)
