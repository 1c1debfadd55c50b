// The team key (docs/ARCHITECTURE.md "Authentication"): key files, the seal, and what an
// Endpoint with the key refuses (unsigned, forged, replayed), on memq://; a whole memq team
// with a key gives the same mission as without.
#include <AgentNode.h>
#include <CoordinatorNode.h>
#include <SimNode.h>
#include <cov/net/Endpoint.h>
#include <cov/net/ProcessNames.h>
#include <cov/net/TeamKey.h>
#include <cov/team/MemqMission.h>
#include <gtest/gtest.h>
#include <helpers/Scenarios.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "MemqStage.h"

namespace cov::net {
namespace {

const std::string kHexA = "000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f";
const std::string kHexB = "ff0102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f";

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string loadError(const std::string& path) {
  try {
    loadTeamKey(path);  // a flag: that file, whatever $COV_KEY_FILE says
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(TeamKey, AKeyFileIs64HexDigitsAndABadOneIsRefusedInOneLine) {
  EXPECT_NE(TeamKey::load(writeFile("a.key", kHexA + "\n")), nullptr);
  const auto upper = TeamKey::load(writeFile("upper.key",
                                             "  000102030405060708090A0B0C0D0E0F"
                                             "101112131415161718191A1B1C1D1E1F\r\n"));
  ASSERT_NE(upper, nullptr);
  // The digits are the key's bytes in order: it seals as the key of bytes 0, 1, ..., 31.
  std::array<std::uint8_t, kKeyBytes> bytes{};
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i);
  std::vector<std::uint8_t> fromFile(3 + kSealBytes, 7), fromBytes = fromFile;
  upper->seal("C", fromFile.data(), 3);
  TeamKey(bytes).seal("C", fromBytes.data(), 3);
  EXPECT_EQ(fromFile, fromBytes);
  const std::string shortFile = writeFile("short.key", "0123456789\n");
  EXPECT_EQ(loadError(shortFile), "key file \"" + shortFile +
                                      "\": expected 64 hex digits (32 bytes), found 10 characters");
  std::string notHex = kHexA;
  notHex[5] = 'g';
  const std::string notHexFile = writeFile("nothex.key", notHex);
  EXPECT_EQ(loadError(notHexFile),
            "key file \"" + notHexFile +
                "\": expected 64 hex digits (32 bytes), found 64 characters that are not all hex "
                "digits");
  EXPECT_EQ(loadError("/nonexistent/team.key"),
            "key file \"/nonexistent/team.key\": No such file or directory");
  const std::string a = TeamKey::generateHex(), b = TeamKey::generateHex();
  EXPECT_EQ(a.size(), 64u);
  EXPECT_EQ(a.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_NE(a, b);
  EXPECT_NE(TeamKey::load(writeFile("new.key", a)), nullptr);

  // --key-file wins over $COV_KEY_FILE; neither: no key.
  setenv(kKeyFileVariable, "/env/team.key", 1);
  EXPECT_EQ(resolveKeyFile("/flag/team.key"), "/flag/team.key");
  EXPECT_EQ(resolveKeyFile(""), "/env/team.key");
  const std::string fromEnv = writeFile("env.key", kHexA);
  setenv(kKeyFileVariable, fromEnv.c_str(), 1);
  EXPECT_NE(loadTeamKey(""), nullptr);  // the key of $COV_KEY_FILE
  EXPECT_EQ(loadError("/flag/team.key"),
            "key file \"/flag/team.key\": No such file or directory");  // the flag's, not it
  unsetenv(kKeyFileVariable);
  EXPECT_EQ(resolveKeyFile(""), "");
  EXPECT_EQ(loadTeamKey(""), nullptr);
}

using Sink = test::Inbox<coverage_delta_t>;
using test::pump;

/// Agent 0's deposit of step 0 on cell (1, 1) with the header given, sealed with `key`.
std::vector<std::uint8_t> sealedDelta(const TeamKey& key, const char* channel, std::int64_t boot,
                                      std::int64_t seq) {
  coverage_delta_t d{};
  d.mission = "m";
  d.sender = agentName(0);
  d.boot = boot;
  d.seq = seq;
  d.prev_tick = -1;  // its first delta
  d.stamp = 0.1;
  d.cx0 = d.cy0 = 1;
  d.width = d.height = d.n = 1;
  d.increments = {1.0};
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(d.getEncodedSize()) + kSealBytes);
  d.encode(buf.data(), 0, d.getEncodedSize());
  key.seal(channel, buf.data(), buf.size() - kSealBytes);
  return buf;
}

void send(lcm::LCM& lcm, const char* channel, const std::vector<std::uint8_t>& bytes) {
  lcm.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
}

TEST(Endpoint, WithAKeyTakesOnlySealedMessagesItHasNotSeen) {
  lcm::LCM lcm("memq://");
  const auto key = std::make_shared<const TeamKey>(std::array<std::uint8_t, kKeyBytes>{1, 2, 3});
  const auto other = std::make_shared<const TeamKey>(std::array<std::uint8_t, kKeyBytes>{9});
  const MessageLimits limits{2, 10, 10, 100, 0.1};
  Endpoint rx(lcm, "m", "rx", 100, key), plain(lcm, "m", "plain", 100);
  Sink got, plainGot;
  const auto valid = [&](const coverage_delta_t& m) { return isValid(m, limits); };
  rx.subscribe<coverage_delta_t>("D", &Sink::on, &got, valid);
  rx.subscribe<coverage_delta_t>("E", &Sink::on, &got, valid);
  plain.subscribe<coverage_delta_t>("D", &Sink::on, &plainGot, valid);
  const Counters& c = rx.counters();

  const std::int64_t boot = nowUtime();
  send(lcm, "D", sealedDelta(*key, "D", boot, 10));
  pump(lcm);
  ASSERT_EQ(got.got.size(), 1u);
  EXPECT_EQ(plainGot.got.size(), 1u);  // without a key the seal is trailing bytes, ignored

  std::vector<std::uint8_t> bytes = sealedDelta(*key, "D", boot, 11);
  send(lcm, "D", std::vector<std::uint8_t>(bytes.begin(), bytes.end() - kSealBytes));
  pump(lcm);
  EXPECT_EQ(c.rejectedUnsigned, 1);
  EXPECT_EQ(plainGot.got.size(), 2u);

  send(lcm, "D", sealedDelta(*other, "D", boot, 11));  // another team's key
  std::vector<std::uint8_t> tampered = bytes;
  tampered[tampered.size() - kSealBytes - 8] ^= 1;  // a bit of the increment
  send(lcm, "D", tampered);
  send(lcm, "E", bytes);  // sealed for channel D
  pump(lcm);
  EXPECT_EQ(c.rejectedForged, 3);
  EXPECT_EQ(got.got.size(), 1u);

  send(lcm, "D", bytes);  // seq 11: new
  send(lcm, "D", bytes);  // the same bytes again
  send(lcm, "D", sealedDelta(*key, "D", boot, 10));
  pump(lcm);
  EXPECT_EQ(got.got.size(), 2u);
  EXPECT_EQ(c.rejectedReplayed, 2);

  // Behind the highest: unseen inside the window is a late arrival, behind it a replay.
  send(lcm, "D", sealedDelta(*key, "D", boot, 100));
  send(lcm, "D", sealedDelta(*key, "D", boot, 100 - SequenceTracker::kReplayWindow));
  send(lcm, "D", sealedDelta(*key, "D", boot, 101 - SequenceTracker::kReplayWindow));
  pump(lcm);
  EXPECT_EQ(got.got.size(), 4u);
  EXPECT_EQ(c.rejectedReplayed, 3);
  EXPECT_EQ(c.reordered, 1);

  // The sender started again: a new stream; its old incarnation is a replay from then on. A
  // boot two minutes ahead of our clock is refused.
  send(lcm, "D", sealedDelta(*key, "D", boot + 1, 0));
  send(lcm, "D", sealedDelta(*key, "D", boot, 102));
  send(lcm, "D", sealedDelta(*key, "D", nowUtime() + 120'000'000, 0));
  pump(lcm);
  EXPECT_EQ(got.got.size(), 5u);
  EXPECT_EQ(c.rejectedReplayed, 4);
  EXPECT_EQ(c.rejectedInvalid, 1);
  EXPECT_EQ(c.line(),
            "received 5 dropped 88 rejected 9 (decode 0 invalid 1 mission 0 unsigned 1 forged 3 "
            "replayed 4) reordered 1 publish_failures 0");

  // What a keyed Endpoint publishes, another with the key takes.
  Endpoint tx(lcm, "m", agentName(0), 100, key);
  coverage_delta_t d = got.got[0];
  tx.publish("D", d);
  pump(lcm);
  EXPECT_EQ(got.got.size(), 6u);
  EXPECT_EQ(got.got[5].sender, agentName(0));
}

// Sealing changes nothing the team computes: the same mission, no message refused.
TEST(MemqMission, WithAKeyGivesTheSameMissionAndRefusesNothing) {
  const Scenario sc = test::paperScenario(50.0, 10.0);
  const auto key = std::make_shared<const TeamKey>(std::array<std::uint8_t, kKeyBytes>{7});
  const report::RunResult plain = team::runMemqMission(sc, 5, std::nullopt, 5.0);
  team::MemqTeam keyed(sc, 5, std::nullopt, 5.0, key);
  for (int i = 0; i < 1000000 && !keyed.finished(); ++i) keyed.step();
  ASSERT_TRUE(keyed.finished());
  const report::RunResult run = keyed.finish(0.0);
  ASSERT_EQ(run.samples.size(), plain.samples.size());
  for (std::size_t i = 0; i < run.samples.size(); ++i)
    ASSERT_EQ(run.samples[i].rmsError, plain.samples[i].rmsError) << i;
  std::int64_t received = 0;
  for (const auto& a : keyed.agents()) {
    EXPECT_EQ(a->endpoint().counters().rejected(), 0);
    received += a->endpoint().counters().received;
  }
  EXPECT_EQ(keyed.sim().endpoint().counters().rejected(), 0);
  EXPECT_EQ(keyed.coordinator().endpoint().counters().rejected(), 0);
  EXPECT_GT(received, 6 * 100);  // every agent took every tick at least
}

}  // namespace
}  // namespace cov::net
