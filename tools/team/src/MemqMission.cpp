#include <AgentNode.h>
#include <CoordinatorNode.h>
#include <SimNode.h>
#include <cov/net/Clock.h>
#include <cov/team/MemqMission.h>

#include <stdexcept>

namespace cov::team {

MemqTeam::MemqTeam(const Scenario& scenario, std::uint64_t seed,
                   const std::optional<PowerParams>& power, double sampleEvery,
                   std::shared_ptr<const net::TeamKey> key)
    : lcm_("memq://") {
  if (!lcm_.good()) throw std::runtime_error("MemqTeam: cannot open memq://");
  net::NodeOptions& o = options_;
  o.scenarioPath = scenario.file;
  o.url = "memq://";
  o.mission = "memq";
  o.mode = net::Mode::kLockstep;
  o.seed = seed;
  o.power = power;
  o.sampleEvery = sampleEvery;
  o.quiet = true;
  o.queueCapacity = 1 << 20;
  o.key = std::move(key);
  o.deadline = 60.0;  // nothing is late in one thread; a stall is a bug, reported below
  o.drain = 0.0;      // nor lost: no lingering at the end for repair requests

  collector_ = std::make_unique<RunCollector>(lcm_, scenario, o.mission, o.queueCapacity, o.key);
  sim_ = std::make_unique<SimNode>(lcm_, scenario, o);
  coordinator_ = std::make_unique<CoordinatorNode>(lcm_, scenario, o);
  net::NodeOptions agent = o;
  for (int i = 0; i < scenario.agentCount(); ++i) {
    agent.agentId = i;
    agents_.push_back(std::make_unique<AgentNode>(lcm_, scenario, agent));
  }
}

MemqTeam::~MemqTeam() = default;

int MemqTeam::step(int maxMessages) {
  int n = 0;
  while ((maxMessages < 0 || n < maxMessages) && lcm_.handleTimeout(0) > 0) ++n;
  sim_->poll();
  coordinator_->poll();
  for (auto& a : agents_) a->poll();
  return n;
}

bool MemqTeam::finished() const {
  return sim_->done() && coordinator_->done() && collector_->finished();
}

report::RunResult MemqTeam::finish(double wallSeconds) {
  for (int k = 0; k < 3; ++k) step();  // the agents' last poll after the final tick
  return collector_->result(wallSeconds);
}

report::RunResult runMemqMission(const Scenario& scenario, std::uint64_t seed,
                                 const std::optional<PowerParams>& power, double sampleEvery) {
  const double t0 = net::nowSeconds();
  MemqTeam team(scenario, seed, power, sampleEvery);
  double lastProgress = net::nowSeconds();
  std::int64_t lastTick = -1;
  while (!team.finished()) {
    team.step();
    if (team.sim().tick() != lastTick) {
      lastTick = team.sim().tick();
      lastProgress = net::nowSeconds();
    } else if (net::nowSeconds() - lastProgress > 10.0) {
      throw std::runtime_error("runMemqMission(): the team stalled at tick " +
                               std::to_string(team.sim().tick()));
    }
  }
  return team.finish(net::nowSeconds() - t0);
}

}  // namespace cov::team
