#include <cov/net/LcmUrl.h>
#include <cov/net/NodeOptions.h>

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace cov::net {

Mode modeFromName(const std::string& name) {
  if (name == "lockstep") return Mode::kLockstep;
  if (name == "realtime") return Mode::kRealtime;
  throw UsageError("--mode \"" + name + "\": expected lockstep or realtime");
}

std::string modeName(Mode mode) { return mode == Mode::kLockstep ? "lockstep" : "realtime"; }

Poses posesFromName(const std::string& name) {
  if (name == "integrated") return Poses::kIntegrated;
  if (name == "measured") return Poses::kMeasured;
  throw UsageError("--poses \"" + name + "\": expected integrated or measured");
}

std::string posesName(Poses poses) {
  return poses == Poses::kIntegrated ? "integrated" : "measured";
}

const std::string& nodeOptionsHelp() {
  static const std::string help =
      "  --lcm-url URL       LCM provider (default: $LCM_DEFAULT_URL, else LCM's default);\n"
      "                      udpm URLs get ?recv_buf_size=" +
      std::to_string(kRecvBufSize) +
      " unless they set it\n"
      "  --mission ID        mission id: messages of another mission are ignored, counted\n"
      "  --mode M            lockstep (default; deterministic) or realtime\n"
      "  --seed N            replaces the scenario's [mission] seed\n"
      "  --set s.k=v         overrides key k of section [s] (repeatable), as cov-run\n"
      "  --power P           variable or a constant K: replaces every class's power law\n"
      "  --rtf X             realtime: real-time factor, mission time per wall time (1)\n"
      "  --deadline S        wall seconds an agent may take on a tick (lockstep) or stay\n"
      "                      silent (realtime) before it is absent (2); realtime, the\n"
      "                      command timeout: cov-sim holds still a robot whose last\n"
      "                      command is older\n"
      "  --pose-timeout S    cov-agent, realtime: when its own pose (the last tick_t) is\n"
      "                      older than S wall seconds it commands zero speed and power,\n"
      "                      again every S until a tick comes (1)\n"
      "  --poses P           cov-sim: integrated (default: it moves the robots by their\n"
      "                      commands) or measured (realtime only: each robot's pose is the\n"
      "                      newest pose_t of its localisation cov-robot-<i> on COV_POSE)\n"
      "  --measured-timeout S  cov-sim, --poses measured: a robot whose newest pose is older\n"
      "                      than S wall seconds is absent until poses come again (0.5)\n"
      "  --start-timeout S   cov-sim waits this long for the team (and, measured, for\n"
      "                      every robot's first pose) to be ready (15)\n"
      "  --keyframe-every T  coordinator keyframes [time units] (10)\n"
      "  --tile N            keyframe tile side [cells] (64)\n"
      "  --sample-every T    Λ quantiles in metrics_t [time units] (5)\n"
      "  --drain S           wall seconds to wait at the end for late deltas (realtime) and\n"
      "                      to answer the repair requests of the others (0.3)\n"
      "  --queue N           messages per subscription before LCM drops (" +
      std::to_string(kDefaultQueueCapacity) +
      ")\n"
      "  --late-agent I      cov-sim: start without waiting for agent I (repeatable)\n"
      "  --dump-map FILE     write the final map as text\n"
      "  --quiet             cov-sim: no start-up line; cov-agent: no late-start note\n"
      "  --key-file FILE     the team's key (64 hex digits): seal every message, take only\n"
      "                      sealed ones (default: $" +
      std::string(kKeyFileVariable) + ", else none: anyone on the network can publish)\n";
  return help;
}

namespace {

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

}  // namespace

PowerParams powerFromName(const std::string& value) {
  const std::optional<PowerParams> p = powerSettingFromName(value);
  if (!p) throw UsageError("--power \"" + value + "\": expected variable or a number >= 0");
  return *p;
}

NodeOptions parseNodeOptions(int argc, char** argv, bool needsId) {
  NodeOptions o;
  std::string url;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return cov::optionValue(argc, argv, i); };
    if (a == "--lcm-url")
      url = value();
    else if (a == "--mission")
      o.mission = value();
    else if (a == "--mode")
      o.mode = modeFromName(value());
    else if (a == "--seed")
      o.seed = static_cast<std::uint64_t>(parseInteger(a, value(), 0));
    else if (a == "--set")
      o.overrides.push_back(value());
    else if (a == "--power")
      o.power = powerFromName(value());
    else if (a == "--rtf")
      o.rtf = parseNumber(a, value(), 1e-6);
    else if (a == "--deadline")
      o.deadline = parseNumber(a, value(), 1e-3);
    else if (a == "--pose-timeout")
      o.poseTimeout = parseNumber(a, value(), 1e-3);
    else if (a == "--poses")
      o.poses = posesFromName(value());
    else if (a == "--measured-timeout")
      o.measuredTimeout = parseNumber(a, value(), 1e-3);
    else if (a == "--start-timeout")
      o.startTimeout = parseNumber(a, value(), 0.0);
    else if (a == "--keyframe-every")
      o.keyframeEvery = parseNumber(a, value(), 1e-9);
    else if (a == "--tile")
      o.tileSize = static_cast<int>(parseInteger(a, value(), 1));
    else if (a == "--sample-every")
      o.sampleEvery = parseNumber(a, value(), 1e-9);
    else if (a == "--drain")
      o.drain = parseNumber(a, value(), 0.0);
    else if (a == "--queue")
      o.queueCapacity = static_cast<int>(parseInteger(a, value(), 1));
    else if (a == "--id")
      o.agentId = static_cast<int>(parseInteger(a, value(), 0));
    else if (a == "--late-agent")
      o.lateAgents.push_back(static_cast<int>(parseInteger(a, value(), 0)));
    else if (a == "--dump-map")
      o.dumpMap = value();
    else if (a == "--quiet")
      o.quiet = true;
    else if (a == "--key-file")
      o.keyFile = value();
    else if (!a.empty() && a[0] == '-')
      throw UsageError("unknown option " + a);
    else if (o.scenarioPath.empty())
      o.scenarioPath = a;
    else
      throw UsageError("one scenario only (got \"" + o.scenarioPath + "\" and \"" + a + "\")");
  }
  if (o.scenarioPath.empty()) throw UsageError("no scenario file given");
  if (needsId && o.agentId < 0) throw UsageError("--id is required");
  if (!needsId && o.agentId >= 0) throw UsageError("--id is for cov-agent only");
  if (o.mission.empty()) throw UsageError("--mission must not be empty");
  if (o.poses == Poses::kMeasured && o.mode != Mode::kRealtime)
    throw UsageError(
        "--poses measured needs --mode realtime: lockstep moves the world only once every "
        "command is in, and a robot's localisation does not wait");
  o.url = resolveLcmUrl(url);
  o.keyFile = resolveKeyFile(o.keyFile);  // handed on as it is (nodeArguments)
  o.key = loadTeamKey(o.keyFile);
  return o;
}

