# cov-sim: the world, the true field and poses (SimNode).
cov_add_node(sim SOURCES SimNode.cpp)
