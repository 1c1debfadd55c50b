#include "SimNode.h"

#include <cov/mission/Mission.h>
#include <cov/mission/Team.h>
#include <cov/motion/WallGuard.h>
#include <cov/net/Channels.h>
#include <cov/net/Clock.h>
#include <cov/net/MapReplica.h>
#include <cov/net/ProcessNames.h>
#include <cov/net/ReplicaLifecycle.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace cov {

namespace {

// The power an agent commanded, as a power law: the true action is then computed by the
// library's own AgentController::decide, so the true deposit of a commanded K is the one the
// agent computed for it, bit for bit, whatever libcov's deposit formula is.
class CommandedPower final : public PowerLaw {
 public:
  std::string name() const override { return "commanded"; }
  double power(double /*weightedError*/) const override { return k_; }
  void set(double k) { k_ = k; }

 private:
  double k_{0.0};
};
}  // namespace

SimNode::SimNode(lcm::LCM& lcm, const Scenario& scenario, const net::NodeOptions& options)
    : scenario_(scenario),
      options_(options),
      endpoint_(lcm, options.mission, net::kSimName, options.queueCapacity, options.key),
      agents_(scenario.agentCount()),
      dt_(scenario.dt),
      total_(static_cast<std::int64_t>(scenario.steps())),
      periodSteps_(objectivePeriodSteps(scenario)),
      sampleSteps_(stepsOf(options.sampleEvery, scenario.dt)),
      map_(scenario.buildDomain(), scenario.A, scenario.B),
      powerName_(teamPowerName(scenario, options.power)),
      seed_(options.seed.value_or(scenario.seed)),
      measuredPoses_(options.poses == net::Poses::kMeasured),
      coordinatorSeen_(net::nowSeconds()),
      keyframe_(map_.domain()),
      sentTicks_(1, net::repairWindowSteps(scenario.dt)) {
  if (agents_ <= 0) throw std::invalid_argument("cov-sim: the team has no agent");
  if (measuredPoses_ && options_.mode != net::Mode::kRealtime)
    throw std::invalid_argument("cov-sim: measured poses need the realtime mode");
  limits_ = net::messageLimits(scenario_, map_.domain());
  const std::vector<int> classes = teamClasses(scenario_);
  for (int c : classes) {
    const AgentClass& k = scenario_.classes[static_cast<std::size_t>(c)];
    auto power = std::make_unique<CommandedPower>();
    commanded_.push_back(power.get());
    truth_.emplace_back(makeActionShape(k.shape), std::move(power), k.motion, k.bodyRadius,
                        k.kinematics);
    reach_.push_back(k.motion.radius);
  }
  kinematics_ = teamKinematics(scenario_);
  poses_ = teamPoses(scenario_, map_.domain(), seed_);
  minSeparation_ = closestPair(poses_);
  const auto n = static_cast<std::size_t>(agents_);
  velocity_.assign(n, Vec2(0, 0));
  base_.assign(n, BaseCommand{});
  pathLengths_.assign(n, 0.0);
  commands_.resize(n);
  localised_.resize(n);
  poseTick_.assign(n, measuredPoses_ ? -1 : 0);
  poseSeq_.assign(n, -1);
  staleSaid_.assign(n, false);
  offDomainSaid_.assign(n, false);
  present_.assign(n, false);
  ready_.assign(n, false);
  late_.assign(n, false);
  for (int i : options_.lateAgents)
    if (i >= 0 && i < agents_) late_[static_cast<std::size_t>(i)] = true;
  // Only the last sample: each one is published, and a mission may never end.
  metrics_.start(map_, 0, MetricsTracker::History::kLast);

  // Commands and objectives answer a tick cov-sim has published: none of a later one.
  endpoint_.subscribe<command_t>(
      net::kCommandChannel, &SimNode::onCommand, this,
      [this](const command_t& m) { return net::isValid(m, limits_) && m.tick <= tick_; });
  endpoint_.subscribe<objectives_t>(
      net::kObjectivesChannel, &SimNode::onObjectives, this,
      [this](const objectives_t& m) { return net::isValid(m, limits_) && m.tick <= tick_; });
  endpoint_.subscribe<status_t>(net::kStatusChannel, &SimNode::onStatus, this, limits_);
  endpoint_.subscribe<repair_t>(net::kRepairChannel, &SimNode::onRepair, this, limits_);
  endpoint_.subscribe<map_tile_t>(net::kMapTileChannel, &SimNode::onTile, this, limits_);
  if (measuredPoses_)
    endpoint_.subscribe<pose_t>(net::kPoseChannel, &SimNode::onPose, this, limits_);
  created_ = net::nowSeconds();
  tickMsg_.n_agents = agents_;
  tickMsg_.poses.resize(n);
  metricsMsg_.n_agents = agents_;
}

