#include <cov/mission/TeamSafety.h>
#include <cov/motion/WallGuard.h>
#include <cov/objectives/Assignment.h>
#include <cov/scenario/Scenario.h>
#include <cov/util/Numbers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "scenario/ScenarioIni.h"
#include "util/ImageFile.h"

namespace cov {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kDomainKeys{"x_min",      "x_max", "y_min",    "y_max",
                                           "resolution", "mask",  "obstacles"};
const std::vector<std::string> kCoverageKeys{
    "A", "B", "target", "target_map", "target_range", "priority", "priority_map", "priority_range"};
const std::vector<std::string> kMissionKeys{"dt", "duration", "seed"};
const std::vector<std::string> kObjectivesKeys{"rule", "assignment", "period", "tolerance",
                                               "merge_distance"};
const std::vector<std::string> kTeamKeys{"classes"};
const std::vector<std::string> kClassKeys{
    "count",      "starts", "radius",    "max_speed",     "beta",        "shape",
    "power",      "C",      "q",         "K_min",         "K_max",       "K",
    "kinematics", "offset", "omega_max", "line_of_sight", "body_radius", "headings"};
const std::vector<std::string> kCompareKeys{"power"};
const std::vector<std::string> kSafetyKeys{"min_separation"};
const std::array<const char*, 7> kFixedSections{"domain", "coverage", "mission", "objectives",
                                                "team",   "compare",  "safety"};

constexpr long long kMaxCount = 100000;
constexpr long long kMaxQ = 1000;

// The limits of checkSizes (docs/ARCHITECTURE.md "Errors").
// Steps of a mission: tick k and t_k = k·dt stay exact (k < 2^53) with room to spare, and a
// mission at dt = 0.1 may still last 1.1·10^11 time units.
constexpr double kMaxSteps = 1099511627776.0;  // 2^40
// Resident bytes per grid cell of one process (the domain's arrays, the map, the
// distribution's buffers, Algorithm 1's labels): cov-run measured 68 (RSS of 2000 × 2000 and
// 1000 × 1000 cells: 318 and 119 MB).
constexpr double kBytesPerCell = 72.0;
// Σ (Λ − Λ*)² over the cells, and Σ M² (M = Λ/s with s ≥ CoverageMap::kRenormaliseBelow =
// 1e-3, so up to 10^6 times more), must stay below DBL_MAX ≈ 1.8e308.
constexpr double kMaxSquaredSum = 1e290;

// MemAvailable of /proc/meminfo [bytes]; nothing where it cannot be read.
std::optional<double> availableMemory() {
  std::ifstream f("/proc/meminfo");
  std::string key;
  double kib = 0.0;
  std::string unit;
  while (f >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024.0;
  return std::nullopt;
}

std::string gigabytes(double bytes) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g GB", bytes / 1e9);
  return b;
}

// The numbers that would overflow, underflow, give NaN or need more memory than the machine
// has, refused before any run with the key and the limit: the step count, the grid's size,
// the largest Λ the dynamics can reach (K·B/(−A), eq. (1)'s equilibrium under the highest
// power) and Λ* against the squared sums, the footprints' patches.
void checkSizes(const ScenarioIni& ini, const Scenario& s) {
  const double steps = s.duration / s.dt;
  if (!(steps <= kMaxSteps)) {
    const bool blameDt = Scenario{}.dt / s.dt >= s.duration / Scenario{}.duration;
    const std::string why = "duration / dt = " + shortestText(steps) +
                            " steps, more than 2^40 = " + shortestText(kMaxSteps);
    if (blameDt)
      ini.fail("mission", "dt", why + ": must be >= " + shortestText(s.duration / kMaxSteps));
    ini.fail("mission", "duration", why + ": must be <= " + shortestText(s.dt * kMaxSteps));
  }
  // A limit names the key furthest from its default (Scenario{}) by ratio.
  const Scenario d;
  const Domain::Geometry& g = s.geometry;
  const double sideX = std::ceil((g.xMax - g.xMin) / g.resolution);
  const double sideY = std::ceil((g.yMax - g.yMin) / g.resolution);
  const double cells = sideX * sideY;
  const double fine = d.geometry.resolution / g.resolution;
  const double wideX = (g.xMax - g.xMin) / (d.geometry.xMax - d.geometry.xMin);
  const double wideY = (g.yMax - g.yMin) / (d.geometry.yMax - d.geometry.yMin);
  const std::string gridKey = fine >= std::max(wideX, wideY) ? "resolution"
                              : wideX >= wideY               ? "x_max"
                                                             : "y_max";
  if (const std::optional<double> available = availableMemory()) {
    const std::string more =
        ", more than the " + gigabytes(*available) + " available (/proc/meminfo MemAvailable)";
    const double need = cells * kBytesPerCell;
    if (!(need <= *available))
      ini.fail("domain", gridKey,
               shortestText(cells) + " cells need about " + gigabytes(need) + " (" +
                   shortestText(kBytesPerCell) + " bytes per cell) in every process" + more);
    // Each agent's deposit is a patch over its footprint's bounding box, 8 bytes a cell.
    for (const AgentClass& c : s.classes) {
      const double side = 2.0 * std::ceil(c.motion.radius / g.resolution) + 1.0;
      const double patches = side * side * 8.0 * c.size();
      if (!(patches <= *available))
        ini.fail(c.name, "radius",
                 "the footprints' patches of " + shortestText(side) + " × " + shortestText(side) +
                     " cells need about " + gigabytes(patches) + more);
    }
  }
  if (!(cells <= static_cast<double>(std::numeric_limits<int>::max())))
    ini.fail("domain", gridKey,
             shortestText(cells) + " cells: must be at most 2^31 - 1 = 2147483647");

  const double perCellLimit = std::sqrt(kMaxSquaredSum / cells);  // the largest Λ, Λ* allowed
  const double target = s.target.png.empty() ? s.target.value : s.target.hi;
  if (!(target <= perCellLimit))
    ini.fail("coverage", s.target.png.empty() ? "target" : "target_range",
             "over " + shortestText(cells) +
                 " cells the squared error overflows: must be <= " + shortestText(perCellLimit));
  double peak = 0.0;  // the highest power of any class
  for (const AgentClass& c : s.classes)
    peak = std::max(peak, c.power.law == kConstantLaw ? c.power.k : c.power.kMax);
  const double lambdaMax = peak * s.B / -s.A;
  if (!(lambdaMax <= perCellLimit)) {
    const std::string why = "Λ can reach K·B/(−A) = " + shortestText(lambdaMax) +
                            " (K = " + shortestText(peak) +
                            ", the highest power), whose squared error " + "over " +
                            shortestText(cells) + " cells overflows: ";
    if (s.B / d.B >= d.A / s.A)
      ini.fail("coverage", "B", why + "must be <= " + shortestText(perCellLimit * -s.A / peak));
    ini.fail("coverage", "A", why + "must be <= " + shortestText(-peak * s.B / perCellLimit));
  }
}

bool contains(const std::vector<std::string>& known, const std::string& key) {
  const std::string l = ScenarioIni::lower(key);
  return std::any_of(known.begin(), known.end(),
                     [&](const std::string& k) { return ScenarioIni::lower(k) == l; });
}

/// A PNG path relative to the scenario's folder, made absolute so that dump() round-trips.
std::string resolvePng(const ScenarioIni& ini, const std::string& sec, const std::string& key,
                       const std::string& baseDir) {
  const std::string v = ini.getString(sec, key, "");
  if (v.empty()) ini.fail(sec, key, "must be a PNG file name");
  fs::path p(v);
  if (p.is_relative()) p = fs::path(baseDir) / p;
  std::error_code ec;
  const fs::path abs = fs::absolute(p, ec);
  const std::string path = (ec ? p : abs).lexically_normal().string();
  if (!fs::is_regular_file(path, ec)) ini.fail(sec, key, "no such file " + path);
  if (readGreyImage(path).empty()) {
    ini.fail(sec, key, "cannot load " + path + " as an image");
  }
  return path;
}

/// Λ* or Φ: a constant `valueKey` or a map `mapKey` with its range `rangeKey`.
FieldSpec readField(const ScenarioIni& ini, const std::string& valueKey, const std::string& mapKey,
                    const std::string& rangeKey, const std::string& baseDir, FieldSpec field,
                    bool isPhi) {
  const std::string sec = "coverage";
  const bool hasMap = ini.has(sec, mapKey);
  if (hasMap && ini.has(sec, valueKey)) {
    ini.fail(sec, valueKey, "give " + valueKey + " or " + mapKey + ", not both");
  }
  if (!hasMap && ini.has(sec, rangeKey)) ini.fail(sec, rangeKey, "only with " + mapKey);
  if (!hasMap) {
    field.value = ini.getDouble(sec, valueKey, field.value);
    if (isPhi && !(field.value > 0.0 && field.value <= 1.0)) {
      ini.fail(sec, valueKey, "must be in (0, 1]");
    }
    if (!isPhi && !(field.value > 0.0)) ini.fail(sec, valueKey, "must be > 0");
    return field;
  }
  field.png = resolvePng(ini, sec, mapKey, baseDir);
  if (!ini.has(sec, rangeKey)) {
    ini.failMissing(sec, rangeKey, "missing: required with " + mapKey + " (\"lo hi\")");
  }
  const auto r = ini.getNumbers(sec, rangeKey, 2);
  field.lo = r[0];
  field.hi = r[1];
  if (isPhi && !(field.lo > 0.0 && field.lo <= field.hi && field.hi <= 1.0)) {
    ini.fail(sec, rangeKey, "must be \"lo hi\" with 0 < lo <= hi <= 1");
  }
  if (!isPhi && !(field.lo > 0.0 && field.lo <= field.hi)) {
    ini.fail(sec, rangeKey, "must be \"lo hi\" with 0 < lo <= hi");
  }
  return field;
}

/// A strategy's name: one of `registry`'s, else the error lists them.
template <class Maker>
std::string oneOf(const ScenarioIni& ini, const std::string& sec, const std::string& key,
                  const std::string& fallback, const Registry<Maker>& registry) {
  const std::string v = ini.getString(sec, key, fallback);
  if (!registry.find(v)) ini.fail(sec, key, "must be " + registry.namesText(" or "));
  return v;
}

AgentClass readClass(const ScenarioIni& ini, const std::string& sec, const Domain::Geometry& g) {
  AgentClass c;
  c.name = sec;

  for (const auto& [x, y] : ini.getPoints(sec, "starts")) {
    if (x < g.xMin || x > g.xMax || y < g.yMin || y > g.yMax) {
      ini.fail(sec, "starts",
               "start (" + shortestText(x) + ", " + shortestText(y) + ") is outside the domain [" +
                   shortestText(g.xMin) + ", " + shortestText(g.xMax) + "] x [" +
                   shortestText(g.yMin) + ", " + shortestText(g.yMax) + "]");
    }
    c.starts.emplace_back(x, y);
  }
  if (ini.has(sec, "starts") && c.starts.empty()) {
    ini.fail(sec, "starts", "must list at least one point \"x y\"");
  }
  if (ini.has(sec, "count")) {
    const long long n = ini.getInt(sec, "count", 0);
    if (n < 1) ini.fail(sec, "count", "must be an integer >= 1");
    if (n > kMaxCount) ini.fail(sec, "count", "must be <= " + std::to_string(kMaxCount));
    if (!c.starts.empty() && static_cast<std::size_t>(n) != c.starts.size()) {
      ini.fail(sec, "count",
               "must equal the number of starts (" + std::to_string(c.starts.size()) + ")");
    }
    c.count = static_cast<int>(n);
  } else if (!c.starts.empty()) {
    c.count = static_cast<int>(c.starts.size());
  } else {
    ini.failMissing(sec, "count", "missing: give count or starts");
  }

  MotionParams& m = c.motion;
  m.radius = ini.getDouble(sec, "radius", m.radius);
  if (!(m.radius > 0.0)) ini.fail(sec, "radius", "must be > 0");
  m.maxSpeed = ini.getDouble(sec, "max_speed", m.maxSpeed);
  if (!(m.maxSpeed >= 0.0)) ini.fail(sec, "max_speed", "must be >= 0");
  m.beta = ini.getDouble(sec, "beta", m.beta);
  if (!(m.beta > 0.0)) ini.fail(sec, "beta", "must be > 0");
  c.bodyRadius = ini.getDouble(sec, "body_radius", c.bodyRadius);
  if (!(c.bodyRadius >= 0.0) || !std::isfinite(c.bodyRadius))
    ini.fail(sec, "body_radius", "must be a finite number >= 0");
  c.shape = oneOf(ini, sec, "shape", c.shape, actionShapes());
  if (ini.has(sec, "line_of_sight")) {
    const std::string v = ScenarioIni::lower(ini.getString(sec, "line_of_sight", ""));
    if (v != "true" && v != "false") ini.fail(sec, "line_of_sight", "must be true or false");
    c.lineOfSight = v == "true";
  }

  KinematicsParams& k = c.kinematics;
  k.model = ini.getString(sec, "kinematics", k.model);
  if (k.model != KinematicsParams::kSingleIntegrator && k.model != KinematicsParams::kUnicycle)
    ini.fail(sec, "kinematics",
             std::string("must be ") + KinematicsParams::kSingleIntegrator + " or " +
                 KinematicsParams::kUnicycle);
  for (const char* key : {"offset", "omega_max"})
    if (ini.has(sec, key) && !k.unicycle())
      ini.fail(sec, key, std::string("only with kinematics = ") + KinematicsParams::kUnicycle);
  k.offset = ini.getDouble(sec, "offset", k.offset);
  if (!(k.offset > 0.0)) ini.fail(sec, "offset", "must be > 0");
  k.omegaMax = ini.getDouble(sec, "omega_max", k.omegaMax);
  if (!(k.omegaMax > 0.0)) ini.fail(sec, "omega_max", "must be > 0");
  if (ini.has(sec, "headings")) {
    if (!k.unicycle())
      ini.fail(sec, "headings",
               std::string("only with kinematics = ") + KinematicsParams::kUnicycle);
    c.headings = ini.getNumbers(sec, "headings", static_cast<std::size_t>(c.size()));
  }

  PowerParams& p = c.power;
  p.law = oneOf(ini, sec, "power", p.law, powerLaws());
  p.C = ini.getDouble(sec, "C", p.C);
  if (!(p.C > 0.0)) ini.fail(sec, "C", "must be > 0");
  const long long q = ini.getInt(sec, "q", p.q);
  if (q < 1) ini.fail(sec, "q", "must be an integer >= 1");
  if (q > kMaxQ) ini.fail(sec, "q", "must be <= " + std::to_string(kMaxQ));
  p.q = static_cast<int>(q);
  p.kMin = ini.getDouble(sec, "K_min", p.kMin);
  if (!(p.kMin >= 0.0)) ini.fail(sec, "K_min", "must be >= 0");
  p.kMax = ini.getDouble(sec, "K_max", p.kMax);
  if (!(p.kMax >= p.kMin)) {
    if (ini.has(sec, "K_max")) ini.fail(sec, "K_max", "must be >= K_min = " + shortestText(p.kMin));
    ini.fail(sec, "K_min", "must be <= K_max = " + shortestText(p.kMax));
  }
  if (ini.has(sec, "K") && p.law != kConstantLaw) ini.fail(sec, "K", "only with power = constant");
  p.k = ini.getDouble(sec, "K", p.k);
  if (!(p.k >= 0.0)) ini.fail(sec, "K", "must be >= 0");
  return c;
}

void checkNames(const ScenarioIni& ini, const std::vector<std::string>& classes) {
  const std::vector<std::string> known = [&] {
    std::vector<std::string> k(kFixedSections.begin(), kFixedSections.end());
    k.insert(k.end(), classes.begin(), classes.end());
    return k;
  }();
  for (const std::string& sec : ini.sections()) {
    if (sec.empty()) {
      const auto keys = ini.keys(sec);
      if (keys.empty()) continue;
      throw ScenarioError(ini.origin() + ": " + keys.front() + " = \"" +
                          ini.getString(sec, keys.front(), "") + "\": key outside any section");
    }
    if (!contains(known, sec)) {
      ini.failSection(sec, "unknown section (known: " + joinNames(known, ", ") + ")");
    }
    const std::string l = ScenarioIni::lower(sec);
    const std::vector<std::string>& keys = l == "domain"       ? kDomainKeys
                                           : l == "coverage"   ? kCoverageKeys
                                           : l == "mission"    ? kMissionKeys
                                           : l == "objectives" ? kObjectivesKeys
                                           : l == "team"       ? kTeamKeys
                                           : l == "compare"    ? kCompareKeys
                                           : l == "safety"     ? kSafetyKeys
                                                               : kClassKeys;
    for (const std::string& key : ini.keys(sec)) {
      if (!contains(keys, key)) {
        ini.fail(sec, key, "unknown key (known in [" + sec + "]: " + joinNames(keys, " ") + ")");
      }
    }
  }
}

std::vector<std::string> readClassNames(const ScenarioIni& ini) {
  if (!ini.hasSection("team")) ini.failSection("team", "missing: the team is required");
  if (!ini.has("team", "classes")) {
    ini.failMissing("team", "classes", "missing: list the agent classes");
  }
  const auto names = ini.getWords("team", "classes");
  if (names.empty()) ini.fail("team", "classes", "must list at least one class");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    if (!std::all_of(n.begin(), n.end(), [](unsigned char c) {
          return std::isalnum(c) != 0 || c == '_' || c == '-';
        })) {
      ini.fail("team", "classes", "class \"" + n + "\": use letters, digits, '_' and '-'");
    }
    if (std::find(kFixedSections.begin(), kFixedSections.end(), ScenarioIni::lower(n)) !=
        kFixedSections.end()) {
      ini.fail("team", "classes", "class \"" + n + "\" has the name of a fixed section");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (ScenarioIni::lower(names[j]) == ScenarioIni::lower(n)) {
        ini.fail("team", "classes", "class \"" + n + "\" is listed twice");
      }
    }
  }
  for (const std::string& n : names) {
    if (!ini.hasSection(n)) {
      ini.fail("team", "classes", "class \"" + n + "\" has no section [" + n + "]");
    }
  }
  return names;
}

