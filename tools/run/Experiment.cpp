#include "Experiment.h"

#include <cov/report/OutputFiles.h>
#include <cov/report/Plots.h>
#include <cov/report/TextFile.h>
#include <cov/team/MemqMission.h>
#include <cov/util/VectorPath.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "Progress.h"

namespace cov::run {

namespace {
// The motion parts of a single run (Fig. 3's input), written by the recorder.
std::string motionFileName(const std::string& suffix) { return "motion" + suffix + ".csv"; }
}  // namespace

std::vector<std::optional<PowerParams>> powerSettings(const Scenario& scenario) {
  std::vector<std::optional<PowerParams>> out;
  for (const PowerParams& p : scenario.compare) out.emplace_back(p);
  if (out.empty()) out.emplace_back(std::nullopt);
  return out;
}

// ---------------------------------------------------------------------------------------------
SingleRunRecorder::SingleRunRecorder(std::string dir, std::string suffix,
                                     std::vector<double> snapshotTimes)
    : dir_(std::move(dir)), suffix_(suffix), times_(std::move(snapshotTimes)) {
  std::sort(times_.begin(), times_.end());
  std::filesystem::create_directories(dir_ + "/maps");
  trajectory_ = std::make_unique<report::TextFile>(dir_ + "/trajectory" + suffix_ + ".csv");
  motion_ = std::make_unique<report::TextFile>(dir_ + "/" + motionFileName(suffix_));
  trajectory_->text(
      "t,agent,x,y,power,varsigma,w_loc,w_glo,u_x,u_y,u_loc_x,u_loc_y,u_glo_x,u_glo_y,"
      "objective,objective_x,objective_y\n");
  motion_->text("t,agent,total,global,local\n");
}

SingleRunRecorder::~SingleRunRecorder() = default;

void SingleRunRecorder::finish() {
  trajectory_->close();
  motion_->close();
}

void SingleRunRecorder::start(const Mission& m) { snapshot(m); }

void SingleRunRecorder::afterStep(const Mission& m, const std::vector<Vec2>& startPositions) {
  const double t = m.time() - m.dt();
  for (std::size_t i = 0; i < m.agents().size(); ++i) {
    const AgentDecision& d = m.agents()[i].last();
    const MotionCommand& c = d.motion;
    const ObjectiveAssignment& a = m.assignments()[i];
    const Vec2& p = startPositions[i];
    const double nan = std::nan("");
    // Every number as "%.6g" (TextFile::number), about 0.3 µs each: 17 per row.
    report::TextFile& f = *trajectory_;
    auto col = [&f](double v) { f.put(',').number(v, 6); };
    f.number(t, 6).put(',').integer(static_cast<std::int64_t>(i));
    for (double v : {p.x(), p.y(), d.power, c.varsigma, c.wLoc, c.wGlo, c.u.x(), c.u.y(),
                     c.uLocHat.x(), c.uLocHat.y(), c.uGlo.x(), c.uGlo.y()})
      col(v);
    f.put(',').integer(a.objectiveId);
    col(a.point ? a.point->x() : nan);
    col(a.point ? a.point->y() : nan);
    f.put('\n');
    // The parts of eq. (16): k(1 − ς⁺)·W_glo·|u_glo| and k(1 − ς⁺)·W_loc·|û_loc| (Fig. 3).
    const double gain =
        m.agents()[i].motionLaw().params().maxSpeed * (1.0 - std::clamp(c.varsigma, 0.0, 1.0));
    motion_->number(t, 6).put(',').integer(static_cast<std::int64_t>(i));
    for (double v : {c.u.norm(), gain * c.wGlo * c.uGlo.norm(), gain * c.wLoc * c.uLocHat.norm()})
      motion_->put(',').number(v, 6);
    motion_->put('\n');
  }
  snapshot(m);
}

void SingleRunRecorder::snapshot(const Mission& m) {
  if (nextSnapshot_ >= times_.size() || m.time() < times_[nextSnapshot_] - 0.5 * m.dt()) return;
  while (nextSnapshot_ < times_.size() && m.time() >= times_[nextSnapshot_] - 0.5 * m.dt())
    ++nextSnapshot_;
  // The data of the maps go to maps/, their pictures beside the other figures' data.
  char stem[96];
  std::snprintf(stem, sizeof stem, "maps/map%s-t%04.0f", suffix_.c_str(), m.time());
  std::vector<report::SnapshotAgent> agents;
  std::vector<int> assigned;
  for (std::size_t i = 0; i < m.agents().size(); ++i) {
    const bool unicycle = m.agents()[i].kinematics().unicycle();
    agents.push_back({m.positions()[i], m.agents()[i].radius(), m.agents()[i].last().power,
                      unicycle ? std::optional<Pose>(m.poses()[i]) : std::nullopt});
    assigned.push_back(m.assignments()[i].objectiveId);
  }
  report::writeSnapshot(dir_, stem, m.map(), agents, m.selector().objectives(), assigned);
  stems_.emplace_back(stem);
}

// ---------------------------------------------------------------------------------------------
report::RunResult runMission(const Scenario& scenario, std::shared_ptr<const Domain> domain,
                             std::uint64_t seed, const std::optional<PowerParams>& power,
                             double sampleEvery, SingleRunRecorder* recorder) {
  const auto t0 = std::chrono::steady_clock::now();
  Mission m(scenario, std::move(domain), Mission::Options{seed, power});
  report::RunResult r;
  r.seed = seed;
  r.power = m.powerName();
  const std::size_t every =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(sampleEvery / m.dt())));
  r.distribution.reserve(m.totalSteps() / every + 2);
  DistributionScratch values;  // coverageDistribution()'s buffers, kept for the run
  r.distribution.push_back({m.time(), coverageDistribution(m.map(), values)});
  std::vector<Vec2> before;
  if (recorder) recorder->start(m);
  while (!m.done()) {
    if (recorder) before = m.positions();
    m.step();
    if (recorder) recorder->afterStep(m, before);
    if (m.stepIndex() % every == 0 || m.done())
      r.distribution.push_back({m.time(), coverageDistribution(m.map(), values)});
  }
  if (recorder) recorder->finish();
  r.samples = m.metrics().samples();
  r.pathLengths = m.pathLengths();
  r.obstacleIncursions = m.obstacleIncursions();
  r.minSeparation = m.minSeparation();
  r.avoidanceActiveSteps = m.avoidanceActiveSteps();
  r.agentSteps = static_cast<std::int64_t>(m.totalSteps() * m.agents().size());
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// ---------------------------------------------------------------------------------------------
namespace {
void reportPlot(const report::PlotResult& r) { report::warnIfNotMade(r, std::cerr); }
}  // namespace

