# cov-coordinator: the CoordinatorNode class (a library, so that the in-process memq run uses the same code)
# and its main.
add_library(cov_coordinator_node STATIC CoordinatorNode.cpp)
add_library(cov::coordinator_node ALIAS cov_coordinator_node)
cov_target_settings(cov_coordinator_node)
target_include_directories(cov_coordinator_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cov_coordinator_node PUBLIC cov::net)

add_executable(cov-coordinator main.cpp)
cov_target_settings(cov-coordinator)
target_link_libraries(cov-coordinator PRIVATE cov::coordinator_node)
