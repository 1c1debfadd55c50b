#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/net/Endpoint.h>
#include <cov/net/MapReplica.h>
#include <cov/net/Messages.h>
#include <cov/net/NodeOptions.h>
#include <cov/net/ReplicaLifecycle.h>
#include <cov/net/TickWindow.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <deque>
#include <functional>
#include <string>

namespace cov::net {

/// A process that keeps a map replica in step with the mission (cov-agent, cov-coordinator),
/// and what such processes share around their own work: it takes cov-sim's ticks, the agents'
/// deltas and cov-sim's end from the bus, queues the ticks and brings the replica to each in
/// turn (lockstep: waiting at most the deadline for the previous step's deltas, then going on
/// without them, counted), says it is alive and ends with the mission (ReplicaLifecycle).
/// A node subscribes its own channels and does its own work on each tick (onStep).
/// docs/ARCHITECTURE.md "Processes" and "Time".
class ReplicaNode {
 public:
  virtual ~ReplicaNode() = default;
  ReplicaNode(const ReplicaNode&) = delete;
  ReplicaNode& operator=(const ReplicaNode&) = delete;

  /// Time-driven work: waits that ran out, the heartbeat, the end of the mission. Call often.
  void poll();
  bool done() const { return done_; }
  /// Seconds until poll() has work (for the process loop's wait).
  double idleFor() const { return 0.05; }
  /// Publishes the final status, writes the map when asked, prints the node's figures and
  /// its counters to stderr.
  void finish(bool interrupted);

  const CoverageMap& map() const { return replica_.map(); }
  const Endpoint& endpoint() const { return endpoint_; }

 protected:
  /// Who the node is on the bus.
  struct Identity {
    std::string process;  //!< status_t's process: "cov-agent", "cov-coordinator"
    int agent{-1};        //!< its team index (its own deltas are not taken from the bus), or -1
    std::string sender;   //!< its name on the bus, also the prefix of its lines on stderr
  };
  ReplicaNode(lcm::LCM& lcm, const Scenario& scenario, const NodeOptions& options,
              Identity identity);

  /// The first tick this process sees, before it is queued: the replica starts here.
  virtual void onFirstTick(const tick_t& m) = 0;
  /// The replica missed deltas or ticks before m (MapReplica::takeLoss).
  /// @return true when the node drops m to rebuild its map; false: it goes on (counted).
  virtual bool onLoss(const tick_t& m);
  /// The replica is at m.tick, before the mission's last tick: the node's own work.
  /// @return false to wait (m stays first in the queue and comes again), true when done.
  virtual bool onStep(const tick_t& m) = 0;
  /// The replica is at the mission's last tick (no step is computed then).
  virtual void onLastTick(const tick_t& m);
  /// The node's own line on stderr at the end.
  virtual void printSummary(bool interrupted) const = 0;

  /// Works through the queued ticks; called on every message and, while it waits, every poll.
  void process();
  /// Ticks still queued (the first is the one being worked on).
  std::size_t queuedTicks() const { return ticks_.size(); }

  const Scenario scenario_;
  const NodeOptions options_;
  const Identity identity_;
  Endpoint endpoint_;
  MessageLimits limits_;
  MapReplica replica_;
  ReplicaLifecycle life_{options_};  // heartbeat and end of the mission
  TickWindow window_;                // the newest tick taken from cov-sim

  /// A subscription's check: isValid, and the message's tick inside window_.
  template <class Msg>
  std::function<bool(const Msg&)> inWindow() const {
    return [this](const Msg& m) { return isValid(m, limits_) && window_.admits(m.tick); };
  }

 private:
  void onTick(const tick_t& m);
  void onDelta(const coverage_delta_t& m);
  void onStatus(const status_t& m);
  void publishStatus(std::int8_t state);

  std::deque<tick_t> ticks_;
  DeadlineWatch deltaWait_;  // for the deltas of the step before a tick
  bool done_{false};
};

}  // namespace cov::net
