# cov-agent: one robot's controller (AgentNode).
cov_add_node(agent SOURCES AgentNode.cpp)
