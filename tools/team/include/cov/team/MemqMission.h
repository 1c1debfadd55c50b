#pragma once

#include <cov/action/PowerLaw.h>
#include <cov/report/RunResult.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <optional>

namespace cov::team {

/// One mission run by the LCM node classes (SimNode, CoordinatorNode, one AgentNode per
/// agent) in this process over lcm::LCM("memq://"), single-threaded and in lockstep: a loop
/// that dispatches every queued message, then polls each node. The numbers equal the
/// in-process Mission's for the same seed (cov-run's runMission); the point is to run the
/// node and message code without a network. `cov-run --transport memq` is meant to call it.
/// @param power replaces every class's power law when set (as runMission's)
/// @param sampleEvery time between the Λ distributions in the result [time units]
/// @throw std::runtime_error when the team stalls (a bug: memq loses nothing)
report::RunResult runMemqMission(const Scenario& scenario, std::uint64_t seed,
                                 const std::optional<PowerParams>& power, double sampleEvery);

}  // namespace cov::team
