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
#include <vector>

namespace cov::net {

/// A process that keeps a map replica in step with the mission (cov-agent, cov-coordinator),
/// and what such processes share around their own work: it takes cov-sim's ticks, the agents'
/// deltas and cov-sim's end from the bus, queues the ticks and brings the replica to each in
/// turn (lockstep: waiting at most the deadline for the previous step's deltas, then going on
/// without them, counted), says it is alive and ends with the mission (ReplicaLifecycle).
/// A node subscribes its own channels and does its own work on each tick (onStep).
/// Unsynced (started late, or after a loss), it asks for a keyframe (repair_t KEYFRAME, of
/// keyframeSource()) until it has one; synced, it answers the requests that name it with a
/// keyframe of its map and the poses of its tick. It says once when cov-sim has gone silent.
/// docs/ARCHITECTURE.md "Processes", "Time", "Keyframes" and "Restarts".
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
  /// Whose keyframe to ask for while unsynced (repair_t.agent: -1 the coordinator's); called
  /// for each request, so a node may turn to another source when one does not answer.
  virtual int keyframeSource() = 0;

  /// The map is wrong (a loss): forget it and rebuild it from a keyframe published from now on.
  void desync();
  /// Publishes the replica as a keyframe (numbered by keyframeNumber) with the poses of its tick.
  void publishKeyframe();
  /// Whether the coordinator has not been heard from for kGoneAfter.
  bool coordinatorGone() const { return coordinatorSeen_.gone(nowSeconds()); }
  /// The poses of the tick the replica is at (from that tick, or from the keyframe it synced from).
  const std::vector<pose_t>& poses() const { return poses_; }
  /// The newest tick seen on the bus (-1: none), its poses' presence included.
  const tick_t* newestTick() const { return newest_.tick >= 0 ? &newest_ : nullptr; }
  std::int64_t keyframesPublished() const { return keyframes_; }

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
  void onTile(const map_tile_t& m);
  void onRepair(const repair_t& m);
  void publishStatus(std::int8_t state);
  void requestKeyframe(double now);

  std::deque<tick_t> ticks_;
  DeadlineWatch deltaWait_;  // for the deltas of the step before a tick
  bool done_{false};
  std::vector<pose_t> poses_;         // of the replica's tick
  tick_t newest_;                     // the newest tick seen
  double firstTickTime_{0.0};         // [time units]
  std::int64_t keyframeNotBefore_;    // [µs] a keyframe older may miss deltas we never saw
  std::int64_t keyframeFromTick_{0};  // nor may one of an earlier tick
  double lastRequest_{-1e9};          // [s] our last repair_t KEYFRAME
  double lastAnswer_{-1e9};           // [s] our last keyframe published on request
  std::int64_t keyframeTick_{-1};     // the tick of our last keyframe
  int keyframesAtTick_{0};            // our keyframes at that tick
  std::int64_t keyframes_{0};         // our keyframes
  PeerWatch simSeen_;
  PeerWatch coordinatorSeen_;
  bool simSilentSaid_{false};
};

}  // namespace cov::net
