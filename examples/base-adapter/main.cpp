// cov-base-adapter SCENARIO.ini --id I --wheel-base L --wheel-radius R: the wheel speeds of
// agent I's differential-drive base from its commands, one line each on stdout
// (docs/ROBOTS.md "The base adapter"), zero once its commands stop for --timeout. With
// --simulate-base it is the robot too: its base moves by those wheels and its localisation
// publishes the pose (docs/ROBOTS.md "Playing the robot").
#include <cov/net/Clock.h>
#include <cov/net/EventLoop.h>
#include <cov/net/LcmUrl.h>
#include <cov/net/TeamKey.h>
#include <cov/util/CommandLine.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <string>
#include <vector>

#include "BaseAdapter.h"

namespace {

const char* const kUsage =
    "usage: cov-base-adapter SCENARIO.ini --id I --wheel-base L --wheel-radius R [options]\n"
    "\n"
    "Prints the wheel speeds of agent I's differential-drive base, one line per command and\n"
    "--rate times a second: `wheels RIGHT LEFT run|hold TICK` (rad/s; hold: zero, no command\n"
    "for --timeout or none yet; TICK: the command's, -1 before the first).\n"
    "\n"
    "  --id I            the agent whose commands drive this base\n"
    "  --wheel-base L    distance between the wheels [units of the scenario]\n"
    "  --wheel-radius R  wheel radius [units]\n"
    "  --timeout S       hold the wheels at zero once the last command is older (0.5 wall s)\n"
    "  --rate HZ         lines per second besides one per command (20)\n"
    "  --rtf X           the team's real-time factor: time units per wall second (1)\n"
    "  --lcm-url URL     LCM provider (default: $LCM_DEFAULT_URL, else LCM's default)\n"
    "  --mission ID      the team's mission id (cov)\n"
    "  --set s.k=v       overrides key k of section [s] of the scenario (repeatable)\n"
    "  --key-file FILE   the team's key (default: $COV_KEY_FILE, else none)\n"
    "  --quiet           no counters line on exit\n"
    "\n"
    "Playing the robot (for a team's test without robots: docs/ROBOTS.md):\n"
    "  --simulate-base   a base moved by these wheels (the exact unicycle step) from the\n"
    "                    scenario's start of agent I, whose pose it publishes on COV_POSE as\n"
    "                    cov-robot-I, and prints `pose SEQ X Y THETA TICK` (%.17g) for each\n"
    "  --pose-rate HZ    poses per second (default: two per step, 2·rtf/dt)\n"
    "  --seed N          the team's seed: where the scenario starts the robot (the scenario's)\n"
    "  --slip F          the base moves at (1 - F) of its wheels' speed, 0 <= F < 1 (0)\n"
    "  --pose-noise S    each published x and y off by N(0, S²) [units] (0)\n";

struct Options {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string url;
  std::string keyFile;
  double rate{20.0};
  double poseRate{0.0};  // 0: two per step
  bool seedGiven{false};
  bool quiet{false};
  cov::base::AdapterOptions adapter;
};

Options parse(int argc, char** argv) {
  using cov::optionValue;
  using cov::parseNumber;
  using cov::UsageError;
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") throw cov::HelpRequested{};
    if (a == "--id") {
      o.adapter.agent = static_cast<int>(cov::parseInteger(a, optionValue(argc, argv, i), 0));
    } else if (a == "--wheel-base") {
      o.adapter.base.wheelBase = parseNumber(a, optionValue(argc, argv, i), 0.0);
    } else if (a == "--wheel-radius") {
      o.adapter.base.wheelRadius = parseNumber(a, optionValue(argc, argv, i), 0.0);
    } else if (a == "--timeout") {
      o.adapter.timeout = parseNumber(a, optionValue(argc, argv, i), 0.0);
    } else if (a == "--rate") {
      o.rate = parseNumber(a, optionValue(argc, argv, i), 0.0);
    } else if (a == "--rtf") {
      o.adapter.rtf = parseNumber(a, optionValue(argc, argv, i), 0.0);
    } else if (a == "--lcm-url") {
      o.url = optionValue(argc, argv, i);
    } else if (a == "--mission") {
      o.adapter.mission = optionValue(argc, argv, i);
    } else if (a == "--set") {
      o.overrides.push_back(optionValue(argc, argv, i));
    } else if (a == "--key-file") {
      o.keyFile = optionValue(argc, argv, i);
    } else if (a == "--simulate-base") {
      o.adapter.simulateBase = true;
    } else if (a == "--pose-rate") {
      o.poseRate = parseNumber(a, optionValue(argc, argv, i), 0.0);
    } else if (a == "--seed") {
      o.adapter.seed =
          static_cast<std::uint64_t>(cov::parseInteger(a, optionValue(argc, argv, i), 0));
      o.seedGiven = true;
    } else if (a == "--slip") {
      o.adapter.slip = parseNumber(a, optionValue(argc, argv, i), 0.0);
    } else if (a == "--pose-noise") {
      o.adapter.poseNoise = parseNumber(a, optionValue(argc, argv, i), 0.0);
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option " + a);
    } else if (o.scenario.empty()) {
      o.scenario = a;
    } else {
      throw UsageError("one scenario only: \"" + a + "\"");
    }
  }
  if (o.scenario.empty()) throw UsageError("no scenario given");
  if (o.adapter.agent < 0) throw UsageError("--id is required");
  if (o.adapter.base.wheelBase <= 0.0) throw UsageError("--wheel-base > 0 is required");
  if (o.adapter.base.wheelRadius <= 0.0) throw UsageError("--wheel-radius > 0 is required");
  if (o.rate <= 0.0) throw UsageError("--rate \"0\": expected a number > 0");
  if (o.adapter.rtf <= 0.0) throw UsageError("--rtf \"0\": expected a number > 0");
  if (o.adapter.slip >= 1.0) throw UsageError("--slip: expected a number < 1");
  o.url = cov::net::resolveLcmUrl(o.url);
  o.adapter.key = cov::net::loadTeamKey(o.keyFile);
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  return cov::runMain("cov-base-adapter", kUsage, [&] {
    const Options o = parse(argc, argv);
    const cov::Scenario scenario = cov::Scenario::load(o.scenario, o.overrides);
    if (o.adapter.agent >= scenario.agentCount())
      throw cov::UsageError("--id " + std::to_string(o.adapter.agent) + ": the team has " +
                            std::to_string(scenario.agentCount()) + " agents");
    cov::base::AdapterOptions ao = o.adapter;
    if (!o.seedGiven) ao.seed = scenario.seed;
    lcm::LCM lcm(o.url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM at \"" + o.url + "\"");
    cov::net::installStopHandlers();
    cov::base::BaseAdapter adapter(lcm, scenario, ao, cov::net::nowSeconds);
    const double period = 1.0 / o.rate;
    // Poses: twice a step by default, so that cov-sim's tick finds one at most half a step old.
    const double posePeriod = o.poseRate > 0.0 ? 1.0 / o.poseRate : scenario.dt / ao.rtf / 2.0;
    double next = cov::net::nowSeconds();
    double nextPose = ao.simulateBase ? next : 1e300;
    cov::base::writeLine(stdout, adapter.output());  // held until the first command
    while (!cov::net::stopRequested()) {
      cov::net::handleFor(lcm, std::max(0.0, std::min(next, nextPose) - cov::net::nowSeconds()));
      const bool fresh = adapter.fresh();
      const double now = cov::net::nowSeconds();
      if (fresh || now >= next) cov::base::writeLine(stdout, adapter.output());
      if (now >= next) next = now + period;
      if (now >= nextPose) {
        const cov::pose_t& p = adapter.publishPose();
        std::printf("pose %" PRId64 " %.17g %.17g %.17g %" PRId64 "\n", p.seq, p.x, p.y, p.theta,
                    p.tick);
        nextPose = std::max(nextPose + posePeriod, now);  // never a burst to catch up
      }
    }
    cov::base::CommandFollower::Output stopped = adapter.output();  // the wheels held
    stopped.holding = true;
    stopped.wheels = {};
    cov::base::writeLine(stdout, stopped);
    if (!o.quiet)
      std::fprintf(stderr, "cov-base-adapter: counters: %s\n", adapter.counters().line().c_str());
    return 0;
  });
}
