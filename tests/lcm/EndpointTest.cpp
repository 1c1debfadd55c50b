// The LCM boundary: validated decoding, counters, the URL policy. memq:// only.
#include <cov/net/Endpoint.h>
#include <cov/net/LcmUrl.h>
#include <cov/net/Messages.h>
#include <cov/net/ProcessNames.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <vector>

#include "MemqStage.h"

namespace cov::net {
namespace {

using Sink = test::Inbox<coverage_delta_t>;
using test::pump;

coverage_delta_t delta(int w, int h) {
  coverage_delta_t d{};
  d.agent = 0;
  d.tick = 0;
  d.prev_tick = -1;
  d.stamp = 0.1;
  d.width = w;
  d.height = h;
  d.n = w * h;
  d.increments.assign(static_cast<std::size_t>(d.n), 1.0);
  return d;
}

TEST(Endpoint, DeliversValidMessagesAndCountsSequenceGaps) {
  lcm::LCM lcm("memq://");
  Endpoint tx(lcm, "m1", agentName(0), 100), rx(lcm, "m1", "rx", 100);
  Sink sink;
  const MessageLimits limits{2, 10, 10, 100, 0.1};
  rx.subscribe<coverage_delta_t>("D", &Sink::on, &sink,
                                 [&](const coverage_delta_t& m) { return isValid(m, limits); });
  coverage_delta_t d = delta(2, 3);
  tx.publish("D", d);  // seq 0
  tx.publish("D", d);  // seq 1
  pump(lcm);
  ASSERT_EQ(sink.got.size(), 2u);
  EXPECT_EQ(sink.got[1].seq, 1);
  EXPECT_EQ(sink.got[1].mission, "m1");
  EXPECT_EQ(sink.got[1].sender, agentName(0));
  // Two messages "lost" on the way: the next seen is seq 4.
  d.seq = 4;
  d.mission = "m1";
  d.sender = agentName(0);
  lcm.publish("D", &d);
  pump(lcm);
  EXPECT_EQ(rx.counters().received, 3);
  EXPECT_EQ(rx.counters().dropped, 2);
  EXPECT_EQ(rx.counters().rejected(), 0);
}

// A stream is one incarnation of a sender: a restarted process (a larger boot) starts a new
// stream at its own seq 0, with nothing counted lost or reordered; a message of the older
// incarnation arriving after it is counted reordered.
TEST(Endpoint, ARestartedSenderIsANewStreamNotALossOrAReorder) {
  lcm::LCM lcm("memq://");
  Endpoint rx(lcm, "m1", "rx", 100);
  Sink sink;
  rx.subscribe<coverage_delta_t>("D", &Sink::on, &sink);
  std::int64_t boot = 0;
  {
    Endpoint first(lcm, "m1", "tx", 100);
    boot = first.boot();
    coverage_delta_t d = delta(1, 1);
    for (int i = 0; i < 5; ++i) first.publish("D", d);  // seq 0..4
    pump(lcm);
  }
  EXPECT_GT(boot, 0);
  coverage_delta_t d = delta(1, 1);
  d.mission = "m1";
  d.sender = "tx";
  d.boot = boot + 1000;  // the same name started again 1 ms later
  d.seq = 0;
  lcm.publish("D", &d);
  d.seq = 1;
  lcm.publish("D", &d);
  pump(lcm);
  EXPECT_EQ(rx.counters().received, 7);
  EXPECT_EQ(rx.counters().dropped, 0);
  EXPECT_EQ(rx.counters().reordered, 0);
  d.boot = boot;  // a late message of the first incarnation
  d.seq = 5;
  lcm.publish("D", &d);
  pump(lcm);
  EXPECT_EQ(rx.counters().reordered, 1);
  EXPECT_EQ(rx.counters().dropped, 0);
  d.boot = boot + 1000;  // the new incarnation goes on: seq 3 after 1, one lost
  d.seq = 3;
  lcm.publish("D", &d);
  pump(lcm);
  EXPECT_EQ(rx.counters().dropped, 1);
  ASSERT_EQ(sink.got.size(), 9u);
  EXPECT_EQ(sink.got[4].boot, boot);
  EXPECT_EQ(sink.got[5].boot, boot + 1000);
}

TEST(Endpoint, RejectsAnotherMissionGarbageAndInvalidFieldsWithoutCrashing) {
  lcm::LCM lcm("memq://");
  Endpoint other(lcm, "m2", agentName(0), 100), rx(lcm, "m1", "rx", 100);
  Sink sink;
  const MessageLimits limits{2, 10, 10, 100, 0.1};
  rx.subscribe<coverage_delta_t>("D", &Sink::on, &sink,
                                 [&](const coverage_delta_t& m) { return isValid(m, limits); });
  coverage_delta_t d = delta(2, 2);
  other.publish("D", d);  // another mission
  pump(lcm);
  EXPECT_EQ(rx.counters().rejectedMission, 1);

  // Garbage: a short buffer, a wrong fingerprint, a negative array count.
  const char junk[5] = {1, 2, 3, 4, 5};
  lcm.publish("D", junk, sizeof junk);
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(d.getEncodedSize()));
  d.mission = "m1";
  d.sender = agentName(0);
  d.encode(buf.data(), 0, static_cast<int>(buf.size()));
  ASSERT_GT(buf.size(), 8u);
  std::vector<std::uint8_t> wrongHash = buf;
  wrongHash.at(0) = static_cast<std::uint8_t>(wrongHash.at(0) ^ 0xFFu);
  lcm.publish("D", wrongHash.data(), static_cast<unsigned>(wrongHash.size()));
  std::vector<std::uint8_t> negative = buf;
  // n is the int32 just before the increments (big-endian): set it to -1.
  const std::size_t nAt = buf.size() - 4 * sizeof(double) - 4;
  negative[nAt] = negative[nAt + 1] = negative[nAt + 2] = negative[nAt + 3] = 0xFF;
  lcm.publish("D", negative.data(), static_cast<unsigned>(negative.size()));
  std::vector<std::uint8_t> huge = buf;  // n = 0x7fffffff in a short buffer
  huge[nAt] = 0x7F;
  huge[nAt + 1] = huge[nAt + 2] = huge[nAt + 3] = 0xFF;
  lcm.publish("D", huge.data(), static_cast<unsigned>(huge.size()));
  pump(lcm);
  EXPECT_EQ(rx.counters().rejectedDecode, 4);

