#include "Launcher.h"

#include <cov/analysis/LogReader.h>
#include <cov/net/Clock.h>
#include <cov/net/EventLoop.h>
#include <cov/net/LcmUrl.h>
#include <cov/net/ProcessNames.h>
#include <cov/report/OutputFiles.h>
#include <cov/team/RunOutputs.h>
#include <cov/util/CommandLine.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace cov::launch {

namespace {

// The logger runs ahead of the nodes when the system allows (see startChildren), and is
// given at least kLoggerGrace seconds to close its file once the nodes have stopped.
constexpr const char* kLoggerName = "lcm-logger";
constexpr int kLoggerNice = -10;
constexpr double kLoggerGrace = 5.0;
// --on-exit restart: a child is started again at most once per kRestartGap wall seconds after
// its last start, and at most kMaxRestarts times (a program that cannot run is not restarted
// in a loop); after that it is left out, as with continue.
constexpr double kRestartGap = 1.0;
constexpr int kMaxRestarts = 10;

const char* policyName(OnExit p) {
  return p == OnExit::kStop ? "stop" : p == OnExit::kContinue ? "continue" : "restart";
}

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Scenario loadChecked(const LaunchOptions& o) {
  Scenario s = Scenario::load(o.node.scenarioPath, o.node.overrides);
  for (int i : o.node.lateAgents)
    if (i < 0 || i >= s.agentCount())
      throw UsageError("--late-agent " + std::to_string(i) + ": no such agent");
  return s;
}

// The outputs folder with the effective scenario, written before anything is started.
std::string prepareOutputs(const std::string& outDir, const Scenario& scenario) {
  const std::string dir =
      outDir.empty() ? report::defaultOutputDir(scenario.name + "-lcm") : outDir;
  std::filesystem::create_directories(dir);
  std::ofstream f(dir + "/scenario.ini");
  f << scenario.dump();
  return dir;
}

lcm::LCM& opened(lcm::LCM& lcm, const std::string& url) {
  if (!lcm.good()) throw std::runtime_error("cannot open LCM at \"" + url + "\"");
  return lcm;
}

}  // namespace

OnExit parseOnExit(const std::string& option, const std::string& value) {
  if (value == "stop") return OnExit::kStop;
  if (value == "continue") return OnExit::kContinue;
  if (value == "restart") return OnExit::kRestart;
  throw UsageError(option + " \"" + value + "\": expected stop, continue or restart");
}

LaunchOptions parseLaunchOptions(int argc, char** argv) {
  // Launcher flags are taken out; the rest is parsed as the nodes' own options.
  LaunchOptions o;
  o.progress = isatty(STDERR_FILENO) != 0;
  std::vector<char*> nodeArgv{argv[0]};
  bool missionGiven = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return optionValue(argc, argv, i); };
    auto seconds = [&](const std::string& v) { return parseNumber(a, v, 0.0); };
    if (a == "-h" || a == "--help") throw HelpRequested{};
    if (a == "--log")
      o.logFile = value();
    else if (a == "--out")
      o.outDir = value();
    else if (a == "--late-delay")
      o.lateDelay = seconds(value());
    else if (a == "--grace")
      o.grace = seconds(value());
    else if (a == "--timeout")
      o.timeout = seconds(value());
    else if (a == "--dump-maps")
      o.dumpMaps = true;
    else if (a == "--no-plots")
      o.plots = false;
    else if (a == "--progress")
      o.progress = true;
    else if (a == "--on-exit")
      o.onExit = parseOnExit(a, value());
    else if (a == "--on-exit-sim") {
      o.onSimExit = parseOnExit(a, value());
      if (o.onSimExit == OnExit::kContinue)
        throw UsageError("--on-exit-sim continue: without cov-sim nothing moves (stop or restart)");
    } else {
      if (a == "--mission") missionGiven = true;
      if (a == "--id" || a == "--dump-map") throw UsageError(a + " is a cov-agent/cov-sim option");
      nodeArgv.push_back(argv[i]);
    }
  }
  o.node = net::parseNodeOptions(static_cast<int>(nodeArgv.size()), nodeArgv.data(), false);
  if (!missionGiven) o.node.mission = "cov-" + std::to_string(getpid());
  return o;
}