void SimNode::onStatus(const status_t& m) {
  if (m.state != status_t::READY && m.state != status_t::RUNNING) return;
  const bool coordinator = m.process == net::kCoordinatorName;
  if (coordinator) {
    coordinatorReady_ = true;
    coordinatorSeen_.heard(net::nowSeconds());
  }
  const bool agent = m.process == net::kAgentProcess && m.agent >= 0 && m.agent < agents_;
  if (agent) ready_[static_cast<std::size_t>(m.agent)] = true;
  // A team already past tick 0: we were restarted; resume from its map instead of starting.
  if (phase_ == Phase::kWaiting && (coordinator || agent) && m.state == status_t::RUNNING &&
      m.tick > 0 && m.tick > teamTick_) {
    if (teamTick_ < 0 && !options_.quiet)
      std::fprintf(stderr,
                   "cov-sim: the team is running (%s at tick %lld): resuming from the "
                   "coordinator's keyframe\n",
                   m.sender.c_str(), static_cast<long long>(m.tick));
    teamTick_ = m.tick;
  }
}

void SimNode::onTile(const map_tile_t& m) {
  if (phase_ != Phase::kWaiting || teamTick_ < 0 || requestedAt_ == 0) return;
  if (m.sender != net::kCoordinatorName || m.tick > total_) return;
  if (keyframe_.add(m, requestedAt_)) resume();
}

void SimNode::resume() {
  // The world as the team last saw it: Λ(t_K) from the keyframe (values with scale 1), the
  // poses of tick K with their velocities, presence and path lengths, and the contributors of
  // step K-1 (the agents whose delta of K-1 is in the keyframe's map).
  tick_ = keyframe_.tick();
  map_.setValues(keyframe_.values(), keyframe_.time());
  contributors_.clear();
  for (int i = 0; i < agents_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const pose_t& p = keyframe_.poses()[k];
    poses_[k] = Pose{Vec2(p.x, p.y), p.theta};
    velocity_[k] = Vec2(p.vx, p.vy);
    pathLengths_[k] = p.path_length;
    present_[k] = p.present;
    poseTick_[k] = p.tick;
    if (keyframe_.applied()[k] == tick_ - 1) contributors_.push_back(i);
  }
  minSeparation_ = closestPair(poses_);  // from here: the steps before are not ours
  metrics_.start(map_, 0, MetricsTracker::History::kLast);  // ē integrates from here
  resumedAt_ = tick_;
  std::fprintf(stderr,
               "cov-sim: resumed at tick %lld (t = %.17g) from keyframe %lld of %s, the team at "
               "tick %lld\n",
               static_cast<long long>(tick_), keyframe_.time(),
               static_cast<long long>(keyframe_.number()), keyframe_.sender().c_str(),
               static_cast<long long>(teamTick_));
  start();
}

