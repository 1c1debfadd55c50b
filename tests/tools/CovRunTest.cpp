// cov-run as a user meets it: its options and errors, its files and its determinism.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int code{-1};
  std::string out;  // stdout and stderr together
};

Outcome runProgram(const std::string& exe, const std::string& args) {
  const std::string cmd = exe + " " + args + " 2>&1";
  Outcome o;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return o;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), p)) > 0;)
    o.out.append(buf.data(), n);
  const int status = pclose(p);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return o;
}

Outcome run(const std::string& args) { return runProgram(COV_RUN_EXE, args); }
Outcome merge(const std::string& args) { return runProgram(COV_MERGE_EXE, args); }

std::string scenario(const std::string& name) { return std::string(COV_SCENARIO_DIR) + "/" + name; }

std::string freshDir(const std::string& name) {
  const fs::path d = fs::path(COV_TEST_TMP_DIR) / "cov-run" / name;
  fs::remove_all(d);
  return d.string();
}

nlohmann::json readJson(const std::string& path) {
  std::ifstream f(path);
  return nlohmann::json::parse(f);
}

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(f, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

bool isPng(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  return f && fs::file_size(path) > 1000 && std::string(sig + 1, 3) == "PNG";
}

std::string readText(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The error line a user sees: exactly one line starting with "<program>: error:".
std::string errorLine(const std::string& out, const std::string& program = "cov-run") {
  std::stringstream ss(out);
  for (std::string line; std::getline(ss, line);)
    if (line.rfind(program + ": error:", 0) == 0) return line;
  return "";
}

TEST(CovRun, BadOptionsGiveOneClearLineAndANonZeroExit) {
  const std::string sim1 = scenario("paper-sim1.ini");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "no scenario file"},
      {sim1 + " --bogus", "unknown option --bogus"},
      {sim1 + " --seeds 0", "--seeds \"0\""},
      {sim1 + " --seeds", "--seeds needs a value"},
      {sim1 + " --jobs two", "--jobs \"two\""},
      {sim1 + " --seed 1 --seeds 2", "exclude each other"},
      {sim1 + " " + sim1, "one scenario only"},
      {sim1 + " --shard 1/2", "--shard needs --seeds N"},
      {sim1 + " --seeds 4 --shard 0/2", "--shard \"0/2\": expected I/N with 1 <= I <= N"},
      {sim1 + " --seeds 4 --shard 3/2", "--shard \"3/2\""},
      {sim1 + " --seeds 4 --shard 1/", "--shard \"1/\""},
      {sim1 + " --seeds 2 --shard 1/3", "--shard 1/3: more parts than the study's 2 seeds"},
  };
  for (const auto& [args, says] : cases) {
    const Outcome o = run(args);
    EXPECT_EQ(o.code, 2) << args;
    EXPECT_NE(errorLine(o.out).find(says), std::string::npos) << args << "\n" << o.out;
  }
}

TEST(CovRun, ScenarioErrorsNameFileSectionKeyAndValue) {
  Outcome o = run(scenario("paper-sim1.ini") + " --set mission.dt=-1 --quiet");
  EXPECT_EQ(o.code, 1);
  const std::string line = errorLine(o.out);
  for (const char* part : {"paper-sim1.ini", "[mission]", "dt", "-1"})
    EXPECT_NE(line.find(part), std::string::npos) << part << " in: " << line;
  o = run("/nonexistent/sim.ini --quiet");
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(errorLine(o.out).find("/nonexistent/sim.ini"), std::string::npos) << o.out;
  // 10^11 steps (fewer than the scenario's 2^40) of a series kept in memory, 136 bytes a step
  // on 2 jobs (two copies of 48-byte samples per job, five doubles of one setting): 13.6 TB,
  // refused before the run instead of std::bad_alloc.
  o = run(scenario("paper-sim1.ini") + " --set mission.duration=1e10 --jobs 2 --quiet");
  EXPECT_EQ(o.code, 1);
  const std::string series = errorLine(o.out);
  for (const char* part : {"paper-sim1.ini", "[mission] duration", "100000000001 steps",
                           "136 bytes a step", "MemAvailable", "must be <="})
    EXPECT_NE(series.find(part), std::string::npos) << part << " in: " << series;
}

