// Scenarios built in code for the tests (no file involved).
#pragma once

#include <cov/scenario/Scenario.h>

namespace cov::test {

/// The paper's Section IV team: 6 agents, R = 10, k = 3, β = 1/5, variable power
/// (C = 12·10⁴, q = 1, K ∈ [0, 3000]) on 100 × 100 with Λ* = target, A = −1/200, B = 1/400.
inline Scenario paperScenario(double target = 50.0, double duration = 1000.0) {
  Scenario s;
  s.file = "<test>";
  s.name = "paper";
  s.target.value = target;
  s.duration = duration;
  AgentClass c;
  c.name = "robot";
  c.count = 6;
  s.classes.push_back(c);
  return s;
}

}  // namespace cov::test
