#include <cov/objectives/Assignment.h>
#include <cov/objectives/BlobObjectiveSelector.h>
#include <cov/objectives/NearestUncoveredSelector.h>
#include <cov/objectives/ObjectiveSelector.h>

#include <opencv2/core.hpp>

#include <stdexcept>

namespace cov {

void useSerialImageProcessing() { cv::setNumThreads(0); }


std::unique_ptr<ObjectiveSelector> makeObjectiveSelector(const ObjectiveParams& params) {
  // The assignment is checked for every rule: a typo must not pass silently just because the
  // chosen rule does not use it.
  assignmentRuleFromName(params.assignment);
  if (params.rule == "blobs") return std::make_unique<BlobObjectiveSelector>(params);
  if (params.rule == "nearest_uncovered") return std::make_unique<NearestUncoveredSelector>(params);
  throw std::invalid_argument("makeObjectiveSelector(): unknown rule \"" + params.rule +
                              "\" (accepted: blobs, nearest_uncovered)");
}

}  // namespace cov