TEST(CovRun, TwoSeedRunWritesWhatItClaims) {
  const std::string dir = freshDir("two-seeds");
  const Outcome o =
      run(scenario("paper-sim1.ini") +
          " --seeds 2 --jobs 2 --set mission.duration=200 --no-plots --quiet --out " + dir);
  ASSERT_EQ(o.code, 0) << o.out;
  EXPECT_NE(o.out.find("Outputs in " + dir), std::string::npos);

  const auto j = readJson(dir + "/summary.json");
  EXPECT_EQ(j["scenario"], "paper-sim1");
  EXPECT_EQ(j["seeds"], nlohmann::json::array({1, 2}));
  ASSERT_EQ(j["settings"].size(), 1u);
  const auto& s = j["settings"][0];
  EXPECT_EQ(s["power"], "variable");
  EXPECT_EQ(s["runs"], 2);
  for (const char* key :
       {"steady_error", "steady_error_std", "min_error", "min_error_time", "time_to_steady",
        "integrated_error", "mean_power", "mean_power_steady", "path_length", "wall_seconds"})
    ASSERT_TRUE(s.contains(key)) << key;
  const double steady = s["steady_error"];
  EXPECT_GT(steady, 0.0);
  EXPECT_LT(steady, 30.0);  // fallen from ê(0) = Λ* = 50
  EXPECT_LE(s["min_error"].get<double>(), steady + s["steady_error_std"].get<double>() + 1e-9);
  EXPECT_LE(s["time_to_steady"].get<double>(), 200.0);
  EXPECT_GT(s["mean_power"].get<double>(),
            s["mean_power_steady"].get<double>());  // saturated start
  EXPECT_LE(s["mean_power"].get<double>(), 3000.0);
  EXPECT_GT(s["path_length"].get<double>(), 0.0);
  EXPECT_LE(s["path_length"].get<double>(), 3.0 * 200.0);  // |u| ≤ k

  const auto rows = readCsv(dir + "/timeseries.csv");
  ASSERT_EQ(rows.size(), 1u + 200u / 5u + 1u);  // header, t = 0, 5, ..., 200
  EXPECT_EQ(rows[0][0], "t");
  EXPECT_EQ(rows[0][1], "rms_error");
  EXPECT_EQ(rows[0].size(), 11u);
  EXPECT_DOUBLE_EQ(std::stod(rows[1][0]), 0.0);
  EXPECT_DOUBLE_EQ(std::stod(rows[1][1]), 50.0);  // uncovered at t = 0
  EXPECT_DOUBLE_EQ(std::stod(rows.back()[0]), 200.0);
  // The summary's ē is the seed mean of ē at the end, the last row's mean_error.
  EXPECT_NEAR(std::stod(rows.back()[2]), s["integrated_error"].get<double>(), 1e-6);
  // Quantiles are ordered in every row.
  for (std::size_t r = 1; r < rows.size(); ++r)
    for (std::size_t c = 5; c < 9; ++c)
      ASSERT_LE(std::stod(rows[r][c]), std::stod(rows[r][c + 1]) + 1e-9);
  EXPECT_TRUE(fs::exists(dir + "/boxplot.csv"));
  EXPECT_FALSE(fs::exists(dir + "/trajectory.csv"));  // only for a single seed
}

TEST(CovRun, SameSeedGivesTheSameNumbersTwice) {
  std::vector<nlohmann::json> results;
  for (const char* name : {"det-a", "det-b"}) {
    const std::string dir = freshDir(name);
    const Outcome o =
        run(scenario("paper-sim1.ini") +
            " --seeds 2 --jobs 2 --set mission.duration=60 --no-plots --quiet --out " + dir);
    ASSERT_EQ(o.code, 0) << o.out;
    auto j = readJson(dir + "/summary.json");
    j["settings"][0].erase("wall_seconds");
    results.push_back(j);
  }
  EXPECT_EQ(results[0], results[1]);
  EXPECT_GT(results[0]["settings"][0]["steady_error"].get<double>(), 0.0);
}

TEST(CovRun, MemqTransportGivesTheLibraryNumbers) {
  // The LCM node classes over memq:// against libcov's Mission, same seeds.
  std::vector<nlohmann::json> results;
  for (const char* transport : {"library", "memq"}) {
    const std::string dir = freshDir(std::string("transport-") + transport);
    const Outcome o = run(scenario("paper-sim1.ini") + " --seeds 2 --set mission.duration=50" +
                          " --no-plots --quiet --transport " + transport + " --out " + dir);
    ASSERT_EQ(o.code, 0) << o.out;
    auto j = readJson(dir + "/summary.json");
    j["settings"][0].erase("wall_seconds");
    results.push_back(j);
  }
  EXPECT_EQ(results[0], results[1]);
  EXPECT_EQ(run(scenario("paper-sim1.ini") + " --transport udp").code, 2);
}

