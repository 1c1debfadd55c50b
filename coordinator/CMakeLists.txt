# cov-coordinator: the global strategy and the map keeper (CoordinatorNode).
cov_add_node(coordinator SOURCES CoordinatorNode.cpp)
