#include "Shard.h"

#include <cov/util/CommandLine.h>
#include <cov/util/Numbers.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "Version.h"  // generated at every build: COV_RUN_VERSION

namespace cov::run {

namespace fs = std::filesystem;

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  const auto i =
      slash == std::string::npos ? std::nullopt : integerFromText<int>(text.substr(0, slash));
  const auto n =
      slash == std::string::npos ? std::nullopt : integerFromText<int>(text.substr(slash + 1));
  if (!i || !n || *i < 1 || *n < 1 || *i > *n)
    throw UsageError("--shard \"" + text + "\": expected I/N with 1 <= I <= N");
  return Shard{*i, *n};
}

std::pair<std::uint64_t, std::uint64_t> shardSeeds(std::uint64_t studySeeds, Shard shard) {
  const auto n = static_cast<std::uint64_t>(shard.count);
  const auto i = static_cast<std::uint64_t>(shard.index);
  return {(i - 1) * studySeeds / n + 1, i * studySeeds / n};
}

const char* programVersion() { return COV_RUN_VERSION; }

namespace {
struct Fnv1a {
  std::uint64_t h{0xcbf29ce484222325ULL};
  void add(const char* p, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k)
      h = (h ^ static_cast<unsigned char>(p[k])) * 0x100000001b3ULL;
  }
  void add(const std::string& s) { add(s.data(), s.size() + 1); }  // with its terminator
};
}  // namespace

std::string scenarioHash(const Scenario& scenario) {
  Fnv1a f;
  std::stringstream dump(scenario.dump());
  for (std::string line; std::getline(dump, line);) {
    if (line.empty() || line[0] == '#') continue;  // the comment names the path it came from
    // key = "file": an image, hashed by its bytes wherever it lies
    const auto q = line.find('"');
    const std::string path =
        q != std::string::npos && line.back() == '"' ? line.substr(q + 1, line.size() - q - 2) : "";
    std::error_code ec;
    if (!path.empty() && fs::is_regular_file(path, ec)) {
      f.add(line.substr(0, q));
      std::ifstream in(path, std::ios::binary);
      char buf[4096];
      while (in.read(buf, sizeof buf) || in.gcount() > 0)
        f.add(buf, static_cast<std::size_t>(in.gcount()));
    } else {
      f.add(line);
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(f.h));
  return hex;
}

// ---------------------------------------------------------------------------------------------
void writePartInfo(const std::string& dir, const PartInfo& p) {
  nlohmann::ordered_json j;
  j["format"] = "cov-run part 1";
  j["version"] = p.version;
  j["vector_path"] = p.vectorPath;
  j["scenario"] = p.scenario;
  j["scenario_hash"] = p.scenarioHash;
  j["settings"] = p.settings;
  j["sample_every"] = p.sampleEvery;
  j["transport"] = p.transport;
  j["study_seeds"] = p.studySeeds;
  j["shard"] = {p.shard.index, p.shard.count};
  j["seeds"] = {p.firstSeed, p.lastSeed};
  j["duration"] = p.duration;
  j["picture_target"] = p.pictureTarget;
  j["agents"] = p.agents;
  const std::string path = dir + "/part.json";
  std::ofstream f(path);
  f << j.dump(2) << "\n";
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
}

PartInfo readPartInfo(const std::string& dir) {
  const std::string path = (fs::path(dir) / "part.json").string();
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": no such file (not the folder of a cov-run --shard)");
  PartInfo p;
  p.dir = dir;
  try {
    const nlohmann::json j = nlohmann::json::parse(f);
    if (j.at("format") != "cov-run part 1")
      throw std::runtime_error("format " + j.at("format").dump() + ", expected \"cov-run part 1\"");
    p.version = j.at("version").get<std::string>();
    p.vectorPath = j.at("vector_path").get<std::string>();
    p.scenario = j.at("scenario").get<std::string>();
    p.scenarioHash = j.at("scenario_hash").get<std::string>();
    p.settings = j.at("settings").get<std::vector<std::string>>();
    p.sampleEvery = j.at("sample_every").get<double>();
    p.transport = j.at("transport").get<std::string>();
    p.studySeeds = j.at("study_seeds").get<std::uint64_t>();
    p.shard = {j.at("shard").at(0).get<int>(), j.at("shard").at(1).get<int>()};
    p.firstSeed = j.at("seeds").at(0).get<std::uint64_t>();
    p.lastSeed = j.at("seeds").at(1).get<std::uint64_t>();
    p.duration = j.at("duration").get<double>();
    p.pictureTarget = j.at("picture_target").get<double>();
    p.agents = j.at("agents").get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (p.settings.empty() || p.firstSeed < 1 || p.firstSeed > p.lastSeed)
    throw std::runtime_error(path + ": no setting or an empty seed range");
  return p;
}

std::string runsFileName(const std::string& suffix) { return "runs" + suffix + ".bin"; }

// ---------------------------------------------------------------------------------------------
namespace {
constexpr char kMagic[8] = {'C', 'O', 'V', 'R', 'U', 'N', 'S', '1'};
constexpr std::uint32_t kByteOrder = 0x01020304;  // reads back so only on the same byte order
constexpr std::uint64_t kMaxCount = std::uint64_t{1} << 32;  // more is a corrupt size
}  // namespace

RunsWriter::RunsWriter(const std::string& path)
    : path_(path), file_(std::fopen(path.c_str(), "wb")) {
  if (!file_) throw std::runtime_error("cannot write '" + path + "'");
  failed_ = std::fwrite(kMagic, 1, sizeof kMagic, file_) != sizeof kMagic ||
            std::fwrite(&kByteOrder, sizeof kByteOrder, 1, file_) != 1;
}

RunsWriter::~RunsWriter() {
  if (file_) std::fclose(file_);
}

void RunsWriter::write(const report::RunResult& r) {
  auto put = [this](const void* p, std::size_t n) {
    if (n > 0 && std::fwrite(p, 1, n, file_) != n) failed_ = true;
  };
  auto u64 = [&](std::uint64_t v) { put(&v, sizeof v); };
  auto i64 = [&](std::int64_t v) { put(&v, sizeof v); };
  auto f64 = [&](double v) { put(&v, sizeof v); };
  u64(r.seed);
  u64(r.power.size());
  put(r.power.data(), r.power.size());
  u64(r.samples.size());
  for (const MetricsSample& s : r.samples) {
    for (double v : {s.time, s.error, s.rmsError, s.meanError, s.meanPower}) f64(v);
    i64(s.objectives);
  }
  u64(r.distribution.size());
  for (const report::DistributionSample& d : r.distribution)
    for (double v : {d.time, d.box.min, d.box.q1, d.box.median, d.box.q3, d.box.max, d.box.mean})
      f64(v);
  u64(r.pathLengths.size());
  for (double v : r.pathLengths) f64(v);
  f64(r.wallSeconds);
  i64(r.metricsMissing);
  i64(r.obstacleIncursions);
  f64(r.minSeparation);
  i64(r.avoidanceActiveSteps);
  i64(r.agentSteps);
}

void RunsWriter::close() {
  if (!file_) return;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed_ || !closed) throw std::runtime_error("cannot write '" + path_ + "'");
}

