# cov-agent: the AgentNode class (a library, so that the in-process memq run uses the same code)
# and its main.
add_library(cov_agent_node STATIC AgentNode.cpp)
add_library(cov::agent_node ALIAS cov_agent_node)
cov_target_settings(cov_agent_node)
target_include_directories(cov_agent_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cov_agent_node PUBLIC cov::net)

add_executable(cov-agent main.cpp)
cov_target_settings(cov-agent)
target_link_libraries(cov-agent PRIVATE cov::agent_node)