Launcher::Launcher(LaunchOptions options)
    : o_(std::move(options)),
      scenario_(loadChecked(o_)),
      agents_(scenario_.agentCount()),
      outDir_(prepareOutputs(o_.outDir, scenario_)),
      lcm_(o_.node.url),
      collector_(opened(lcm_, o_.node.url), scenario_, o_.node.mission, o_.node.queueCapacity,
                 o_.node.key) {
  net::installStopHandlers();
  bin_ = executableDir();
  common_ = net::nodeArguments(o_.node);
}

int Launcher::run() {
  t0_ = net::nowSeconds();
  std::cerr << "cov-launch: " << scenario_.name << ", " << agents_ << " agents, "
            << scenario_.duration << " time units, " << net::modeName(o_.node.mode)
            << ", mission \"" << o_.node.mission << "\" on " << o_.node.url << "\n";
  int exitCode = 0;
  try {
    startChildren();
    exitCode = waitForTheTeam();
  } catch (...) {
    stopChildren(children_, o_.grace);
    throw;
  }
  const double wall = net::nowSeconds() - t0_;
  const bool stopped = exitCode == 130;
  exitCode = collectChildren(exitCode, stopped);
  return exitCode == 0 ? report(wall) : exitCode;
}

std::vector<std::string> Launcher::dumpArguments(const std::string& process) const {
  if (!o_.dumpMaps) return {};
  return {"--dump-map", outDir_ + "/map-" + process + ".txt"};
}

void Launcher::startAgent(int i) {
  children_.emplace_back(
      net::agentName(i), bin_ + "/cov-agent",
      with(with(common_, {"--id", std::to_string(i)}), dumpArguments(net::agentName(i))));
}

void Launcher::startChildren() {
  // The logger gets the nodes' receive buffer, and runs ahead of them when the system
  // allows: lcm-logger 1.3.1 holds 30 messages per subscription, and drops the next of a
  // lockstep burst whenever the busy nodes keep it off the CPU for longer than that.
  if (!o_.logFile.empty())
    children_.emplace_back(
        kLoggerName, "lcm-logger",
        std::vector<std::string>{"-f", "--lcm-url=" + net::withReceiveBuffer(o_.node.url),
                                 o_.logFile},
        kLoggerNice);
  children_.emplace_back("cov-coordinator", bin_ + "/cov-coordinator",
                         with(common_, dumpArguments("cov-coordinator")));
  const std::vector<int>& late = o_.node.lateAgents;
  for (int i = 0; i < agents_; ++i) {
    if (std::find(late.begin(), late.end(), i) != late.end())
      lateToStart_.push_back(i);
    else
      startAgent(i);
  }
  std::vector<std::string> simArgs = with(common_, dumpArguments("cov-sim"));
  for (int i : late) simArgs.insert(simArgs.end(), {"--late-agent", std::to_string(i)});
  children_.emplace_back("cov-sim", bin_ + "/cov-sim", simArgs);
}

void Launcher::startLateAgents(double now) {
  if (lateToStart_.empty() || now - t0_ < o_.lateDelay) return;
  for (int i : lateToStart_) startAgent(i);
  lateToStart_.clear();
}

