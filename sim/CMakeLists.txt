# cov-sim: the SimNode class (a library, so that the in-process memq run uses the same code)
# and its main.
add_library(cov_sim_node STATIC SimNode.cpp)
add_library(cov::sim_node ALIAS cov_sim_node)
cov_target_settings(cov_sim_node)
target_include_directories(cov_sim_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cov_sim_node PUBLIC cov::net)

add_executable(cov-sim main.cpp)
cov_target_settings(cov-sim)
target_link_libraries(cov-sim PRIVATE cov::sim_node)
