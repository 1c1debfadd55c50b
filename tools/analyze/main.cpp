// cov-analyze: a mission rebuilt from an lcm-logger file (or a live bus): cov-sim's true
// metrics when they were recorded, the team's own map and ê from the deltas alone, the
// per-channel table, and the coverage map over time (Fig. 1 frames). The outputs are cov-run's
// (the shared report writers).
#include <cov/util/CommandLine.h>

#include "Analyzer.h"

namespace {

constexpr const char* kUsage =
    "usage: cov-analyze LOG.lcm [--out DIR] [--scenario SCENARIO.ini] [--mission ID]\n"
    "                   [--from T] [--to T] [--every N] [--agents I,J,...] [--sample-every T]\n"
    "                   [--no-plots] [--no-frames] [--quiet]\n"
    "       cov-analyze --live [--lcm-url URL] --scenario SCENARIO.ini [--out DIR] [...]\n"
    "\n"
    "  LOG.lcm          a file written by lcm-logger (cov-launch --log); a file cut mid-write\n"
    "                   or still being written is read to its last whole event\n"
    "  --live           subscribe to a bus instead (lcm-logplayer, a running mission); stops\n"
    "                   at the mission's last step or on Ctrl-C\n"
    "  --lcm-url URL    with --live (default: $LCM_DEFAULT_URL, then LCM's default)\n"
    "  --scenario FILE  the mission's scenario (geometry, A, B, Λ*, Φ, dt: not in the messages);\n"
    "                   default: scenario.ini beside the log (cov-launch --out writes it)\n"
    "  --mission ID     the mission to follow (default: the first seen)\n"
    "  --key-file FILE  the team's key: only sealed messages are taken, the others counted\n"
    "                   (default: $COV_KEY_FILE, else none)\n"
    "  --out DIR        output folder (default: <log without .lcm>-analysis/)\n"
    "  --from T --to T  the time window of the reports and frames [time units]\n"
    "  --every N        a map frame every N steps (default: 50 frames over the mission)\n"
    "  --agents I,J     the agents drawn in the frames (default: all)\n"
    "  --sample-every T the Λ distribution samples of the team view (default 5, cov-launch's)\n"
    "  --no-plots       no gnuplot pictures (data files only)\n"
    "  --no-frames      no map frames\n"
    "  --quiet          no tables on stdout (the channel table, the summaries); files and the\n"
    "                   notes on stderr are unchanged\n";

}  // namespace

int main(int argc, char** argv) {
  return cov::runMain("cov-analyze", kUsage, [&] {
    return cov::analyze::Analyzer(cov::analyze::parseAnalyzeOptions(argc, argv)).run();
  });
}
