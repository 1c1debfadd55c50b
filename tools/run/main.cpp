// cov-run: runs a scenario in-process with libcov, one seed or a Monte Carlo batch, and
// writes summary.json, time series and pictures.
#include <cov/objectives/ObjectiveSelector.h>
#include <cov/report/OutputFiles.h>
#include <cov/scenario/Scenario.h>
#include <cov/util/CommandLine.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "Experiment.h"

namespace {

constexpr const char* kUsage =
    "usage: cov-run SCENARIO.ini [--seed N | --seeds N [--shard I/N]] [--set section.key=value "
    "...]\n"
    "               [--jobs N] [--out DIR] [--sample-every T] [--snapshots t1,t2,...]\n"
    "               [--transport library|memq] [--no-plots] [--quiet]\n"
    "\n"
    "  --seed N          one run with seed N (default: the scenario's [mission] seed);\n"
    "                    writes trajectory.csv, motion.csv and coverage maps\n"
    "  --seeds N         Monte Carlo: seeds 1..N for every power setting of the scenario\n"
    "  --shard I/N       part I of N of that study (its seeds, a consecutive range), for\n"
    "                    cov-merge to fold into the study's outputs (docs/cluster.md)\n"
    "  --set s.k=v       overrides key k of section [s] (repeatable)\n"
    "  --jobs N          parallel runs (default: all cores)\n"
    "  --out DIR         output folder (default: runs/<scenario>-<date>-<time>/)\n"
    "  --sample-every T  time between time-series rows and Λ quantiles (default 5)\n"
    "  --snapshots LIST  times of the coverage maps of a single run (default 1,5,10,20,50,100 %)\n"
    "  --transport T     library (default): libcov's Mission; memq: the LCM node classes\n"
    "                    (cov-sim, cov-coordinator, cov-agent) in this process over memq://\n"
    "  --no-plots        CSV and JSON only\n"
    "  --quiet           no progress on stderr\n";

using cov::HelpRequested;
using cov::parseInteger;
using cov::parseNumber;
using cov::UsageError;

int run(int argc, char** argv) {
  std::string scenarioPath, outDir;
  std::vector<std::string> overrides;
  std::optional<long> seed, seeds;
  std::optional<cov::run::Shard> shard;
  cov::run::ExperimentOptions opt;
  opt.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return cov::optionValue(argc, argv, i); };
    if (a == "-h" || a == "--help") {
      throw HelpRequested{};
    } else if (a == "--seed") {
      seed = parseInteger(a, value(), 0);
    } else if (a == "--seeds") {
      seeds = parseInteger(a, value(), 1);
    } else if (a == "--shard") {
      shard = cov::run::parseShard(value());
    } else if (a == "--set") {
      overrides.push_back(value());
    } else if (a == "--jobs") {
      opt.jobs = static_cast<int>(parseInteger(a, value(), 1));
    } else if (a == "--out") {
      outDir = value();
    } else if (a == "--sample-every") {
      opt.sampleEvery = parseNumber(a, value(), 0.0);
      if (!(opt.sampleEvery > 0.0)) throw UsageError("--sample-every must be > 0");
    } else if (a == "--snapshots") {
      std::stringstream ss(value());
      for (std::string t; std::getline(ss, t, ',');)
        opt.snapshotTimes.push_back(parseNumber(a, t, 0.0));
    } else if (a == "--transport") {
      opt.transport = value();
      if (opt.transport != "library" && opt.transport != "memq")
        throw UsageError("--transport \"" + opt.transport + "\": expected library or memq");
    } else if (a == "--no-plots") {
      opt.plots = false;
    } else if (a == "--quiet") {
      opt.progress = false;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option " + a);
    } else if (scenarioPath.empty()) {
      scenarioPath = a;
    } else {
      throw UsageError("one scenario only (got \"" + scenarioPath + "\" and \"" + a + "\")");
    }
  }
  if (scenarioPath.empty()) throw UsageError("no scenario file given");
  if (seed && seeds) throw UsageError("--seed and --seeds exclude each other");
  if (shard && !seeds) throw UsageError("--shard needs --seeds N (the whole study's seeds)");
  if (shard && static_cast<long>(shard->count) > *seeds)
    throw UsageError("--shard " + std::to_string(shard->index) + "/" +
                     std::to_string(shard->count) + ": more parts than the study's " +
                     std::to_string(*seeds) + " seeds");

  const cov::Scenario scenario = cov::Scenario::load(scenarioPath, overrides);
  if (shard) {
    opt.shard = shard;
    opt.studySeeds = static_cast<std::uint64_t>(*seeds);
    const auto [first, last] = cov::run::shardSeeds(opt.studySeeds, *shard);
    for (std::uint64_t s = first; s <= last; ++s) opt.seeds.push_back(s);
  } else if (seeds) {
    for (long s = 1; s <= *seeds; ++s) opt.seeds.push_back(static_cast<std::uint64_t>(s));
  } else {
    opt.seeds.push_back(seed ? static_cast<std::uint64_t>(*seed) : scenario.seed);
  }
  opt.outDir = outDir.empty() ? cov::report::defaultOutputDir(scenario.name) : outDir;
  std::filesystem::create_directories(opt.outDir);
  {
    std::ofstream f(opt.outDir + "/scenario.ini");
    f << scenario.dump();  // the effective scenario, overrides applied
  }

  std::cerr << "cov-run: " << scenario.name << ", " << scenario.agentCount() << " agents, "
            << scenario.duration << " time units, " << opt.seeds.size() << " seed(s) x "
            << cov::run::powerSettings(scenario).size() << " setting(s) on " << opt.jobs
            << " job(s)\n";
  const auto t0 = std::chrono::steady_clock::now();
  const auto summaries = cov::run::runExperiment(scenario, opt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::cout << "\n";
  cov::report::printSummaryTable(std::cout, summaries);
  std::cout << "\nwall time " << wall << " s. Outputs in " << opt.outDir << "/:\n";
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(opt.outDir))
    if (e.is_regular_file()) {
      const auto ext = e.path().extension().string();
      if (ext == ".png" || ext == ".json" || ext == ".csv" || ext == ".ini" || ext == ".bin")
        files.push_back(e.path().filename().string());
    }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) std::cout << "  " << f << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  cov::useSerialImageProcessing();
  return cov::runMain("cov-run", std::string(kUsage) + "\n" + cov::scenarioStrategiesHelp(),
                      [&] { return run(argc, argv); });
}
