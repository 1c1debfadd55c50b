#pragma once

#include <cov/analysis/LogReader.h>
#include <cov/analysis/MissionAnalysis.h>
#include <cov/report/RunResult.h>
#include <cov/scenario/Scenario.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cov::analyze {

/// cov-analyze's command line.
struct AnalyzeOptions {
  std::string log;       //!< the lcm-logger file (empty with --live)
  bool live{false};      //!< --live: a bus instead of a file
  std::string url;       //!< --lcm-url (with --live)
  std::string scenario;  //!< --scenario, or scenario.ini beside the log
  std::string mission;   //!< --mission (empty: the first seen)
  std::string keyFile;   //!< --key-file, else $COV_KEY_FILE: only sealed messages are taken
  std::string out;       //!< --out, or <log without .lcm>-analysis
  double from{-std::numeric_limits<double>::infinity()};  //!< --from [time units]
  double to{std::numeric_limits<double>::infinity()};     //!< --to [time units]
  long every{0};            //!< --every N steps a frame (0: 50 frames over the mission)
  std::vector<int> agents;  //!< --agents drawn in the frames (empty: all)
  double sampleEvery{5.0};  //!< --sample-every of the team view's Λ distribution
  bool plots{true};         //!< --no-plots
  bool frames{true};        //!< --no-frames
  bool quiet{false};        //!< --quiet: no tables on stdout
};

/// @throw HelpRequested on -h/--help, UsageError for options that cannot be used
AnalyzeOptions parseAnalyzeOptions(int argc, char** argv);

/// A mission rebuilt from a log (or a live bus): reads every event into a MissionAnalysis,
/// then writes the channel table, the reports of cov-sim's true metrics and of the team's
/// view, the map frames (Fig. 1 over time) and analysis.json.
class Analyzer {
 public:
  /// Loads the scenario, checks --agents against it, makes the output folders.
  explicit Analyzer(AnalyzeOptions options);

  /// @return the exit code (0)
  int run();

 private:
  struct Frame {
    std::string stem;
    double time;
  };

  void recordFrame(const analysis::TeamView& v);
  void readLog();
  void listen();
  void describeSource(double readSeconds);
  void writeChannels();
  void writeReports();
  void compareTeamWithTruth(const report::RunResult& truth, const report::RunResult& teamRun);
  void drawFrames();
  void writeInfo();

  AnalyzeOptions o_;
  Scenario scenario_;
  int agents_;
  long every_;
  double target_;
  std::string mapsDir_;
  analysis::MissionAnalysis analysis_;
  std::unique_ptr<analysis::LogReader> reader_;  // null with --live
  std::int64_t firstUtime_{0}, lastUtime_{0};
  std::vector<Frame> frames_;
  nlohmann::json info_;
};

}  // namespace cov::analyze
