#include <cov/objectives/Assignment.h>
#include <cov/objectives/BlobObjectiveSelector.h>
#include <cov/objectives/NearestUncoveredSelector.h>
#include <cov/objectives/ObjectiveSelector.h>
#include <cov/util/Numbers.h>

#include <opencv2/core.hpp>
#include <stdexcept>

namespace cov {

void useSerialImageProcessing() { cv::setNumThreads(0); }

void checkTolerance(double t, const std::string& who) {
  if (!isTolerance(t))
    throw std::invalid_argument(who + ": tolerance=" + shortestText(t) + " is outside " +
                                kToleranceRange);
}

namespace {
template <class Selector>
std::unique_ptr<ObjectiveSelector> make(const ObjectiveParams& params) {
  return std::make_unique<Selector>(params);
}
}  // namespace

const Registry<SelectorMaker>& objectiveRules() {
  static const Registry<SelectorMaker> rules(
      "objective rule",
      {{"blobs", "Algorithm 1: objectives at blobs of uncovered cells, kept between updates",
        make<BlobObjectiveSelector>},
       {"nearest_uncovered", "each agent heads for its nearest uncovered cell ([12] of the paper)",
        make<NearestUncoveredSelector>}});
  return rules;
}

std::unique_ptr<ObjectiveSelector> makeObjectiveSelector(const ObjectiveParams& params) {
  // The assignment is checked for every rule: a typo must not pass silently just because the
  // chosen rule does not use it.
  assignmentRuleFromName(params.assignment);
  return objectiveRules().at(params.rule).make(params);
}

}  // namespace cov
