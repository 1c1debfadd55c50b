// cov-run as a user meets it: its options and errors, its files and its determinism.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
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

Outcome run(const std::string& args) {
  const std::string cmd = std::string(COV_RUN_EXE) + " " + args + " 2>&1";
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

// The error line a user sees: exactly one line starting with "cov-run: error:".
std::string errorLine(const std::string& out) {
  std::stringstream ss(out);
  for (std::string line; std::getline(ss, line);)
    if (line.rfind("cov-run: error:", 0) == 0) return line;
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

}  // namespace