  // Decodes, but width·height ≠ n; then an agent out of the team.
  coverage_delta_t bad = delta(2, 2);
  bad.width = 3;
  Endpoint agent0(lcm, "m1", agentName(0), 100);
  agent0.publish("D", bad);
  coverage_delta_t stranger = delta(1, 1);
  stranger.agent = 7;
  agent0.publish("D", stranger);
  pump(lcm);
  EXPECT_EQ(rx.counters().rejectedInvalid, 2);
  EXPECT_TRUE(sink.got.empty());
  EXPECT_EQ(rx.counters().received, 0);
}

struct TickSink {
  std::vector<tick_t> got;
  void on(const tick_t& m) { got.push_back(m); }
};

// LCM's decode leaves an array alone when its count is 0: the message the Endpoint reuses must
// not hand the previous message's array on.
TEST(Endpoint, AMessageWithAnEmptyArrayKeepsNothingOfThePreviousOne) {
  lcm::LCM lcm("memq://");
  Endpoint tx(lcm, "m1", "tx", 100), rx(lcm, "m1", "rx", 100);
  TickSink sink;
  rx.subscribe<tick_t>("T", &TickSink::on, &sink);
  tick_t t{};
  t.total_ticks = 10;
  t.n_agents = 1;
  t.poses.resize(1);
  t.n_contributors = 2;
  t.contributors = {0, 1};
  tx.publish("T", t);
  t.tick = 1;
  t.n_contributors = 0;  // every agent absent over step 0
  t.contributors.clear();
  tx.publish("T", t);
  pump(lcm);
  ASSERT_EQ(sink.got.size(), 2u);
  EXPECT_EQ(sink.got[0].contributors, (std::vector<int>{0, 1}));
  EXPECT_TRUE(sink.got[1].contributors.empty());
}

TEST(LcmUrl, AppendsTheReceiveBufferToUdpmOnly) {
  EXPECT_EQ(withReceiveBuffer("udpm://239.255.76.67:7667?ttl=0"),
            "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304");
  EXPECT_EQ(withReceiveBuffer("udpm://239.255.76.67:7667"),
            "udpm://239.255.76.67:7667?recv_buf_size=4194304");
  EXPECT_EQ(withReceiveBuffer("udpm://1.2.3.4:5?recv_buf_size=100"),
            "udpm://1.2.3.4:5?recv_buf_size=100");
  EXPECT_EQ(withReceiveBuffer("memq://"), "memq://");
  EXPECT_EQ(resolveLcmUrl("memq://"), "memq://");
  setenv("LCM_DEFAULT_URL", "udpm://239.255.1.2:7000?ttl=0", 1);
  EXPECT_EQ(resolveLcmUrl(""), "udpm://239.255.1.2:7000?ttl=0&recv_buf_size=4194304");
  unsetenv("LCM_DEFAULT_URL");
  EXPECT_EQ(resolveLcmUrl(""), std::string(kLcmDefaultUrl) + "&recv_buf_size=4194304");
}

}  // namespace
}  // namespace cov::net

namespace cov::net {
namespace {

// A forged sequence number near 2^63 makes a gap as large; the dropped count stops at the
// largest int64 instead of overflowing (a fuzzed seq did, under UBSan).
TEST(SequenceTracker, ADroppedCountStopsAtTheLargestInt64) {
  SequenceTracker t;
  Counters c;
  const std::int64_t top = std::numeric_limits<std::int64_t>::max();
  t.record("A", "s", 1, 0, c);
  t.record("A", "s", 1, top, c);  // 2^63 - 2 messages "lost" between 0 and 2^63 - 1
  EXPECT_EQ(c.dropped, top - 1);
  t.record("B", "s", 1, 0, c);
  t.record("B", "s", 1, 5, c);  // 4 more
  EXPECT_EQ(c.dropped, top);
  t.record("B", "s", 1, 6, c);  // none lost
  EXPECT_EQ(c.dropped, top);
}

TEST(Counters, AddEveryCounterAndStopAtTheLargestInt64) {
  Counters a, b;
  a.received = 1, a.dropped = 2, a.reordered = 3, a.rejectedDecode = 4, a.rejectedInvalid = 5;
  a.rejectedMission = 6, a.rejectedUnsigned = 7, a.rejectedForged = 8, a.rejectedReplayed = 9;
  a.publishFailures = 10;
  b = a;
  b += a;
  EXPECT_EQ(b.line(),
            "received 2 dropped 4 rejected 78 (decode 8 invalid 10 mission 12 unsigned 14 forged "
            "16 replayed 18) reordered 6 publish_failures 20");
  Counters top;
  top.dropped = std::numeric_limits<std::int64_t>::max() - 1;
  top += a;
  EXPECT_EQ(top.dropped, std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(top.received, 1);
}

}  // namespace
}  // namespace cov::net
