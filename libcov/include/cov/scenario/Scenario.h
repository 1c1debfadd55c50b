#pragma once

#include <cov/action/ActionShape.h>
#include <cov/action/PowerLaw.h>
#include <cov/core/Domain.h>
#include <cov/core/Types.h>
#include <cov/motion/Kinematics.h>
#include <cov/motion/MotionLaw.h>
#include <cov/motion/SafetyFilter.h>
#include <cov/objectives/ObjectiveSelector.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace cov {

/// A scenario file that cannot be used: the message names file, section, key and value.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A field over the domain (Λ* or Φ): a constant, or a grey-level PNG mapped to [lo, hi].
struct FieldSpec {
  double value{1.0};
  std::string png;  //!< empty: the constant `value`; else a path (relative to the scenario file)
  double lo{0.0};   //!< value of black
  double hi{1.0};   //!< value of white
};

/// One class of agents: every agent of the class shares these parameters.
struct AgentClass {
  std::string name;                          //!< its section in the file
  std::string shape{QuadraticShape::kName};  //!< σ: a name in actionShapes()
  MotionParams motion;                       //!< k_i, β, R
  KinematicsParams kinematics;               //!< single integrator or unicycle (docs/MODEL.md §8)
  PowerParams power;                         //!< eq. (6) or constant
  int count{0};                              //!< agents in the class
  std::vector<Vec2> starts;      //!< explicit starts (count of them), else random starts
  std::vector<double> headings;  //!< a unicycle's explicit start headings [rad], else random
  double bodyRadius{0.0};        //!< the robot's body [units]: kept out of occupied cells
  bool lineOfSight{false};       //!< [<class>] line_of_sight: the action stops at walls

  /// Agents in the class: one per explicit start, else `count`.
  int size() const { return starts.empty() ? count : static_cast<int>(starts.size()); }
};

/// Everything a mission needs, read from an INI file (MRPT's config classes).
///
///   [domain]     x_min x_max y_min y_max resolution [mask] [obstacles]
///   [coverage]   A B target [target_map target_range] priority [priority_map priority_range]
///   [mission]    dt duration seed
///   [objectives] rule assignment period tolerance [merge_distance]
///   [team]       classes = name1 name2 ...      (each a section of its own)
///   [<class>]    count | starts, radius, max_speed, beta, shape, power, C, q, K_min, K_max, K,
///                kinematics [offset omega_max headings],
///                body_radius
///   [safety]     min_separation                 (optional: the safety filter, docs/MODEL.md §9)
///   [compare]    power = variable 100 300 ...  (optional: settings a study runs side by side)
struct Scenario {
  std::string file;  //!< path it was read from ("<memory>" for text)
  std::string name;  //!< file name without folder and extension

  Domain::Geometry geometry;
  std::string maskPng;  //!< empty: every cell inside
  /// [domain] obstacles: one pixel a cell, dark = occupied (docs/MODEL.md §10); empty: none.
  std::string obstaclesPng;
  double A{-1.0 / 200.0};
  double B{1.0 / 400.0};
  FieldSpec target{50.0, {}, 0.0, 1.0};   //!< Λ*
  FieldSpec priority{1.0, {}, 0.0, 1.0};  //!< Φ

  double dt{0.1};         //!< [time units]
  double duration{1000};  //!< [time units]
  std::uint64_t seed{1};

  ObjectiveParams objectives;
  std::vector<AgentClass> classes;
  SafetyParams safety;  //!< [safety]; disabled when the section is absent

  /// Power settings to compare ([compare] power); empty: the classes' own laws only.
  std::vector<PowerParams> compare;

  int agentCount() const;     //!< the sum of the classes' size()
  std::size_t steps() const;  //!< round(duration / dt)
  /// A program that keeps `bytesPerStep` for every step (cov-run's series) checks that its
  /// steps() + 1 of them fit in the machine's available memory (/proc/meminfo MemAvailable).
  /// @throw ScenarioError naming [mission] duration and the limit
  void checkSeriesFits(double bytesPerStep, const std::string& what) const;

  /// The Domain with its mask, obstacles, Λ* and Φ maps loaded.
  /// @throw ScenarioError on a bad PNG (an obstacle image of another size than the grid).
  std::shared_ptr<Domain> buildDomain() const;

  /// Reads and checks a scenario. `overrides` are "section.key=value" strings applied on top
  /// of the file (a command line's --set), checked like the file's own keys.
  /// @throw ScenarioError naming file, section, key and value.
  static Scenario load(const std::string& path, const std::vector<std::string>& overrides = {});
  /// The same from INI text; `origin` stands for the file name in messages and `baseDir` is
  /// where relative PNG paths are looked up.
  static Scenario parse(const std::string& text, const std::string& origin,
                        const std::string& baseDir = ".",
                        const std::vector<std::string>& overrides = {});

  /// The effective values, as an INI text that parse() reads back to the same scenario.
  std::string dump() const;
};

/// The names the keys [<class>] shape and power and [objectives] rule and assignment accept,
/// each with its one-line description, for the programs' --help.
std::string scenarioStrategiesHelp();

}  // namespace cov
