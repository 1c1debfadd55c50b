// ReplicaLifecycle and DeadlineWatch: the heartbeat's pace, the lockstep deadline of a wait,
// and how a replica process ends with the mission. Times are given, never read from a clock.
#include <cov/net/ReplicaLifecycle.h>
#include <gtest/gtest.h>

namespace cov::net {
namespace {

TEST(ReplicaLifecycle, BeatsFastWhileWaitingAndSlowOnceStarted) {
  NodeOptions o;
  ReplicaLifecycle life(o);
  EXPECT_TRUE(life.heartbeatDue(0.0));  // never sent: due at once
  life.heartbeatSent(10.0);
  EXPECT_FALSE(life.heartbeatDue(10.04));
  EXPECT_TRUE(life.heartbeatDue(10.05));  // kHeartbeatWaiting = 0.05 s
  life.started();
  EXPECT_TRUE(life.isStarted());
  EXPECT_FALSE(life.heartbeatDue(10.49));
  EXPECT_TRUE(life.heartbeatDue(10.5));  // kHeartbeatRunning = 0.5 s
}

TEST(ReplicaLifecycle, ADeadlineRunsFromTheFirstWaitForEachTick) {
  DeadlineWatch w;
  EXPECT_FALSE(w.expired(5, 100.0, 2.0));  // the clock starts now
  EXPECT_FALSE(w.expired(5, 101.5, 2.0));
  EXPECT_FALSE(w.expired(5, 102.0, 2.0));  // exactly the deadline: not past it
  EXPECT_TRUE(w.expired(5, 102.1, 2.0));
  EXPECT_FALSE(w.expired(6, 102.1, 2.0));  // the next tick has its own clock
  EXPECT_TRUE(w.expired(6, 104.2, 2.0));
}

struct Passes {
  int forced{0};
  int due{0};
};

bool finishAt(ReplicaLifecycle& life, double now, bool lastTickApplied, Passes& p,
              bool awaitingRepair = false) {
  return life.finish(
      now, lastTickApplied, awaitingRepair, [&p] { ++p.forced; }, [&p] { ++p.due; });
}

TEST(ReplicaLifecycle, LockstepEndsAtTheLastTickOrForcesAPassAfterTheDeadline) {
  NodeOptions o;
  o.mode = Mode::kLockstep;
  o.deadline = 2.0;
  o.drain = 0.3;
  Passes p;
  {
    ReplicaLifecycle life(o);
    EXPECT_FALSE(finishAt(life, 50.0, true, p));  // the mission has not ended
    life.end(50.0);
    EXPECT_TRUE(life.ended());
    // Last tick applied: done once it has lingered `drain` for repair requests, no pass.
    EXPECT_FALSE(finishAt(life, 50.2, true, p));
    EXPECT_TRUE(finishAt(life, 50.31, true, p));
    EXPECT_EQ(p.forced + p.due, 0);
  }
  ReplicaLifecycle life(o);
  life.end(50.0);
  life.end(60.0);  // idempotent: the allowance runs from the first end
  EXPECT_FALSE(finishAt(life, 51.9, false, p));  // still catching up: max(drain, deadline) = 2
  EXPECT_FALSE(life.forcingEnd());
  EXPECT_TRUE(finishAt(life, 52.1, false, p));
  EXPECT_TRUE(life.forcingEnd());  // waits for lost deltas give up
  EXPECT_EQ(p.forced, 1);
  EXPECT_EQ(p.due, 1);
}

// Realtime options with a deadline of 2 s and a drain of 0.3 s.
NodeOptions realtime() {
  NodeOptions o;
  o.mode = Mode::kRealtime;
  o.deadline = 2.0;
  o.drain = 0.3;
  return o;
}

TEST(ReplicaLifecycle, RealtimeDrainsLateDeltasThenAppliesWhatIsDue) {
  const NodeOptions o = realtime();
  ReplicaLifecycle life(o);  // keeps a reference to o
  life.end(50.0);
  Passes p;
  EXPECT_FALSE(finishAt(life, 50.2, true, p));  // realtime always drains
  EXPECT_TRUE(finishAt(life, 50.31, true, p));
  EXPECT_EQ(p.forced, 0);  // no forced lockstep pass
  EXPECT_FALSE(life.forcingEnd());
  EXPECT_EQ(p.due, 1);
}

TEST(ReplicaLifecycle, RealtimeWaitsUpToTheDeadlineForDeltasItHasAskedFor) {
  const NodeOptions o = realtime();
  ReplicaLifecycle life(o);  // keeps a reference to o
  life.end(50.0);
  Passes p;
  EXPECT_FALSE(finishAt(life, 50.31, true, p, true));  // past the drain, a repair on its way
  EXPECT_FALSE(finishAt(life, 51.9, true, p, true));
  EXPECT_TRUE(finishAt(life, 51.95, true, p, false));  // it came: done
  EXPECT_EQ(p.due, 1);
  ReplicaLifecycle late(o);
  late.end(50.0);
  EXPECT_FALSE(finishAt(late, 51.99, true, p, true));
  EXPECT_TRUE(finishAt(late, 52.01, true, p, true));  // never came: given up, counted
  EXPECT_FALSE(late.forcingEnd());
  EXPECT_EQ(p.forced, 0);
}

}  // namespace
}  // namespace cov::net