// A robot's localisation (docs/ROBOTS.md "The measured poses"): its newest pose in the domain
// is held, with when it came; one that says it is lost (present = false) makes the robot's
// pose stale at once.
void SimNode::onPose(const pose_t& m) {
  const auto k = static_cast<std::size_t>(m.agent);
  // Off the domain: farther outside its rectangle than the robot's footprint reaches (a
  // robot near the edge may be a little outside, its axle behind the controlled point).
  const Domain::Geometry& g = map_.domain().geometry();
  const double out = std::max({g.xMin - m.x, m.x - g.xMax, g.yMin - m.y, m.y - g.yMax});
  if (out > reach_[k]) {
    ++measuredCounts_.offDomain;
    if (!offDomainSaid_[k])
      std::fprintf(stderr, "cov-sim: robot %d: pose (%g, %g) off the domain: dropped\n", m.agent,
                   m.x, m.y);
    offDomainSaid_[k] = true;
    return;
  }
  Measured& r = localised_[k];
  if (m.boot < r.boot || (m.boot == r.boot && m.seq <= r.seq)) return;  // older than the one held
  r.boot = m.boot;
  r.seq = m.seq;
  if (!m.present) {
    ++measuredCounts_.lost;
    r.wall = -std::numeric_limits<double>::infinity();
    return;
  }
  r.have = true;
  r.sampled = false;
  r.pose = Pose{Vec2(m.x, m.y), wrapAngle(m.theta)};
  r.velocity = Vec2(m.vx, m.vy);
  r.tick = tick_;
  r.wall = net::nowSeconds();
  ++measuredCounts_.taken;
}

void SimNode::takeMeasured(std::int64_t tick, double now) {
  for (int i = 0; i < agents_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    Measured& r = localised_[k];
    if (!r.have) continue;  // none yet: not present, at the scenario's start
    if (!r.sampled) {       // a pose since the last tick
      // The path as the straight lines between its measured poses.
      if (poseTick_[k] >= 0) pathLengths_[k] += (r.pose.p - poses_[k].p).norm();
      poses_[k] = r.pose;
      poseSeq_[k] = r.seq;
      r.sampled = true;
    }
    // Fresh, the pose of this tick; else of the tick it came in, so that a receiver sees its
    // age (the agent's --pose-timeout), and absent.
    const bool fresh = now - r.wall <= options_.measuredTimeout;
    poseTick_[k] = fresh ? tick : r.tick;
    velocity_[k] = fresh ? r.velocity : Vec2(0, 0);
    if (!fresh && !staleSaid_[k]) {
      staleSaid_[k] = true;
      ++measuredCounts_.stale;
      if (std::isinf(r.wall))
        std::fprintf(stderr, "cov-sim: robot %d: its localisation is lost: absent from tick %lld\n",
                     i, static_cast<long long>(tick));
      else
        std::fprintf(stderr,
                     "cov-sim: robot %d: its pose is %.2f s old, more than --measured-timeout "
                     "%g s: absent from tick %lld\n",
                     i, now - r.wall, options_.measuredTimeout, static_cast<long long>(tick));
    } else if (fresh && staleSaid_[k]) {
      staleSaid_[k] = false;
      std::fprintf(stderr, "cov-sim: robot %d: a pose again at tick %lld\n", i,
                   static_cast<long long>(tick));
    }
  }
}

bool SimNode::everyPoseIn() const {
  if (!measuredPoses_) return true;
  for (int i = 0; i < agents_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!localised_[k].have && !late_[k]) return false;
  }
  return true;
}

bool SimNode::waitsForObjectives(double now) const {
  // Only from a coordinator that is there: one known gone (no heartbeat for kGoneAfter) would
  // cost the deadline on every objective tick.
  return static_cast<std::size_t>(tick_) % periodSteps_ == 0 && objectivesTick_ < tick_ &&
         objectivesGivenUp_ < tick_ && !coordinatorSeen_.gone(now);
}

