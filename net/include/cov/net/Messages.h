// Conversions between lcmtypes and libcov types, and the checks a received message must pass
// before a handler sees it (Endpoint::subscribe's validators).
#pragma once

#include <cov/core/CoveragePatch.h>
#include <cov/core/Domain.h>
#include <cov/metrics/Metrics.h>
#include <cov/mission/AgentController.h>
#include <cov/objectives/Objective.h>
#include <cov/scenario/Scenario.h>

#include <cov/command_t.hpp>
#include <cov/coverage_delta_t.hpp>
#include <cov/map_tile_t.hpp>
#include <cov/metrics_t.hpp>
#include <cov/objectives_t.hpp>
#include <cov/pose_t.hpp>
#include <cov/repair_t.hpp>
#include <cov/status_t.hpp>
#include <cov/tick_t.hpp>
#include <cstdint>
#include <optional>
#include <vector>

namespace cov::net {

/// A deposit as a delta message (header fields are the Endpoint's); `prevTick`: the step of
/// the agent's previous delta, -1 for none.
void toMessage(const CoveragePatch& patch, int agent, std::int64_t tick, coverage_delta_t& out,
               std::int64_t prevTick = -1);
/// The patch of a delta message (already validated).
void fromMessage(const coverage_delta_t& msg, CoveragePatch& out);

/// Agent `agent`'s decision for step `tick` (from t) as command_t: u, K, the parts of the
/// motion law (eqs. 12-16) and the objective it heads for (header fields are the Endpoint's).
void toMessage(const AgentDecision& decision, const ObjectiveAssignment& objective, int agent,
               std::int64_t tick, double t, command_t& out);
/// The decision of a validated command_t: K and the motion command; the footprint integrals
/// are not sent (left at their defaults), nor the motion law's û_loc and u_glo.
void fromMessage(const command_t& msg, AgentDecision& out);
/// The objective a validated command_t heads for.
ObjectiveAssignment objectiveOf(const command_t& msg);

/// The pose of a pose_t: its position and heading.
Pose poseOf(const pose_t& msg);
/// The controlled point z of every pose of a validated tick (docs/MODEL.md §8), agent i's
/// with kinematics[i], into `out` (its size: the team's): what Algorithm 1 and a footprint
/// use.
void controlledPoints(const tick_t& m, const std::vector<Kinematics>& kinematics,
                      std::vector<Vec2>& out);

/// An update of the global strategy (Algorithm 1, docs/MODEL.md §6) as objectives_t: agent i's
/// assignment at index i, then the live objectives (header fields are the Endpoint's).
/// Objective::cell is not sent: a receiver has the position.
void toMessage(const std::vector<ObjectiveAssignment>& assignments,
               const std::vector<Objective>& objectives, std::int64_t tick, double t,
               objectives_t& out);
/// Agent `agent`'s assignment in a validated objectives_t (0 <= agent < n_agents).
ObjectiveAssignment assignmentOf(const objectives_t& msg, int agent);
/// The live objectives of a validated objectives_t (Objective::cell left at its default).
void fromMessage(const objectives_t& msg, std::vector<Objective>& out);

/// A sample of the true metrics as metrics_t's figures, with the Λ distribution when one was
/// taken (the Λ fields are 0 without it). The tick, the run's fields (power, seed,
/// path_length, present) and the header are the sender's.
void toMessage(const MetricsSample& sample, const std::optional<BoxStats>& distribution,
               metrics_t& out);
/// The sample of a validated metrics_t.
void fromMessage(const metrics_t& msg, MetricsSample& out);
/// The Λ distribution of a validated metrics_t, when it carries one.
std::optional<BoxStats> distributionOf(const metrics_t& msg);

/// The largest patch side accepted [cells] (a footprint is 2R/h + 1 wide).
inline constexpr int kMaxPatchSide = 4096;

/// The most ticks one repair request may name.
inline constexpr int kMaxRepairTicks = 256;

/// What the receivers check, from their own scenario (docs/ARCHITECTURE.md "Messages"): the
/// team, the grid, the mission's length and step.
struct MessageLimits {
  int agents{0};
  int sizeX{0};
  int sizeY{0};
  std::int64_t totalTicks{0};       //!< Scenario::steps(): every tick lies in [0, totalTicks]
  double dt{0.0};                   //!< a message's times are its tick · dt
  int maxPatchSide{kMaxPatchSide};  //!< a delta's sides: the widest footprint's box [cells]
};
/// The limits of `scenario`'s team on its grid `domain`.
MessageLimits messageLimits(const Scenario& scenario, const Domain& domain);
/// Whether `t` is the time `expected` (a tick · dt) to rounding: within 10⁻⁶·dt + 10⁻¹²·|t|.
bool isTimeOf(double t, double expected, double dt);
bool isValid(const tick_t& m, const MessageLimits& l);
/// A robot's measured pose on COV_POSE (docs/ROBOTS.md "The measured poses"): from
/// robotName(agent), its tick in [-1, total_ticks] with its time (0 for -1), every number
/// finite, path_length >= 0. Whether it lies in the domain is the receiver's to judge.
bool isValid(const pose_t& m, const MessageLimits& l);
bool isValid(const command_t& m, const MessageLimits& l);
bool isValid(const coverage_delta_t& m, const MessageLimits& l);
bool isValid(const objectives_t& m, const MessageLimits& l);
bool isValid(const map_tile_t& m, const MessageLimits& l);
bool isValid(const metrics_t& m, const MessageLimits& l);
bool isValid(const status_t& m, const MessageLimits& l);
bool isValid(const repair_t& m, const MessageLimits& l);

/// Checks, before decoding, that every array count and string length of an encoded message
/// fits in its bytes. LCM's generated decode resizes a vector to the count it reads before it
/// checks the buffer, so a forged count of 2^31 would allocate and zero 16 GiB, and copies a
/// string of its length - 1 bytes, 2^31 - 1 of them for a length of -2^31 (docs/PLATFORM.md
/// "LCM"): a receiver must refuse them first.
bool arraysFit(const tick_t*, const void* data, int size);
bool arraysFit(const pose_t*, const void* data, int size);
bool arraysFit(const command_t*, const void* data, int size);
bool arraysFit(const status_t*, const void* data, int size);
bool arraysFit(const coverage_delta_t*, const void* data, int size);
bool arraysFit(const objectives_t*, const void* data, int size);
bool arraysFit(const map_tile_t*, const void* data, int size);
bool arraysFit(const metrics_t*, const void* data, int size);
bool arraysFit(const repair_t*, const void* data, int size);

/// Cuts every array of a decoded message to its count. LCM's generated decode resizes an
/// array only when its count is not 0, so a message decoded into the one a receiver reuses
/// would keep the previous message's array after a count of 0 (a tick without contributors
/// would name the last tick's). Keeps the capacity: no allocation. Messages without arrays
/// have nothing to cut.
void fitArrays(tick_t& m);
void fitArrays(coverage_delta_t& m);
void fitArrays(objectives_t& m);
void fitArrays(map_tile_t& m);
void fitArrays(metrics_t& m);
void fitArrays(repair_t& m);
template <class Msg>
void fitArrays(Msg&) {}

}  // namespace cov::net
