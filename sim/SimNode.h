#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/metrics/Metrics.h>
#include <cov/metrics/SampleReservoir.h>
#include <cov/mission/AgentController.h>
#include <cov/net/Endpoint.h>
#include <cov/net/KeyframeAssembly.h>
#include <cov/net/Messages.h>
#include <cov/net/NodeOptions.h>
#include <cov/net/Repair.h>
#include <cov/net/ReplicaLifecycle.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace cov {

/// cov-sim: the world. Owns the true field Λ and the agents' true poses, integrates each
/// agent's motion from its command (ṗ = u, |u| ≤ k; a unicycle's exact step for its (v, ω),
/// docs/MODEL.md §8) and its action (K at its true controlled point,
/// the deposit AgentController computes for that K), and publishes the poses (tick_t) and the true
/// metrics (metrics_t). Lockstep: advances tick k → k+1 once every present agent has answered
/// k (and, on an objective tick, the coordinator has published k's objectives), or when the
/// deadline passes (the missing agents are then absent: still, zero power). Realtime: a step
/// every dt/rtf wall seconds with the last command of each agent. Started while the team is
/// running (their RUNNING statuses with a tick > 0: a restart), it resumes from the
/// coordinator's keyframe: Λ, the tick and the poses (docs/ARCHITECTURE.md "Restarts").
/// With measured poses (--poses measured, realtime only) it moves nobody: each tick carries
/// each robot's newest pose_t from its localisation, and a robot whose pose is older than
/// --measured-timeout is absent (docs/ROBOTS.md "The measured poses").
class SimNode {
 public:
  SimNode(lcm::LCM& lcm, const Scenario& scenario, const net::NodeOptions& options);

  /// Time-driven work: start handshake, deadlines, realtime steps, heartbeats. Call often.
  void poll();
  /// The mission is over and the linger to answer repairs (lingerFor()) has passed.
  bool done() const;
  /// Seconds until poll() has work (for the process loop's wait).
  double idleFor() const;
  /// Publishes the final status and prints the counters and speed to stderr.
  void finish(bool interrupted);

  const CoverageMap& map() const { return map_; }
  const MetricsTracker& metrics() const { return metrics_; }
  const net::Endpoint& endpoint() const { return endpoint_; }
  std::int64_t tick() const { return tick_; }
  double ticksPerSecond() const;
  /// Pose-to-command latencies [s], as seen by the sim (tick_t sent → command_t received): a
  /// bounded sample of them (exact for the first kLatencySamples).
  const SampleReservoir& latencies() const { return latencies_; }
  /// Latencies kept for the median and p99: 512 KiB, whatever the mission's length.
  static constexpr std::size_t kLatencySamples = 65536;
  /// The last metrics_t kept to answer a repair_t METRICS, 1024 steps (4 wall seconds at
  /// rtf 25 with dt = 0.1): docs/ARCHITECTURE.md "The truth report".
  static constexpr std::size_t kMetricsRing = 1024;
  /// The tick it resumed from (a restart into a running team), or -1.
  std::int64_t resumedAt() const { return resumedAt_; }
  const net::RepairCounters& repair() const { return repair_; }
  /// --poses measured: the counts of the robots' pose_t.
  struct MeasuredCounters {
    std::int64_t taken{0};      //!< poses held as a robot's newest
    std::int64_t offDomain{0};  //!< dropped: outside the domain's grid
    std::int64_t lost{0};       //!< with present = false: the localisation lost
    std::int64_t stale{0};      //!< times a robot turned absent for want of a fresh pose
  };
  const MeasuredCounters& measured() const { return measuredCounts_; }

 private:
  enum class Phase { kWaiting, kRunning, kDone };

  void onCommand(const command_t& m);
  void onObjectives(const objectives_t& m);
  void onStatus(const status_t& m);
  void onRepair(const repair_t& m);
  void onTile(const map_tile_t& m);
  void onPose(const pose_t& m);
  /// --poses measured: each robot's newest pose, when fresh, becomes its pose of `tick`.
  void takeMeasured(std::int64_t tick, double now);
  /// Every robot (but the late ones) has a measured pose, or poses are integrated.
  bool everyPoseIn() const;
  void resume();
  bool waitsForObjectives(double now) const;
  /// Realtime start: every ready agent answered tick 0 and the coordinator sent its objectives.
  bool startAnswered(double now) const;
  void start();
  bool lockstepReady() const;
  /// How long cov-sim stays after its last step to answer repairs [s].
  double lingerFor() const;
  /// Every agent expected in this step has sent its command of this tick.
  bool everyCommandIn() const;
  /// The tick was answered (by every command, and in lockstep the objectives): its answer
  /// time goes into the moving mean when nothing of it was lost.
  void noteAnswered(double now);
  void step();
  void publishTick();
  /// Stamps a tick (and its poses, pose_t.lcm) and sends it.
  void sendTick(tick_t& m);
  /// Lockstep: the first resend of a tick is due this long after it went out [s].
  double resendAfter() const;
  void publishMetrics();
  void publishStatus(std::int8_t state);

