#include "Drivers.h"

#include <AgentNode.h>
#include <CoordinatorNode.h>
#include <SimNode.h>
#include <cov/net/Channels.h>
#include <cov/net/Endpoint.h>
#include <cov/net/ProcessNames.h>
#include <helpers/Scenarios.h>

#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

namespace cov::fuzz {

namespace {

// Counts what passed the Endpoint.
template <class Msg>
struct CountingSink {
  std::int64_t handled{0};
  void on(const Msg&) { ++handled; }
};

template <class Msg>
class DecoderOf final : public DecoderDriver {
 public:
  DecoderOf(const char* channel, const std::string& mission, const net::MessageLimits& limits)
      : lcm_("memq://"), endpoint_(lcm_, mission, "cov-fuzz", 1 << 20), channel_(channel) {
    if (!lcm_.good()) throw std::runtime_error("DecoderDriver: cannot open memq://");
    endpoint_.subscribe<Msg>(channel, &CountingSink<Msg>::on, &sink_, limits);
  }
  void feed(const std::uint8_t* data, std::size_t size) override {
    lcm_.publish(channel_, data, static_cast<unsigned int>(size));
    while (lcm_.handleTimeout(0) > 0) {
    }
  }
  const net::Counters& counters() const override { return endpoint_.counters(); }
  std::int64_t handled() const override { return sink_.handled; }

 private:
  lcm::LCM lcm_;
  net::Endpoint endpoint_;
  std::string channel_;
  CountingSink<Msg> sink_;
};

template <class Msg>
class TypeOf final : public MessageType {
 public:
  TypeOf(const char* name, const char* channel) : name_(name), channel_(channel) {}
  const char* name() const override { return name_; }
  const char* channel() const override { return channel_; }
  Seed seedOf(const std::uint8_t* data, std::size_t size) const override {
    Msg m;
    const int n = static_cast<int>(size);
    if (!net::arraysFit(&m, data, n) || m.decode(data, 0, n) < 0)
      throw std::invalid_argument(std::string("not a whole ") + name_);
    net::fitArrays(m);
    return makeSeed(m);
  }
  void mutate(Mutator& m, const Seed& seed, const Seed& other,
              std::vector<std::uint8_t>& out) const override {
    m.mutate<Msg>(seed, other, out);
  }
  std::size_t visitedBytes(const Seed& seed) const override {
    Msg m;
    m.decode(seed.bytes.data(), 0, static_cast<int>(seed.bytes.size()));
    return fuzz::visitedBytes(m);
  }
  std::unique_ptr<DecoderDriver> decoder(const std::string& mission,
                                         const net::MessageLimits& limits) const override {
    return std::make_unique<DecoderOf<Msg>>(channel_, mission, limits);
  }

