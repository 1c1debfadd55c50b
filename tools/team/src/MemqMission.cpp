#include <AgentNode.h>
#include <CoordinatorNode.h>
#include <SimNode.h>
#include <cov/net/Clock.h>
#include <cov/team/MemqMission.h>
#include <cov/team/RunCollector.h>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <vector>

namespace cov::team {

report::RunResult runMemqMission(const Scenario& scenario, std::uint64_t seed,
                                 const std::optional<PowerParams>& power, double sampleEvery) {
  const double t0 = net::nowSeconds();
  lcm::LCM lcm("memq://");
  if (!lcm.good()) throw std::runtime_error("runMemqMission(): cannot open memq://");
  net::NodeOptions o;
  o.scenarioPath = scenario.file;
  o.url = "memq://";
  o.mission = "memq";
  o.mode = net::Mode::kLockstep;
  o.seed = seed;
  o.power = power;
  o.sampleEvery = sampleEvery;
  o.quiet = true;
  o.queueCapacity = 1 << 20;
  o.deadline = 60.0;  // nothing is late in one thread; a stall is a bug, reported below

  RunCollector collector(lcm, scenario, o.mission, o.queueCapacity);
  SimNode sim(lcm, scenario, o);
  CoordinatorNode coordinator(lcm, scenario, o);
  std::vector<std::unique_ptr<AgentNode>> agents;
  for (int i = 0; i < scenario.agentCount(); ++i) {
    o.agentId = i;
    agents.push_back(std::make_unique<AgentNode>(lcm, scenario, o));
  }
  auto pump = [&]() {
    int n = 0;
    while (lcm.handleTimeout(0) > 0) ++n;
    return n;
  };
  double lastProgress = net::nowSeconds();
  std::int64_t lastTick = -1;
  while (!(sim.done() && coordinator.done() && collector.finished())) {
    pump();
    sim.poll();
    coordinator.poll();
    for (auto& a : agents) a->poll();
    if (sim.tick() != lastTick) {
      lastTick = sim.tick();
      lastProgress = net::nowSeconds();
    } else if (net::nowSeconds() - lastProgress > 10.0) {
      throw std::runtime_error("runMemqMission(): the team stalled at tick " +
                               std::to_string(sim.tick()));
    }
  }
  for (int k = 0; k < 3; ++k) {  // the agents' last poll after the final tick
    pump();
    for (auto& a : agents) a->poll();
  }
  return collector.result(net::nowSeconds() - t0);
}

}  // namespace cov::team
