// cov-launch: one mission as separate processes over LCM: cov-sim, cov-coordinator, one
// cov-agent per agent (and lcm-logger); shows progress, writes cov-run's outputs from the
// true metrics cov-sim publishes, stops every child at the end or on Ctrl-C/SIGTERM and
// reports their exit codes.
#include <cov/net/Clock.h>
#include <cov/net/EventLoop.h>
#include <cov/net/LcmUrl.h>
#include <cov/net/NodeOptions.h>
#include <cov/net/ProcessNames.h>
#include <cov/report/OutputFiles.h>
#include <cov/scenario/Scenario.h>
#include <cov/team/RunCollector.h>
#include <cov/team/RunOutputs.h>
#include <cov/util/CommandLine.h>
#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "ChildProcess.h"

namespace {

using cov::net::UsageError;

constexpr const char* kUsage =
    "usage: cov-launch SCENARIO.ini [--mode lockstep|realtime] [--log FILE.lcm]\n"
    "                  [--lcm-url URL] [--seed N] [--set section.key=value ...] [--out DIR]\n"
    "                  [--mission ID] [--late-agent I] [--late-delay S] [--dump-maps]\n"
    "                  [--grace S] [--timeout S] [--no-plots] [--progress] [node options]\n"
    "\n"
    "  --log FILE        also run lcm-logger into FILE\n"
    "  --out DIR         output folder (default: runs/<scenario>-lcm-<date>-<time>/)\n"
    "  --mission ID      mission id (default: cov-<pid>)\n"
    "  --late-agent I    start agent I --late-delay seconds (default 1) after the others\n"
    "  --dump-maps       every process writes its final map to DIR/map-<process>.txt\n"
    "  --grace S         after SIGINT, seconds before SIGKILL (default 1.5)\n"
    "  --timeout S       stop the mission after S wall seconds (default: none)\n"
    "  --no-plots        no fig2.png\n"
    "  --progress        progress lines on stderr even when it is not a terminal\n"
    "node options, handed to every child (cov-sim --help): --rtf --deadline --start-timeout\n"
    "  --keyframe-every --tile --sample-every --drain --queue --power --quiet\n";

std::string defaultOutDir(const std::string& scenarioName) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + scenarioName + "-lcm-" + stamp;
}

