// The node classes over memq:// give the in-process Mission's numbers.
#include <cov/mission/Mission.h>
#include <cov/team/MemqMission.h>
#include <gtest/gtest.h>
#include <helpers/Scenarios.h>

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace cov {
namespace {

// What cov-run's runMission records, from the library alone.
struct Reference {
  std::vector<MetricsSample> samples;
  std::vector<BoxStats> distribution;
  std::vector<double> paths;
  std::int64_t avoidanceActive{0};
  std::int64_t obstacleIncursions{0};
};

Reference runLibrary(const Scenario& sc, std::uint64_t seed,
                     const std::optional<PowerParams>& power, double sampleEvery) {
  Mission m(sc, Mission::Options{seed, power});
  Reference r;
  const auto every = static_cast<std::size_t>(std::llround(sampleEvery / m.dt()));
  r.distribution.push_back(coverageDistribution(m.map()));
  while (!m.done()) {
    m.step();
    if (m.stepIndex() % every == 0 || m.done())
      r.distribution.push_back(coverageDistribution(m.map()));
  }
  r.samples = m.metrics().samples();
  r.paths = m.pathLengths();
  r.avoidanceActive = m.avoidanceActiveSteps();
  r.obstacleIncursions = m.obstacleIncursions();
  return r;
}

void expectSame(const Reference& ref, const report::RunResult& run) {
  ASSERT_EQ(run.samples.size(), ref.samples.size());
  for (std::size_t i = 0; i < ref.samples.size(); ++i) {
    const MetricsSample &a = ref.samples[i], &b = run.samples[i];
    ASSERT_NEAR(a.time, b.time, 1e-12) << i;
    ASSERT_NEAR(a.rmsError, b.rmsError, 1e-9) << "sample " << i << " t=" << a.time;
    ASSERT_NEAR(a.error, b.error, 1e-9 * std::max(1.0, a.error)) << i;
    ASSERT_NEAR(a.meanError, b.meanError, 1e-9) << i;
    ASSERT_NEAR(a.meanPower, b.meanPower, 1e-9) << i;
    ASSERT_EQ(a.objectives, b.objectives) << i;
  }
  ASSERT_EQ(run.distribution.size(), ref.distribution.size());
  for (std::size_t i = 0; i < ref.distribution.size(); ++i) {
    EXPECT_NEAR(run.distribution[i].box.median, ref.distribution[i].median, 1e-9) << i;
    EXPECT_NEAR(run.distribution[i].box.max, ref.distribution[i].max, 1e-9) << i;
  }
  ASSERT_EQ(run.pathLengths.size(), ref.paths.size());
  for (std::size_t i = 0; i < ref.paths.size(); ++i)
    EXPECT_NEAR(run.pathLengths[i], ref.paths[i], 1e-9);
}

TEST(MemqMission, EqualsTheLibraryRunForTheSameSeed) {
  const Scenario sc = test::paperScenario(50.0, 40.0);  // 400 steps, 40 objective updates
  const Reference ref = runLibrary(sc, 5, std::nullopt, 5.0);
  const report::RunResult run = team::runMemqMission(sc, 5, std::nullopt, 5.0);
  EXPECT_EQ(run.seed, 5u);
  EXPECT_EQ(run.power, "variable");
  expectSame(ref, run);
  EXPECT_LT(run.samples.back().rmsError, run.samples.front().rmsError);
}

TEST(MemqMission, EqualsTheLibraryRunWithAConstantPowerOverride) {
  Scenario sc = test::paperScenario(50.0, 15.0);
  sc.classes[0].count = 3;
  PowerParams k;
  k.law = "constant";
  k.k = 500.0;
  const Reference ref = runLibrary(sc, 2, k, 5.0);
  const report::RunResult run = team::runMemqMission(sc, 2, k, 5.0);
  EXPECT_EQ(run.power, "500");
  expectSame(ref, run);
}

TEST(MemqMission, AUnicycleTeamEqualsTheLibraryRun) {
  // cov-agent's (v, ω) from the same library call as Mission's, cov-sim's exact step of it.
  Scenario sc = test::paperScenario(50.0, 30.0);
  sc.classes[0].kinematics.model = KinematicsParams::kUnicycle;
  sc.classes[0].kinematics.offset = 0.5;
  sc.classes[0].kinematics.omegaMax = 2.0;
  const Reference ref = runLibrary(sc, 4, std::nullopt, 5.0);
  const report::RunResult run = team::runMemqMission(sc, 4, std::nullopt, 5.0);
  expectSame(ref, run);
  // The kinematics took effect: the single integrator travels otherwise.
  const Reference si = runLibrary(test::paperScenario(50.0, 30.0), 4, std::nullopt, 5.0);
  EXPECT_NE(si.paths, ref.paths);
}

TEST(MemqMission, EqualsTheLibraryRunWithTheSafetyFilter) {
  // 20 robots on 50 × 50 that meet: each cov-agent filters its command from the tick's poses
  // with the library's call, as Mission::step does from its own.
  Scenario sc = test::paperScenario(50.0, 20.0);
  sc.geometry.xMax = sc.geometry.yMax = 50.0;
  sc.classes[0].count = 20;
  sc.classes[0].bodyRadius = 1.0;
  sc.safety.minSeparation = 2.5;
  for (const bool unicycle : {false, true}) {
    SCOPED_TRACE(unicycle ? "unicycle" : "single integrator");
    if (unicycle) sc.classes[0].kinematics.model = KinematicsParams::kUnicycle;
    const Reference ref = runLibrary(sc, 3, std::nullopt, 5.0);
    EXPECT_GT(ref.avoidanceActive, 100);  // the filter changed commands
    const report::RunResult run = team::runMemqMission(sc, 3, std::nullopt, 5.0);
    expectSame(ref, run);
    EXPECT_EQ(run.avoidanceActiveSteps, ref.avoidanceActive);
    EXPECT_GE(run.minSeparation, 2.5);
  }
}

TEST(MemqMission, CountsObstacleIncursionsFromTheTruePosesAsTheLibraryDoes) {
  // A block of walls at [40, 60)² on the paper's 100 × 100 (symmetric, so the image's row
  // order does not matter). Robot 0 starts with its centre free at (39.5, 50) and its body
  // (radius 1) 0.5 into the block: a start the scenario file refuses, set here in code. The
  // wall guard keeps a body from going further in and cannot take one out, so robot 0 never
  // moves and every one of its 150 steps is an incursion; robots 1 and 2 never make one.
  const std::filesystem::path png = std::filesystem::path(COV_TEST_TMP_DIR) / "incursion-block.png";
  cv::Mat img(100, 100, CV_8UC1, cv::Scalar(255));
  img(cv::Rect(40, 40, 20, 20)).setTo(cv::Scalar(0));
  ASSERT_TRUE(cv::imwrite(png.string(), img));
  Scenario sc = test::paperScenario(50.0, 15.0);
  sc.obstaclesPng = png.string();
  sc.classes[0].bodyRadius = 1.0;
  sc.classes[0].starts = {Vec2(39.5, 50.0), Vec2(10.0, 10.0), Vec2(90.0, 90.0)};
  const Reference ref = runLibrary(sc, 1, std::nullopt, 5.0);
  EXPECT_EQ(ref.obstacleIncursions, 150);
  EXPECT_EQ(ref.paths[0], 0.0);
  const report::RunResult run = team::runMemqMission(sc, 1, std::nullopt, 5.0);
  expectSame(ref, run);
  EXPECT_EQ(run.obstacleIncursions, 150);  // cov-sim's count, through metrics_t
}

}  // namespace
}  // namespace cov