// With obstacles: D_x keeps a cell, and no explicit start puts a body into an occupied cell
// (the wall guard keeps a body out, it cannot take one out; docs/MODEL.md §10).
void checkFreeSpace(const ScenarioIni& ini, const Scenario& s) {
  const std::shared_ptr<const Domain> d = s.buildDomain();
  if (d->insideCount() == 0)
    ini.fail("domain", "obstacles",
             "leaves no free cell in D_x (" + std::to_string(d->occupiedCount()) + " of " +
                 std::to_string(d->cellCount()) + " cells occupied)");
  for (const AgentClass& c : s.classes)
    for (const Vec2& p : c.starts)
      if (const double r =
              startRadius(c.bodyRadius, Kinematics(c.kinematics, c.motion.maxSpeed), s.dt);
          overlapsObstacle(*d, p, r))
        ini.fail(c.name, "starts",
                 "start (" + shortestText(p.x()) + ", " + shortestText(p.y()) +
                     ") puts the body (radius " + shortestText(c.bodyRadius) +
                     (c.kinematics.unicycle()
                          ? ", with the controlled point's disc " + shortestText(r) + " from p"
                          : std::string()) +
                     ") into an occupied cell of [domain] obstacles = " + s.obstaclesPng);
}

// [safety] min_separation (docs/MODEL.md §9): > 0, and no less than the two largest bodies
// of the team side by side (at d_min two bodies may touch, never overlap); explicit starts at
// least safeStartDistance apart (d_min for single integrators), since the filter keeps a pair
// beyond d_min only from such a start.
void readSafety(const ScenarioIni& ini, Scenario& s) {
  if (!ini.has("safety", "min_separation")) return;
  const double d = ini.getDouble("safety", "min_separation", 0.0);
  if (!(d > 0.0 && std::isfinite(d))) ini.fail("safety", "min_separation", "must be > 0");
  // The two largest body radii of the team (a class of two or more agents gives both).
  const AgentClass* first = nullptr;
  const AgentClass* second = nullptr;
  for (const AgentClass& c : s.classes)
    for (int k = 0; k < std::min(c.size(), 2); ++k) {
      if (!first || c.bodyRadius > first->bodyRadius) {
        second = first;
        first = &c;
      } else if (!second || c.bodyRadius > second->bodyRadius) {
        second = &c;
      }
    }
  if (second && !(d >= first->bodyRadius + second->bodyRadius))
    ini.fail("safety", "min_separation",
             "must be >= " + shortestText(first->bodyRadius + second->bodyRadius) +
                 ", body_radius " + shortestText(first->bodyRadius) + " of [" + first->name +
                 "] + body_radius " + shortestText(second->bodyRadius) + " of [" + second->name +
                 "]: the bodies would overlap");
  std::vector<std::pair<const AgentClass*, Vec2>> starts;
  for (const AgentClass& c : s.classes)
    for (const Vec2& p : c.starts) {
      for (const auto& [other, q] : starts) {
        const double least = safeStartDistance(d, safetyOffset(c), safetyOffset(*other));
        if ((p - q).norm() < least)
          ini.fail(c.name, "starts",
                   "start (" + shortestText(p.x()) + ", " + shortestText(p.y()) + ") is " +
                       shortestText((p - q).norm()) + " from (" + shortestText(q.x()) + ", " +
                       shortestText(q.y()) + ") of [" + other->name + "]: must be >= " +
                       shortestText(least) + " ([safety] min_separation = " + shortestText(d) +
                       (least > d ? " + 2 × the unicycles' offsets)" : ")"));
      }
      starts.emplace_back(&c, p);
    }
  s.safety.minSeparation = d;
}

}  // namespace

