// Speed of the hot parts: a mission step, an objective update, a whole paper run.
//   build/bin/cov-bench                      (all)
//   build/bin/cov-bench --benchmark_filter=Step
//   COV_VECTOR_PATH=baseline build/bin/cov-bench   (the SSE2 code on an AVX2 machine)
#include <benchmark/benchmark.h>
#include <cov/mission/Mission.h>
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
BENCHMARK(BM_MissionStep)->Args({100, 6})->Args({1000, 50})->Unit(benchmark::kMicrosecond);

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
BENCHMARK(BM_ObjectiveUpdate)->Args({100, 6})->Args({1000, 50})->Unit(benchmark::kMicrosecond);

// The same selector updated every time unit of a running mission (objectives carried over).
void BM_ObjectiveUpdateIncremental(benchmark::State& state) {
  cov::Mission m(scaledScenario(100, 6, 1e9, 1e5));
  for (int k = 0; k < 3000; ++k) m.step();
  auto selector = cov::makeObjectiveSelector(cov::ObjectiveParams{});
  std::vector<cov::ObjectiveAssignment> out;
  for (auto _ : state) {
    state.PauseTiming();
    for (int k = 0; k < 10; ++k) m.step();
    state.ResumeTiming();
    selector->update(m.map(), m.positions(), out);
  }
}
BENCHMARK(BM_ObjectiveUpdateIncremental)->Unit(benchmark::kMicrosecond);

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
