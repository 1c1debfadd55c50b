#include "Analyzer.h"

#include <cov/analysis/AgentList.h>
#include <cov/mission/Team.h>
#include <cov/net/Clock.h>
#include <cov/net/EventLoop.h>
#include <cov/net/LcmUrl.h>
#include <cov/net/NodeOptions.h>
#include <cov/net/ReplicaLifecycle.h>
#include <cov/process/Spawn.h>
#include <cov/report/OutputFiles.h>
#include <cov/report/Plots.h>
#include <cov/report/Summary.h>
#include <cov/team/RunOutputs.h>
#include <cov/util/CommandLine.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <system_error>

namespace cov::analyze {

namespace {

namespace fs = std::filesystem;

// The run restricted to the window [from, to].
report::RunResult window(report::RunResult r, double from, double to) {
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
bool writeRun(const std::string& dir, const Scenario& scenario, const report::RunResult& run,
              bool plots, const std::string& what, bool quiet) {
  if (run.samples.size() < 2) {
    std::cerr << "cov-analyze: " << what << ": fewer than two samples in the window, no summary\n";
    return false;
  }
  team::writeRunOutputs(dir, scenario, run, plots);
  if (!quiet) {
    std::cout << "\n"
              << what << " (t = " << run.samples.front().time << " .. " << run.samples.back().time
              << ", " << run.samples.size() << " samples), in " << dir << "/:\n";
    report::printSummaryTable(std::cout, {report::summariseRun(run)});
  }
  return true;
}

// The frames as a video, when ffmpeg is installed. @return whether coverage.mp4 was written
bool writeVideo(const std::string& mapsDir, const std::string& video) {
  const std::string ffmpeg = process::findProgram("ffmpeg");
  if (ffmpeg.empty()) return false;
  try {
    process::SpawnOptions o;
    o.stdinFile = "/dev/null";  // ffmpeg reads its keyboard commands from stdin
    const process::Spawned child = process::spawn(
        ffmpeg,
        {"-loglevel", "error", "-y", "-framerate", "10", "-i", mapsDir + "/frame-%04d.png",
         "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", video},
        o);
    const std::optional<int> status = process::waitFor(child.pid);
    return child.started() && status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0;
  } catch (const std::system_error&) {
    return false;  // no fork: no video, as when ffmpeg is missing
  }
}

}  // namespace

AnalyzeOptions parseAnalyzeOptions(int argc, char** argv) {
  AnalyzeOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return optionValue(argc, argv, i); };
    if (a == "-h" || a == "--help") throw HelpRequested{};
    if (a == "--live")
      o.live = true;
    else if (a == "--lcm-url")
      o.url = value();
    else if (a == "--scenario")
      o.scenario = value();
    else if (a == "--mission")
      o.mission = value();
    else if (a == "--key-file")
      o.keyFile = value();
    else if (a == "--out")
      o.out = value();
    else if (a == "--from")
      o.from = parseNumber(a, value());
    else if (a == "--to")
      o.to = parseNumber(a, value());
    else if (a == "--sample-every") {
      o.sampleEvery = parseNumber(a, value());
      if (!(o.sampleEvery > 0.0)) throw UsageError("--sample-every: must be > 0");
    } else if (a == "--every") {
      const double n = parseNumber(a, value());
      if (n < 1 || n != std::floor(n)) throw UsageError("--every: expected a whole number >= 1");
      o.every = static_cast<long>(n);
    } else if (a == "--agents")
      o.agents = analysis::parseAgentList(a, value());
    else if (a == "--no-plots")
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

Analyzer::Analyzer(AnalyzeOptions options)
    : o_(std::move(options)),
      scenario_(Scenario::load(o_.scenario)),
      agents_(scenario_.agentCount()),
      every_(o_.every > 0 ? o_.every : std::max(1L, static_cast<long>(scenario_.steps()) / 50)),
      target_(report::pictureTarget(scenario_)),
      mapsDir_(o_.out + "/maps"),
      analysis_(scenario_, o_.mission, o_.sampleEvery, net::loadTeamKey(o_.keyFile)) {
  for (int id : o_.agents)
    if (id >= agents_)
      throw UsageError("--agents: no agent " + std::to_string(id) + " in a team of " +
                       std::to_string(agents_));
  fs::create_directories(o_.out);
  if (o_.frames) fs::create_directories(mapsDir_);
  analysis_.team().onStep = [this](const analysis::TeamView& v) { recordFrame(v); };
}

int Analyzer::run() {
  const auto t0 = std::chrono::steady_clock::now();
  if (o_.live)
    listen();
  else
    readLog();
  analysis_.finish();
  describeSource(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  writeChannels();
  writeReports();
  drawFrames();
  writeInfo();
  return 0;
}

// Called by the team view at each step: the data of a Fig. 1 frame every `every` steps of the
// window (pictures are drawn at the end, from these files).
void Analyzer::recordFrame(const analysis::TeamView& v) {
  if (!o_.frames || v.tick() % every_ != 0) return;
  const double t = v.map().time();
  if (t < o_.from - 1e-9 || t > o_.to + 1e-9) return;
  std::vector<report::SnapshotAgent> drawn;
  std::vector<int> assigned;
  for (int i = 0; i < agents_; ++i) {
    const analysis::AgentView& a = v.agents()[static_cast<std::size_t>(i)];
    assigned.push_back(a.objectiveId);
    if (analysis::isListed(o_.agents, i) && a.seen)
      drawn.push_back({a.position, a.radius, a.power, std::nullopt});
  }
  char stem[32];
  std::snprintf(stem, sizeof stem, "frame-%04zu", frames_.size());
  report::writeSnapshot(mapsDir_, stem, v.map(), drawn, v.objectives(), assigned);
  frames_.push_back({stem, t});
}

void Analyzer::readLog() {
  reader_ = std::make_unique<analysis::LogReader>(o_.log);
  while (const lcm::LogEvent* e = reader_->next()) {
    if (reader_->events() == 1) firstUtime_ = e->timestamp;
    lastUtime_ = e->timestamp;
    analysis_.onEvent(e->channel, e->data, e->datalen, e->timestamp);
  }
}

void Analyzer::listen() {
  const std::string url = net::resolveLcmUrl(o_.url);
  lcm::LCM bus(url);
  if (!bus.good()) throw std::runtime_error("cannot open LCM at \"" + url + "\"");
  lcm::Subscription* sub = analysis_.subscribeAll(bus);
  net::installStopHandlers();
  std::cerr << "cov-analyze: listening on " << url << " (Ctrl-C to stop)\n";
  double endSeen = 0.0;
  firstUtime_ = net::nowUtime();
  // A mission that stops moving for kGoneAfter (cov-sim gone: docs/ARCHITECTURE.md
  // "Restarts") is said once, and again when it moves on.
  net::PeerWatch moving(net::nowSeconds());
  std::int64_t tick = -1;
  bool silentSaid = false;
  while (!net::stopRequested()) {
    net::handleFor(bus, 0.05);
    const double now = net::nowSeconds();
    if (analysis_.team().tick() != tick) {
      tick = analysis_.team().tick();
      moving.heard(now);
      if (silentSaid) std::cerr << "cov-analyze: the mission moves again (tick " << tick << ")\n";
      silentSaid = false;
    } else if (tick >= 0 && !silentSaid && !analysis_.ended() && moving.gone(now)) {
      silentSaid = true;
      std::cerr << "cov-analyze: no step for " << net::kGoneAfter << " s (tick " << tick
                << "): cov-sim silent, waiting\n";
    }
    if (analysis_.ended()) {
      if (endSeen == 0.0) endSeen = now;
      if (now - endSeen > 0.5) break;  // late stragglers of the last step
    }
  }
  lastUtime_ = net::nowUtime();
  bus.unsubscribe(sub);
}

// What was read: events, speed, the log's state, other missions.
void Analyzer::describeSource(double readSeconds) {
  const double eventsPerSecond =
      readSeconds > 0 ? static_cast<double>(analysis_.events()) / readSeconds : 0.0;
  info_["source"] = o_.live ? "live:" + net::resolveLcmUrl(o_.url) : o_.log;
  info_["scenario"] = o_.scenario;
  info_["mission"] = analysis_.mission();
  info_["events"] = analysis_.events();
  info_["foreign_events"] = analysis_.foreignEvents();
  info_["read_seconds"] = readSeconds;
  info_["events_per_second"] = eventsPerSecond;
  info_["log_seconds"] = 1e-6 * static_cast<double>(lastUtime_ - firstUtime_);
  std::cerr << "cov-analyze: " << analysis_.events() << " events in " << readSeconds << " s ("
            << static_cast<long long>(eventsPerSecond) << " events/s), mission \""
            << analysis_.mission() << "\"\n";
  if (reader_) {
    const analysis::LogReader& r = *reader_;
    info_["file_bytes"] = r.fileBytes();
    info_["good_bytes"] = r.goodBytes();
    info_["truncated"] = r.trailingBytes() > 0;
    info_["trailing_bytes"] = r.trailingBytes();
    info_["logger_skipped_events"] = r.eventNumberGaps();
    info_["damaged_events"] = r.damagedEvents();
    info_["damaged_bytes"] = r.skippedBytes();
    if (r.damagedEvents() > 0)
      std::cerr << "cov-analyze: warning: " << r.damagedEvents()
                << " damaged places in the log (a bad sync word, or lengths that do not fit in "
                   "the file): skipped "
                << r.skippedBytes() << " bytes to the next event\n";
    if (r.trailingBytes() > 0)
      std::cerr << "cov-analyze: warning: the log is truncated: it ends " << r.trailingBytes()
                << " bytes into an event, after the last whole event at byte " << r.goodBytes()
                << " of " << r.fileBytes()
                << " (cut off mid-write, or still being written); analysed the " << r.events()
                << " whole events before it\n";
    if (r.eventNumberGaps() > 0)
      std::cerr << "cov-analyze: warning: lcm-logger skipped " << r.eventNumberGaps()
                << " event numbers\n";
  }
  for (const auto& [id, n] : analysis_.otherMissions())
    std::cerr << "cov-analyze: " << n << " messages of another mission \"" << id
              << "\" skipped (--mission " << id << " to follow it)\n";
  if (analysis_.mission().empty())
    std::cerr << "cov-analyze: warning: no message of the team in the log\n";
}

void Analyzer::writeChannels() {
  const auto rows = analysis_.channels();
  analysis::writeChannelsCsv(o_.out + "/channels.csv", rows);
  if (!o_.quiet) {
    std::cout << "\n";
    analysis::printChannelTable(std::cout, rows);
  }
}

// The true metrics (cov-sim) and the team's view (deltas alone), each as cov-run's files.
void Analyzer::writeReports() {
  const analysis::TeamView& team = analysis_.team();
  const std::int64_t total = static_cast<std::int64_t>(scenario_.steps());
  const double logSeconds = info_["log_seconds"].get<double>();
  report::RunResult truth;
  if (analysis_.hasTruth()) truth = analysis_.truth()->result(logSeconds);
  const std::uint64_t seed = truth.samples.empty() ? scenario_.seed : truth.seed;
  const std::string power =
      truth.samples.empty() ? teamPowerName(scenario_, std::nullopt) : truth.power;
  report::RunResult teamRun = team.result(seed, power);
  teamRun.wallSeconds = logSeconds;
  info_["truth_samples"] = truth.samples.size();
  info_["team_samples"] = teamRun.samples.size();
  info_["team_first_tick"] = team.firstTick();
  info_["team_missing_deltas"] = team.missingDeltas();
  info_["team_late_deltas"] = team.lateDeltas();
  info_["total_ticks"] = total;
  info_["truth_interpolated"] = truth.metricsMissing;
  if (truth.metricsMissing > 0)
    std::cerr << "cov-analyze: warning: " << truth.metricsMissing
              << " of cov-sim's metrics samples are not in the log: interpolated between their "
                 "neighbours (metrics_missing in summary.json)\n";
  if (!truth.samples.empty() && static_cast<std::int64_t>(truth.samples.size()) < total + 1)
    std::cerr << "cov-analyze: cov-sim's metrics end at t = " << truth.samples.back().time << " of "
              << scenario_.duration << " (the log stops before the mission's end)\n";
  if (truth.samples.empty())
    std::cerr << "cov-analyze: no metrics of cov-sim in the log: the reports are the team's "
                 "view\n";
  compareTeamWithTruth(truth, teamRun);
  const bool topFromTruth = !truth.samples.empty();
  writeRun(o_.out, scenario_, window(topFromTruth ? truth : teamRun, o_.from, o_.to), o_.plots,
           topFromTruth ? "true metrics (cov-sim)" : "the team's view (deltas)", o_.quiet);
  writeRun(o_.out + "/team", scenario_, window(teamRun, o_.from, o_.to), o_.plots,
           "the team's view (from the deltas alone)", o_.quiet);
}

// ê of the team's map against the truth, sample by sample (equal in lockstep).
void Analyzer::compareTeamWithTruth(const report::RunResult& truth,
                                    const report::RunResult& teamRun) {
  if (truth.samples.empty() || teamRun.samples.empty()) return;
  double worst = 0.0;
  std::size_t compared = 0;
  for (const auto& s : teamRun.samples) {
    const auto k = static_cast<std::size_t>(std::llround(s.time / scenario_.dt));
    if (k >= truth.samples.size()) continue;
    worst = std::max(worst, std::abs(s.rmsError - truth.samples[k].rmsError));
    ++compared;
  }
  info_["team_vs_truth_max_rms_difference"] = worst;
  info_["team_vs_truth_compared"] = compared;
  std::cerr << "cov-analyze: the team's ê against cov-sim's over " << compared
            << " samples: largest difference " << worst << "\n";
}

// Fig. 1 over time: a picture per recorded frame, and a video of them.
void Analyzer::drawFrames() {
  info_["frames"] = frames_.size();
  int drawn = 0;
  if (o_.plots) {
    for (const Frame& f : frames_) {
      char title[160];
      std::snprintf(title, sizeof title, "mission %s, the team's map, t = %.1f",
                    analysis_.mission().c_str(), f.time);
      const report::PlotResult p = report::plotCoverageMap(mapsDir_, f.stem, target_, title);
      if (p.ok)
        ++drawn;
      else
        std::cerr << "cov-analyze: warning: frame " << p.png << " not drawn: " << p.message << "\n";
    }
    const std::string video = o_.out + "/coverage.mp4";
    if (drawn > 1 && writeVideo(mapsDir_, video)) info_["video"] = video;
  }
  info_["frame_pictures"] = drawn;
}

void Analyzer::writeInfo() {
  {
    std::ofstream f(o_.out + "/analysis.json");
    f << info_.dump(2) << "\n";
  }
  std::cerr << "cov-analyze: " << frames_.size() << " frames";
  if (o_.plots) std::cerr << " (" << info_["frame_pictures"].get<int>() << " drawn)";
  std::cerr << "; outputs in " << o_.out << "/\n";
}

}  // namespace cov::analyze