std::string scenarioStrategiesHelp() {
  const std::size_t w = std::max({actionShapes().nameWidth(), powerLaws().nameWidth(),
                                  objectiveRules().nameWidth(), assignmentRules().nameWidth()});
  return "strategies a scenario chooses by name:\n"
         "  [<class>] shape\n" +
         actionShapes().help(w) + "  [<class>] power\n" + powerLaws().help(w) +
         "  [objectives] rule\n" + objectiveRules().help(w) + "  [objectives] assignment\n" +
         assignmentRules().help(w);
}

int Scenario::agentCount() const {
  int n = 0;
  for (const AgentClass& c : classes) n += c.size();
  return n;
}

std::size_t Scenario::steps() const {
  return static_cast<std::size_t>(std::llround(duration / dt));
}

void Scenario::checkSeriesFits(double bytesPerStep, const std::string& what) const {
  const std::optional<double> available = availableMemory();
  const double need = (static_cast<double>(steps()) + 1.0) * bytesPerStep;
  if (!available || need <= *available) return;
  throw ScenarioError(file + ": [mission] duration = \"" + shortestText(duration) + "\": " + what +
                      " of " + shortestText(static_cast<double>(steps()) + 1) +
                      " steps need about " + gigabytes(need) + " (" + shortestText(bytesPerStep) +
                      " bytes a step), more than the " + gigabytes(*available) +
                      " available (/proc/meminfo MemAvailable): must be <= " +
                      shortestText(dt * std::floor(*available / bytesPerStep - 1.0)));
}

