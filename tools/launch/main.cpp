// cov-launch: one mission as separate processes over LCM: cov-sim, cov-coordinator, one
// cov-agent per agent (and lcm-logger); shows progress, writes cov-run's outputs from the
// true metrics cov-sim publishes, stops every child at the end or on Ctrl-C/SIGTERM and
// reports their exit codes.
#include <cov/scenario/Scenario.h>
#include <cov/util/CommandLine.h>

#include <string>

#include "Launcher.h"

namespace {

constexpr const char* kUsage =
    "usage: cov-launch SCENARIO.ini [--mode lockstep|realtime] [--log FILE.lcm]\n"
    "                  [--lcm-url URL] [--seed N] [--set section.key=value ...] [--out DIR]\n"
    "                  [--mission ID] [--late-agent I] [--late-delay S] [--dump-maps]\n"
    "                  [--grace S] [--timeout S] [--no-plots] [--progress]\n"
    "                  [--on-exit stop|continue|restart] [--on-exit-sim stop|restart]\n"
    "                  [node options]\n"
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
    "  --on-exit P       when an agent or the coordinator dies before the end: stop the\n"
    "                    mission, continue without it (default), or restart it (the same\n"
    "                    command, at most 10 times, 1 s apart); reported on stderr and in\n"
    "                    DIR/processes.csv\n"
    "  --on-exit-sim P   the same for cov-sim, the world: stop (default) or restart\n"
    "node options, handed to every child (cov-sim --help): --rtf --deadline --pose-timeout\n"
    "  --start-timeout --keyframe-every --tile --sample-every --drain --queue --power --quiet\n";

}  // namespace

int main(int argc, char** argv) {
  const std::string usage = std::string(kUsage) + "\n" + cov::scenarioStrategiesHelp();
  return cov::runMain("cov-launch", usage, [&] {
    return cov::launch::Launcher(cov::launch::parseLaunchOptions(argc, argv)).run();
  });
}
