#pragma once

#include <cov/action/PowerLaw.h>
#include <cov/net/LcmUrl.h>
#include <cov/net/TeamKey.h>
#include <cov/util/CommandLine.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cov::net {

/// How the team keeps time (docs/ARCHITECTURE.md "Time").
enum class Mode {
  kLockstep,  //!< cov-sim advances a tick when every live agent has answered it: deterministic
  kRealtime,  //!< wall clock × real-time factor; late deltas applied with their age
};
Mode modeFromName(const std::string& name);  //!< "lockstep" or "realtime"; @throw UsageError
std::string modeName(Mode mode);

/// Where cov-sim's poses come from (docs/ROBOTS.md "The measured poses").
enum class Poses {
  kIntegrated,  //!< from the commands: cov-sim moves the robots (simulation)
  kMeasured,    //!< from each robot's localisation (pose_t on COV_POSE): a real team; realtime
};
Poses posesFromName(const std::string& name);  //!< "integrated" or "measured"; @throw UsageError
std::string posesName(Poses poses);

using cov::UsageError;  // the project's one command-line error (cov/util/CommandLine.h)

/// What cov-sim, cov-agent and cov-coordinator are told (the same flags for all three).
struct NodeOptions {
  std::string scenarioPath;
  std::vector<std::string> overrides;  //!< --set section.key=value, as cov-run
  std::string url;                     //!< resolved (resolveLcmUrl): never empty after parsing
  std::string mission{"cov"};          //!< --mission ID
  Mode mode{Mode::kLockstep};
  std::optional<std::uint64_t> seed;  //!< --seed: replaces the scenario's
  std::optional<PowerParams> power;   //!< --power variable|K: replaces every class's law
  double rtf{1.0};                    //!< --rtf: mission time units per wall second (realtime)
  double deadline{2.0};               //!< --deadline: wall s before an agent is marked absent
  double poseTimeout{1.0};  //!< --pose-timeout: an agent's own pose this old [s]: zero command
  Poses poses{Poses::kIntegrated};  //!< --poses (cov-sim)
  double measuredTimeout{
      0.5};                    //!< --measured-timeout: a robot's measured pose this old [s]: absent
  double startTimeout{15.0};   //!< --start-timeout: cov-sim waits this for the team [s]
  double keyframeEvery{10.0};  //!< --keyframe-every: between keyframes [time units]
  int tileSize{64};            //!< --tile: keyframe tiles are tile×tile cells
  double sampleEvery{5.0};     //!< --sample-every: Λ quantiles in metrics_t [time units]
  double drain{
      0.3};  //!< --drain: wall s to wait for late deltas, and to answer repairs, at the end
  int queueCapacity{kDefaultQueueCapacity};  //!< --queue: per subscription
  int agentId{-1};                           //!< --id (cov-agent)
  std::vector<int> lateAgents;               //!< --late-agent ID (cov-sim: do not wait for it)
  std::string dumpMap;                       //!< --dump-map FILE: the final map, as text
  bool quiet{false};                         //!< --quiet
  std::string keyFile;  //!< --key-file FILE, else $COV_KEY_FILE (resolveKeyFile); empty: none
  std::shared_ptr<const TeamKey> key;  //!< loaded from keyFile by parseNodeOptions
};

/// The usage text of the common flags.
const std::string& nodeOptionsHelp();

/// Parses argv[1..] and loads the key file. `needsId`: --id is required (cov-agent).
/// @throw UsageError naming the flag and the value (also --poses measured without --mode
/// realtime); std::runtime_error for a bad key file.
NodeOptions parseNodeOptions(int argc, char** argv, bool needsId);

/// Power settings from a --power value: "variable" (the classes' own C, q, K bounds are kept
/// only when no override is given) or a constant K. @throw UsageError
PowerParams powerFromName(const std::string& value);

/// The command-line flags that reproduce `o` (for cov-launch to hand to its children).
std::vector<std::string> nodeArguments(const NodeOptions& o);

}  // namespace cov::net