// A metrics sample asked for again is published again, with a new header, when it is
// still in the ring (docs/ARCHITECTURE.md "The truth report"); a tick asked for, when it is in
// the ring of ticks (docs/ARCHITECTURE.md "Repair").
void SimNode::onRepair(const repair_t& m) {
  if (m.kind == repair_t::TICK && phase_ != Phase::kWaiting) {
    const double now = net::nowSeconds();
    for (std::int64_t k : m.ticks)
      if (auto* s = sentTicks_.find(0, k); s && net::answerNow(*s, now)) {
        sendTick(s->msg);
        ++repair_.answers;
      }
    return;
  }
  if (m.kind != repair_t::METRICS) return;
  // One requester (cov-launch, every RunCollector::kRepairEvery): each request answered.
  for (const std::int64_t k : m.ticks)
    if (auto* s = metricsRing_.find(0, k)) {
      endpoint_.publish(net::kMetricsChannel, s->msg);
      ++metricsRepaired_;
    }
}

void SimNode::onObjectives(const objectives_t& m) {
  coordinatorSeen_.heard(net::nowSeconds());
  if (m.tick == objectivesTick_ && options_.mode == net::Mode::kLockstep) ++repair_.duplicates;
  if (m.tick < objectivesTick_) return;
  objectivesTick_ = m.tick;
  objectiveCount_ = m.n_blobs;
  if (options_.mode == net::Mode::kLockstep && phase_ == Phase::kRunning && lockstepReady()) step();
  if (options_.mode == net::Mode::kRealtime && phase_ == Phase::kRunning && tick_ == 0 &&
      resend_.active() && startAnswered(net::nowSeconds()))
    resend_.stop();
}

void SimNode::onCommand(const command_t& m) {
  Held& h = commands_[static_cast<std::size_t>(m.agent)];
  if (m.tick < h.tick) return;  // older than the one held
  const double now = net::nowSeconds();
  if (m.tick == h.tick) {
    ++repair_.duplicates;  // sent again on a re-sent tick: we have it
    return;
  }
  if (phase_ == Phase::kRunning && m.tick == tick_) latencies_.add(now - tickSent_);
  h.have = true;
  h.tick = m.tick;
  net::fromMessage(m, h.decision);
  h.wall = now;
  if (phase_ != Phase::kRunning) return;
  if (options_.mode == net::Mode::kLockstep) {
    if (lockstepReady()) step();
  } else if (resend_.active() && (tick_ > 0 ? everyCommandIn() : startAnswered(now))) {
    noteAnswered(now);
    resend_.stop();
  }
}

bool SimNode::startAnswered(double now) const {
  return everyCommandIn() && !waitsForObjectives(now);
}

bool SimNode::everyCommandIn() const {
  for (int i = 0; i < agents_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (present_[k] && commands_[k].tick != tick_) return false;
  }
  return true;
}

void SimNode::noteAnswered(double now) {
  if (resent_) return;  // only ticks answered without loss
  const double took = now - tickSent_;
  answerTime_ = answerTime_ < 0.0 ? took : 0.9 * answerTime_ + 0.1 * took;
}

bool SimNode::lockstepReady() const {
  if (waitsForObjectives(net::nowSeconds()) || !everyCommandIn()) return false;
  bool anyPresent = false, anyAnswer = false;
  for (int i = 0; i < agents_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    anyPresent = anyPresent || present_[k];
    anyAnswer = anyAnswer || commands_[k].tick == tick_;
  }
  // Every agent absent: wait for one to answer (at most the deadline), or lockstep would run
  // ahead of the whole team and no agent could answer a tick in time to rejoin.
  return anyPresent || anyAnswer;
}