int run(int argc, char** argv) {
  // Launcher flags are taken out; the rest is parsed as the nodes' own options.
  std::vector<char*> nodeArgv{argv[0]};
  std::string logFile, outDir;
  double lateDelay = 1.0, grace = 1.5, timeout = 0.0;
  bool dumpMaps = false, plots = true, progress = isatty(STDERR_FILENO) != 0;
  bool missionGiven = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return cov::optionValue(argc, argv, i); };
    auto seconds = [&](const std::string& v) { return cov::parseNumber(a, v, 0.0); };
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--log")
      logFile = value();
    else if (a == "--out")
      outDir = value();
    else if (a == "--late-delay")
      lateDelay = seconds(value());
    else if (a == "--grace")
      grace = seconds(value());
    else if (a == "--timeout")
      timeout = seconds(value());
    else if (a == "--dump-maps")
      dumpMaps = true;
    else if (a == "--no-plots")
      plots = false;
    else if (a == "--progress")
      progress = true;
    else {
      if (a == "--mission") missionGiven = true;
      if (a == "--id" || a == "--dump-map") throw UsageError(a + " is a cov-agent/cov-sim option");
      nodeArgv.push_back(argv[i]);
    }
  }
  cov::net::NodeOptions o =
      cov::net::parseNodeOptions(static_cast<int>(nodeArgv.size()), nodeArgv.data(), false);
  if (!missionGiven) o.mission = "cov-" + std::to_string(getpid());
  const cov::Scenario scenario = cov::Scenario::load(o.scenarioPath, o.overrides);
  const int agents = scenario.agentCount();
  for (int i : o.lateAgents)
    if (i < 0 || i >= agents)
      throw UsageError("--late-agent " + std::to_string(i) + ": no such agent");
  if (outDir.empty()) outDir = defaultOutDir(scenario.name);
  std::filesystem::create_directories(outDir);
  {
    std::ofstream f(outDir + "/scenario.ini");
    f << scenario.dump();
  }

  lcm::LCM lcm(o.url);
  if (!lcm.good()) throw std::runtime_error("cannot open LCM at \"" + o.url + "\"");
  cov::team::RunCollector collector(lcm, scenario, o.mission, o.queueCapacity);
  cov::net::installStopHandlers();

  const std::string bin = cov::launch::executableDir();
  const std::vector<std::string> common = cov::net::nodeArguments(o);
  auto dumpArg = [&](const std::string& process) {
    return dumpMaps ? std::vector<std::string>{"--dump-map", outDir + "/map-" + process + ".txt"}
                    : std::vector<std::string>{};
  };
  auto with = [](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  std::vector<cov::launch::ChildProcess> children;
  constexpr int kLoggerNice = -10;
  std::vector<int> lateToStart;
  const double t0 = cov::net::nowSeconds();
  std::cerr << "cov-launch: " << scenario.name << ", " << agents << " agents, " << scenario.duration
            << " time units, " << cov::net::modeName(o.mode) << ", mission \"" << o.mission
            << "\" on " << o.url << "\n";
  int exitCode = 0;
  bool stopped = false;
  try {
    // The logger gets the nodes' receive buffer, and runs ahead of them when the system
    // allows: lcm-logger 1.3.1 holds 30 messages per subscription, and drops the next of a
    // lockstep burst whenever the busy nodes keep it off the CPU for longer than that.
    if (!logFile.empty())
      children.emplace_back("lcm-logger", "lcm-logger",
                            std::vector<std::string>{
                                "-f", "--lcm-url=" + cov::net::withReceiveBuffer(o.url), logFile},
                            kLoggerNice);
    children.emplace_back("cov-coordinator", bin + "/cov-coordinator",
                          with(common, dumpArg("cov-coordinator")));
    for (int i = 0; i < agents; ++i) {
      bool late = false;
      for (int l : o.lateAgents) late = late || l == i;
      if (late) {
        lateToStart.push_back(i);
        continue;
      }
      children.emplace_back(
          cov::net::agentName(i), bin + "/cov-agent",
          with(with(common, {"--id", std::to_string(i)}), dumpArg(cov::net::agentName(i))));
    }
    std::vector<std::string> simArgs = with(common, dumpArg("cov-sim"));
    for (int i : o.lateAgents) simArgs.insert(simArgs.end(), {"--late-agent", std::to_string(i)});
    children.emplace_back("cov-sim", bin + "/cov-sim", simArgs);

    double lastProgress = 0.0;
    std::int64_t lastDecile = -1;
    bool simDone = false;
    double endSeen = 0.0;
    for (;;) {
      cov::net::handleFor(lcm, 0.02);
      const double now = cov::net::nowSeconds();
      if (cov::net::stopRequested()) {
        std::cerr << "cov-launch: interrupted, stopping the team\n";
        stopped = true;
        exitCode = 130;
        break;
      }
      if (!lateToStart.empty() && now - t0 >= lateDelay) {
        for (int i : lateToStart)
          children.emplace_back(
              cov::net::agentName(i), bin + "/cov-agent",
              with(with(common, {"--id", std::to_string(i)}), dumpArg(cov::net::agentName(i))));
        lateToStart.clear();
      }
      const bool ending = simDone || collector.finished();
      bool failed = false;
      for (auto& c : children) {
        if (c.running() && c.poll()) {
          if (c.name() == "cov-sim" && c.succeeded()) {
            simDone = true;
          } else if (!(ending && c.succeeded())) {
            std::cerr << "cov-launch: " << c.name() << " died: " << c.describe() << "\n";
            failed = true;
          }
        }
      }
      if (failed) {
        exitCode = 1;
        break;
      }
      if (simDone || collector.finished()) {
        if (endSeen == 0.0) endSeen = now;
        bool others = false;
        for (auto& c : children) others = others || (c.running() && c.name() != "lcm-logger");
        if ((simDone && !others && collector.finished()) || now - endSeen > 5.0) break;
      }
      if (timeout > 0.0 && now - t0 > timeout) {
        std::cerr << "cov-launch: timeout after " << timeout << " s\n";
        exitCode = 1;
        break;
      }
      const std::int64_t decile =
          collector.total() > 0
              ? (10 * std::max<std::int64_t>(0, collector.samples() - 1)) / collector.total()
              : 0;
      if ((progress && now - lastProgress >= 0.5) || decile != lastDecile) {
        if (collector.samples() > 0)
          std::fprintf(stderr, "cov-launch: t = %.1f / %g, rms error %.4g (%lld samples)\n",
                       collector.lastTime(), scenario.duration, collector.lastRmsError(),
                       static_cast<long long>(collector.samples()));
        lastProgress = now;
        lastDecile = decile;
      }
    }
  } catch (...) {
    cov::launch::stopChildren(children, grace);
    throw;
  }
  const double wall = cov::net::nowSeconds() - t0;
  cov::launch::stopChildren(children, grace);
  std::cerr << "cov-launch: exit codes:";
  for (const auto& c : children) {
    std::cerr << " " << c.name() << "=" << c.describe() << ";";
    if (!stopped && !c.succeeded() && c.name() != "lcm-logger") exitCode = exitCode ? exitCode : 1;
  }
  std::cerr << "\ncov-launch: counters: " << collector.endpoint().counters().line() << "\n";
  for (const auto& [name, s] : collector.statuses())
    std::cerr << "cov-launch: last status of " << name << ": state " << int(s.state) << " tick "
              << s.tick << " received " << s.received << " dropped " << s.dropped << " rejected "
              << s.rejected << "\n";
  if (exitCode == 0) {
    if (!collector.finished() || collector.missing() != 0) {
      std::cerr << "cov-launch: error: " << collector.missing() << " metrics samples missing\n";
      return 1;
    }
    const cov::report::RunResult r = collector.result(wall);
    cov::team::writeRunOutputs(outDir, scenario, r, plots);
    std::cout << "\n";
    cov::report::printSummaryTable(std::cout, {cov::report::summariseRun(r)});
    std::cout << "\nwall time " << wall << " s. Outputs in " << outDir << "/\n";
  }
  return exitCode;
}

}  // namespace

int main(int argc, char** argv) {
  return cov::runMain("cov-launch", kUsage, [&] { return run(argc, argv); });
}
