# cov::net: the LCM boundary shared by cov-sim, cov-agent, cov-coordinator and cov-launch:
# stamping and validated decoding (Endpoint), counters, the URL and queue policy, message
# conversions, the map kept from deltas (MapReplica) and from keyframes (KeyframeAssembly) and the nodes that keep one (ReplicaNode),
# the node main loop, the team key that seals every message (TeamKey, libsodium).
add_library(cov_net STATIC
  src/Counters.cpp src/Endpoint.cpp src/EventLoop.cpp src/KeyframeAssembly.cpp src/LcmUrl.cpp
  src/MapReplica.cpp
  src/Messages.cpp src/NodeOptions.cpp src/Repair.cpp src/ReplicaNode.cpp src/TeamKey.cpp)
add_library(cov::net ALIAS cov_net)
cov_target_settings(cov_net)
target_include_directories(cov_net PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cov_net PUBLIC cov::cov cov::lcmtypes PRIVATE PkgConfig::SODIUM)