std::vector<report::SettingSummary> runExperiment(const Scenario& scenario,
                                                  const ExperimentOptions& options) {
  if (options.seeds.empty()) throw std::invalid_argument("runExperiment(): no seed");
  const auto settings = powerSettings(scenario);
  const std::shared_ptr<const Domain> domain = scenario.buildDomain();
  const std::size_t nSeeds = options.seeds.size();
  const std::size_t nJobs = settings.size() * nSeeds;
  // Each running job keeps its Mission's samples and their copy in its RunResult; each
  // setting's accumulator five curves of doubles.
  const double jobsAtOnce = static_cast<double>(
      std::min<std::size_t>(static_cast<std::size_t>(std::max(1, options.jobs)), nJobs));
  scenario.checkSeriesFits(2.0 * sizeof(MetricsSample) * jobsAtOnce +
                               5.0 * sizeof(double) * static_cast<double>(settings.size()),
                           "the series of every step");
  const bool memq = options.transport == "memq";
  if (!memq && options.transport != "library")
    throw std::invalid_argument("unknown transport \"" + options.transport +
                                "\" (known: library, memq)");
  // The trajectory and the maps are recorded from a Mission; over memq the nodes run instead.
  // A part of a study is never a single run, whatever its number of seeds.
  const bool single = nSeeds == 1 && !memq && !options.shard;
  const std::vector<double> snapshotTimes =
      options.snapshotTimes.empty()
          ? report::timesAtFractions(scenario.duration, {0.01, 0.05, 0.1, 0.2, 0.5, 1.0})
          : options.snapshotTimes;

  // Each setting folds its runs in seed order; a run that finishes early waits in `pending`,
  // so the numbers do not depend on the number of threads or their timing.
  std::vector<report::SettingAccumulator> acc;
  std::vector<std::string> names, suffix;
  for (const auto& s : settings) names.push_back(teamPowerName(scenario, s));
  for (std::size_t s = 0; s < settings.size(); ++s) {
    acc.emplace_back(names[s]);
    suffix.push_back(settingSuffix(names, s));
  }
  // A part keeps every run, as the accumulator takes it, for cov-merge (Shard.h).
  std::vector<std::unique_ptr<RunsWriter>> runsOut;
  if (options.shard)
    for (const std::string& sfx : suffix)
      runsOut.push_back(std::make_unique<RunsWriter>(options.outDir + "/" + runsFileName(sfx)));
  std::vector<std::size_t> nextSeed(settings.size(), 0);
  std::map<std::size_t, report::RunResult> pending;
  std::vector<std::vector<std::string>> snapshotStems(settings.size());
  std::mutex mutex;
  std::atomic<std::size_t> nextJob{0};
  std::exception_ptr failure;

  std::optional<Progress> progress;  // none with --quiet
  if (options.progress) progress.emplace(static_cast<int>(nJobs), isatty(STDERR_FILENO) != 0);
  auto worker = [&]() {
    for (std::size_t j = nextJob++; j < nJobs; j = nextJob++) {
      const std::size_t s = j / nSeeds, k = j % nSeeds;
      try {
        std::unique_ptr<SingleRunRecorder> rec;
        if (single)
          rec = std::make_unique<SingleRunRecorder>(options.outDir, suffix[s], snapshotTimes);
        report::RunResult r = memq ? team::runMemqMission(scenario, options.seeds[k], settings[s],
                                                          options.sampleEvery)
                                   : runMission(scenario, domain, options.seeds[k], settings[s],
                                                options.sampleEvery, rec.get());
        std::lock_guard<std::mutex> lock(mutex);
        if (rec) snapshotStems[s] = rec->snapshots();
        pending.emplace(j, std::move(r));
        for (auto it = pending.find(s * nSeeds + nextSeed[s]); it != pending.end();
             it = pending.find(s * nSeeds + nextSeed[s])) {
          acc[s].add(it->second);
          if (!runsOut.empty()) runsOut[s]->write(it->second);
          pending.erase(it);
          ++nextSeed[s];
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        nextJob = nJobs;  // the others finish their run and stop
      }
      if (progress) progress->tick();
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(nJobs)));
  std::vector<std::thread> pool;
  for (int i = 1; i < jobs; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (progress) progress->finish();
  if (failure) std::rethrow_exception(failure);

  std::vector<report::SettingSummary> out;
  for (const auto& a : acc) out.push_back(a.finish());

  StudyFiles files{scenario.name,
                   scenario.duration,
                   report::pictureTarget(scenario),
                   scenario.agentCount(),
                   single,
                   options.plots,
                   snapshotStems};
  if (options.shard) {
    for (auto& w : runsOut) w->close();
    PartInfo part;
    part.version = programVersion();
    part.vectorPath = vectorPathName(vectorPath());
    part.scenario = scenario.name;
    part.scenarioHash = scenarioHash(scenario);
    part.settings = names;
    part.sampleEvery = options.sampleEvery;
    part.transport = options.transport;
    part.studySeeds = options.studySeeds;
    part.shard = *options.shard;
    part.firstSeed = options.seeds.front();
    part.lastSeed = options.seeds.back();
    part.duration = files.duration;
    part.pictureTarget = files.pictureTarget;
    part.agents = files.agents;
    writePartInfo(options.outDir, part);
  }
  writeStudyFiles(options.outDir, files, options.seeds, out);
  return out;
}

std::string settingSuffix(const std::vector<std::string>& names, std::size_t s) {
  return names.size() > 1 ? "-" + report::settingLabel(names[s]) : "";
}

void writeStudyFiles(const std::string& dir, const StudyFiles& f,
                     const std::vector<std::uint64_t>& seeds,
                     const std::vector<report::SettingSummary>& out) {
  const std::size_t nSeeds = seeds.size();
  std::vector<std::string> names;
  for (const auto& o : out) names.push_back(o.power);
  report::writeSummaryJson(dir + "/summary.json", f.scenario, seeds, out);
  const std::vector<double> boxTimes = report::boxPlotTimes(f.duration);
  std::vector<std::string> labels, series;
  for (std::size_t s = 0; s < out.size(); ++s) {
    const std::string sfx = settingSuffix(names, s);
    const std::string ts = "timeseries" + sfx + ".csv";
    const std::string box = "boxplot" + sfx + ".csv";
    report::writeTimeseriesCsv(dir + "/" + ts, out[s]);
    report::writeBoxCsv(dir + "/" + box, out[s], boxTimes);
    labels.push_back(report::settingTitle(out[s].power));
    series.push_back(ts);
    if (!f.plots) continue;
    reportPlot(report::plotFig2(dir, ts, box, f.pictureTarget,
                                f.scenario + ": " + labels.back() + " power, " +
                                    std::to_string(nSeeds) + (nSeeds == 1 ? " run" : " runs"),
                                "fig2" + sfx));
    if (f.single) {
      for (const std::string& stem : f.snapshotStems[s])
        reportPlot(report::plotCoverageMap(
            dir, stem, f.pictureTarget,
            f.scenario + " (" + labels.back() + "): coverage at t = " +
                std::to_string(std::stoi(stem.substr(stem.rfind('t') + 1)))));
      reportPlot(report::plotFig3(dir, motionFileName(sfx), f.agents,
                                  f.scenario + " (" + labels.back() + "): motion action",
                                  "fig3" + sfx));
    }
  }
  if (out.size() > 1) {
    report::writeSettingsCsv(dir + "/settings.csv", out);
    if (f.plots)
      reportPlot(
          report::plotFig5(dir, labels, series, "settings.csv",
                           f.scenario + ": " + std::to_string(nSeeds) + " runs per setting"));
  }
}

}  // namespace cov::run