TEST(CovRun, SingleRunWritesItsTrajectoryAndPictures) {
  const std::string dir = freshDir("single");
  const Outcome o =
      run(scenario("paper-sim1.ini") +
          " --seed 4 --set mission.duration=40 --snapshots 0,20,40 --quiet --out " + dir);
  ASSERT_EQ(o.code, 0) << o.out;
  for (const char* png :
       {"fig2.png", "fig3.png", "maps/map-t0000.png", "maps/map-t0020.png", "maps/map-t0040.png"})
    EXPECT_TRUE(isPng(dir + "/" + png)) << png;
  const auto traj = readCsv(dir + "/trajectory.csv");
  ASSERT_EQ(traj.size(), 1u + 400u * 6u);  // a row per step and agent
  EXPECT_EQ(traj[0][0], "t");
  EXPECT_EQ(traj[0][4], "power");
  EXPECT_DOUBLE_EQ(std::stod(traj[1][4]), 3000.0);  // uncovered start: saturated
  const auto j = readJson(dir + "/summary.json");
  EXPECT_EQ(j["seeds"], nlohmann::json::array({4}));
}

TEST(CovRun, ComparisonRunsEverySettingOnTheSameSeeds) {
  const std::string dir = freshDir("compare");
  const Outcome o =
      run(scenario("paper-sim3.ini") + " --seeds 2 --set mission.duration=30 --quiet --out " + dir);
  ASSERT_EQ(o.code, 0) << o.out;
  const auto j = readJson(dir + "/summary.json");
  ASSERT_EQ(j["settings"].size(), 6u);
  EXPECT_EQ(j["settings"][0]["power"], "variable");
  EXPECT_EQ(j["settings"][1]["power"], 100.0);
  EXPECT_EQ(j["settings"][5]["power"], 900.0);
  // Constant power K is what every agent spends, at every step.
  EXPECT_NEAR(j["settings"][3]["mean_power"].get<double>(), 500.0, 1e-9);
  for (const char* f : {"timeseries-variable.csv", "timeseries-K100.csv", "settings.csv"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  EXPECT_TRUE(isPng(dir + "/fig5.png"));
  EXPECT_TRUE(isPng(dir + "/fig2-K500.png"));
}

// ---------------------------------------------------------------------------------------------
// A study in parts (docs/cluster.md). Sim 3 with two settings, 30 time units: 3.5 ms a run.
const std::string kStudy = " --set mission.duration=30 --set 'compare.power=variable 500'";

// Part I/N of a study of `seeds` seeds into a fresh folder; `extra` more options.
std::string makePart(const std::string& name, int seeds, const std::string& shard,
                     const std::string& extra = "") {
  const std::string dir = freshDir(name);
  const Outcome o =
      run(scenario("paper-sim3.ini") + kStudy + " --seeds " + std::to_string(seeds) + " --shard " +
          shard + " --jobs 2 --no-plots --quiet --out " + dir + " " + extra);
  EXPECT_EQ(o.code, 0) << o.out;
  return dir;
}

// summary.json without its wall-time lines: the only numbers a merge may change.
std::string withoutWallTimes(const std::string& json) {
  std::stringstream in(json);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.find("\"wall_seconds\"") == std::string::npos) out += line + "\n";
  return out;
}

TEST(CovMerge, ThreeShardsMergedEqualOneRunByteForByte) {
  const std::string whole = freshDir("study-whole");
  Outcome o = run(scenario("paper-sim3.ini") + kStudy +
                  " --seeds 7 --jobs 2 --no-plots --quiet --out " + whole);
  ASSERT_EQ(o.code, 0) << o.out;
  // 7 seeds in 3 parts: [(I − 1)·7/3 + 1, I·7/3] = 1..2, 3..4, 5..7.
  const std::string p1 = makePart("study-1", 7, "1/3"), p2 = makePart("study-2", 7, "2/3"),
                    p3 = makePart("study-3", 7, "3/3");
  EXPECT_EQ(readJson(p1 + "/part.json")["seeds"], nlohmann::json::array({1, 2}));
  EXPECT_EQ(readJson(p2 + "/part.json")["seeds"], nlohmann::json::array({3, 4}));
  EXPECT_EQ(readJson(p3 + "/part.json")["seeds"], nlohmann::json::array({5, 7}));
  EXPECT_EQ(readJson(p3 + "/summary.json")["seeds"], nlohmann::json::array({5, 6, 7}));
  const std::string merged = freshDir("study-merged");
  o = merge(p3 + " " + p1 + " " + p2 + " --no-plots --out " + merged);  // in any order
  ASSERT_EQ(o.code, 0) << o.out;
  EXPECT_NE(o.out.find("3 parts of paper-sim3, 7 seeds x 2 setting(s)"), std::string::npos)
      << o.out;

  const std::string a = readText(whole + "/summary.json"), b = readText(merged + "/summary.json");
  ASSERT_NE(a.find("\"runs\": 7"), std::string::npos) << a;
  EXPECT_EQ(withoutWallTimes(a), withoutWallTimes(b));
  // Every CSV of the whole study, byte for byte, and no other.
  std::vector<std::string> csvs, mergedCsvs;
  for (const auto& e : fs::directory_iterator(whole))
    if (e.path().extension() == ".csv") csvs.push_back(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(merged))
    if (e.path().extension() == ".csv") mergedCsvs.push_back(e.path().filename().string());
  std::sort(csvs.begin(), csvs.end());
  std::sort(mergedCsvs.begin(), mergedCsvs.end());
  EXPECT_EQ(csvs,
            (std::vector<std::string>{"boxplot-K500.csv", "boxplot-variable.csv", "settings.csv",
                                      "timeseries-K500.csv", "timeseries-variable.csv"}));
  EXPECT_EQ(mergedCsvs, csvs);
  for (const std::string& f : csvs)
    EXPECT_EQ(readText(whole + "/" + f), readText(merged + "/" + f)) << f;
  EXPECT_EQ(readText(whole + "/scenario.ini"), readText(merged + "/scenario.ini"));
}

TEST(CovMerge, PartsOfUnlikeStudiesAreRefusedNamingWhatDiffers) {
  const std::string p1 = makePart("unlike-1", 4, "1/2"), p2 = makePart("unlike-2", 4, "2/2");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {makePart("unlike-scenario", 4, "2/2", "--set coverage.target=60"),
       "the parts differ in the scenario: " + p1 + " has paper-sim3 (scenario hash "},
      {makePart("unlike-settings", 4, "2/2", "--set 'compare.power=variable 300'"),
       "the parts differ in the power settings: " + p1 + " has \"variable 500\", "},
      {makePart("unlike-sample", 4, "2/2", "--sample-every 2"),
       "the parts differ in --sample-every: " + p1 + " has 5, "},
      {makePart("unlike-transport", 4, "2/2", "--transport memq"),
       "the parts differ in --transport: " + p1 + " has library, "},
      {makePart("unlike-study", 5, "2/2"),
       "the parts differ in the study: " + p1 + " has --seeds 4, "},
  };
  for (const auto& [other, says] : cases) {
    const Outcome o = merge(p1 + " " + other + " --out " + freshDir("unlike-out"));
    EXPECT_EQ(o.code, 1) << other;
    EXPECT_NE(errorLine(o.out, "cov-merge").find(says), std::string::npos) << says << "\n" << o.out;
  }
  // The other vector path (the two-lane code, docs: README "Determinism"): its sums differ in
  // the last digits, so its part is not of this study.
  ASSERT_EQ(setenv("COV_VECTOR_PATH", "baseline", 1), 0);
  const std::string baseline = makePart("unlike-lanes", 4, "2/2");
  ASSERT_EQ(unsetenv("COV_VECTOR_PATH"), 0);
  const std::string lanes = readJson(p1 + "/part.json")["vector_path"];
  Outcome o = merge(p1 + " " + baseline + " --out " + freshDir("unlike-out"));
  if (lanes != "baseline") {  // on a CPU without AVX2 both parts ran the baseline path
    EXPECT_EQ(o.code, 1);
    EXPECT_NE(errorLine(o.out, "cov-merge")
                  .find("the parts differ in the vector path (COV_VECTOR_PATH=baseline on every "
                        "host makes them one): " +
                        p1 + " has " + lanes + ", " + baseline + " has baseline"),
              std::string::npos)
        << o.out;
  }
  // Another version of cov-run: the part's own record of it, changed.
  const std::string old = makePart("unlike-version", 4, "2/2");
  auto j = readJson(old + "/part.json");
  j["version"] = "0.0.9 (v0.0.9-3-gabcdef0)";
  std::ofstream(old + "/part.json") << j.dump(2);
  o = merge(p1 + " " + old + " --out " + freshDir("unlike-out"));
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(errorLine(o.out, "cov-merge")
                .find("the parts differ in the program version: " + p1 + " has \"0.1.0 ("),
            std::string::npos)
      << o.out;
  EXPECT_NE(o.out.find(old + " has \"0.0.9 (v0.0.9-3-gabcdef0)\""), std::string::npos) << o.out;
  // The like parts merge.
  EXPECT_EQ(merge(p1 + " " + p2 + " --no-plots --out " + freshDir("unlike-out")).code, 0);
}

