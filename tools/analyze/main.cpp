// cov-analyze: a mission rebuilt from an lcm-logger file (or a live bus): cov-sim's true
// metrics when they were recorded, the team's own map and ê from the deltas alone, the
// per-channel table, and the coverage map over time (Fig. 1 frames). The outputs are cov-run's
// (the shared report writers).
#include <cov/analysis/LogReader.h>
#include <cov/analysis/MissionAnalysis.h>
#include <cov/mission/Team.h>
#include <cov/net/Clock.h>
#include <cov/net/EventLoop.h>
#include <cov/net/LcmUrl.h>
#include <cov/net/NodeOptions.h>
#include <cov/report/OutputFiles.h>
#include <cov/report/Plots.h>
#include <cov/report/Summary.h>
#include <cov/scenario/Scenario.h>
#include <cov/team/RunOutputs.h>
#include <cov/util/CommandLine.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using cov::net::UsageError;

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
    "  --out DIR        output folder (default: <log without .lcm>-analysis/)\n"
    "  --from T --to T  the time window of the reports and frames [time units]\n"
    "  --every N        a map frame every N steps (default: 50 frames over the mission)\n"
    "  --agents I,J     the agents drawn in the frames (default: all)\n"
    "  --sample-every T the Λ distribution samples of the team view (default 5, cov-launch's)\n"
    "  --no-plots       no gnuplot pictures (data files only)\n"
    "  --no-frames      no map frames\n";

struct Options {
  std::string log;
  bool live{false};
  std::string url;
  std::string scenario;
  std::string mission;
  std::string out;
  double from{-std::numeric_limits<double>::infinity()};
  double to{std::numeric_limits<double>::infinity()};
  long every{0};
  std::vector<int> agents;
  double sampleEvery{5.0};
  bool plots{true};
  bool frames{true};
  bool quiet{false};
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return cov::optionValue(argc, argv, i); };
    if (a == "-h" || a == "--help") throw cov::HelpRequested{};
    if (a == "--live")
      o.live = true;
    else if (a == "--lcm-url")
      o.url = value();
    else if (a == "--scenario")
      o.scenario = value();
    else if (a == "--mission")
      o.mission = value();
    else if (a == "--out")
      o.out = value();
    else if (a == "--from")
      o.from = cov::parseNumber(a, value());
    else if (a == "--to")
      o.to = cov::parseNumber(a, value());
    else if (a == "--sample-every") {
      o.sampleEvery = cov::parseNumber(a, value());
      if (!(o.sampleEvery > 0.0)) throw UsageError("--sample-every: must be > 0");
    } else if (a == "--every") {
      const double n = cov::parseNumber(a, value());
      if (n < 1 || n != std::floor(n)) throw UsageError("--every: expected a whole number >= 1");
      o.every = static_cast<long>(n);
    } else if (a == "--agents") {
      std::stringstream ss(value());
      std::string item;
      while (std::getline(ss, item, ',')) {
        const double id = cov::parseNumber("--agents", item);
        if (id < 0 || id != std::floor(id))
          throw UsageError("--agents \"" + item + "\": not an agent id");
        o.agents.push_back(static_cast<int>(id));
      }
    } else if (a == "--no-plots")
      o.plots = false;
    else if (a == "--no-frames")
      o.frames = false;
    else if (a == "--quiet")
      o.quiet = true;
    else if (!a.empty() && a[0] == '-')
      throw UsageError("unknown option " + a);
    else if (o.log.empty())
      o.log = a;
    else
      throw UsageError("one log only (\"" + a + "\")");
  }
  if (o.live == !o.log.empty())
    throw UsageError(o.live ? "--live takes no log file" : "no log file");
  if (!o.url.empty() && !o.live) throw UsageError("--lcm-url needs --live");
  if (o.from > o.to) throw UsageError("--from is after --to");
  if (o.scenario.empty() && !o.live) {
    const fs::path beside = fs::path(o.log).parent_path() / "scenario.ini";
    if (fs::exists(beside)) o.scenario = beside.string();
  }
  if (o.scenario.empty())
    throw UsageError(
        "--scenario is needed (the domain, A, B, Λ* and dt are in no message), "
        "and there is no scenario.ini beside the log");
  if (o.out.empty())
    o.out = o.live ? "runs/live-analysis"
                   : (fs::path(o.log).replace_extension("").string() + "-analysis");
  return o;
}

