// The fuzz drivers (tests/README.md "Fuzzing"): valid messages of every type from a real
// mission (Corpus), their mutations (Mutator.h) fed to an Endpoint as a node's subscription
// has them (DecoderDriver), and to the real nodes of a running mission (MissionDriver).
#pragma once

#include <cov/net/Counters.h>
#include <cov/net/Messages.h>
#include <cov/scenario/Scenario.h>
#include <cov/team/MemqMission.h>

#include <cstdint>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <string>
#include <vector>

#include "Mutator.h"

namespace cov::fuzz {

/// A DecoderDriver feeds bytes, as LCM hands them to a subscription, to an Endpoint that
/// subscribes the type's channel with the receivers' checks (net::isValid with the team's
/// MessageLimits): arraysFit, decode, fitArrays, the mission, isValid; every message that
/// passes reaches a handler that checks its arrays hold exactly their counts.
class DecoderDriver {
 public:
  virtual ~DecoderDriver() = default;
  /// One input: published on the driver's own memq:// bus and dispatched.
  virtual void feed(const std::uint8_t* data, std::size_t size) = 0;
  virtual const net::Counters& counters() const = 0;
  /// Messages handed to the handler.
  virtual std::int64_t handled() const = 0;
};

/// One message type: its name, channel, seeds and mutations.
class MessageType {
 public:
  virtual ~MessageType() = default;
  virtual const char* name() const = 0;     //!< "tick_t"
  virtual const char* channel() const = 0;  //!< its channel (cov/net/Channels.h)
  /// The seed of a valid encoding (its count offsets found, Mutator.h).
  virtual Seed seedOf(const std::uint8_t* data, std::size_t size) const = 0;
  /// One input from `seed`, `other` a second seed of the type (Mutator::mutate).
  virtual void mutate(Mutator& m, const Seed& seed, const Seed& other,
                      std::vector<std::uint8_t>& out) const = 0;
  /// The bytes of `seed`'s encoding that the typed edits reach (visitFields, Fields.h).
  virtual std::size_t visitedBytes(const Seed& seed) const = 0;
  virtual std::unique_ptr<DecoderDriver> decoder(const std::string& mission,
                                                 const net::MessageLimits& limits) const = 0;
};

/// The eight types: tick_t, command_t, coverage_delta_t, objectives_t, map_tile_t,
/// metrics_t, status_t, repair_t.
const std::vector<std::unique_ptr<MessageType>>& messageTypes();
/// The type called `name`, or nullptr.
const MessageType* messageType(const std::string& name);

/// The scenario of the fuzz missions: the paper's team of 6 on 100 × 100 (tests/helpers),
/// 20 time units (200 ticks, keyframes at ticks 0, 100, 200).
Scenario fuzzScenario();
/// Its receivers' limits (team size, grid).
net::MessageLimits fuzzLimits(const Scenario& scenario);

/// Valid messages of every type as a real team publishes them: a whole MemqTeam mission,
/// every message on every channel, kept evenly spread, at most `perType` of each type.
/// No repair_t is sent where nothing is lost: those are made here (each kind) and stamped
/// by an Endpoint of the mission, then encoded.
class Corpus {
 public:
  Corpus(const Scenario& scenario, std::uint64_t seed, std::size_t perType);
  const std::vector<Seed>& seeds(const MessageType& type) const;
  const std::string& mission() const { return mission_; }

 private:
  std::string mission_;
  std::vector<std::vector<Seed>> seeds_;  // by messageTypes() index
};

/// The real nodes of a running mission (MemqTeam: SimNode, CoordinatorNode, the agents, a
/// RunCollector) receiving fuzzed bytes on their channels between the mission's own
/// messages. A mission that ends, or stalls (no tick for kStallSteps steps: a forged message
/// can make the team wait for what never comes), is replaced by a new one.
class MissionDriver {
 public:
  static constexpr int kStallSteps = 400;
  MissionDriver(const Scenario& scenario, std::uint64_t seed);

  /// Publishes one input on `channel`; the nodes get it at the next step().
  void inject(const char* channel, const std::uint8_t* data, std::size_t size);
  /// One step of the team: the queued messages dispatched in the order they were published,
  /// at most the inputs injected since the last step and kMissionMessages more (so that the
  /// inputs meet the mission's messages, and the queue never grows), every node polled.
  void step();
  static constexpr int kMissionMessages = 16;
  team::MemqTeam& team() { return *team_; }
  /// Missions started, and how many of them ended (the others stalled).
  int missions() const { return missions_; }
  int completed() const { return completed_; }
  /// The counters of every node (and RunCollector) of every mission so far, summed.
  net::Counters counters() const;

 private:
  void restart();

  Scenario scenario_;
  std::uint64_t seed_;
  std::unique_ptr<team::MemqTeam> team_;
  net::Counters total_;  // of the missions before this one
  int missions_{0};
  int completed_{0};
  std::int64_t lastTick_{-1};
  int idleSteps_{0};
  int injected_{0};  // since the last step
};

/// The counters of every node of `team` (and its RunCollector), summed.
net::Counters teamCounters(const team::MemqTeam& team);

/// The process's resident set [KiB] (VmRSS of /proc/self/status), 0 when unknown.
long residentKiB();

}  // namespace cov::fuzz