// The office (an obstacle image) copied to two places, as two hosts hold it: their parts
// merge though their scenario.ini name other paths; with another image under the same name
// the scenario differs.
TEST(CovMerge, TheScenarioHashIsOfTheImagesBytesNotOfTheirPaths) {
  std::vector<std::string> copies;
  for (const char* host : {"host-a", "host-b"}) {
    const fs::path d = freshDir(host);
    fs::create_directories(d / "maps");
    fs::copy_file(scenario("office.ini"), d / "office.ini");
    fs::copy_file(scenario("maps/office.png"), d / "maps" / "office.png");
    copies.push_back(d.string());
  }
  auto part = [&](const std::string& host, const std::string& name, const std::string& shard) {
    const std::string dir = freshDir(name);
    const Outcome o = run(host + "/office.ini --set mission.duration=5 --seeds 2 --shard " + shard +
                          " --no-plots --quiet --out " + dir);
    EXPECT_EQ(o.code, 0) << o.out;
    return dir;
  };
  const std::string a = part(copies[0], "office-1", "1/2"), b = part(copies[1], "office-2", "2/2");
  EXPECT_NE(readText(a + "/scenario.ini"), readText(b + "/scenario.ini"));  // the paths
  EXPECT_EQ(readJson(a + "/part.json")["scenario_hash"],
            readJson(b + "/part.json")["scenario_hash"]);
  Outcome o = merge(a + " " + b + " --no-plots --out " + freshDir("office-merged"));
  EXPECT_EQ(o.code, 0) << o.out;
  // The field's trees under the office's name.
  fs::copy_file(scenario("maps/field.png"), copies[1] + "/maps/office.png",
                fs::copy_options::overwrite_existing);
  const std::string c = part(copies[1], "office-2-field", "2/2");
  o = merge(a + " " + c + " --out " + freshDir("office-merged"));
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(errorLine(o.out, "cov-merge").find("the parts differ in the scenario"),
            std::string::npos)
      << o.out;
}

