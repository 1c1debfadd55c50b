#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/net/Endpoint.h>
#include <cov/net/MapReplica.h>
#include <cov/net/Messages.h>
#include <cov/net/NodeOptions.h>
#include <cov/net/Repair.h>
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
  /// Seconds until poll() has work (for the process loop's wait): a repair request due.
  double idleFor() const;
  /// Publishes the final status, writes the map when asked, prints the node's figures and
  /// its counters to stderr.
  void finish(bool interrupted);

  const CoverageMap& map() const { return replica_.map(); }
  const Endpoint& endpoint() const { return endpoint_; }
  /// What the node counted of the repair, with its map's duplicates and repaired deltas.
  RepairCounters repair() const;
  /// Deltas its map went on without (MapReplica::missingDeltas).
  std::int64_t missingDeltas() const { return replica_.missingDeltas(); }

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
  /// A tick this node has already queued or passed came again (cov-sim sent it again for want
  /// of an answer): the node sends again what it answered it with, if it did.
  virtual void onRepeatedTick(const tick_t& m);
  /// Every poll(), after the node's own timers, until the mission ends (`now` [s, steady]).
  virtual void onPoll(double now);
  /// Wall seconds since the last tick_t arrived (since the node was made, before the first).
  double tickAge(double now) const { return now - tickHeard_; }
  /// A delta from the bus (not one's own), before the replica takes it.
  virtual void onDeltaHeard(const coverage_delta_t& m);
  /// A repair request for a tick or a delta (docs/ARCHITECTURE.md "Repair"), not our own:
  /// the node answers what it holds.
  virtual void answerRepair(const repair_t& m);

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
  RepairCounters repair_;
  std::int64_t lastDeltaSent_{-1};  // an agent: the step of its last delta (status_t.last_delta)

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
  /// Lockstep: asks the owners for the deltas that tick m waits for (when due).
  void askDeltas(const tick_t& m, double now);
  /// Lockstep: asks cov-sim for the ticks between the map's and m.
  void askTicks(const tick_t& m, double now);
  /// The same for the ticks first..last.
  void sendRequest(std::int8_t kind, int agent, std::int64_t first, std::int64_t last);
  /// Realtime: asks the owners for the deltas the map knows it misses (when due); gives up
  /// those missing for longer than the deadline.
  /// After a delta or a status: asks for the deltas marked missing (at once for a new mark,
  /// after the grace).
  void noteMissing(bool newlyMarked, double now);
  void askMissing(double now);
  /// Publishes request_ as a request of `kind` for `agent` with its ticks, counted; clears them.
  void sendRequest(std::int8_t kind, int agent);
  /// The mission is over: says so at once, with the last delta, for a peer's tail repair.
  void endMission(double now);

  std::deque<tick_t> ticks_;  // in increasing tick, each once
  DeadlineWatch deltaWait_;   // for the deltas of the step before a tick
  DeadlineWatch tickWait_;    // for a tick missed on the bus
  Backoff deltaAsk_;
  std::int64_t deltaAskTick_{-1};  // the tick whose deltas deltaAsk_ asks for
  std::size_t deltaAsked_{0};      // how many were asked for (then repaired, or given up)
  Backoff tickAsk_;
  std::int64_t tickAskFirst_{-1};  // the first missing tick tickAsk_ asks for
  std::vector<int> missing_;       // reused
  repair_t request_;               // reused
  Backoff missingAsk_;
  Backoff endStatus_;  // the status naming our last delta, sent again while we linger
  std::vector<std::pair<int, std::int64_t>> givenUp_;  // reused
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
  double tickHeard_;  // when the last tick_t arrived [s, steady]
  PeerWatch coordinatorSeen_;
  bool simSilentSaid_{false};
};

}  // namespace cov::net
