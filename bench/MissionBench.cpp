// Speed of the hot parts: a mission step, an objective update, a whole paper run.
//   build/bin/cov-bench                      (all)
//   build/bin/cov-bench --benchmark_filter=Step
//   COV_VECTOR_PATH=baseline build/bin/cov-bench   (the SSE2 code on an AVX2 machine)
#include <benchmark/benchmark.h>
#include <cov/mission/Mission.h>
#include <cov/objectives/BlobObjectiveSelector.h>
#include <cov/util/VectorPath.h>

#include <memory>
#include <string>

namespace {

// The paper's team scaled to `agents` on a side×side domain at resolution 1, with the
// objectives recomputed every `period` time units.
cov::Scenario scaledScenario(double side, int agents, double period, double duration) {
  cov::Scenario s;
  s.file = "<bench>";
  s.name = "bench";
  s.geometry = {0.0, side, 0.0, side, 1.0};
  s.duration = duration;
  s.objectives.period = period;
  cov::AgentClass c;
  c.name = "robot";
  c.count = agents;
  s.classes.push_back(c);
  return s;
}

// One step (power, motion, deposits, decay, metrics) with no objective update in the loop.
void BM_MissionStep(benchmark::State& state) {
  const double side = static_cast<double>(state.range(0));
  const int agents = static_cast<int>(state.range(1));
  cov::Mission m(scaledScenario(side, agents, 1e9, 1e5));
  for (int k = 0; k < 2000; ++k) m.step();  // leave the start, where every agent saturates
  for (auto _ : state) m.step();
  state.SetLabel(std::to_string(agents) + " agents, " + std::to_string(int(side)) + "x" +
                 std::to_string(int(side)));
}
// The sizes of the Speed table, the large presets' (200 agents on 3000 × 3000, 1000 on
// 10⁴ × 10⁴) and a fixed team of 50 from 100 × 100 to 10⁴ × 10⁴ (a step's cost must not
// grow with the area).
BENCHMARK(BM_MissionStep)
    ->Args({100, 6})
    ->Args({1000, 50})
    ->Args({3000, 200})
    ->Args({10000, 1000})
    ->Args({100, 50})
    ->Args({300, 50})
    ->Args({3000, 50})
    ->Args({10000, 50})
    ->Unit(benchmark::kMicrosecond);

// One step of the office preset (walls: geodesic guides and the wall guard, docs/MODEL.md
// §10), with the action stopping at walls (line_of_sight, arg 1) or not (0).
void BM_OfficeStep(benchmark::State& state) {
  cov::Scenario s = cov::Scenario::load(std::string(COV_SCENARIO_DIR) + "/office.ini");
  for (cov::AgentClass& c : s.classes) c.lineOfSight = state.range(0) != 0;
  s.duration = 1e5;
  cov::Mission m(s);
  for (int k = 0; k < 2000; ++k) m.step();
  for (auto _ : state) m.step();
  state.SetLabel(state.range(0) ? "6 agents, line of sight" : "6 agents");
}
BENCHMARK(BM_OfficeStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// One update of Algorithm 1 and the assignment on a map in steady state.
void BM_ObjectiveUpdate(benchmark::State& state) {
  const double side = static_cast<double>(state.range(0));
  const int agents = static_cast<int>(state.range(1));
  cov::Mission m(scaledScenario(side, agents, 1.0, 1e5));
  for (int k = 0; k < 3000; ++k) m.step();
  cov::ObjectiveParams p;
  std::vector<cov::ObjectiveAssignment> out;
  for (auto _ : state) {
    state.PauseTiming();
    auto selector = cov::makeObjectiveSelector(p);  // from scratch each time: the worst case
    state.ResumeTiming();
    selector->update(m.map(), m.positions(), out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_ObjectiveUpdate)
    ->Args({100, 6})
    ->Args({1000, 50})
    ->Args({3000, 200})
    ->Args({10000, 1000})
    ->Unit(benchmark::kMicrosecond);

// A selector of its own updated every time unit of a running mission (objectives carried over
// from one update to the next). Arg 2 = 0: the mission's own objectives never recomputed, after
// 300 time units (the Speed table's 100 × 100 row); 1: recomputed every time unit too, as in a
// run, after 100 time units of such updates (a mission without them sends every agent to the
// first objective, and its map is no run's). Arg 3 = 1: π⁰ scanned over every cell
// (BlobScan::full) instead of the changed tiles only.
void BM_ObjectiveUpdateIncremental(benchmark::State& state) {
  const double side = static_cast<double>(state.range(0));
  const int agents = static_cast<int>(state.range(1));
  const bool steered = state.range(2) != 0;
  cov::Mission m(scaledScenario(side, agents, steered ? 1.0 : 1e9, 1e5));
  auto selector = std::make_unique<cov::BlobObjectiveSelector>(
      cov::ObjectiveParams{}, cov::BlobLabelling::automatic,
      state.range(3) != 0 ? cov::BlobScan::full : cov::BlobScan::incremental);
  std::vector<cov::ObjectiveAssignment> out;
  for (int k = 0; k < (steered ? 1000 : 3000); ++k) {
    if (steered && k % 10 == 0) selector->update(m.map(), m.positions(), out);
    m.step();
  }
  for (auto _ : state) {
    state.PauseTiming();
    for (int k = 0; k < 10; ++k) m.step();
    state.ResumeTiming();
    selector->update(m.map(), m.positions(), out);
  }
}
BENCHMARK(BM_ObjectiveUpdateIncremental)
    ->Args({100, 6, 0, 0})
    ->Args({100, 6, 1, 0})
    ->Args({100, 6, 1, 1})
    ->Args({3000, 200, 1, 0})
    ->Args({3000, 200, 1, 1})
    ->Args({10000, 1000, 1, 0})
    ->Unit(benchmark::kMicrosecond);

// Steps of a running mission with the objectives recomputed every time unit (one update in
// ten steps, dt = 0.1), after 100 time units: the rate a large preset runs at is 1 / this.
void BM_MissionStepWithObjectives(benchmark::State& state) {
  const double side = static_cast<double>(state.range(0));
  const int agents = static_cast<int>(state.range(1));
  cov::Mission m(scaledScenario(side, agents, 1.0, 1e5));
  for (int k = 0; k < 1000; ++k) m.step();
  for (auto _ : state) m.step();
  state.SetLabel(std::to_string(agents) + " agents, " + std::to_string(int(side)) + "x" +
                 std::to_string(int(side)));
}
BENCHMARK(BM_MissionStepWithObjectives)
    ->Args({100, 6})
    ->Args({3000, 200})
    ->Args({10000, 1000})
    ->Unit(benchmark::kMicrosecond);

// The paper's Sim 1: 1000 time units at dt = 0.1, objectives every time unit.
void BM_PaperSim1Run(benchmark::State& state) {
  const cov::Scenario s = scaledScenario(100, 6, 1.0, 1000.0);
  const auto domain = s.buildDomain();
  std::uint64_t seed = 1;
  for (auto _ : state) {
    cov::Mission m(s, domain, cov::Mission::Options{seed++, std::nullopt});
    m.run();
    benchmark::DoNotOptimize(m.metrics().last().rmsError);
  }
}
BENCHMARK(BM_PaperSim1Run)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

int main(int argc, char** argv) {
  cov::useSerialImageProcessing();
  // Which vector code the step ran (COV_VECTOR_PATH=baseline pins the SSE2 one).
  benchmark::AddCustomContext("cov_vector_path", cov::vectorPathName(cov::vectorPath()));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
