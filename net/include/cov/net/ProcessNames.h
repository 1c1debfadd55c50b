// The processes' names on the bus: the sender of every message (docs/ARCHITECTURE.md,
// "Processes").
#pragma once

#include <string>
#include <string_view>

namespace cov::net {

inline std::string agentName(int id) { return "cov-agent-" + std::to_string(id); }
inline constexpr const char* kSimName = "cov-sim";
inline constexpr const char* kCoordinatorName = "cov-coordinator";
inline constexpr const char* kLaunchName = "cov-launch";
/// status_t's process of every agent (its sender is agentName(id)).
inline constexpr const char* kAgentProcess = "cov-agent";

/// The agent whose name `sender` is (agentName(id) exactly, 0 <= id < agents), or -1: an
/// agent's name has one spelling ("cov-agent-01" is nobody's). No allocation.
inline int agentOf(std::string_view sender, int agents) {
  constexpr std::string_view prefix = "cov-agent-";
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

/// Whether `sender` is one of a team of `agents`: cov-sim, cov-coordinator, cov-launch or an
/// agent.
inline bool isTeamName(std::string_view sender, int agents) {
  return sender == kSimName || sender == kCoordinatorName || sender == kLaunchName ||
         agentOf(sender, agents) >= 0;
}

}  // namespace cov::net
