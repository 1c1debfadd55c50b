#include <cov/net/Channels.h>
#include <cov/net/Clock.h>
#include <cov/net/ProcessNames.h>
#include <cov/net/ReplicaNode.h>

#include <cstdio>

namespace cov::net {

ReplicaNode::ReplicaNode(lcm::LCM& lcm, const Scenario& scenario, const NodeOptions& options,
                         Identity identity)
    : scenario_(scenario),
      options_(options),
      identity_(std::move(identity)),
      endpoint_(lcm, options.mission, identity_.sender, options.queueCapacity),
      replica_(scenario.buildDomain(), scenario.A, scenario.B, scenario.dt, scenario.agentCount(),
               options.mode),
      window_(TickWindow::of(options, scenario.dt)) {
  limits_ = messageLimits(scenario, replica_.map().domain());
  endpoint_.subscribe<tick_t>(kTickChannel, &ReplicaNode::onTick, this, [this](const tick_t& m) {
    return isValid(m, limits_) && window_.admitsTick(m.tick, nowSeconds());
  });
  endpoint_.subscribe<coverage_delta_t>(kDeltaChannel, &ReplicaNode::onDelta, this,
                                        inWindow<coverage_delta_t>());
  endpoint_.subscribe<status_t>(kStatusChannel, &ReplicaNode::onStatus, this, limits_);
}

bool ReplicaNode::onLoss(const tick_t&) { return false; }

void ReplicaNode::onLastTick(const tick_t&) {}

void ReplicaNode::onTick(const tick_t& m) {
  if (!life_.isStarted()) {
    life_.started();
    onFirstTick(m);
  }
  window_.reached(m.tick, nowSeconds());
  ticks_.push_back(m);
  process();
}

void ReplicaNode::onDelta(const coverage_delta_t& m) {
  if (m.agent == identity_.agent) return;  // its own deposit is added locally
  replica_.addDelta(m);
  if (life_.ended())
    replica_.applyDue();
  else
    process();
}

void ReplicaNode::onStatus(const status_t& m) {
  // A user's stop ends the mission; cov-sim's DONE only near this replica's own end (a
  // replica still catching up), never mid-mission (docs/ARCHITECTURE.md "The end").
  if (m.sender != kSimName) return;
  const bool nearEnd = window_.position() >= limits_.totalTicks - kTicksAhead;
  if (m.state == status_t::STOPPED || (m.state == status_t::DONE && nearEnd))
    life_.end(nowSeconds());
}

void ReplicaNode::process() {
  while (!ticks_.empty()) {
    const tick_t& m = ticks_.front();
    if (!replica_.synced() || m.tick < replica_.tick()) {
      ticks_.pop_front();  // before the keyframe the replica waits for, or stale
      continue;
    }
    // Lockstep: wait for the previous step's deltas, at most the deadline (then the delta
    // was lost on the bus: go on without it, counted).
    if (!replica_.advanceTo(
            m, life_.forcingEnd() || deltaWait_.expired(m.tick, nowSeconds(), options_.deadline)))
      return;
    if (replica_.takeLoss() && onLoss(m)) {
      ticks_.pop_front();
      continue;
    }
    if (m.tick >= limits_.totalTicks) {  // the receiver's own scenario ends the mission
      onLastTick(m);
      ticks_.clear();
      life_.end(nowSeconds());
      return;
    }
    if (!onStep(m)) return;
    ticks_.pop_front();
  }
}

void ReplicaNode::poll() {
  const double now = nowSeconds();
  if (!ticks_.empty() && !life_.ended()) process();  // a wait may have run out
  if (life_.heartbeatDue(now))
    publishStatus(life_.isStarted() ? status_t::RUNNING : status_t::READY);
  // Lockstep waits (deltas of a step, objectives of a tick) end after the deadline: what has
  // not come by then was lost on the bus, counted.
  const bool atEnd = replica_.tick() >= static_cast<std::int64_t>(scenario_.steps());
  if (life_.finish(
          now, atEnd, [this] { process(); }, [this] { replica_.applyDue(); }))
    done_ = true;
}

void ReplicaNode::publishStatus(std::int8_t state) {
  endpoint_.publishStatus(identity_.process, identity_.agent, state, replica_.tick());
  life_.heartbeatSent(nowSeconds());
}

void ReplicaNode::finish(bool interrupted) {
  publishStatus(interrupted ? status_t::STOPPED : status_t::DONE);
  if (!options_.dumpMap.empty()) writeMapFile(options_.dumpMap, replica_.map());
  printSummary(interrupted);
  std::fprintf(stderr, "%s: counters: %s\n", identity_.sender.c_str(),
               endpoint_.counters().line().c_str());
}

}  // namespace cov::net
