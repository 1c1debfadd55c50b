#include <cov/analysis/MissionAnalysis.h>
#include <cov/net/Channels.h>
#include <cov/net/Messages.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <optional>
#include <ostream>
#include <stdexcept>

namespace cov::analysis {

struct MissionAnalysis::Channel {
  std::string name;
  std::string type;      // empty: foreign
  std::int64_t hash{0};  // the type's fingerprint
  std::int64_t messages{0};
  std::int64_t bytes{0};
  std::int64_t firstUtime{0};
  std::int64_t lastUtime{0};
  std::int64_t undecodedBeforeMission{0};  // no mission id could be read from them
  std::unique_ptr<net::Endpoint> endpoint;
};

namespace {

constexpr const char* kAnalyzerName = "cov-analyze";

struct OurChannel {
  const char* channel;
  const char* type;
  std::int64_t hash;
};

const std::vector<OurChannel>& ourChannels() {
  static const std::vector<OurChannel> v = {
      {net::kTickChannel, "tick_t", tick_t::getHash()},
      {net::kCommandChannel, "command_t", command_t::getHash()},
      {net::kDeltaChannel, "coverage_delta_t", coverage_delta_t::getHash()},
      {net::kObjectivesChannel, "objectives_t", objectives_t::getHash()},
      {net::kMapTileChannel, "map_tile_t", map_tile_t::getHash()},
      {net::kMetricsChannel, "metrics_t", metrics_t::getHash()},
      {net::kStatusChannel, "status_t", status_t::getHash()},
  };
  return v;
}

std::uint64_t bigEndian(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

// Every message of the team starts with its fingerprint, `int64_t utime` and `string
// mission` (docs/ARCHITECTURE.md "Messages"): the mission id, read without decoding the rest, or
// nothing when the bytes are not such a message.
std::optional<std::string> peekMission(std::int64_t hash, const void* data, int size) {
  const auto* p = static_cast<const unsigned char*>(data);
  if (size < 20 || static_cast<std::int64_t>(bigEndian(p, 8)) != hash) return std::nullopt;
  const auto len = static_cast<std::int64_t>(static_cast<std::int32_t>(bigEndian(p + 16, 4)));
  if (len < 1 || len > 4096 || 20 + len > size || p[20 + len - 1] != 0) return std::nullopt;
  return std::string(reinterpret_cast<const char*>(p + 20), static_cast<std::size_t>(len - 1));
}

}  // namespace

MissionAnalysis::MissionAnalysis(const Scenario& scenario, std::string mission, double sampleEvery,
                                 std::shared_ptr<const net::TeamKey> key)
    : scenario_(scenario), key_(std::move(key)), memq_("memq://"), team_(scenario, sampleEvery) {
  if (!memq_.good()) throw std::runtime_error("MissionAnalysis: cannot open memq://");
  const auto domain = scenario.buildDomain();
  limits_ = net::messageLimits(scenario, *domain);
  for (const OurChannel& c : ourChannels()) {
    auto ch = std::make_unique<Channel>();
    ch->name = c.channel;
    ch->type = c.type;
    ch->hash = c.hash;
    channels_[c.channel] = std::move(ch);
  }
  if (!mission.empty()) start(mission);
}

MissionAnalysis::~MissionAnalysis() = default;

// Our channel `channel` through an Endpoint of its own (so that it counts on its own), its
// messages checked by the nodes' validation before they reach `handler`.
template <class Msg>
void MissionAnalysis::follow(const char* channel, void (MissionAnalysis::*handler)(const Msg&)) {
  Channel& c = *channels_.at(channel);
  c.endpoint = std::make_unique<net::Endpoint>(memq_, mission_, kAnalyzerName, 16, key_);
  const net::MessageLimits* l = &limits_;
  c.endpoint->subscribe<Msg>(channel, handler, this,
                             [l](const Msg& m) { return net::isValid(m, *l); });
}

void MissionAnalysis::start(const std::string& mission) {
  mission_ = mission;
  collector_ = std::make_unique<team::RunCollector>(memq_, scenario_, mission, 16, key_);
  follow<tick_t>(net::kTickChannel, &MissionAnalysis::onTick);
  follow<command_t>(net::kCommandChannel, &MissionAnalysis::onCommand);
  follow<coverage_delta_t>(net::kDeltaChannel, &MissionAnalysis::onDelta);
  follow<objectives_t>(net::kObjectivesChannel, &MissionAnalysis::onObjectives);
  follow<map_tile_t>(net::kMapTileChannel, &MissionAnalysis::onTile);
  follow<metrics_t>(net::kMetricsChannel, &MissionAnalysis::onMetrics);
  follow<status_t>(net::kStatusChannel, &MissionAnalysis::onStatus);
}

void MissionAnalysis::onEvent(const std::string& channel, const void* data, int size,
                              std::int64_t utime) {
  ++events_;
  auto& slot = channels_[channel];
  if (!slot) {
    slot = std::make_unique<Channel>();
    slot->name = channel;
  }
  Channel& c = *slot;
  if (c.messages == 0) c.firstUtime = utime;
  ++c.messages;
  c.bytes += size;
  c.lastUtime = utime;
  if (c.type.empty()) {  // not one of ours: counted, skipped
    ++foreign_;
    return;
  }
  const std::optional<std::string> id = peekMission(c.hash, data, size);
  if (mission_.empty()) {
    if (!id) {
      ++c.undecodedBeforeMission;
      return;
    }
    start(*id);
  }
  if (id && *id != mission_) ++others_[*id];
  // Through LCM's own dispatch, so that the Endpoints decode and count as on the bus.
  memq_.publish(channel, data, static_cast<unsigned int>(size));
  while (memq_.handleTimeout(0) > 0) {
  }
}

bool MissionAnalysis::ended() const {
  return (collector_ && collector_->finished()) || team_.ended();
}

std::vector<ChannelRow> MissionAnalysis::channels() const {
  std::vector<ChannelRow> rows;
  auto row = [](const Channel& c) {
    ChannelRow r;
    r.channel = c.name;
    r.type = c.type.empty() ? "foreign" : c.type;
    r.messages = c.messages;
    r.bytes = c.bytes;
    if (c.lastUtime > c.firstUtime)
      r.rateHz = static_cast<double>(c.messages - 1) /
                 (1e-6 * static_cast<double>(c.lastUtime - c.firstUtime));
    if (c.endpoint) r.counters = c.endpoint->counters();
    r.counters.rejectedDecode += c.undecodedBeforeMission;
    return r;
  };
  for (const OurChannel& o : ourChannels()) rows.push_back(row(*channels_.at(o.channel)));
  for (const auto& [name, c] : channels_)
    if (c->type.empty()) rows.push_back(row(*c));
  return rows;
}

void writeChannelsCsv(const std::string& path, const std::vector<ChannelRow>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  std::fputs(
      "channel,type,messages,rate_hz,bytes,accepted,seq_gaps,reordered,decode_failures,"
      "invalid,other_mission,unsigned,forged,replayed\n",
      f);
  for (const ChannelRow& r : rows) {
    const net::Counters& c = r.counters;
    std::fprintf(
        f, "%s,%s,%lld,%.6g,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld,%lld\n", r.channel.c_str(),
        r.type.c_str(), static_cast<long long>(r.messages), r.rateHz,
        static_cast<long long>(r.bytes), static_cast<long long>(c.received),
        static_cast<long long>(c.dropped), static_cast<long long>(c.reordered),
        static_cast<long long>(c.rejectedDecode), static_cast<long long>(c.rejectedInvalid),
        static_cast<long long>(c.rejectedMission), static_cast<long long>(c.rejectedUnsigned),
        static_cast<long long>(c.rejectedForged), static_cast<long long>(c.rejectedReplayed));
  }
  if (std::fclose(f) != 0) throw std::runtime_error("error writing '" + path + "'");
}

void printChannelTable(std::ostream& os, const std::vector<ChannelRow>& rows) {
  // The rates' one decimal must not stay on the caller's stream ("t = 0 .. 1e+02" after it).
  const std::ios_base::fmtflags flags = os.flags();
  const std::streamsize precision = os.precision();
  std::size_t w = 7;
  for (const ChannelRow& r : rows) w = std::max(w, r.channel.size());
  const int W = static_cast<int>(w);
  os << std::left << std::setw(W) << "channel" << std::right << std::setw(18) << "type"
     << std::setw(10) << "messages" << std::setw(10) << "rate/s" << std::setw(12) << "bytes"
     << std::setw(9) << "lost" << std::setw(9) << "decode" << std::setw(9) << "invalid"
     << std::setw(9) << "other"
     << "\n";
  for (const ChannelRow& r : rows) {
    os << std::left << std::setw(W) << r.channel << std::right << std::setw(18) << r.type
       << std::setw(10) << r.messages << std::setw(10) << std::fixed << std::setprecision(1)
       << r.rateHz << std::defaultfloat << std::setw(12) << r.bytes;
    if (r.type == "foreign")
      os << std::setw(9) << "-" << std::setw(9) << "-" << std::setw(9) << "-" << std::setw(9)
         << "-";
    else
      os << std::setw(9) << r.counters.dropped << std::setw(9) << r.counters.rejectedDecode
         << std::setw(9) << r.counters.rejectedInvalid << std::setw(9)
         << r.counters.rejectedMission;
    os << "\n";
  }
  os << "(lost: sequence gaps over the sender streams; decode: undecodable bytes; invalid: a "
        "field out of range; other: another mission's)\n";
  os.flags(flags);
  os.precision(precision);
}

}  // namespace cov::analysis