std::shared_ptr<Domain> Scenario::buildDomain() const {
  const auto wrap = [&](const std::string& what, auto&& f) {
    try {
      f();
    } catch (const ScenarioError&) {
      throw;
    } catch (const std::exception& e) {
      throw ScenarioError(file + ": " + what + ": " + e.what());
    }
  };
  std::shared_ptr<Domain> d;
  wrap("[domain]", [&] { d = std::make_shared<Domain>(geometry); });
  if (!maskPng.empty()) {
    wrap("[domain] mask = \"" + maskPng + "\"", [&] { d->loadMaskPng(maskPng); });
  }
  if (!obstaclesPng.empty()) {
    wrap("[domain] obstacles = \"" + obstaclesPng + "\"",
         [&] { d->loadObstaclesPng(obstaclesPng); });
  }
  // Λ* or Φ: the constant, or the PNG stretched to [lo, hi].
  const auto field = [&](const FieldSpec& f, const std::string& key,
                         void (Domain::*setConstant)(double),
                         void (Domain::*loadPng)(const std::string&, double, double)) {
    if (f.png.empty()) {
      wrap("[coverage] " + key + " = \"" + shortestText(f.value) + "\"",
           [&] { (d.get()->*setConstant)(f.value); });
    } else {
      wrap("[coverage] " + key + "_map = \"" + f.png + "\"",
           [&] { (d.get()->*loadPng)(f.png, f.lo, f.hi); });
    }
  };
  field(target, "target", &Domain::setTarget, &Domain::loadTargetPng);
  field(priority, "priority", &Domain::setPhi, &Domain::loadPhiPng);
  return d;
}