  Scenario scenario_;
  net::NodeOptions options_;
  net::Endpoint endpoint_;
  net::MessageLimits limits_;
  int agents_;
  double dt_;
  std::int64_t total_;
  std::size_t periodSteps_;
  std::size_t sampleSteps_;
  CoverageMap map_;
  MetricsTracker metrics_;
  std::string powerName_;
  std::uint64_t seed_;
  std::vector<AgentController> truth_;  // the true action of each agent (its K, its true pose)
  std::vector<PowerLaw*> commanded_;    // truth_[i]'s power law: the K agent i commanded
  std::vector<Kinematics> kinematics_;
  std::vector<Pose> poses_;
  std::vector<Vec2> velocity_;     // pose_t vx, vy: u (single integrator), v·(cos θ, sin θ)
  std::vector<BaseCommand> base_;  // the (v, ω) held over the last step
  std::vector<double> pathLengths_;

  struct Held {
    bool have{false};
    std::int64_t tick{-1};
    AgentDecision decision;  // the commanded K and u (net::fromMessage)
    double wall{0.0};        // when it arrived [s, steady]
  };
  std::vector<Held> commands_;
  // --poses measured (docs/ROBOTS.md "The measured poses"): each robot's newest pose_t, and
  // the tick its pose in poses_ is of (-1: none yet); integrated, always the current tick.
  struct Measured {
    bool have{false};
    bool sampled{false};  // in poses_ already
    Pose pose;
    Vec2 velocity{0, 0};
    std::int64_t boot{0};
    std::int64_t seq{-1};
    std::int64_t tick{0};  // cov-sim's tick when it came
    double wall{0.0};      // when it came [s, steady]; -inf: its localisation is lost
  };
  bool measuredPoses_;
  std::vector<Measured> localised_;
  std::vector<std::int64_t> poseTick_;
  std::vector<std::int64_t> poseSeq_;  // the seq of the pose_t poses_ holds
  std::vector<bool> staleSaid_;
  std::vector<bool> offDomainSaid_;
  std::vector<double> reach_;  // each robot's footprint radius R: how far off the domain it may be
  MeasuredCounters measuredCounts_;
  std::vector<bool> present_;  // took part in the last step / expected in this one
  std::vector<bool> ready_;    // agents that reported READY
  std::vector<bool> late_;     // not waited for at the start
  std::vector<int> contributors_;
  bool coordinatorReady_{false};
  net::PeerWatch coordinatorSeen_;  // its heartbeats and objectives
  // A restart into a running team: the team's tick seen in a RUNNING status, the keyframe
  // asked of the coordinator (repair_t KEYFRAME -1) and gathered.
  std::int64_t teamTick_{-1};
  double lastRequest_{-1e9};
  std::int64_t requestedAt_{0};  // [µs] our first request: the keyframe must be newer
  net::KeyframeAssembly keyframe_;
  std::int64_t resumedAt_{-1};
  std::int64_t objectivesTick_{-1};
  int objectiveCount_{0};

  Phase phase_{Phase::kWaiting};
  std::int64_t tick_{0};
  double created_{0.0};
  double tickSent_{0.0};  // steady time tick_ was published
  double waitFrom_{0.0};  // lockstep: when the wait for tick_'s answers began [s, steady]
  std::int64_t objectivesGivenUp_{-1};  // lockstep: the tick whose objectives ran out of time
  double nextStepAt_{0.0};              // realtime
  double runStart_{0.0};
  double runEnd_{0.0};
  double lastHeartbeat_{-1e9};
  SampleReservoir latencies_{kLatencySamples};
  std::int64_t absentEvents_{0};
  std::int64_t staleCommands_{0};  // steps held with a command of an older tick
  // The true smallest distance between two robots since the start (or the resume), O(N²) a
  // step, and the agent-steps moved by a command the safety filter changed (docs/MODEL.md §9).
  double minSeparation_{0.0};
  std::int64_t avoidanceActive_{0};
  std::int64_t obstacleIncursions_{0};  // as Mission::obstacleIncursions, from the true poses
  tick_t tickMsg_;
  metrics_t metricsMsg_;
  net::MessageRing<metrics_t> metricsRing_{1, kMetricsRing};  // the last metrics sent
  std::int64_t metricsRepaired_{0};
  // docs/ARCHITECTURE.md "Repair": the recent ticks, answered on request; the current one
  // sent again while an answer of it is missing.
  net::MessageRing<tick_t> sentTicks_;
  net::Backoff resend_;
  bool resent_{false};       // the current tick was sent again
  double answerTime_{-1.0};  // [s] a moving mean of a tick's answer time without loss
  net::RepairCounters repair_;
};

}  // namespace cov