std::vector<std::string> nodeArguments(const NodeOptions& o) {
  std::vector<std::string> a{o.scenarioPath, "--lcm-url", o.url,           "--mission",
                             o.mission,      "--mode",    modeName(o.mode)};
  if (o.seed) a.insert(a.end(), {"--seed", std::to_string(*o.seed)});
  for (const auto& s : o.overrides) a.insert(a.end(), {"--set", s});
  if (o.power) a.insert(a.end(), {"--power", powerSettingName(*o.power)});
  a.insert(a.end(), {"--rtf", fmt(o.rtf), "--deadline", fmt(o.deadline), "--pose-timeout",
                     fmt(o.poseTimeout), "--start-timeout", fmt(o.startTimeout), "--keyframe-every",
                     fmt(o.keyframeEvery), "--tile", std::to_string(o.tileSize), "--sample-every",
                     fmt(o.sampleEvery), "--drain", fmt(o.drain), "--queue",
                     std::to_string(o.queueCapacity)});
  if (o.poses == Poses::kMeasured)  // only then: the default's command lines stay as they were
    a.insert(a.end(),
             {"--poses", posesName(o.poses), "--measured-timeout", fmt(o.measuredTimeout)});
  if (o.quiet) a.push_back("--quiet");
  if (!o.keyFile.empty()) a.insert(a.end(), {"--key-file", o.keyFile});
  return a;
}

}  // namespace cov::net