// The run restricted to the window [from, to].
cov::report::RunResult window(cov::report::RunResult r, double from, double to) {
  auto out = [&](double t) { return t < from - 1e-9 || t > to + 1e-9; };
  r.samples.erase(std::remove_if(r.samples.begin(), r.samples.end(),
                                 [&](const auto& s) { return out(s.time); }),
                  r.samples.end());
  r.distribution.erase(std::remove_if(r.distribution.begin(), r.distribution.end(),
                                      [&](const auto& s) { return out(s.time); }),
                       r.distribution.end());
  return r;
}

// Writes cov-run's files for one run into dir; false when there is too little to summarise.
bool writeRun(const std::string& dir, const cov::Scenario& scenario,
              const cov::report::RunResult& run, bool plots, const std::string& what, bool quiet) {
  if (run.samples.size() < 2) {
    std::cerr << "cov-analyze: " << what << ": fewer than two samples in the window, no summary\n";
    return false;
  }
  cov::team::writeRunOutputs(dir, scenario, run, plots);
  if (!quiet) {
    std::cout << "\n"
              << what << " (t = " << run.samples.front().time << " .. " << run.samples.back().time
              << ", " << run.samples.size() << " samples), in " << dir << "/:\n";
    cov::report::printSummaryTable(std::cout, {cov::report::summariseRun(run)});
  }
  return true;
}

struct Frame {
  std::string stem;
  double time;
};

