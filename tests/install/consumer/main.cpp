// Uses the installed libcov: loads the paper's Sim 1 scenario from the installed share/cov,
// checks the map it builds, steps its mission for one time unit, and sends a message of the
// team through its encoding (the installed lcmtypes).
//   cov_consumer SCENARIO.ini      exit 0 when every value is the expected one
#include <cov/core/CoverageMap.h>
#include <cov/mission/Mission.h>
#include <cov/scenario/Scenario.h>

#include <cmath>
#include <cov/tick_t.hpp>
#include <cstdio>
#include <vector>

namespace {

int failures = 0;

void expectNear(const char* what, double value, double expected, double tolerance) {
  const bool ok = std::fabs(value - expected) <= tolerance;
  std::printf("%s %s = %.17g (expected %.17g)\n", ok ? "ok  " : "FAIL", what, value, expected);
  if (!ok) ++failures;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: cov_consumer SCENARIO.ini\n");
    return 2;
  }
  const cov::Scenario scenario = cov::Scenario::load(argv[1]);
  const auto domain = scenario.buildDomain();
  // Sim 1: [0, 100)² at h = 1; an uncovered map's RMS error ê is Λ* = 50 (Φ = 1).
  expectNear("cells", static_cast<double>(domain->cellCount()), 10000.0, 0.0);
  const cov::CoverageMap map(domain, scenario.A, scenario.B);
  expectNear("uncovered rms error", map.rmsError(), 50.0, 1e-12);
  // The deposit gain of one step, (B/-A)(1 - e^{A dt}) = 0.5 (1 - e^{-0.0005}).
  expectNear("deposit gain", map.depositGain(scenario.dt), 0.5 * -std::expm1(-0.0005), 1e-18);

  cov::Mission mission(scenario);
  for (int k = 0; k < 10; ++k) mission.step();
  expectNear("mission time", mission.time(), 1.0, 0.0);
  const bool covered = mission.map().rmsError() < 50.0;
  std::printf("%s the team has covered some of the domain (rms error %.6g < 50)\n",
              covered ? "ok  " : "FAIL", mission.map().rmsError());
  if (!covered) ++failures;

  // A tick with one pose, encoded and decoded: the generated code and LCM's core types.
  cov::tick_t tick;
  tick.tick = 7;
  tick.n_agents = 1;
  tick.poses.resize(1);
  tick.poses[0].x = 12.5;
  tick.n_contributors = 0;
  std::vector<unsigned char> buffer(static_cast<std::size_t>(tick.getEncodedSize()));
  tick.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
  cov::tick_t back;
  back.decode(buffer.data(), 0, static_cast<int>(buffer.size()));
  expectNear("decoded tick", static_cast<double>(back.tick), 7.0, 0.0);
  expectNear("decoded pose x", back.poses.at(0).x, 12.5, 0.0);
  return failures == 0 ? 0 : 1;
}
