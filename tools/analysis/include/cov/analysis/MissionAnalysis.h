#pragma once

#include <cov/analysis/TeamView.h>
#include <cov/net/Counters.h>
#include <cov/net/Endpoint.h>
#include <cov/net/LcmUrl.h>
#include <cov/scenario/Scenario.h>
#include <cov/team/RunCollector.h>

#include <cstdint>
#include <iosfwd>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace cov::analysis {

/// One channel of a log or a live bus, as the channel table reports it.
struct ChannelRow {
  std::string channel;
  std::string type;  //!< the lcmtype of one of our channels, "foreign" otherwise
  std::int64_t messages{0};
  std::int64_t bytes{0};
  double rateHz{0.0};      //!< messages per second of the events' timestamps
  net::Counters counters;  //!< ours: accepted, sequence gaps, decode failures, ...
};

/// A mission's messages, fed one raw event at a time (from a log file or a live bus), decoded
/// through the team's own boundary: each of our channels has a net::Endpoint of its own on a
/// private memq:// bus, so that undecodable bytes, invalid fields and another mission's
/// messages are counted per channel, exactly as the nodes count them, and never crash the
/// analysis. Accepted messages feed the true metrics (team::RunCollector, cov-sim's
/// metrics_t) and the team's view (TeamView, from the deltas alone).
class MissionAnalysis {
 public:
  /// @param mission the mission to follow; empty: the first mission id seen on our channels
  /// @param key the team's key: only sealed messages are taken (others counted), or none
  MissionAnalysis(const Scenario& scenario, std::string mission, double sampleEvery,
                  std::shared_ptr<const net::TeamKey> key = nullptr);
  ~MissionAnalysis();
  MissionAnalysis(const MissionAnalysis&) = delete;
  MissionAnalysis& operator=(const MissionAnalysis&) = delete;

 private:
  void onRaw(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    onEvent(channel, rbuf->data, static_cast<int>(rbuf->data_size), rbuf->recv_utime);
  }

 public:
  /// One event: channel, the encoded message, its timestamp [µs].
  void onEvent(const std::string& channel, const void* data, int size, std::int64_t utime);
  /// Feeds every message of a live bus into the analysis (a running mission, or an
  /// lcm-logplayer replay), with the project's queue capacity (LCM's 30 drops bursts).
  /// @return the subscription, for unsubscribing
  lcm::Subscription* subscribeAll(lcm::LCM& bus) {
    lcm::Subscription* sub = bus.subscribe(".*", &MissionAnalysis::onRaw, this);
    sub->setQueueCapacity(net::kDefaultQueueCapacity);
    return sub;
  }
  /// No more events: the team view applies the steps that are known to be over, the true
  /// metrics interpolate the samples still missing.
  void finish() {
    team_.finish();
    if (collector_) collector_->finish();
  }

  const std::string& mission() const { return mission_; }
  std::int64_t events() const { return events_; }
  std::int64_t foreignEvents() const { return foreign_; }
  /// Messages of other missions seen on our channels, by mission id.
  const std::map<std::string, std::int64_t>& otherMissions() const { return others_; }
  /// The mission is over: cov-sim's last sample, or the team view's last step.
  bool ended() const;

  TeamView& team() { return team_; }
  const TeamView& team() const { return team_; }
  /// cov-sim's metrics (null until the mission id is known).
  const team::RunCollector* truth() const { return collector_.get(); }
  bool hasTruth() const { return collector_ && collector_->samples() > 0; }

  /// Every channel seen, ours first in a fixed order, then the foreign ones by name.
  std::vector<ChannelRow> channels() const;

 private:
  struct Channel;
  void start(const std::string& mission);
  template <class Msg>
  void follow(const char* channel, void (MissionAnalysis::*handler)(const Msg&));
  void onTick(const tick_t& m) { team_.onTick(m); }
  void onCommand(const command_t& m) { team_.onCommand(m); }
  void onDelta(const coverage_delta_t& m) { team_.onDelta(m); }
  void onObjectives(const objectives_t& m) { team_.onObjectives(m); }
  void onTile(const map_tile_t& m) { team_.onTile(m); }
  void onMetrics(const metrics_t&) {}
  void onStatus(const status_t&) {}

  const Scenario& scenario_;
  std::string mission_;
  net::MessageLimits limits_;
  std::shared_ptr<const net::TeamKey> key_;
  lcm::LCM memq_;
  TeamView team_;
  std::unique_ptr<team::RunCollector> collector_;
  std::map<std::string, std::unique_ptr<Channel>> channels_;
  std::map<std::string, std::int64_t> others_;
  std::int64_t events_{0};
  std::int64_t foreign_{0};
};

/// channels.csv: channel,type,messages,rate_hz,bytes,accepted,seq_gaps,reordered,
/// decode_failures,invalid,other_mission,unsigned,forged,replayed.
void writeChannelsCsv(const std::string& path, const std::vector<ChannelRow>& rows);
/// The same as an aligned table.
void printChannelTable(std::ostream& os, const std::vector<ChannelRow>& rows);

}  // namespace cov::analysis