void SimNode::start() {
  if (resumedAt_ < 0)  // resumed: the keyframe's presence
    for (int i = 0; i < agents_; ++i)
      present_[static_cast<std::size_t>(i)] = ready_[static_cast<std::size_t>(i)];
  phase_ = Phase::kRunning;
  runStart_ = net::nowSeconds();
  if (measuredPoses_) {  // tick 0's poses; a robot without one is not expected in step 0
    takeMeasured(tick_, runStart_);
    for (int i = 0; i < agents_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      present_[k] = present_[k] && poseTick_[k] == tick_;
    }
  }
  nextStepAt_ = runStart_ + dt_ / options_.rtf;
  if (!options_.quiet)
    std::fprintf(
        stderr, "cov-sim: %s, %d agents, %lld steps, %s, mission \"%s\", seed %llu\n",
        scenario_.name.c_str(), agents_, static_cast<long long>(total_),
        (net::modeName(options_.mode) + (measuredPoses_ ? ", measured poses" : "")).c_str(),
        options_.mission.c_str(), static_cast<unsigned long long>(seed_));
  publishStatus(status_t::RUNNING);
  publishMetrics();
  publishTick();
}

double SimNode::idleFor() const {
  if (phase_ == Phase::kRunning && options_.mode == net::Mode::kRealtime)
    return std::min(std::max(0.0, nextStepAt_ - net::nowSeconds()),
                    resend_.waitFor(net::nowSeconds()));
  const double now = net::nowSeconds();
  if (phase_ == Phase::kDone)
    return std::min(resend_.waitFor(now), std::max(0.0, runEnd_ + lingerFor() - now));
  if (phase_ != Phase::kWaiting) return std::min(0.05, resend_.waitFor(now));
  return 0.01;  // waiting for the team: its READY statuses come every 0.05 s
}

bool SimNode::done() const {
  return phase_ == Phase::kDone && net::nowSeconds() - runEnd_ >= lingerFor();
}

double SimNode::lingerFor() const {
  // Half the others' (they linger `drain` from when they see the end, later than ours): the
  // team's processes end after cov-sim, as cov-launch expects.
  return 0.5 * options_.drain;
}

