// The fuzz drivers' short run (tests/README.md "Fuzzing"): the mutator, the decoders of every
// type, and the real nodes of a running mission.
#include <SimNode.h>
#include <cov/net/Channels.h>
#include <gtest/gtest.h>

#include <cstring>

#include "Drivers.h"

namespace cov::fuzz {
namespace {

constexpr int kInputs = 10000;  // per type; cov_fuzz --inputs 1000000 is the long run

const Corpus& corpus() {
  static const Corpus c(fuzzScenario(), 3, 64);
  return c;
}

std::int32_t bigEndian32(const std::vector<std::uint8_t>& b, int at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | b[static_cast<std::size_t>(at + i)];
  return static_cast<std::int32_t>(v);
}

TEST(Mutator, TheSameSeedGivesTheSameInputs) {
  const MessageType& type = *messageType("objectives_t");
  const std::vector<Seed>& seeds = corpus().seeds(type);
  Mutator a(7), b(7), c(8);
  std::vector<std::uint8_t> x, y, z;
  int differentFromC = 0, edited = 0;
  for (int i = 0; i < 1000; ++i) {
    const Seed& s = seeds[static_cast<std::size_t>(i) % seeds.size()];
    type.mutate(a, s, seeds[0], x);
    type.mutate(b, s, seeds[0], y);
    type.mutate(c, s, seeds[0], z);
    ASSERT_EQ(x, y) << "input " << i;
    differentFromC += x != z;
    edited += x != s.bytes;
  }
  EXPECT_GT(differentFromC, 900);
  EXPECT_GT(edited, 900);  // 5 % are the seed unchanged, and a few edits change nothing
}

// The count offsets point at the counts: a tick of 2 poses and 1 contributor, a delta of
// 3 × 2 increments, objectives of 2 agents and 3 blobs.
TEST(Mutator, FindsTheArrayCountsInTheEncoding) {
  tick_t t;
  t.mission = "m";
  t.sender = "s";
  t.n_agents = 2;
  t.poses.resize(2);
  t.n_contributors = 1;
  t.contributors = {1};
  const Seed st = makeSeed(t);
  ASSERT_EQ(st.countOffsets.size(), 2u);
  EXPECT_EQ(bigEndian32(st.bytes, st.countOffsets[0]), 2);
  EXPECT_EQ(bigEndian32(st.bytes, st.countOffsets[1]), 1);

  coverage_delta_t d;
  d.width = 3;
  d.height = 2;
  d.n = 6;
  d.increments.assign(6, 0.5);
  const Seed sd = makeSeed(d);
  ASSERT_EQ(sd.countOffsets.size(), 1u);
  EXPECT_EQ(bigEndian32(sd.bytes, sd.countOffsets[0]), 6);
  // The 6 doubles follow the count, to the end of the message.
  EXPECT_EQ(sd.bytes.size(), static_cast<std::size_t>(sd.countOffsets[0]) + 4 + 6 * 8);

  objectives_t o;
  o.n_agents = 2;
  o.n_blobs = 3;
  net::fitArrays(o);
  const Seed so = makeSeed(o);
  ASSERT_EQ(so.countOffsets.size(), 2u);
  EXPECT_EQ(bigEndian32(so.bytes, so.countOffsets[0]), 2);
  EXPECT_EQ(bigEndian32(so.bytes, so.countOffsets[1]), 3);
  // Between them: 2 ids (4 bytes), 2 flags (1), 2 + 2 points (8).
  EXPECT_EQ(so.countOffsets[1] - so.countOffsets[0], 4 + 2 * (4 + 1 + 8 + 8));
}

class EveryType : public ::testing::TestWithParam<std::string> {};

// The typed edits reach every field: the fields visitFields sees make up the whole encoding
// of every seed (a field added to a .lcm and not to Fields.h fails here).
TEST_P(EveryType, ItsFieldsMakeUpTheWholeEncoding) {
  const MessageType& type = *messageType(GetParam());
  for (const Seed& s : corpus().seeds(type)) ASSERT_EQ(type.visitedBytes(s), s.bytes.size());
}

// Every input is counted once, as received or rejected, and every one received reaches the
// handler; the seeds themselves are all received; a seed one byte short never decodes, nor
// one whose count claims 2^31 - 1.
TEST_P(EveryType, TheDecoderCountsEveryInputAndHandsOnOnlyWholeMessages) {
  const MessageType& type = *messageType(GetParam());
  const std::vector<Seed>& seeds = corpus().seeds(type);
  const auto decoder = type.decoder(corpus().mission(), fuzzLimits(fuzzScenario()));
  for (const Seed& s : seeds) decoder->feed(s.bytes.data(), s.bytes.size());
  EXPECT_EQ(decoder->counters().received, static_cast<std::int64_t>(seeds.size()));
  EXPECT_EQ(decoder->counters().rejected(), 0);

  std::int64_t lying = 0;
  for (const Seed& s : seeds) {
    decoder->feed(s.bytes.data(), s.bytes.size() - 1);
    for (int at : s.countOffsets) {
      std::vector<std::uint8_t> b = s.bytes;
      b[static_cast<std::size_t>(at)] = 0x7f;
      std::memset(&b[static_cast<std::size_t>(at) + 1], 0xff, 3);
      decoder->feed(b.data(), b.size());
      ++lying;
    }
  }
  EXPECT_EQ(decoder->counters().rejectedDecode, static_cast<std::int64_t>(seeds.size()) + lying);

  Mutator m(11);
  std::vector<std::uint8_t> in;
  const net::Counters before = decoder->counters();
  for (int i = 0; i < kInputs; ++i) {
    type.mutate(m, seeds[m.below(seeds.size())], seeds[m.below(seeds.size())], in);
    decoder->feed(in.data(), in.size());
  }
  const net::Counters& c = decoder->counters();
  EXPECT_EQ(c.received + c.rejected() - before.received - before.rejected(), kInputs);
  EXPECT_EQ(decoder->handled(), c.received);
  EXPECT_GT(c.rejectedDecode - before.rejectedDecode, kInputs / 10);  // byte edits
  EXPECT_GT(c.received - before.received, kInputs / 20);              // typed edits, unchanged
}

// The real nodes of running missions take kInputs inputs of the type on its channel, 32
// between two steps of the team: none crashes, and the missions go on (a stalled or ended one
// is replaced).
TEST_P(EveryType, TheNodesOfARunningMissionTakeFuzzedInputs) {
  const MessageType& type = *messageType(GetParam());
  const std::vector<Seed>& seeds = corpus().seeds(type);
  MissionDriver driver(fuzzScenario(), 21);
  Mutator m(13);
  std::vector<std::uint8_t> in;
  for (int i = 0; i < kInputs; ++i) {
    type.mutate(m, seeds[m.below(seeds.size())], seeds[m.below(seeds.size())], in);
    driver.inject(type.channel(), in.data(), in.size());
    if (i % 32 == 31) driver.step();
  }
  for (int i = 0; i < 20; ++i) driver.step();
  EXPECT_GE(driver.missions(), 1);
  EXPECT_GT(driver.counters().received, 0);
  RecordProperty("missions", driver.missions());
  RecordProperty("completed", driver.completed());
}

INSTANTIATE_TEST_SUITE_P(Fuzz, EveryType,
                         ::testing::Values("tick_t", "command_t", "coverage_delta_t",
                                           "objectives_t", "map_tile_t", "metrics_t", "status_t",
                                           "repair_t"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// Inputs that the Endpoint refuses change nothing: a mission that gets 4000 of them (500 of
// each type, mixed, 3 before each step of at most 4 messages) gives the same result, bit for bit,
// as the same mission without them; each was counted once by every node that subscribes its channel
// (calibrated with one 5-byte message per channel on a team of its own).
TEST(Missions, RefusedInputsLeaveTheMissionUnchanged) {
  const Scenario sc = fuzzScenario();
  const report::RunResult clean = team::runMemqMission(sc, 5, std::nullopt, 5.0);

  std::vector<std::int64_t> subscribers;
  {
    team::MemqTeam probe(sc, 5, std::nullopt, 5.0);
    probe.step();
    net::Counters base = teamCounters(probe);
    const char junk[5] = {1, 2, 3, 4, 5};
    for (const auto& t : messageTypes()) {
      probe.lcm().publish(t->channel(), junk, sizeof junk);
      while (probe.lcm().handleTimeout(0) > 0) {
      }
      const net::Counters now = teamCounters(probe);
      subscribers.push_back(now.rejectedDecode - base.rejectedDecode);
      base = now;
    }
  }
  EXPECT_EQ(subscribers[6], 9);  // status_t: cov-sim, the coordinator, 6 agents, the collector

  struct Input {
    const char* channel;
    std::vector<std::uint8_t> bytes;
    std::int64_t subscribers;
  };
  std::vector<Input> refused;
  Mutator m(17);
  const auto& types = messageTypes();
  for (std::size_t k = 0; k < types.size(); ++k) {
    const auto decoder = types[k]->decoder(corpus().mission(), fuzzLimits(sc));
    const std::vector<Seed>& seeds = corpus().seeds(*types[k]);
    std::vector<std::uint8_t> in;
    for (int n = 0; n < 500;) {
      types[k]->mutate(m, seeds[m.below(seeds.size())], seeds[m.below(seeds.size())], in);
      const std::int64_t was = decoder->counters().rejected();
      decoder->feed(in.data(), in.size());
      if (decoder->counters().rejected() > was) {
        refused.push_back({types[k]->channel(), in, subscribers[k]});
        ++n;
      }
    }
  }
  team::MemqTeam fuzzed(sc, 5, std::nullopt, 5.0);
  std::int64_t expectedRejections = 0;
  std::size_t next = 0;
  int steps = 0, messages = 0;
  while (!fuzzed.finished()) {
    for (int k = 0; k < 3 && next < refused.size(); ++k, ++next) {
      const Input& in = refused[(next * 7919) % refused.size()];  // the types mixed
      fuzzed.lcm().publish(in.channel, in.bytes.data(), static_cast<unsigned int>(in.bytes.size()));
      expectedRejections += in.subscribers;
    }
    messages += fuzzed.step(4);
    ASSERT_LT(++steps, 200000) << "the mission stalled at tick " << fuzzed.sim().tick();
  }
  const report::RunResult got = fuzzed.finish(0.0);
  ASSERT_EQ(next, refused.size()) << "the mission ended before every input was sent, " << steps
                                  << " steps, " << messages << " messages";
  EXPECT_EQ(teamCounters(fuzzed).rejected(), expectedRejections);
  ASSERT_EQ(got.samples.size(), clean.samples.size());
  for (std::size_t i = 0; i < clean.samples.size(); ++i) {
    ASSERT_EQ(got.samples[i].rmsError, clean.samples[i].rmsError) << i;
    ASSERT_EQ(got.samples[i].meanPower, clean.samples[i].meanPower) << i;
    ASSERT_EQ(got.samples[i].objectives, clean.samples[i].objectives) << i;
  }
  ASSERT_EQ(got.pathLengths, clean.pathLengths);
}

}  // namespace
}  // namespace cov::fuzz