TEST(CovMerge, AMissingOrOverlappingPartIsRefused) {
  // 9 seeds: thirds 1..3, 4..6, 7..9; halves 1..4, 5..9.
  const std::string t1 = makePart("tile-t1", 9, "1/3"), t2 = makePart("tile-t2", 9, "2/3"),
                    t3 = makePart("tile-t3", 9, "3/3"), h1 = makePart("tile-h1", 9, "1/2"),
                    h2 = makePart("tile-h2", 9, "2/2");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {t1 + " " + t3, "seeds 4..6 of the study's 9 are in no part (a part is missing before " + t3},
      {t2 + " " + t3, "seeds 1..3 of the study's 9 are in no part"},
      {t1 + " " + t2, "seeds 7..9 of the study's 9 are in no part (a part is missing after " + t2},
      {t1 + " " + t2 + " " + t2 + " " + t3, "seeds 4..6 are in two parts: " + t2},
      {t1 + " " + h1 + " " + h2,
       "seeds 1..3 are in two parts: " + t1 + " (seeds 1..3) and " + h1 + " (seeds 1..4)"},
      {h1 + " " + t2 + " " + t3, "seed 4 is in two parts: " + h1},
      {t1 + " " + freshDir("tile-empty"), "part.json: no such file"},
  };
  for (const auto& [parts, says] : cases) {
    const Outcome o = merge(parts + " --out " + freshDir("tile-out"));
    EXPECT_EQ(o.code, 1) << parts;
    EXPECT_NE(errorLine(o.out, "cov-merge").find(says), std::string::npos) << says << "\n" << o.out;
  }
  // Halves and thirds do not mix, but each set merges, to the same numbers.
  const std::string a = freshDir("tile-thirds"), b = freshDir("tile-halves");
  ASSERT_EQ(merge(t2 + " " + t1 + " " + t3 + " --no-plots --out " + a).code, 0);
  ASSERT_EQ(merge(h1 + " " + h2 + " --no-plots --out " + b).code, 0);
  EXPECT_EQ(withoutWallTimes(readText(a + "/summary.json")),
            withoutWallTimes(readText(b + "/summary.json")));
  // A runs file cut short is named, not read past.
  fs::resize_file(t3 + "/runs-K500.bin", fs::file_size(t3 + "/runs-K500.bin") - 100);
  const Outcome o = merge(t1 + " " + t2 + " " + t3 + " --out " + freshDir("tile-out"));
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(errorLine(o.out, "cov-merge").find(t3 + "/runs-K500.bin: ends inside a run"),
            std::string::npos)
      << o.out;
}

}  // namespace