void SimNode::poll() {
  const double now = net::nowSeconds();
  if (phase_ == Phase::kDone) {
    // The last tick may be lost too: sent again a few times while we linger to answer
    // repair requests (docs/ARCHITECTURE.md "Repair").
    if (resend_.due(now))
      if (auto* s = sentTicks_.find(0, tick_)) sendTick(s->msg);
    return;
  }
  const double beat = phase_ == Phase::kWaiting ? net::kHeartbeatWaiting : net::kHeartbeatRunning;
  if (now - lastHeartbeat_ >= beat)
    publishStatus(phase_ == Phase::kWaiting ? status_t::STARTING : status_t::RUNNING);

  if (phase_ == Phase::kWaiting && teamTick_ >= 0) {
    // Resuming: ask the coordinator for its map until a keyframe newer than the first request
    // is whole (onTile).
    if (now - lastRequest_ >= net::kKeyframeRequestEvery) {
      if (requestedAt_ == 0) requestedAt_ = net::nowUtime();
      lastRequest_ = now;
      endpoint_.requestKeyframe(-1);
    }
    if (now - created_ > options_.startTimeout)
      throw std::runtime_error("cov-sim: the team runs at tick " + std::to_string(teamTick_) +
                               " but no keyframe of cov-coordinator came in " +
                               std::to_string(options_.startTimeout) + " s");
    return;
  }
  if (phase_ == Phase::kWaiting) {
    bool all = coordinatorReady_ && everyPoseIn();
    for (int i = 0; i < agents_; ++i)
      all = all && (ready_[static_cast<std::size_t>(i)] || late_[static_cast<std::size_t>(i)]);
    if (all) {
      start();
    } else if (now - created_ > options_.startTimeout) {
      if (!coordinatorReady_)
        throw std::runtime_error("cov-sim: no cov-coordinator ready after " +
                                 std::to_string(options_.startTimeout) + " s");
      std::fprintf(stderr, "cov-sim: warning: starting without the agents that are not ready%s\n",
                   everyPoseIn() ? "" : " and the robots without a measured pose");
      start();
    }
    return;
  }
  // An answer of the tick is missing (the tick, a command or, lockstep, the objectives were
  // lost): send the tick again; whoever answered it answers again (docs/ARCHITECTURE.md
  // "Repair"). Realtime too, so that the step is taken with the command of this tick.
  if (resend_.due(now)) {
    if (auto* s = sentTicks_.find(0, tick_)) {
      s->sentAt = now;
      sendTick(s->msg);
      resent_ = true;
      ++repair_.resends;
    }
  }
  if (options_.mode == net::Mode::kLockstep) {
    if (now - waitFrom_ > options_.deadline) {
      if (waitsForObjectives(now)) {
        // The objectives' deadline first. The agents wait as long for the same objectives
        // (from when they got the tick), then decide: they get a deadline of their own after
        // it, instead of all being found absent together.
        std::fprintf(stderr, "cov-sim: warning: no objectives for tick %lld\n",
                     static_cast<long long>(tick_));
        objectivesGivenUp_ = tick_;
        waitFrom_ = now;
        if (lockstepReady()) step();
        return;
      }
      // The deadline: whoever has not answered is absent for this step (held still).
      for (int i = 0; i < agents_; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (present_[k] && commands_[k].tick != tick_) {
          present_[k] = false;
          ++absentEvents_;
          std::fprintf(stderr, "cov-sim: agent %d missed the deadline of tick %lld: absent\n", i,
                       static_cast<long long>(tick_));
        }
      }
      step();
    }
    return;
  }
  // Realtime: every dt/rtf, with what each agent last commanded. The clock starts once every
  // replica has tick 0 (or the deadline passed): a tick 0 lost by every replica would leave
  // none with a map for the others to sync from (docs/ARCHITECTURE.md "Realtime").
  if (tick_ == 0 && resumedAt_ < 0 && !startAnswered(now) && now - runStart_ < options_.deadline) {
    nextStepAt_ = now + dt_ / options_.rtf;
    return;
  }
  while (phase_ == Phase::kRunning && now >= nextStepAt_) {
    for (int i = 0; i < agents_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      // Measured: only with a fresh pose at this tick (takeMeasured).
      present_[k] = commands_[k].have && now - commands_[k].wall <= options_.deadline &&
                    (!measuredPoses_ || poseTick_[k] == tick_);
    }
    step();
    nextStepAt_ += dt_ / options_.rtf;
    if (now - nextStepAt_ > 1.0) nextStepAt_ = now;  // far behind: do not race to catch up
  }
}