int run(int argc, char** argv) {
  const Options o = parse(argc, argv);
  const cov::Scenario scenario = cov::Scenario::load(o.scenario);
  const int agents = scenario.agentCount();
  for (int id : o.agents)
    if (id >= agents)
      throw UsageError("--agents: no agent " + std::to_string(id) + " in a team of " +
                       std::to_string(agents));
  const long steps = static_cast<long>(scenario.steps());
  const long every = o.every > 0 ? o.every : std::max(1L, steps / 50);
  const double target = scenario.target.png.empty() ? scenario.target.value : scenario.target.hi;
  fs::create_directories(o.out);
  const std::string mapsDir = o.out + "/maps";
  if (o.frames) fs::create_directories(mapsDir);

  cov::analysis::MissionAnalysis analysis(scenario, o.mission, o.sampleEvery);
  std::vector<Frame> frames;
  analysis.team().onStep = [&](const cov::analysis::TeamView& v) {
    if (!o.frames || v.tick() % every != 0) return;
    const double t = v.map().time();
    if (t < o.from - 1e-9 || t > o.to + 1e-9) return;
    std::vector<cov::report::SnapshotAgent> drawn;
    std::vector<int> assigned;
    for (int i = 0; i < agents; ++i) {
      const cov::analysis::AgentView& a = v.agents()[static_cast<std::size_t>(i)];
      assigned.push_back(a.objectiveId);
      const bool chosen =
          o.agents.empty() || std::find(o.agents.begin(), o.agents.end(), i) != o.agents.end();
      if (chosen && a.seen) drawn.push_back({a.position, a.radius, a.power});
    }
    char stem[32];
    std::snprintf(stem, sizeof stem, "frame-%04zu", frames.size());
    cov::report::writeSnapshot(mapsDir, stem, v.map(), drawn, v.objectives(), assigned);
    frames.push_back({stem, t});
  };

  // Read.
  cov::analysis::LogReader* reader = nullptr;
  std::unique_ptr<cov::analysis::LogReader> readerOwner;
  const auto t0 = std::chrono::steady_clock::now();
  std::int64_t firstUtime = 0, lastUtime = 0;
  if (!o.live) {
    readerOwner = std::make_unique<cov::analysis::LogReader>(o.log);
    reader = readerOwner.get();
    while (const lcm::LogEvent* e = reader->next()) {
      if (reader->events() == 1) firstUtime = e->timestamp;
      lastUtime = e->timestamp;
      analysis.onEvent(e->channel, e->data, e->datalen, e->timestamp);
    }
  } else {
    const std::string url = cov::net::resolveLcmUrl(o.url);
    lcm::LCM bus(url);
    if (!bus.good()) throw std::runtime_error("cannot open LCM at \"" + url + "\"");
    lcm::Subscription* sub = analysis.subscribeAll(bus);
    cov::net::installStopHandlers();
    std::cerr << "cov-analyze: listening on " << url << " (Ctrl-C to stop)\n";
    double endSeen = 0.0;
    firstUtime = cov::net::nowUtime();
    while (!cov::net::stopRequested()) {
      cov::net::handleFor(bus, 0.05);
      if (analysis.ended()) {
        const double now = cov::net::nowSeconds();
        if (endSeen == 0.0) endSeen = now;
        if (now - endSeen > 0.5) break;  // late stragglers of the last step
      }
    }
    lastUtime = cov::net::nowUtime();
    bus.unsubscribe(sub);
  }
  analysis.finish();
  const double readSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double eventsPerSecond =
      readSeconds > 0 ? static_cast<double>(analysis.events()) / readSeconds : 0.0;

  nlohmann::json info;
  info["source"] = o.live ? "live:" + cov::net::resolveLcmUrl(o.url) : o.log;
  info["scenario"] = o.scenario;
  info["mission"] = analysis.mission();
  info["events"] = analysis.events();
  info["foreign_events"] = analysis.foreignEvents();
  info["read_seconds"] = readSeconds;
  info["events_per_second"] = eventsPerSecond;
  info["log_seconds"] = 1e-6 * static_cast<double>(lastUtime - firstUtime);
  std::cerr << "cov-analyze: " << analysis.events() << " events in " << readSeconds << " s ("
            << static_cast<long long>(eventsPerSecond) << " events/s), mission \""
            << analysis.mission() << "\"\n";
  if (reader) {
    info["file_bytes"] = reader->fileBytes();
    info["good_bytes"] = reader->goodBytes();
    info["truncated"] = reader->trailingBytes() > 0;
    info["trailing_bytes"] = reader->trailingBytes();
    info["logger_skipped_events"] = reader->eventNumberGaps();
    if (reader->trailingBytes() > 0)
      std::cerr << "cov-analyze: warning: the log is truncated: it ends " << reader->trailingBytes()
                << " bytes into an event, after the last whole event at byte "
                << reader->goodBytes() << " of " << reader->fileBytes()
                << " (cut off mid-write, or still being written); analysed the " << reader->events()
                << " whole events before it\n";
    if (reader->eventNumberGaps() > 0)
      std::cerr << "cov-analyze: warning: lcm-logger skipped " << reader->eventNumberGaps()
                << " event numbers\n";
  }
  for (const auto& [id, n] : analysis.otherMissions())
    std::cerr << "cov-analyze: " << n << " messages of another mission \"" << id
              << "\" skipped (--mission " << id << " to follow it)\n";
  if (analysis.mission().empty())
    std::cerr << "cov-analyze: warning: no message of the team in the log\n";

  // Channels.
  const auto rows = analysis.channels();
  cov::analysis::writeChannelsCsv(o.out + "/channels.csv", rows);
  if (!o.quiet) {
    std::cout << "\n";
    cov::analysis::printChannelTable(std::cout, rows);
  }

  // The true metrics (cov-sim) and the team's view (deltas alone).
  const cov::analysis::TeamView& team = analysis.team();
  const std::int64_t total = static_cast<std::int64_t>(scenario.steps());
  cov::report::RunResult truth;
  if (analysis.hasTruth()) truth = analysis.truth()->prefix(info["log_seconds"].get<double>());
  const std::uint64_t seed = truth.samples.empty() ? scenario.seed : truth.seed;
  const std::string power =
      truth.samples.empty() ? cov::teamPowerName(scenario, std::nullopt) : truth.power;
  cov::report::RunResult teamRun = team.result(seed, power);
  teamRun.wallSeconds = info["log_seconds"].get<double>();
  info["truth_samples"] = truth.samples.size();
  info["team_samples"] = teamRun.samples.size();
  info["team_first_tick"] = team.firstTick();
  info["team_missing_deltas"] = team.missingDeltas();
  info["team_late_deltas"] = team.lateDeltas();
  info["total_ticks"] = total;
  if (!truth.samples.empty() && static_cast<std::int64_t>(truth.samples.size()) < total + 1) {
    const std::int64_t received = analysis.truth()->samples();
    if (received > static_cast<std::int64_t>(truth.samples.size()))
      std::cerr << "cov-analyze: warning: " << analysis.truth()->missing()
                << " of cov-sim's metrics samples were lost; the true reports stop at the "
                   "first gap, t = "
                << truth.samples.back().time
                << " (the team/ reports cover "
                   "the whole log)\n";
    else
      std::cerr << "cov-analyze: cov-sim's metrics end at t = " << truth.samples.back().time
                << " of " << scenario.duration << " (the log stops before the mission's end)\n";
  }
  if (truth.samples.empty())
    std::cerr << "cov-analyze: no metrics of cov-sim in the log: the reports are the team's view\n";

  // ê of the team's map against the truth, sample by sample (equal in lockstep).
  if (!truth.samples.empty() && !teamRun.samples.empty()) {
    double worst = 0.0;
    std::size_t compared = 0;
    for (const auto& s : teamRun.samples) {
      const auto k = static_cast<std::size_t>(std::llround(s.time / scenario.dt));
      if (k >= truth.samples.size()) continue;
      worst = std::max(worst, std::abs(s.rmsError - truth.samples[k].rmsError));
      ++compared;
    }
    info["team_vs_truth_max_rms_difference"] = worst;
    info["team_vs_truth_compared"] = compared;
    std::cerr << "cov-analyze: the team's ê against cov-sim's over " << compared
              << " samples: largest difference " << worst << "\n";
  }
  const bool topFromTruth = !truth.samples.empty();
  writeRun(o.out, scenario, window(topFromTruth ? truth : teamRun, o.from, o.to), o.plots,
           topFromTruth ? "true metrics (cov-sim)" : "the team's view (deltas)", o.quiet);
  writeRun(o.out + "/team", scenario, window(teamRun, o.from, o.to), o.plots,
           "the team's view (from the deltas alone)", o.quiet);

  // Frames: Fig. 1 over time.
  info["frames"] = frames.size();
  int framePlotsOk = 0;
  if (o.plots) {
    for (const Frame& f : frames) {
      char title[160];
      std::snprintf(title, sizeof title, "mission %s, the team's map, t = %.1f",
                    analysis.mission().c_str(), f.time);
      const cov::report::PlotResult p =
          cov::report::plotCoverageMap(mapsDir, f.stem, target, title);
      if (p.ok)
        ++framePlotsOk;
      else
        std::cerr << "cov-analyze: warning: frame " << p.png << " not drawn: " << p.message << "\n";
    }
    if (framePlotsOk > 1 && std::system("command -v ffmpeg > /dev/null 2>&1") == 0) {
      const std::string cmd =
          "ffmpeg -loglevel error -y -framerate 10 -i '" + mapsDir +
          "/frame-%04d.png' -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' '" + o.out +
          "/coverage.mp4'";
      if (std::system(cmd.c_str()) == 0) info["video"] = o.out + "/coverage.mp4";
    }
  }
  info["frame_pictures"] = framePlotsOk;
  {
    std::ofstream f(o.out + "/analysis.json");
    f << info.dump(2) << "\n";
  }
  std::cerr << "cov-analyze: " << frames.size() << " frames";
  if (o.plots) std::cerr << " (" << framePlotsOk << " drawn)";
  std::cerr << "; outputs in " << o.out << "/\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cov::runMain("cov-analyze", kUsage, [&] { return run(argc, argv); });
}