 private:
  const char* name_;
  const char* channel_;
};

// Every message of the bus, raw, by channel.
struct Recorder {
  std::map<std::string, std::vector<std::vector<std::uint8_t>>> byChannel;
  void on(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    const auto* p = static_cast<const std::uint8_t*>(rbuf->data);
    byChannel[channel].emplace_back(p, p + rbuf->data_size);
  }
};

repair_t repairRequest(std::int8_t kind, int agent, std::vector<std::int64_t> ticks) {
  repair_t r;
  r.kind = kind;
  r.agent = agent;
  r.n = static_cast<std::int32_t>(ticks.size());
  r.ticks = std::move(ticks);
  return r;
}

}  // namespace

const std::vector<std::unique_ptr<MessageType>>& messageTypes() {
  static const std::vector<std::unique_ptr<MessageType>> types = [] {
    std::vector<std::unique_ptr<MessageType>> t;
    t.push_back(std::make_unique<TypeOf<tick_t>>("tick_t", net::kTickChannel));
    t.push_back(std::make_unique<TypeOf<command_t>>("command_t", net::kCommandChannel));
    t.push_back(std::make_unique<TypeOf<coverage_delta_t>>("coverage_delta_t", net::kDeltaChannel));
    t.push_back(std::make_unique<TypeOf<objectives_t>>("objectives_t", net::kObjectivesChannel));
    t.push_back(std::make_unique<TypeOf<map_tile_t>>("map_tile_t", net::kMapTileChannel));
    t.push_back(std::make_unique<TypeOf<metrics_t>>("metrics_t", net::kMetricsChannel));
    t.push_back(std::make_unique<TypeOf<status_t>>("status_t", net::kStatusChannel));
    t.push_back(std::make_unique<TypeOf<repair_t>>("repair_t", net::kRepairChannel));
    return t;
  }();
  return types;
}

const MessageType* messageType(const std::string& name) {
  for (const auto& t : messageTypes())
    if (name == t->name()) return t.get();
  return nullptr;
}

Scenario fuzzScenario() { return test::paperScenario(50.0, 20.0); }

net::MessageLimits fuzzLimits(const Scenario& scenario) {
  const auto d = scenario.buildDomain();
  return net::messageLimits(scenario, *d);
}

Corpus::Corpus(const Scenario& scenario, std::uint64_t seed, std::size_t perType)
    : seeds_(messageTypes().size()) {
  team::MemqTeam team(scenario, seed, std::nullopt, 5.0);
  mission_ = team.options().mission;
  Recorder rec;
  lcm::Subscription* sub = team.lcm().subscribe(".*", &Recorder::on, &rec);
  {
    net::Endpoint requester(team.lcm(), mission_, net::agentName(1), 16);
    std::vector<repair_t> requests = {
        repairRequest(repair_t::TICK, -1, {3, 4}),       repairRequest(repair_t::DELTA, 2, {5}),
        repairRequest(repair_t::METRICS, -1, {7, 8, 9}), repairRequest(repair_t::KEYFRAME, -1, {}),
        repairRequest(repair_t::KEYFRAME, 3, {}),
    };
    for (repair_t& r : requests) requester.publish(net::kRepairChannel, r);
  }
  int steps = 0;
  while (!team.finished()) {
    team.step();
    if (++steps > 1000000) throw std::runtime_error("Corpus: the mission did not end");
  }
  team.finish(0.0);
  team.lcm().unsubscribe(sub);
  const auto& types = messageTypes();
  for (std::size_t i = 0; i < types.size(); ++i) {
    const auto& raw = rec.byChannel[types[i]->channel()];
    if (raw.empty())
      throw std::logic_error(std::string("Corpus: the mission sent no ") + types[i]->name());
    const std::size_t n = std::min(perType, raw.size());
    for (std::size_t k = 0; k < n; ++k) {  // evenly over the mission
      const auto& bytes = raw[k * raw.size() / n];
      seeds_[i].push_back(types[i]->seedOf(bytes.data(), bytes.size()));
    }
  }
}

const std::vector<Seed>& Corpus::seeds(const MessageType& type) const {
  const auto& types = messageTypes();
  for (std::size_t i = 0; i < types.size(); ++i)
    if (types[i].get() == &type) return seeds_[i];
  throw std::logic_error("Corpus::seeds(): not one of messageTypes()");
}

MissionDriver::MissionDriver(const Scenario& scenario, std::uint64_t seed)
    : scenario_(scenario), seed_(seed) {
  restart();
}

void MissionDriver::restart() {
  if (team_) total_ += teamCounters(*team_);
  team_.reset();  // the nodes unsubscribe before a new bus is made
  team_ = std::make_unique<team::MemqTeam>(scenario_, seed_ + static_cast<std::uint64_t>(missions_),
                                           std::nullopt, 5.0);
  ++missions_;
  lastTick_ = -1;
  idleSteps_ = 0;
  injected_ = 0;
}

void MissionDriver::inject(const char* channel, const std::uint8_t* data, std::size_t size) {
  team_->lcm().publish(channel, data, static_cast<unsigned int>(size));
  ++injected_;
}

void MissionDriver::step() {
  team_->step(injected_ + kMissionMessages);
  injected_ = 0;
  if (team_->finished()) {
    team_->finish(0.0);
    ++completed_;
    restart();
    return;
  }
  if (team_->sim().tick() != lastTick_) {
    lastTick_ = team_->sim().tick();
    idleSteps_ = 0;
  } else if (++idleSteps_ > kStallSteps) {
    restart();
  }
}

net::Counters teamCounters(const team::MemqTeam& team) {
  net::Counters c;
  c += team.sim().endpoint().counters();
  c += team.coordinator().endpoint().counters();
  for (const auto& a : team.agents()) c += a->endpoint().counters();
  c += team.collector().endpoint().counters();
  return c;
}

net::Counters MissionDriver::counters() const {
  net::Counters c = total_;
  c += teamCounters(*team_);
  return c;
}

long residentKiB() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      long kib = 0;
      in >> kib;
      return kib;
    }
    in.ignore(1 << 20, '\n');
  }
  return 0;
}

}  // namespace cov::fuzz
