#pragma once

#include <cov/net/NodeOptions.h>
#include <cov/scenario/Scenario.h>
#include <cov/team/RunCollector.h>

#include <cstdint>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "ChildProcess.h"

namespace cov::launch {

/// What cov-launch does when a child ends before the mission does (--on-exit): stop the
/// mission, go on without it, or start it again with the same command.
enum class OnExit { kStop, kContinue, kRestart };

/// @throw UsageError for anything but stop, continue or restart
OnExit parseOnExit(const std::string& option, const std::string& value);

/// cov-launch's command line: its own flags, and the nodes' options it hands to every child.
struct LaunchOptions {
  std::string logFile;               //!< --log: also run lcm-logger into it
  std::string outDir;                //!< --out (default: runs/<scenario>-lcm-<date>-<time>/)
  double lateDelay{1.0};             //!< --late-delay [wall s]
  double grace{1.5};                 //!< --grace: after SIGINT, before SIGKILL [wall s]
  double timeout{0.0};               //!< --timeout [wall s]; 0: none
  bool dumpMaps{false};              //!< --dump-maps
  bool plots{true};                  //!< --no-plots
  bool progress{false};              //!< --progress, or stderr is a terminal
  OnExit onExit{OnExit::kContinue};  //!< --on-exit: the agents and the coordinator
  OnExit onSimExit{OnExit::kStop};   //!< --on-exit-sim: cov-sim (stop or restart)
  net::NodeOptions node;             //!< the rest; the mission defaults to cov-<pid>
};

/// @throw HelpRequested on -h/--help, UsageError for a flag that cannot be used
LaunchOptions parseLaunchOptions(int argc, char** argv);

/// One mission as separate processes over LCM: starts cov-coordinator, the agents, cov-sim
/// (and lcm-logger), follows cov-sim's true metrics, stops every child at the end, on
/// Ctrl-C/SIGTERM, on a child's death (as --on-exit says) or the timeout, reports their exit
/// codes and writes cov-run's outputs from the metrics.
class Launcher {
 public:
  /// Loads the scenario, writes the outputs folder's scenario.ini, opens LCM.
  /// @throw UsageError for a late agent outside the team, std::runtime_error
  explicit Launcher(LaunchOptions options);

  /// @return the exit code: 0, 1 (a child died under --on-exit stop, the timeout, fewer than
  /// two samples), 130 (interrupted)
  int run();

 private:
  void startChildren();
  void startAgent(int i);
  void startLateAgents(double now);
  int waitForTheTeam();
  bool childDied(double now);
  void writeProcesses() const;
  void checkLog() const;
  bool teamFinished(double now);
  void showProgress(double now);
  int collectChildren(int exitCode, bool stopped);
  int report(double wall);
  std::vector<std::string> dumpArguments(const std::string& process) const;

  LaunchOptions o_;
  Scenario scenario_;
  int agents_;
  std::string outDir_;
  lcm::LCM lcm_;
  team::RunCollector collector_;
  std::string bin_;
  std::vector<std::string> common_;  // the node options every child gets
  std::vector<ChildProcess> children_;
  std::vector<int> lateToStart_;
  std::vector<int> deaths_;  // per child, before the mission's end
  double t0_{0.0};
  // The waiting loop's state.
  double lastProgress_{0.0};
  std::int64_t lastDecile_{-1};
  bool simDone_{false};
  double endSeen_{0.0};
};

}  // namespace cov::launch