Scenario Scenario::load(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError(path + ": cannot read the scenario file");
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  return parse(text.str(), path, dir.string(), overrides);
}

Scenario Scenario::parse(const std::string& text, const std::string& origin,
                         const std::string& baseDir, const std::vector<std::string>& overrides) {
  const ScenarioIni ini(text, origin, overrides);
  Scenario s;
  s.file = origin;
  s.name = fs::path(origin).stem().string();

  const std::vector<std::string> names = readClassNames(ini);
  checkNames(ini, names);

  // [domain]
  Domain::Geometry& g = s.geometry;
  g.xMin = ini.getDouble("domain", "x_min", g.xMin);
  g.xMax = ini.getDouble("domain", "x_max", g.xMax);
  g.yMin = ini.getDouble("domain", "y_min", g.yMin);
  g.yMax = ini.getDouble("domain", "y_max", g.yMax);
  g.resolution = ini.getDouble("domain", "resolution", g.resolution);
  if (!(g.xMax > g.xMin)) {
    ini.fail("domain", ini.has("domain", "x_max") ? "x_max" : "x_min",
             "must have x_min < x_max (x_min = " + shortestText(g.xMin) +
                 ", x_max = " + shortestText(g.xMax) + ")");
  }
  if (!(g.yMax > g.yMin)) {
    ini.fail("domain", ini.has("domain", "y_max") ? "y_max" : "y_min",
             "must have y_min < y_max (y_min = " + shortestText(g.yMin) +
                 ", y_max = " + shortestText(g.yMax) + ")");
  }
  if (!(g.resolution > 0.0)) ini.fail("domain", "resolution", "must be > 0");
  if (g.resolution > std::min(g.xMax - g.xMin, g.yMax - g.yMin)) {
    ini.fail("domain", "resolution", "must not exceed the extent of the domain");
  }
  if (ini.has("domain", "mask")) s.maskPng = resolvePng(ini, "domain", "mask", baseDir);
  if (ini.has("domain", "obstacles"))
    s.obstaclesPng = resolvePng(ini, "domain", "obstacles", baseDir);

  // [coverage]
  s.A = ini.getDouble("coverage", "A", s.A);
  if (!(s.A < 0.0)) ini.fail("coverage", "A", "must be < 0");
  s.B = ini.getDouble("coverage", "B", s.B);
  if (!(s.B > 0.0)) ini.fail("coverage", "B", "must be > 0");
  s.target = readField(ini, "target", "target_map", "target_range", baseDir, s.target, false);
  s.priority =
      readField(ini, "priority", "priority_map", "priority_range", baseDir, s.priority, true);

  // [mission]
  s.dt = ini.getDouble("mission", "dt", s.dt);
  if (!(s.dt > 0.0)) ini.fail("mission", "dt", "must be > 0");
  s.duration = ini.getDouble("mission", "duration", s.duration);
  if (!(s.duration > 0.0)) ini.fail("mission", "duration", "must be > 0");
  if (!(s.duration >= s.dt))
    ini.fail("mission", "duration", "must be >= dt = " + shortestText(s.dt));
  s.seed = ini.getUint64("mission", "seed", s.seed);

  // [team] and one section per class
  for (const std::string& n : names) s.classes.push_back(readClass(ini, n, g));

  // [objectives]
  ObjectiveParams& o = s.objectives;
  o.rule = oneOf(ini, "objectives", "rule", o.rule, objectiveRules());
  o.assignment = oneOf(ini, "objectives", "assignment", o.assignment, assignmentRules());
  o.period = ini.getDouble("objectives", "period", o.period);
  if (!(o.period > 0.0)) ini.fail("objectives", "period", "must be > 0");
  o.tolerance = ini.getDouble("objectives", "tolerance", o.tolerance);
  if (!isTolerance(o.tolerance)) {
    ini.fail("objectives", "tolerance", std::string("must be in ") + kToleranceRange);
  }
  double smallestRadius = std::numeric_limits<double>::infinity();
  for (const AgentClass& c : s.classes) smallestRadius = std::min(smallestRadius, c.motion.radius);
  o.mergeDistance = ini.getDouble("objectives", "merge_distance", smallestRadius);
  // Objectives lie where the team's largest controlled-point disc fits (docs/MODEL.md §10).
  for (const AgentClass& c : s.classes)
    o.bodyRadius = std::max(
        o.bodyRadius,
        controlledPointRadius(c.bodyRadius, Kinematics(c.kinematics, c.motion.maxSpeed), s.dt));
  if (!(o.mergeDistance > 0.0)) ini.fail("objectives", "merge_distance", "must be > 0");

  // [compare]: each entry is the first class's law with `law` (and K) replaced.
  if (ini.has("compare", "power")) {
    const auto entries = ini.getWords("compare", "power");
    if (entries.empty()) {
      ini.fail("compare", "power", "must list \"variable\" and/or constant powers K >= 0");
    }
    for (const std::string& e : entries) {
      const std::optional<PowerParams> p = powerSettingFromName(e, s.classes.front().power);
      if (!p) {
        ini.fail("compare", "power",
                 "entry \"" + e + "\" must be \"variable\" or a constant power K >= 0");
      }
      s.compare.push_back(*p);
    }
  }
  readSafety(ini, s);
  checkSizes(ini, s);
  if (!s.obstaclesPng.empty()) checkFreeSpace(ini, s);
  return s;
}

