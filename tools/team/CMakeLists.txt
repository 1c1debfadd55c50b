# cov::team: the team over LCM as cov-launch and the memq in-process run share it: the
# metrics collector, a run's output files, runMemqMission (the node classes over memq://).
add_library(cov_team STATIC src/RunCollector.cpp src/RunOutputs.cpp src/MemqMission.cpp)
add_library(cov::team ALIAS cov_team)
cov_target_settings(cov_team)
target_include_directories(cov_team PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cov_team PUBLIC cov::report cov::sim_node cov::agent_node
                                      cov::coordinator_node)
