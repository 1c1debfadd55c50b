#pragma once

#include <cov/analysis/TeamView.h>

#include <opencv2/core.hpp>
#include <vector>

namespace cov::view {

/// Draws the team's view with OpenCV, y up: Λ as a colour map over [0, 2Λ*] (as Fig. 1),
/// cells outside D_x grey, each agent's footprint (circle of radius R), the agent (a dot),
/// its motion action (green), the line to its objective point, and the objectives (rhombi,
/// filled when assigned). A live viewer, not a publication figure (that is plotCoverageMap).
class MapRenderer {
 public:
  /// @param width the image width it aims for [px] (whole pixels per cell, at least 1)
  MapRenderer(double target, int width = 640);

  /// @param agents which agents to draw (empty: all)
  cv::Mat render(const analysis::TeamView& view, const std::vector<int>& agents = {}) const;

 private:
  double target_;
  int width_;
};

}  // namespace cov::view
