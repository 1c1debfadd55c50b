// cov-merge: the parts of a study (cov-run --seeds S --shard I/N, docs/cluster.md) folded into
// the outputs of one cov-run of the whole study: their runs go, in seed order, through the
// same SettingAccumulator and the same writers, so every number equals the unsharded run's.
#include <cov/report/OutputFiles.h>
#include <cov/report/Summary.h>
#include <cov/util/CommandLine.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "Experiment.h"
#include "Shard.h"

namespace {

constexpr const char* kUsage =
    "usage: cov-merge PART_DIR... --out DIR [--no-plots]\n"
    "\n"
    "  PART_DIR   the output folders of cov-run --seeds S --shard I/N, every part of one\n"
    "             study, in any order\n"
    "  --out DIR  the study's summary.json, CSVs and pictures, as one cov-run --seeds S writes\n"
    "             them (but the wall times)\n"
    "  --no-plots CSV and JSON only\n"
    "\n"
    "Parts of another version of cov-run, vector path (COV_VECTOR_PATH), power settings,\n"
    "--sample-every, --transport, scenario or study (--seeds), and parts whose seeds overlap\n"
    "or leave a gap, are refused with a line naming what differs.\n";

namespace fs = std::filesystem;
using cov::run::PartInfo;

std::string seedRange(std::uint64_t first, std::uint64_t last) {
  return first == last ? "seed " + std::to_string(first)
                       : "seeds " + std::to_string(first) + ".." + std::to_string(last);
}

// "seed 4 is" or "seeds 4..6 are".
std::string seedsAre(std::uint64_t first, std::uint64_t last) {
  return seedRange(first, last) + (first == last ? " is" : " are");
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : " ") + s;
  return out;
}

// One line naming the first fact in which `b` is not of `a`'s study.
void checkSameStudy(const PartInfo& a, const PartInfo& b) {
  auto differ = [&](const std::string& what, const std::string& x, const std::string& y) {
    if (x != y)
      throw std::runtime_error("the parts differ in " + what + ": " + a.dir + " has " + x + ", " +
                               b.dir + " has " + y);
  };
  auto number = [](double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  };
  differ("the program version", "\"" + a.version + "\"", "\"" + b.version + "\"");
  differ("the vector path (COV_VECTOR_PATH=baseline on every host makes them one)", a.vectorPath,
         b.vectorPath);
  differ("the power settings", "\"" + joined(a.settings) + "\"", "\"" + joined(b.settings) + "\"");
  differ("--sample-every", number(a.sampleEvery), number(b.sampleEvery));
  differ("--transport", a.transport, b.transport);
  differ("the scenario", a.scenario + " (scenario hash " + a.scenarioHash + ")",
         b.scenario + " (scenario hash " + b.scenarioHash + ")");
  differ("the study", "--seeds " + std::to_string(a.studySeeds),
         "--seeds " + std::to_string(b.studySeeds));
}

// The parts, sorted by their first seed, must hold seeds 1..S exactly once.
void checkSeedsTile(const std::vector<PartInfo>& parts) {
  std::uint64_t next = 1;
  const PartInfo* before = nullptr;
  for (const PartInfo& p : parts) {
    if (p.firstSeed > next)
      throw std::runtime_error(
          seedRange(next, p.firstSeed - 1) + " of the study's " + std::to_string(p.studySeeds) +
          (next == p.firstSeed - 1 ? " is" : " are") + " in no part (a part is " +
          "missing before " + p.dir + ", " + seedRange(p.firstSeed, p.lastSeed) + ")");
    if (p.firstSeed < next)
      throw std::runtime_error(seedsAre(p.firstSeed, std::min(p.lastSeed, next - 1)) +
                               " in two parts: " + before->dir + " (" +
                               seedRange(before->firstSeed, before->lastSeed) + ") and " + p.dir +
                               " (" + seedRange(p.firstSeed, p.lastSeed) + ")");
    next = p.lastSeed + 1;
    before = &p;
  }
  const std::uint64_t total = parts.front().studySeeds;
  if (next <= total)
    throw std::runtime_error(seedRange(next, total) + " of the study's " + std::to_string(total) +
                             (next == total ? " is" : " are") +
                             " in no part (a part is missing after " + before->dir + ", " +
                             seedRange(before->firstSeed, before->lastSeed) + ")");
  if (next - 1 > total)
    throw std::runtime_error(before->dir + " holds " +
                             seedRange(before->firstSeed, before->lastSeed) +
                             ", beyond the study's " + std::to_string(total));
}

int run(int argc, char** argv) {
  std::vector<std::string> dirs;
  std::string outDir;
  bool plots = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      throw cov::HelpRequested{};
    } else if (a == "--out") {
      outDir = cov::optionValue(argc, argv, i);
    } else if (a == "--no-plots") {
      plots = false;
    } else if (!a.empty() && a[0] == '-') {
      throw cov::UsageError("unknown option " + a);
    } else {
      dirs.push_back(a);
    }
  }
  if (dirs.empty()) throw cov::UsageError("no part folder given");
  if (outDir.empty()) throw cov::UsageError("--out DIR is needed");

  std::vector<PartInfo> parts;
  for (const std::string& d : dirs) parts.push_back(cov::run::readPartInfo(d));
  for (const PartInfo& p : parts) checkSameStudy(parts.front(), p);
  std::stable_sort(parts.begin(), parts.end(),
                   [](const PartInfo& a, const PartInfo& b) { return a.firstSeed < b.firstSeed; });
  checkSeedsTile(parts);

  // Each setting's runs in seed order, one run in memory at a time.
  const PartInfo& study = parts.front();
  std::vector<cov::report::SettingSummary> out;
  cov::report::RunResult r;
  for (std::size_t s = 0; s < study.settings.size(); ++s) {
    cov::report::SettingAccumulator acc(study.settings[s]);
    for (const PartInfo& p : parts) {
      const std::string path =
          (fs::path(p.dir) / cov::run::runsFileName(cov::run::settingSuffix(study.settings, s)))
              .string();
      cov::run::RunsReader in(path);
      std::uint64_t seed = p.firstSeed;
      for (; in.next(r); ++seed) {
        if (seed > p.lastSeed || r.seed != seed || r.power != study.settings[s])
          throw std::runtime_error(path + ": a run of seed " + std::to_string(r.seed) +
                                   " and power " + r.power + " where part.json has " +
                                   seedRange(p.firstSeed, p.lastSeed) + " of power " +
                                   study.settings[s]);
        acc.add(r);
      }
      if (seed != p.lastSeed + 1)
        throw std::runtime_error(path + ": " + std::to_string(seed - p.firstSeed) +
                                 " runs where part.json has " + seedRange(p.firstSeed, p.lastSeed));
    }
    out.push_back(acc.finish());
  }

  fs::create_directories(outDir);
  fs::copy_file(fs::path(study.dir) / "scenario.ini", fs::path(outDir) / "scenario.ini",
                fs::copy_options::overwrite_existing);
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t k = 1; k <= study.studySeeds; ++k) seeds.push_back(k);
  cov::run::writeStudyFiles(
      outDir, {study.scenario, study.duration, study.pictureTarget, study.agents, false, plots, {}},
      seeds, out);
  std::cout << "cov-merge: " << parts.size() << " parts of " << study.scenario << ", "
            << seeds.size() << " seeds x " << out.size() << " setting(s)\n\n";
  cov::report::printSummaryTable(std::cout, out);
  std::cout << "\nOutputs in " << outDir << "/\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cov::runMain("cov-merge", kUsage, [&] { return run(argc, argv); });
}