// A child that ended is a death unless it is cov-sim ending well, or any child ending well
// once the mission is over. A death is reported, and handled as --on-exit (the agents and
// the coordinator) or --on-exit-sim says; lcm-logger's is reported alone. @return true when
// the mission must stop.
bool Launcher::childDied(double now) {
  const bool ending = simDone_ || collector_.finished();
  bool stop = false;
  deaths_.resize(children_.size(), 0);
  for (std::size_t i = 0; i < children_.size(); ++i) {
    ChildProcess& c = children_[i];
    const bool isSim = c.name() == net::kSimName;
    const bool isLogger = c.name() == kLoggerName;
    const OnExit policy = isSim ? o_.onSimExit : isLogger ? OnExit::kContinue : o_.onExit;
    if (c.running() && c.poll()) {
      if (isSim && c.succeeded()) {
        simDone_ = true;
        continue;
      }
      if (ending && c.succeeded()) continue;
      ++deaths_[i];
      const bool restartable = policy == OnExit::kRestart && c.restarts() < kMaxRestarts;
      std::cerr << "cov-launch: " << c.name() << " died: " << c.describe() << " ("
                << (policy == OnExit::kStop ? "stopping the mission"
                    : restartable           ? "starting it again"
                                            : "going on without it")
                << ", --on-exit" << (isSim ? "-sim " : " ") << policyName(policy) << ")\n";
      stop = stop || policy == OnExit::kStop;
    }
    // A restart waits kRestartGap after the last start; none once the mission is over.
    if (!c.running() && deaths_[i] > 0 && policy == OnExit::kRestart && !ending &&
        c.restarts() < kMaxRestarts && now - c.startedAt() >= kRestartGap) {
      c.restart();
      std::cerr << "cov-launch: started " << c.name() << " again (restart " << c.restarts()
                << " of at most " << kMaxRestarts << ")\n";
    }
  }
  return stop;
}

