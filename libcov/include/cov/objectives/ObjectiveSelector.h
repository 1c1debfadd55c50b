#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/objectives/Objective.h>
#include <cov/util/Registry.h>

#include <memory>
#include <string>
#include <vector>

namespace cov {

/// Parameters of the global strategy (Section III, docs/MODEL.md §6).
struct ObjectiveParams {
  std::string rule{"blobs"};                //!< a name in objectiveRules()
  std::string assignment{"error_closest"};  //!< a name in assignmentRules()
  double period{1.0};                       //!< between updates [time units]
  double tolerance{0.2};                    //!< 𝔗, in kToleranceRange
  double mergeDistance{10.0};               //!< objectives closer than this merge [units] (R)
  /// The team's largest body radius, a unicycle's with its offset (controlledPointRadius();
  /// not a key: the classes'): on a domain with obstacles an objective lies where the disc
  /// the wall guard keeps clear around such a robot's controlled point fits (docs/MODEL.md §10).
  double bodyRadius{0.0};
};

/// The values the tolerance 𝔗 may take, the one range the scenario and the selectors check.
/// 𝔗 is the admissible error as a fraction of Λ* (Section III: a cell is covered when
/// Λ* − Λ ≤ 𝔗·Λ*). 𝔗 = 0 asks for Λ ≥ Λ*; a negative 𝔗 would ask for more than Λ*. At 𝔗 = 1
/// the test reads Λ ≥ 0, which every cell passes (Λ starts at 0 and K ≥ 0 never takes it
/// below), so nothing is ever uncovered and Algorithm 1 has no objective to make: 1 is out.
inline constexpr const char* kToleranceRange = "[0, 1)";
constexpr bool isTolerance(double t) { return t >= 0.0 && t < 1.0; }
/// @throw std::invalid_argument "WHO: tolerance=T is outside [0, 1)" unless isTolerance(t).
void checkTolerance(double t, const std::string& who);

/// Chooses a global objective p_i^obj for every agent from the map. Strategies are chosen by
/// name (makeObjectiveSelector).
class ObjectiveSelector {
 public:
  virtual ~ObjectiveSelector() = default;
  virtual std::string name() const = 0;

  /// Recomputes the objectives from the map at its time and assigns one to each agent.
  /// @param agents the agents' positions, one per agent
  /// @param[out] out resized to agents.size(); entry i is agent i's objective
  virtual void update(const CoverageMap& map, const std::vector<Vec2>& agents,
                      std::vector<ObjectiveAssignment>& out) = 0;

  /// The live objectives after the last update (for display and logs).
  virtual const std::vector<Objective>& objectives() const = 0;
};

/// Makes OpenCV run its image operations on the calling thread. Its thread pool costs more
/// than it saves on mission-sized grids (a 100×100 update went from 158 µs to under 80 µs) and
/// spins on the cores that parallel runs need; programs call this once at start-up.
void useSerialImageProcessing();

using SelectorMaker = std::unique_ptr<ObjectiveSelector> (*)(const ObjectiveParams&);
/// The objective rules a scenario names ([objectives] rule).
const Registry<SelectorMaker>& objectiveRules();

/// The rule params.rule names in objectiveRules(), with its parameters.
/// @throw std::invalid_argument naming the rule or assignment when it is unknown.
std::unique_ptr<ObjectiveSelector> makeObjectiveSelector(const ObjectiveParams& params);

}  // namespace cov
