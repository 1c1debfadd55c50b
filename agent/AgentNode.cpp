#include "AgentNode.h"

#include <cov/mission/Team.h>
#include <cov/net/Channels.h>
#include <cov/net/Clock.h>
#include <cov/net/ProcessNames.h>

#include <cstdio>

namespace cov {

AgentNode::AgentNode(lcm::LCM& lcm, const Scenario& scenario, const net::NodeOptions& options)
    : ReplicaNode(lcm, scenario, options,
                  {net::kAgentProcess, options.agentId, net::agentName(options.agentId)}),
      id_(options.agentId),
      dt_(scenario.dt),
      periodSteps_(objectivePeriodSteps(scenario)),
      controller_(makeAgentController(scenario, options.agentId, options.power)),
      selector_(makeObjectiveSelector(scenario.objectives)),
      localAssignments_(static_cast<std::size_t>(scenario.agentCount())),
      kinematics_(teamKinematics(scenario)),
      positions_(static_cast<std::size_t>(scenario.agentCount()), Vec2(0, 0)),
      sent_(1, net::repairWindowSteps(scenario.dt)) {
  endpoint_.subscribe<objectives_t>(net::kObjectivesChannel, &AgentNode::onObjectives, this,
                                    inWindow<objectives_t>());
  if (scenario.safety.enabled()) safety_.emplace(scenario);
}

void AgentNode::onFirstTick(const tick_t& m) {
  if (m.tick == 0) {
    replica_.startEmpty();
    return;
  }
  lateStart_ = true;
  if (!options_.quiet)
    std::fprintf(stderr, "cov-agent-%d: first tick %lld (t = %g): asking for a keyframe\n", id_,
                 static_cast<long long>(m.tick), m.t);
}

void AgentNode::onObjectives(const objectives_t& m) {
  if (m.tick < objectivesTick_) return;
  objectivesTick_ = m.tick;
  coordinators_ = net::assignmentOf(m, id_);
  assignment_ = coordinators_;
  if (coordinatorGoneSaid_) {
    coordinatorGoneSaid_ = false;
    std::fprintf(stderr, "cov-agent-%d: objectives from cov-coordinator again (tick %lld)\n", id_,
                 static_cast<long long>(m.tick));
  }
  compareLocal();
  process();
}

bool AgentNode::onLoss(const tick_t& m) {
  // A delta (or a tick) was lost: our copy is wrong; rebuild it from a keyframe.
  std::fprintf(stderr,
               "cov-agent-%d: lost deltas before tick %lld: rebuilding the map from the next "
               "keyframe\n",
               id_, static_cast<long long>(m.tick));
  desync();
  ++resyncs_;
  return true;
}

void AgentNode::chooseLocally(const tick_t& m) {
  // Algorithm 1 and the assignment on our map and the tick's poses, as the coordinator runs
  // them (CoordinatorNode::publishObjectives): with the same map and the same history every
  // agent gets the coordinator's assignment. One update costs well under a millisecond on a
  // 100 × 100 grid, once per objective period.
  net::controlledPoints(m, kinematics_, positions_);
  selector_->update(replica_.map(), positions_, localAssignments_);
  localTick_ = m.tick;
  compareLocal();
}

void AgentNode::compareLocal() {
  if (localTick_ < 0 || localTick_ != objectivesTick_ || comparedTick_ == localTick_) return;
  comparedTick_ = localTick_;
  ++localCompared_;
  const ObjectiveAssignment& mine = localAssignments_[static_cast<std::size_t>(id_)];
  // The point is what the robot heads for; the objective ids are each selector's own labels
  // (a selector started later numbers its blobs from 0 again).
  if (mine.point == coordinators_.point) ++localAgreed_;
}

bool AgentNode::onStep(const tick_t& m) {
  if (queuedTicks() > 1) return true;  // a newer tick is waiting: this one is past (we were absent)
  // A tick already decided comes again only as a repeat (a re-sent tick, a resumed cov-sim),
  // which onRepeatedTick answers; not here.
  if (m.tick <= decidedTick_) return true;
  if (life_.ended()) return true;  // catching up after the end: nobody waits for a decision
  // Realtime: no move from a pose older than --pose-timeout (onPoll commands zero): a measured
  // pose keeps the tick it was taken at (docs/ROBOTS.md "The measured poses").
  if (options_.mode == net::Mode::kRealtime && poseLag(m) > options_.poseTimeout) return true;
  const bool objectiveTick = static_cast<std::size_t>(m.tick) % periodSteps_ == 0;
  if (objectiveTick && objectivesTick_ < m.tick) {
    if (coordinatorGone()) {
      // No coordinator: our own choice, the one it would have made from the same map.
      chooseLocally(m);
      if (!coordinatorGoneSaid_) {
        coordinatorGoneSaid_ = true;
        std::fprintf(stderr,
                     "cov-agent-%d: cov-coordinator gone (silent for %.1f s): choosing "
                     "objectives on my own map from tick %lld\n",
                     id_, net::kGoneAfter, static_cast<long long>(m.tick));
      }
      assignment_ = localAssignments_[static_cast<std::size_t>(id_)];
      ++localUsed_;
    } else if (options_.mode == net::Mode::kLockstep &&
               !objectivesWait_.expired(m.tick, net::nowSeconds(), options_.deadline)) {
      return false;
    }
  }
  decide(m);
  // With a coordinator, our own choice only keeps our selector's history in step with its
  // (for when it is gone): after the command, off the pose-to-command latency.
  if (objectiveTick && localTick_ < m.tick) chooseLocally(m);
  return true;
}

void AgentNode::decide(const tick_t& m) {
  // The stages of docs/ARCHITECTURE.md "One agent's step", as Mission::step runs them.
  const Pose pose = net::poseOf(m.poses[static_cast<std::size_t>(id_)]);
  controller_.decide(replica_.map(), pose, assignment_.point, dt_);
  if (safety_) {
    // Stage 2, the library call of Mission::step on the tick's poses: a pose's age is the
    // time from its tick to this one (docs/MODEL.md §9).
    net::controlledPoints(m, kinematics_, positions_);
    for (std::size_t i = 0; i < positions_.size(); ++i)
      safety_->see(i, positions_[i], static_cast<double>(m.tick - m.poses[i].tick) * dt_);
    avoidanceActive_ +=
        safety_->apply(static_cast<std::size_t>(id_), controller_, pose.theta, dt_).active;
  }
  controller_.guardWalls(replica_.map().domain(), pose, dt_,
                         safety_ ? safety_->planes() : PlaneSet{});
  const AgentDecision& d = controller_.last();
  controller_.drive(pose);
  decidedTick_ = m.tick;
  ++decisions_;
  const CoveragePatch& dep = controller_.deposit();
  for (double v : dep.increments) deposited_ += v;
  replica_.addDeposit(id_, m.tick, dep);
  // The delta before the command: once cov-sim counts us as a contributor of this step (on
  // the command), our delta is already on its way to every map copy.
  net::toMessage(dep, id_, m.tick, deltaMsg_, lastDeltaSent_);
  endpoint_.publish(net::kDeltaChannel, deltaMsg_);
  lastDeltaSent_ = m.tick;
  sent_.put(0, m.tick, deltaMsg_, net::nowSeconds());

  net::toMessage(d, assignment_, id_, m.tick, m.t, commandMsg_);
  commandMsg_.tick_utime = m.utime;
  endpoint_.publish(net::kCommandChannel, commandMsg_);
}

double AgentNode::poseLag(const tick_t& m) const {
  const pose_t& own = m.poses[static_cast<std::size_t>(id_)];
  return static_cast<double>(m.tick - own.tick) * dt_ / options_.rtf;
}

void AgentNode::onRepeatedTick(const tick_t& m) {
  // cov-sim lacks an answer of this tick (our command, or another's): send ours again. Not
  // the delta: a replica that lacks it asks for it (docs/ARCHITECTURE.md "Repair").
  if (m.tick != decidedTick_) return;
  commandMsg_.tick_utime = m.utime;
  endpoint_.publish(net::kCommandChannel, commandMsg_);
  ++repair_.answers;
}

void AgentNode::onPoll(double now) {
  // Realtime: a robot that no longer knows where it is stops (docs/ARCHITECTURE.md
  // "Realtime"): its own pose, the last tick, older than --pose-timeout gives zero speed and
  // power, again every timeout while it lasts. Lockstep has no wall clock: it waits.
  if (options_.mode != net::Mode::kRealtime || decidedTick_ < 0) return;
  const double age = tickAge(now) + (newestTick() ? poseLag(*newestTick()) : 0.0);
  if (age <= options_.poseTimeout) {
    if (stopSaid_)
      std::fprintf(stderr, "cov-agent-%d: a pose again (tick %lld): commanding again\n", id_,
                   static_cast<long long>(newestTick() ? newestTick()->tick : decidedTick_));
    stopSaid_ = false;
    stopSentAt_ = -1e300;
    return;
  }
  if (now - stopSentAt_ < options_.poseTimeout) return;
  stopSentAt_ = now;
  stopMsg_ = commandMsg_;  // the last command's tick and objective, nothing moving
  stopMsg_.ux = stopMsg_.uy = 0.0;
  stopMsg_.v = stopMsg_.omega = 0.0;
  stopMsg_.power = 0.0;
  endpoint_.publish(net::kCommandChannel, stopMsg_);
  ++stopCommands_;
  if (!stopSaid_)
    std::fprintf(stderr,
                 "cov-agent-%d: own pose %.2f s old (tick %lld), more than --pose-timeout %g s: "
                 "commanding zero speed and power\n",
                 id_, age, static_cast<long long>(decidedTick_), options_.poseTimeout);
  stopSaid_ = true;
}

void AgentNode::answerRepair(const repair_t& m) {
  if (m.kind != repair_t::DELTA || m.agent != id_) return;
  const double now = net::nowSeconds();
  for (std::int64_t k : m.ticks)
    if (auto* s = sent_.find(0, k); s && net::answerNow(*s, now)) {
      endpoint_.publish(net::kDeltaChannel, s->msg);
      ++repair_.answers;
    }
}

void AgentNode::printSummary(bool interrupted) const {
  std::fprintf(
      stderr,
      "cov-agent-%d: %s at tick %lld, %lld decisions, deposited %.6g, late start %s, "
      "map rms error %.6g, late deltas discarded %lld applied %lld missing %lld, resyncs %lld, "
      "avoidance active %lld, own objective points same as the coordinator's %lld of %lld, "
      "used %lld\n",
      id_, interrupted ? "stopped" : "done", static_cast<long long>(replica_.tick()),
      static_cast<long long>(decisions_), deposited_, lateStart_ ? "yes" : "no",
      replica_.map().rmsError(), static_cast<long long>(replica_.lateDiscarded()),
      static_cast<long long>(replica_.lateApplied()),
      static_cast<long long>(replica_.missingDeltas()), static_cast<long long>(resyncs_),
      static_cast<long long>(avoidanceActive_), static_cast<long long>(localAgreed_),
      static_cast<long long>(localCompared_), static_cast<long long>(localUsed_));
  std::fprintf(stderr, "cov-agent-%d: zero commands of a stale pose (--pose-timeout) %lld\n", id_,
               static_cast<long long>(stopCommands_));
}

}  // namespace cov