void SimNode::step() {
  // Each agent's action over [t, t + dt] at its true position, from the true map at t (the
  // deposit of AgentController::decide, with the commanded K); then the exact step of eq. (1):
  // decay, then every deposit in agent order (Mission::step).
  double powerSum = 0.0;
  contributors_.clear();
  const bool lockstep = options_.mode == net::Mode::kLockstep;
  for (int i = 0; i < agents_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Held& h = commands_[k];
    const bool active = lockstep ? (h.tick == tick_) : present_[k];
    present_[k] = active;
    if (active && h.tick != tick_) ++staleCommands_;  // realtime: the command of an older tick
    if (!active) {
      velocity_[k] = Vec2(0, 0);
      base_[k] = BaseCommand{};
      continue;
    }
    static_cast<CommandedPower*>(commanded_[k])->set(h.decision.power);
    const AgentDecision& d = truth_[k].decide(map_, poses_[k], std::nullopt, dt_);
    powerSum += d.power;  // the commanded K (0 off the domain, as the agent's own)
    // The base within its limits, whatever was sent (Kinematics::bounded).
    velocity_[k] = kinematics_[k].bounded(h.decision.motion.u);
    base_[k] = kinematics_[k].bounded(h.decision.base);
    avoidanceActive_ += h.decision.motion.avoiding ? 1 : 0;
    contributors_.push_back(i);
  }
  // Step times t_k = k·dt, exact (CoverageMap::advanceTo), as Mission counts them.
  map_.advanceTo(static_cast<double>(tick_ + 1) * dt_);
  for (int i : contributors_) map_.applyPatch(truth_[static_cast<std::size_t>(i)].deposit());
  if (measuredPoses_) {
    takeMeasured(tick_ + 1, net::nowSeconds());  // where the robots are, not where they went
  } else {
    for (int i : contributors_) {
      const auto k = static_cast<std::size_t>(i);
      const Kinematics& kin = kinematics_[k];
      poses_[k] = kin.step(poses_[k], velocity_[k], base_[k], dt_);  // as Mission::step
      pathLengths_[k] += kin.distance(velocity_[k], base_[k], dt_);
      if (kin.unicycle())
        velocity_[k] = base_[k].v * Vec2(std::cos(poses_[k].theta), std::sin(poses_[k].theta));
    }
  }
  // Every robot's body after the step, as Mission counts it: O((2r/h + 3)²) cells per agent,
  // with obstacles only.
  for (int i = 0; i < agents_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (overlapsObstacle(map_.domain(), poses_[k].p, truth_[k].bodyRadius())) ++obstacleIncursions_;
  }
  minSeparation_ = std::min(minSeparation_, closestPair(poses_));
  if (lockstep) noteAnswered(net::nowSeconds());
  ++tick_;
  metrics_.record(map_, powerSum / static_cast<double>(agents_), objectiveCount_);
  publishMetrics();
  publishTick();
  if (tick_ >= total_) {
    phase_ = Phase::kDone;
    runEnd_ = net::nowSeconds();
  }
}

void SimNode::publishTick() {
  tick_t& m = tickMsg_;
  m.tick = tick_;
  m.t = map_.time();
  m.total_ticks = total_;
  for (int i = 0; i < agents_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    pose_t& p = m.poses[k];
    p.agent = i;
    // Measured: a stale pose keeps the tick it was taken at (before any, tick 0's).
    const std::int64_t at = measuredPoses_ ? std::max<std::int64_t>(poseTick_[k], 0) : tick_;
    p.tick = at;
    p.t = at == tick_ ? m.t : static_cast<double>(at) * dt_;
    p.x = poses_[k].p.x();
    p.y = poses_[k].p.y();
    p.vx = velocity_[k].x();
    p.vy = velocity_[k].y();
    p.theta = poses_[k].theta;
    p.path_length = pathLengths_[k];
    p.present = present_[k] && (!measuredPoses_ || poseTick_[k] == tick_);
    p.mission = endpoint_.mission();
    p.sender = endpoint_.sender();
  }
  m.contributors = contributors_;
  m.n_contributors = static_cast<std::int32_t>(contributors_.size());
  tickSent_ = net::nowSeconds();
  waitFrom_ = tickSent_;
  sendTick(m);
  sentTicks_.put(0, m.tick, m, tickSent_);
  resent_ = false;
  // Sent again while a command of it is missing; the last tick, which nobody answers, while
  // we linger (a replica that lost it would end a step short of the others).
  resend_.start(tickSent_, resendAfter());
}

void SimNode::sendTick(tick_t& m) {
  endpoint_.stamp(net::kTickChannel, m);
  for (auto& p : m.poses) {  // each pose carries its tick's header (pose_t.lcm)
    p.utime = m.utime;
    p.seq = m.seq;
    p.boot = m.boot;
  }
  endpoint_.send(net::kTickChannel, m);
}

double SimNode::resendAfter() const {
  // 1.5 times the usual answer time, within [0.3 ms, 20 ms]: soon after an answer is overdue,
  // rarely for one that is merely slow (an objective tick runs Algorithm 1). Realtime: within
  // a quarter of a step, so that the answer comes before the step is taken.
  const double cap = options_.mode == net::Mode::kRealtime ? 0.25 * dt_ / options_.rtf : 2e-2;
  if (answerTime_ < 0.0) return cap;
  return std::clamp(1.5 * answerTime_, std::min(3e-4, cap), cap);
}

