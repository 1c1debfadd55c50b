// A study in parts (docs/cluster.md): `cov-run --seeds S --shard I/N` runs part I's seeds and
// leaves, besides its own outputs, part.json (what the part is) and runs*.bin (every run as
// the study's accumulator takes it); cov-merge checks that the parts are of one study and
// folds their runs, in seed order, through the same SettingAccumulator as one cov-run.
#pragma once

#include <cov/report/RunResult.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace cov::run {

/// Part `index` (1-based) of `count`.
struct Shard {
  int index{1};
  int count{1};
};

/// "I/N" with 1 <= I <= N. @throw UsageError naming --shard and the value.
Shard parseShard(const std::string& text);

/// The seeds of a part of a study of seeds 1..studySeeds, [first, last]: consecutive, the
/// parts together exactly 1..studySeeds, the sizes differing by one at most.
std::pair<std::uint64_t, std::uint64_t> shardSeeds(std::uint64_t studySeeds, Shard shard);

/// The program's version: the project's and `git describe --always --dirty` of its build.
const char* programVersion();

/// A fingerprint of a scenario (FNV-1a, 64 bits, in hex) that does not depend on where its
/// files are: its dump without comment lines, each image it names as its bytes' hash.
std::string scenarioHash(const Scenario& scenario);

/// What a part is, as part.json says it.
struct PartInfo {
  std::string dir;  //!< the folder it was read from (not in the file)
  std::string version;
  std::string vectorPath;  //!< cov::vectorPathName(): machines of the two paths differ to rounding
  std::string scenario;    //!< the scenario's name
  std::string scenarioHash;           //!< scenarioHash()
  std::vector<std::string> settings;  //!< the power settings' names, in order
  double sampleEvery{0.0};
  std::string transport;
  std::uint64_t studySeeds{0};  //!< S of the whole study (--seeds)
  Shard shard;
  std::uint64_t firstSeed{0}, lastSeed{0};
  // What the study's files and pictures need besides the runs (runExperiment's writer).
  double duration{0.0};
  double pictureTarget{0.0};
  int agents{0};
};

void writePartInfo(const std::string& dir, const PartInfo& info);
/// @throw std::runtime_error naming the file and what is wrong with it.
PartInfo readPartInfo(const std::string& dir);

/// The runs of one setting of a part: `<dir>/runs<suffix>.bin`.
std::string runsFileName(const std::string& suffix);

/// Writes runs one after the other, each whole (every sample, the distribution and the
/// counters of RunResult: what SettingAccumulator::add reads), in the machine's own byte order.
class RunsWriter {
 public:
  explicit RunsWriter(const std::string& path);
  ~RunsWriter();
  RunsWriter(const RunsWriter&) = delete;
  RunsWriter& operator=(const RunsWriter&) = delete;
  void write(const report::RunResult& run);
  /// @throw std::runtime_error when a write failed.
  void close();

 private:
  std::string path_;
  std::FILE* file_{nullptr};
  bool failed_{false};
};

/// Reads what RunsWriter wrote, a run at a time.
class RunsReader {
 public:
  /// @throw std::runtime_error when the file is missing or not a runs file of this program.
  explicit RunsReader(const std::string& path);
  ~RunsReader();
  RunsReader(const RunsReader&) = delete;
  RunsReader& operator=(const RunsReader&) = delete;
  /// The next run into `run` (its buffers reused); false at the end of the file.
  /// @throw std::runtime_error when the file ends inside a run or a size is impossible.
  bool next(report::RunResult& run);

 private:
  std::string path_;
  std::FILE* file_{nullptr};
};

}  // namespace cov::run
