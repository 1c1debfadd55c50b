#include <cov/net/Channels.h>
#include <cov/net/Clock.h>
#include <cov/net/ProcessNames.h>
#include <cov/net/ReplicaNode.h>

#include <algorithm>
#include <cstdio>

namespace cov::net {

namespace {
// A keyframe published less than this after we started listening may lack a delta sent just
// before we listened (still on its way to the keeper) [µs]: the bus latency, with margin.
constexpr std::int64_t kKeyframeGuard = 20000;
// Ticks an unsynced replica keeps for when its keyframe comes (the newest; at 200 ticks per
// wall second, more than a second of them): lockstep then steps on from the keyframe's tick
// without a gap.
constexpr std::size_t kUnsyncedTicksKept = 256;
}  // namespace

ReplicaNode::ReplicaNode(lcm::LCM& lcm, const Scenario& scenario, const NodeOptions& options,
                         Identity identity)
    : scenario_(scenario),
      options_(options),
      identity_(std::move(identity)),
      endpoint_(lcm, options.mission, identity_.sender, options.queueCapacity, options.key),
      replica_(scenario.buildDomain(), scenario.A, scenario.B, scenario.dt, scenario.agentCount(),
               options.mode),
      window_(TickWindow::of(options, scenario.dt)),
      keyframeNotBefore_(nowUtime() + kKeyframeGuard),
      simSeen_(nowSeconds()),
      tickHeard_(nowSeconds()),
      coordinatorSeen_(nowSeconds()) {
  limits_ = messageLimits(scenario, replica_.map().domain());
  poses_.resize(static_cast<std::size_t>(scenario.agentCount()));
  for (std::size_t i = 0; i < poses_.size(); ++i) poses_[i].agent = static_cast<std::int32_t>(i);
  newest_.tick = -1;
  endpoint_.subscribe<tick_t>(kTickChannel, &ReplicaNode::onTick, this, [this](const tick_t& m) {
    return isValid(m, limits_) && window_.admitsTick(m.tick, nowSeconds());
  });
  endpoint_.subscribe<coverage_delta_t>(kDeltaChannel, &ReplicaNode::onDelta, this,
                                        inWindow<coverage_delta_t>());
  endpoint_.subscribe<status_t>(kStatusChannel, &ReplicaNode::onStatus, this, limits_);
  endpoint_.subscribe<map_tile_t>(kMapTileChannel, &ReplicaNode::onTile, this,
                                  inWindow<map_tile_t>());
  endpoint_.subscribe<repair_t>(kRepairChannel, &ReplicaNode::onRepair, this, limits_);
  request_.mission = options_.mission;
}

bool ReplicaNode::onLoss(const tick_t&) { return false; }

void ReplicaNode::onLastTick(const tick_t&) {}

void ReplicaNode::onRepeatedTick(const tick_t&) {}

void ReplicaNode::onDeltaHeard(const coverage_delta_t&) {}

void ReplicaNode::onPoll(double) {}

void ReplicaNode::answerRepair(const repair_t&) {}

void ReplicaNode::onTick(const tick_t& m) {
  simSeen_.heard(nowSeconds());
  tickHeard_ = nowSeconds();
  if (simSilentSaid_) {
    simSilentSaid_ = false;
    std::fprintf(stderr, "%s: cov-sim is back (tick %lld): carrying on\n", identity_.sender.c_str(),
                 static_cast<long long>(m.tick));
  }
  // The newest tick seen; one asked for or sent again is older (same team size every time:
  // no allocation after the first).
  const std::int64_t before = newest_.tick;
  if (m.tick > before) newest_ = m;
  if (!life_.isStarted()) {
    life_.started();
    firstTickTime_ = m.t;
    keyframeFromTick_ = m.tick;
    onFirstTick(m);
  }
  window_.reached(m.tick, nowSeconds());
  // docs/ARCHITECTURE.md "Repair": a tick comes again when cov-sim sends it again (an answer
  // of it was lost) or on a request; one missed on the bus fills its place in the queue.
  const auto at = std::lower_bound(ticks_.begin(), ticks_.end(), m.tick,
                                   [](const tick_t& q, std::int64_t k) { return q.tick < k; });
  const bool queued = at != ticks_.end() && at->tick == m.tick;
  if (queued || (m.tick <= before && replica_.synced() && m.tick <= replica_.tick())) {
    ++repair_.duplicates;
    onRepeatedTick(m);
    if (queued) process();
    return;
  }
  if (m.tick < before) ++repair_.repaired;  // a tick asked for, or sent again
  ticks_.insert(at, m);
  process();
}

void ReplicaNode::onDelta(const coverage_delta_t& m) {
  if (m.agent == identity_.agent) return;  // its own deposit is added locally
  onDeltaHeard(m);
  const double now = nowSeconds();
  noteMissing(replica_.addDelta(m, now), now);
  if (life_.ended())
    replica_.applyDue();
  else
    process();
}

void ReplicaNode::onStatus(const status_t& m) {
  const double now = nowSeconds();
  if (m.sender == kCoordinatorName) coordinatorSeen_.heard(now);
  // Realtime: a peer's last delta, lost with nothing after it to tell (a tail loss).
  if (options_.mode == Mode::kRealtime && m.process == kAgentProcess && m.agent >= 0 &&
      m.agent != identity_.agent && m.last_delta >= 0) {
    noteMissing(replica_.expect(m.agent, m.last_delta, now), now);
  }
  // A user's stop ends the mission; cov-sim's DONE only near this replica's own end (a
  // replica still catching up), never mid-mission (docs/ARCHITECTURE.md "The end").
  if (m.sender != kSimName) return;
  simSeen_.heard(now);
  const bool nearEnd = window_.position() >= limits_.totalTicks - kTicksAhead;
  if (m.state == status_t::STOPPED || (m.state == status_t::DONE && nearEnd)) endMission(now);
}

void ReplicaNode::onTile(const map_tile_t& m) {
  if (m.sender == kCoordinatorName) coordinatorSeen_.heard(nowSeconds());
  // Keyframes published before we listened may miss deltas we never saw: wait for a newer one.
  // So may a keyframe of a tick before the first we saw (or the one we lost at): the deltas
  // of the steps between were sent before we listened (or lost), and are not in its map.
  if (m.tick < keyframeFromTick_ || !replica_.addTile(m, keyframeNotBefore_)) return;
  const KeyframeAssembly& kf = replica_.lastKeyframe();
  poses_ = kf.poses();
  std::fprintf(stderr,
               "%s: synced from keyframe %lld of %s at t = %.17g (first tick seen at t = %.17g, "
               "%.6g time units later)\n",
               identity_.sender.c_str(), static_cast<long long>(kf.number()), kf.sender().c_str(),
               kf.time(), firstTickTime_, kf.time() - firstTickTime_);
  process();
}

void ReplicaNode::onRepair(const repair_t& m) {
  if (m.kind == repair_t::TICK || m.kind == repair_t::DELTA) {
    if (m.sender != identity_.sender) answerRepair(m);
    return;
  }
  // A process that lacks a map asks for ours (docs/ARCHITECTURE.md "Restarts"): answered at
  // most every kKeyframeAnswerEvery, so that a burst of requests costs one keyframe.
  if (m.kind != repair_t::KEYFRAME || m.agent != identity_.agent || !replica_.synced()) return;
  const double now = nowSeconds();
  if (now - lastAnswer_ < kKeyframeAnswerEvery) return;
  lastAnswer_ = now;
  publishKeyframe();
}

void ReplicaNode::publishKeyframe() {
  const std::int64_t k = replica_.tick();
  if (k != keyframeTick_) {
    keyframeTick_ = k;
    keyframesAtTick_ = 0;
  }
  if (keyframesAtTick_ >= kKeyframesPerTick) return;  // this tick's numbers are used up
  const std::int64_t number = keyframeNumber(k, keyframesAtTick_++);
  for (map_tile_t& t : replica_.keyframe(number, options_.tileSize, poses_))
    endpoint_.publish(kMapTileChannel, t);
  ++keyframes_;
}

void ReplicaNode::desync() {
  replica_.desync();
  keyframeNotBefore_ = nowUtime() + kKeyframeGuard;
  keyframeFromTick_ = newest_.tick;
}

void ReplicaNode::requestKeyframe(double now) {
  lastRequest_ = now;
  request_.ticks.clear();
  sendRequest(repair_t::KEYFRAME, keyframeSource());
}

void ReplicaNode::endMission(double now) {
  if (life_.ended()) return;
  life_.end(now);
  publishStatus(status_t::RUNNING);
  // It tells the others of our last delta (a tail loss): lost, it would leave them without
  // it, so it goes again a few times while we linger (docs/ARCHITECTURE.md "Repair").
  endStatus_.start(now, kRepairGrace);
}

RepairCounters ReplicaNode::repair() const {
  RepairCounters r = repair_;
  r.repaired += replica_.repaired();
  r.duplicates += replica_.duplicates();
  return r;
}

void ReplicaNode::noteMissing(bool newlyMarked, double now) {
  if (newlyMarked) missingAsk_.stop();  // a new loss: ask soon (after the grace)
  if (replica_.missingCount() > 0) askMissing(now);
}

void ReplicaNode::askMissing(double now) {
  if (replica_.missingCount() == 0) {
    missingAsk_.stop();
    return;
  }
  if (!missingAsk_.active()) missingAsk_.start(now, kRepairGrace);
  if (!missingAsk_.due(now)) return;
  // One request per owner with its missing steps (the coordinator answers a repeat).
  givenUp_.clear();
  int agent = -1;
  request_.ticks.clear();
  replica_.forEachMissing([&](int a, std::int64_t step, double since) {
    if (now - since > options_.deadline) {
      givenUp_.emplace_back(a, step);
      return;
    }
    if (a != agent) {
      if (!request_.ticks.empty()) sendRequest(repair_t::DELTA, agent);
      agent = a;
    }
    if (request_.ticks.size() < static_cast<std::size_t>(kMaxRepairTicks))
      request_.ticks.push_back(step);
  });
  if (!request_.ticks.empty()) sendRequest(repair_t::DELTA, agent);
  for (const auto& [a, step] : givenUp_) replica_.giveUp(a, step);
  if (replica_.missingCount() == 0) missingAsk_.stop();
}

void ReplicaNode::sendRequest(std::int8_t kind, int agent) {
  request_.kind = kind;
  request_.agent = agent;
  request_.n = static_cast<std::int32_t>(request_.ticks.size());
  endpoint_.publish(kRepairChannel, request_);
  request_.ticks.clear();
  ++repair_.requests;
}

void ReplicaNode::process() {
  const bool lockstep = options_.mode == Mode::kLockstep;
  while (!ticks_.empty()) {
    if (!replica_.synced()) {
      // Keep the newest ticks for when the keyframe comes: the node goes on from its tick.
      while (ticks_.size() > kUnsyncedTicksKept) ticks_.pop_front();
      return;
    }
    const tick_t& m = ticks_.front();
    if (m.tick < replica_.tick()) {
      ticks_.pop_front();  // before the keyframe the replica synced from, or stale
      continue;
    }
    const double now = nowSeconds();
    // Lockstep: a tick missed on the bus is asked for, until the deadline; past it the gap is
    // taken as a loss (MapReplica::advanceTo). A gap wider than cov-sim's ring of ticks (we
    // were absent) cannot be filled: at once.
    if (lockstep && m.tick > replica_.tick() + 1 && !life_.forcingEnd() &&
        m.tick - replica_.tick() <= static_cast<std::int64_t>(repairWindowSteps(scenario_.dt)) &&
        !tickWait_.expired(replica_.tick() + 1, now, options_.deadline)) {
      askTicks(m, now);
      return;
    }
    tickAsk_.stop();
    // Lockstep: wait for the previous step's deltas, asking their owners for those missing,
    // at most the deadline (then they were lost for good: go on without them, counted).
    const std::int64_t missingBefore = replica_.missingDeltas();
    if (!replica_.advanceTo(
            m, life_.forcingEnd() || deltaWait_.expired(m.tick, now, options_.deadline))) {
      askDeltas(m, now);
      return;
    }
    if (deltaAskTick_ == m.tick) {
      repair_.repaired +=
          static_cast<std::int64_t>(deltaAsked_) - (replica_.missingDeltas() - missingBefore);
      deltaAskTick_ = -1;
      deltaAsked_ = 0;
    }
    deltaAsk_.stop();
    poses_ = m.poses;
    if (replica_.takeLoss() && onLoss(m)) {
      ticks_.pop_front();
      continue;
    }
    if (m.tick >= limits_.totalTicks) {  // the receiver's own scenario ends the mission
      onLastTick(m);
      ticks_.clear();
      endMission(nowSeconds());
      return;
    }
    if (!onStep(m)) return;
    ticks_.pop_front();
  }
}

void ReplicaNode::askDeltas(const tick_t& m, double now) {
  if (deltaAskTick_ != m.tick) {
    deltaAskTick_ = m.tick;
    deltaAsked_ = 0;
    deltaAsk_.start(now, kRepairGrace);
  }
  if (!deltaAsk_.due(now)) return;
  // One request per owner: it answers from its ring (the coordinator too, on a repeat).
  replica_.missingContributors(m, missing_);
  deltaAsked_ = std::max(deltaAsked_, missing_.size());
  for (int agent : missing_) sendRequest(repair_t::DELTA, agent, replica_.tick(), replica_.tick());
}

void ReplicaNode::askTicks(const tick_t& m, double now) {
  const std::int64_t first = replica_.tick() + 1;
  if (tickAskFirst_ != first) {
    tickAskFirst_ = first;
    tickAsk_.start(now, kRepairGrace);
  }
  if (tickAsk_.due(now))
    sendRequest(repair_t::TICK, -1, first, std::min(m.tick - 1, first + kMaxRepairTicks - 1));
}

void ReplicaNode::sendRequest(std::int8_t kind, int agent, std::int64_t first, std::int64_t last) {
  request_.ticks.clear();
  for (std::int64_t k = first; k <= last; ++k) request_.ticks.push_back(k);
  sendRequest(kind, agent);
}

double ReplicaNode::idleFor() const {
  const double now = nowSeconds();
  return std::min({0.05, deltaAsk_.waitFor(now), tickAsk_.waitFor(now), missingAsk_.waitFor(now),
                   endStatus_.waitFor(now)});
}

void ReplicaNode::poll() {
  const double now = nowSeconds();
  if (!ticks_.empty() && !life_.ended()) process();  // a wait may have run out
  askMissing(now);
  if (life_.heartbeatDue(now) || (life_.ended() && endStatus_.due(now)))
    publishStatus(life_.isStarted() ? status_t::RUNNING : status_t::READY);
  // Unsynced: ask for a keyframe once the guard has passed, and again until one comes.
  if (life_.isStarted() && !life_.ended() && !replica_.synced() &&
      nowUtime() >= keyframeNotBefore_ && now - lastRequest_ >= kKeyframeRequestEvery)
    requestKeyframe(now);
  if (life_.isStarted() && !life_.ended() && !simSilentSaid_ && simSeen_.gone(now)) {
    simSilentSaid_ = true;
    std::fprintf(
        stderr, "%s: cov-sim silent for %.1f s: holding still at tick %lld until it is back\n",
        identity_.sender.c_str(), simSeen_.silentFor(now), static_cast<long long>(replica_.tick()));
  }
  if (life_.isStarted() && !life_.ended()) onPoll(now);
  // Lockstep waits (deltas of a step, objectives of a tick) end after the deadline: what has
  // not come by then was lost on the bus, counted.
  const bool atEnd = replica_.tick() >= static_cast<std::int64_t>(scenario_.steps());
  if (life_.finish(
          now, atEnd, replica_.missingCount() > 0, [this] { process(); },
          [this] { replica_.applyDue(); })) {
    replica_.giveUpAll();  // what the drain did not bring is lost to this copy, counted
    done_ = true;
  }
}

void ReplicaNode::publishStatus(std::int8_t state) {
  endpoint_.publishStatus(identity_.process, identity_.agent, state, replica_.tick(),
                          lastDeltaSent_);
  life_.heartbeatSent(nowSeconds());
}

void ReplicaNode::finish(bool interrupted) {
  publishStatus(interrupted ? status_t::STOPPED : status_t::DONE);
  if (!options_.dumpMap.empty()) writeMapFile(options_.dumpMap, replica_.map());
  printSummary(interrupted);
  std::fprintf(stderr, "%s: repair: %s\n", identity_.sender.c_str(), repair().line().c_str());
  std::fprintf(stderr, "%s: counters: %s\n", identity_.sender.c_str(),
               endpoint_.counters().line().c_str());
}

}  // namespace cov::net