void SimNode::publishMetrics() {
  const MetricsSample& s = metrics_.last();
  metrics_t& m = metricsMsg_;
  m.tick = tick_;
  m.total_ticks = total_;
  const bool sampled = static_cast<std::size_t>(tick_) % sampleSteps_ == 0 || tick_ == total_;
  net::toMessage(s, sampled ? std::optional<BoxStats>(coverageDistribution(map_)) : std::nullopt,
                 m);
  m.power = powerName_;
  m.seed = static_cast<std::int64_t>(seed_);
  m.min_separation = std::isfinite(minSeparation_) ? minSeparation_ : -1.0;  // -1: one robot
  m.avoidance_active = avoidanceActive_;
  m.obstacle_incursions = obstacleIncursions_;
  m.path_length = pathLengths_;
  m.present.assign(present_.begin(), present_.end());
  endpoint_.publish(net::kMetricsChannel, m);
  // A copy into a slot whose vectors have the team's size after the first lap: no allocation.
  metricsRing_.put(0, tick_, m, net::nowSeconds());
}

void SimNode::publishStatus(std::int8_t state) {
  endpoint_.publishStatus(net::kSimName, -1, state, tick_);
  lastHeartbeat_ = net::nowSeconds();
}

double SimNode::ticksPerSecond() const {
  const double end = phase_ == Phase::kDone ? runEnd_ : net::nowSeconds();
  const std::int64_t ticks = tick_ - std::max<std::int64_t>(resumedAt_, 0);  // this run's
  return end > runStart_ && runStart_ > 0.0 ? static_cast<double>(ticks) / (end - runStart_) : 0.0;
}

void SimNode::finish(bool interrupted) {
  publishStatus(interrupted ? status_t::STOPPED : status_t::DONE);
  if (!options_.dumpMap.empty()) net::writeMapFile(options_.dumpMap, map_);
  const double med = latencies_.quantile(0.5), p99 = latencies_.quantile(0.99);
  std::fprintf(stderr,
               "cov-sim: %s at tick %lld/%lld, %.1f ticks/s, rms error %.17g, min separation "
               "%.17g, avoidance active %lld, absent events %lld, stale commands %lld, metrics "
               "repaired %lld, pose->command latency median %.1f us p99 %.1f us (%llu)\n",
               interrupted ? "stopped" : "done", static_cast<long long>(tick_),
               static_cast<long long>(total_), ticksPerSecond(), metrics_.last().rmsError,
               minSeparation_, static_cast<long long>(avoidanceActive_),
               static_cast<long long>(absentEvents_), static_cast<long long>(staleCommands_),
               static_cast<long long>(metricsRepaired_), med * 1e6, p99 * 1e6,
               static_cast<unsigned long long>(latencies_.seen()));
  std::fprintf(stderr, "cov-sim: repair: %s\n", repair_.line().c_str());
  if (measuredPoses_) {
    const MeasuredCounters& c = measuredCounts_;
    std::fprintf(stderr,
                 "cov-sim: measured poses: taken %lld, off the domain %lld, lost %lld, stale "
                 "%lld\n",
                 static_cast<long long>(c.taken), static_cast<long long>(c.offDomain),
                 static_cast<long long>(c.lost), static_cast<long long>(c.stale));
    for (int i = 0; i < agents_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      std::fprintf(stderr,
                   "cov-sim: robot %d: last pose %.17g %.17g %.17g of tick %lld, pose_t seq %lld "
                   "of %s\n",
                   i, poses_[k].p.x(), poses_[k].p.y(), poses_[k].theta,
                   static_cast<long long>(poseTick_[k]), static_cast<long long>(poseSeq_[k]),
                   net::robotName(i).c_str());
    }
  }
  std::fprintf(stderr, "cov-sim: counters: %s\n", endpoint_.counters().line().c_str());
}

}  // namespace cov