std::string Scenario::dump() const {
  std::ostringstream o;
  o << "# Effective values of " << file << "\n\n";
  o << "[domain]\n"
    << "x_min = " << shortestText(geometry.xMin) << "\n"
    << "x_max = " << shortestText(geometry.xMax) << "\n"
    << "y_min = " << shortestText(geometry.yMin) << "\n"
    << "y_max = " << shortestText(geometry.yMax) << "\n"
    << "resolution = " << shortestText(geometry.resolution) << "\n";
  if (!maskPng.empty()) o << "mask = \"" << maskPng << "\"\n";
  if (!obstaclesPng.empty()) o << "obstacles = \"" << obstaclesPng << "\"\n";

  o << "\n[coverage]\n"
    << "A = " << shortestText(A) << "\n"
    << "B = " << shortestText(B) << "\n";
  const auto field = [&](const FieldSpec& f, const char* key) {
    if (f.png.empty()) {
      o << key << " = " << shortestText(f.value) << "\n";
    } else {
      o << key << "_map = \"" << f.png << "\"\n"
        << key << "_range = \"" << shortestText(f.lo) << " " << shortestText(f.hi) << "\"\n";
    }
  };
  field(target, "target");
  field(priority, "priority");

  o << "\n[mission]\n"
    << "dt = " << shortestText(dt) << "\n"
    << "duration = " << shortestText(duration) << "\n"
    << "seed = " << seed << "\n";

  o << "\n[objectives]\n"
    << "rule = " << objectives.rule << "\n"
    << "assignment = " << objectives.assignment << "\n"
    << "period = " << shortestText(objectives.period) << "\n"
    << "tolerance = " << shortestText(objectives.tolerance) << "\n"
    << "merge_distance = " << shortestText(objectives.mergeDistance) << "\n";

  o << "\n[team]\nclasses =";
  for (const AgentClass& c : classes) o << " " << c.name;
  o << "\n";
  for (const AgentClass& c : classes) {
    o << "\n[" << c.name << "]\n"
      << "count = " << c.size() << "\n";  // equal to the starts' number when there are starts
    if (!c.starts.empty()) {
      o << "starts = \"";
      for (std::size_t i = 0; i < c.starts.size(); ++i) {
        o << (i ? "; " : "") << shortestText(c.starts[i].x()) << " "
          << shortestText(c.starts[i].y());
      }
      o << "\"\n";
    }
    o << "radius = " << shortestText(c.motion.radius) << "\n"
      << "max_speed = " << shortestText(c.motion.maxSpeed) << "\n"
      << "beta = " << shortestText(c.motion.beta) << "\n"
      << "body_radius = " << shortestText(c.bodyRadius) << "\n"
      << "shape = " << c.shape << "\n"
      << "line_of_sight = " << (c.lineOfSight ? "true" : "false") << "\n"
      << "power = " << c.power.law << "\n"
      << "C = " << shortestText(c.power.C) << "\n"
      << "q = " << c.power.q << "\n"
      << "K_min = " << shortestText(c.power.kMin) << "\n"
      << "K_max = " << shortestText(c.power.kMax) << "\n";
    if (c.power.law == kConstantLaw) o << "K = " << shortestText(c.power.k) << "\n";
    o << "kinematics = " << c.kinematics.model << "\n";
    if (c.kinematics.unicycle())
      o << "offset = " << shortestText(c.kinematics.offset) << "\n"
        << "omega_max = " << shortestText(c.kinematics.omegaMax) << "\n";
    if (!c.headings.empty()) {
      o << "headings = \"";
      for (std::size_t i = 0; i < c.headings.size(); ++i)
        o << (i ? " " : "") << shortestText(c.headings[i]);
      o << "\"\n";
    }
  }
  if (safety.enabled())
    o << "\n[safety]\nmin_separation = " << shortestText(safety.minSeparation) << "\n";

  if (!compare.empty()) {
    o << "\n[compare]\npower =";
    for (const PowerParams& p : compare) o << " " << powerSettingName(p);
    o << "\n";
  }
  return o.str();
}

}  // namespace cov
