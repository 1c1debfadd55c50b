// The processes' names on the bus: the sender of every message (docs/ARCHITECTURE.md,
// "Processes").
#pragma once

#include <string>

namespace cov::net {

inline std::string agentName(int id) { return "cov-agent-" + std::to_string(id); }
inline constexpr const char* kSimName = "cov-sim";
inline constexpr const char* kCoordinatorName = "cov-coordinator";
inline constexpr const char* kLaunchName = "cov-launch";
/// status_t's process of every agent (its sender is agentName(id)).
inline constexpr const char* kAgentProcess = "cov-agent";

}  // namespace cov::net
