// The processes' names on the bus: the sender of every message (docs/ARCHITECTURE.md,
// "Processes").
#pragma once

#include <string>
#include <string_view>

namespace cov::net {

inline constexpr std::string_view kAgentPrefix = "cov-agent-";
/// Robot i's localisation: cov-sim --poses measured takes robot i's pose_t on COV_POSE from
/// it only (docs/ROBOTS.md "The measured poses").
inline constexpr std::string_view kRobotPrefix = "cov-robot-";

inline std::string agentName(int id) { return std::string(kAgentPrefix) + std::to_string(id); }
inline std::string robotName(int id) { return std::string(kRobotPrefix) + std::to_string(id); }
inline constexpr const char* kSimName = "cov-sim";
inline constexpr const char* kCoordinatorName = "cov-coordinator";
inline constexpr const char* kLaunchName = "cov-launch";
/// status_t's process of every agent (its sender is agentName(id)).
inline constexpr const char* kAgentProcess = "cov-agent";

/// The index i of the name `prefix` + i exactly (0 <= i < agents), or -1: a name has one
/// spelling ("cov-agent-01" is nobody's). No allocation.
inline int indexOf(std::string_view prefix, std::string_view sender, int agents) {
  if (sender.size() <= prefix.size() || sender.substr(0, prefix.size()) != prefix) return -1;
  const std::string_view digits = sender.substr(prefix.size());
  if (digits.size() > 9 || (digits.size() > 1 && digits[0] == '0')) return -1;
  int id = 0;
  for (char c : digits) {
    if (c < '0' || c > '9') return -1;
    id = id * 10 + (c - '0');
  }
  return id < agents ? id : -1;
}

/// The agent whose name `sender` is (agentName(id) exactly, 0 <= id < agents), or -1.
inline int agentOf(std::string_view sender, int agents) {
  return indexOf(kAgentPrefix, sender, agents);
}
/// The robot whose localisation `sender` is (robotName(id) exactly), or -1.
inline int robotOf(std::string_view sender, int agents) {
  return indexOf(kRobotPrefix, sender, agents);
}

/// Whether `sender` is one of a team of `agents`: cov-sim, cov-coordinator, cov-launch or an
/// agent.
inline bool isTeamName(std::string_view sender, int agents) {
  return sender == kSimName || sender == kCoordinatorName || sender == kLaunchName ||
         agentOf(sender, agents) >= 0;
}

}  // namespace cov::net