// The log ends on a whole event: lcm-logger closes its file on SIGINT, but one killed (or a
// full disk) leaves a partial event at the end, which is cut off here with a warning.
// Reads the whole log (LogReader: about 10^5 events a second): only after such a logger.
void Launcher::checkLog() const {
  try {
    analysis::LogReader r(o_.logFile);
    while (r.next()) {
    }
    if (r.trailingBytes() > 0) {
      std::filesystem::resize_file(o_.logFile, static_cast<std::uintmax_t>(r.goodBytes()));
      std::cerr << "cov-launch: warning: the log " << o_.logFile << " ended in a partial event ("
                << r.trailingBytes() << " bytes): cut after its last whole event, " << r.events()
                << " events\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "cov-launch: warning: " << e.what() << "\n";
  }
}

// processes.csv: each child's deaths during the mission, restarts and last exit.
void Launcher::writeProcesses() const {
  std::ofstream f(outDir_ + "/processes.csv");
  f << "process,deaths,restarts,exit\n";
  for (std::size_t i = 0; i < children_.size(); ++i)
    f << children_[i].name() << ',' << (i < deaths_.size() ? deaths_[i] : 0) << ','
      << children_[i].restarts() << ',' << children_[i].describe() << '\n';
}

// Over when cov-sim has ended, the others too and every sample is in, or 5 s after the end
// was first seen (lcm-logger runs until it is stopped).
bool Launcher::teamFinished(double now) {
  if (!simDone_ && !collector_.finished()) return false;
  if (endSeen_ == 0.0) endSeen_ = now;
  bool others = false;
  for (auto& c : children_) others = others || (c.running() && c.name() != kLoggerName);
  return (simDone_ && !others && collector_.finished()) || now - endSeen_ > 5.0;
}

void Launcher::showProgress(double now) {
  const std::int64_t decile =
      collector_.total() > 0
          ? (10 * std::max<std::int64_t>(0, collector_.samples() - 1)) / collector_.total()
          : 0;
  if (!(o_.progress && now - lastProgress_ >= 0.5) && decile == lastDecile_) return;
  if (collector_.samples() > 0)
    std::fprintf(stderr, "cov-launch: t = %.1f / %g, rms error %.4g (%lld samples)\n",
                 collector_.lastTime(), scenario_.duration, collector_.lastRmsError(),
                 static_cast<long long>(collector_.samples()));
  lastProgress_ = now;
  lastDecile_ = decile;
}

int Launcher::waitForTheTeam() {
  for (;;) {
    net::handleFor(lcm_, 0.02);
    const double now = net::nowSeconds();
    collector_.poll(now);
    if (net::stopRequested()) {
      std::cerr << "cov-launch: interrupted, stopping the team\n";
      return 130;
    }
    startLateAgents(now);
    if (childDied(now)) return 1;
    if (teamFinished(now)) return 0;
    if (o_.timeout > 0.0 && now - t0_ > o_.timeout) {
      std::cerr << "cov-launch: timeout after " << o_.timeout << " s\n";
      return 1;
    }
    showProgress(now);
  }
}

// Stops the children, the nodes first and lcm-logger last, so that the log holds everything
// they sent and ends on a whole event (checkLog). A child that failed at the end is a failure
// (one that died during the mission was handled by --on-exit, in childDied).
int Launcher::collectChildren(int exitCode, bool stopped) {
  const auto isLogger = [](const ChildProcess& c) { return c.name() == kLoggerName; };
  stopChildren(children_, o_.grace, [&](const ChildProcess& c) { return !isLogger(c); });
  stopChildren(children_, std::max(o_.grace, kLoggerGrace), isLogger);
  // lcm-logger that ended by itself on SIGINT closed its file on a whole event; only one
  // killed or failed (a full disk) needs the log read through.
  if (!o_.logFile.empty())
    for (const ChildProcess& c : children_)
      if (isLogger(c) && !c.succeeded()) checkLog();
  std::cerr << "cov-launch: exit codes:";
  deaths_.resize(children_.size(), 0);
  for (std::size_t i = 0; i < children_.size(); ++i) {
    const ChildProcess& c = children_[i];
    std::cerr << " " << c.name() << "=" << c.describe() << ";";
    if (!stopped && !c.succeeded() && c.name() != kLoggerName && deaths_[i] == 0)
      exitCode = exitCode ? exitCode : 1;
  }
  writeProcesses();
  std::cerr << "\ncov-launch: counters: " << collector_.endpoint().counters().line() << "\n";
  for (const auto& [name, s] : collector_.statuses())
    std::cerr << "cov-launch: last status of " << name << ": state " << int(s.state) << " tick "
              << s.tick << " received " << s.received << " dropped " << s.dropped << " rejected "
              << s.rejected << " (unsigned " << s.rejected_unsigned << " forged "
              << s.rejected_forged << " replayed " << s.rejected_replayed << ")\n";
  return exitCode;
}

// The outputs from cov-sim's metrics; samples lost on the way (and not sent again on request)
// are interpolated, or missing at the end, and counted in summary.json's metrics_missing.
int Launcher::report(double wall) {
  collector_.finish();
  report::RunResult r = collector_.result(wall);
  const std::int64_t tail = collector_.total() + 1 - static_cast<std::int64_t>(r.samples.size());
  r.metricsMissing += tail;
  if (collector_.missing() > 0 || collector_.recovered() > 0)
    std::cerr << "cov-launch: metrics: " << collector_.missing() << " of " << collector_.total() + 1
              << " samples never arrived (" << collector_.interpolated() << " interpolated, "
              << tail << " missing at the end), " << collector_.recovered()
              << " late or sent again, " << collector_.repairRequests() << " repair requests\n";
  if (r.samples.size() < 2) {
    std::cerr << "cov-launch: error: fewer than two metrics samples arrived: no outputs\n";
    return 1;
  }
  team::writeRunOutputs(outDir_, scenario_, r, o_.plots);
  std::cout << "\n";
  report::printSummaryTable(std::cout, {report::summariseRun(r)});
  std::cout << "\nwall time " << wall << " s. Outputs in " << outDir_ << "/\n";
  return 0;
}

}  // namespace cov::launch