RunsReader::RunsReader(const std::string& path)
    : path_(path), file_(std::fopen(path.c_str(), "rb")) {
  if (!file_) throw std::runtime_error(path + ": no such file");
  char magic[sizeof kMagic];
  std::uint32_t order = 0;
  if (std::fread(magic, 1, sizeof magic, file_) != sizeof magic ||
      std::memcmp(magic, kMagic, sizeof kMagic) != 0 ||
      std::fread(&order, sizeof order, 1, file_) != 1)
    throw std::runtime_error(path + ": not a runs file of cov-run --shard");
  if (order != kByteOrder)
    throw std::runtime_error(path + ": written on a machine of another byte order");
}

RunsReader::~RunsReader() {
  if (file_) std::fclose(file_);
}

bool RunsReader::next(report::RunResult& r) {
  std::uint64_t seed = 0;
  const std::size_t got = std::fread(&seed, 1, sizeof seed, file_);
  if (got == 0 && std::feof(file_)) return false;
  auto truncated = [this] { return std::runtime_error(path_ + ": ends inside a run"); };
  if (got != sizeof seed) throw truncated();
  auto get = [&](void* p, std::size_t n) {
    if (n > 0 && std::fread(p, 1, n, file_) != n) throw truncated();
  };
  auto count = [&] {
    std::uint64_t n = 0;
    get(&n, sizeof n);
    if (n > kMaxCount) throw std::runtime_error(path_ + ": a size of " + std::to_string(n));
    return static_cast<std::size_t>(n);
  };
  auto f64 = [&] {
    double v = 0.0;
    get(&v, sizeof v);
    return v;
  };
  auto i64 = [&] {
    std::int64_t v = 0;
    get(&v, sizeof v);
    return v;
  };
  r.seed = seed;
  r.power.resize(count());
  get(r.power.data(), r.power.size());
  r.samples.resize(count());
  for (MetricsSample& s : r.samples) {
    s.time = f64(), s.error = f64(), s.rmsError = f64(), s.meanError = f64(), s.meanPower = f64();
    s.objectives = static_cast<int>(i64());
  }
  r.distribution.resize(count());
  for (report::DistributionSample& d : r.distribution) {
    d.time = f64();
    BoxStats& b = d.box;
    b.min = f64(), b.q1 = f64(), b.median = f64(), b.q3 = f64(), b.max = f64(), b.mean = f64();
  }
  r.pathLengths.resize(count());
  for (double& v : r.pathLengths) v = f64();
  r.wallSeconds = f64();
  r.metricsMissing = i64();
  r.obstacleIncursions = i64();
  r.minSeparation = f64();
  r.avoidanceActiveSteps = i64();
  r.agentSteps = i64();
  return true;
}

}  // namespace cov::run
