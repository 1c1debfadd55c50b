#include "MapRenderer.h"

#include <cov/analysis/AgentList.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace cov::view {

MapRenderer::MapRenderer(double target, int width) : target_(target), width_(width) {}

cv::Mat MapRenderer::render(const analysis::TeamView& view, const std::vector<int>& agents) const {
  const CoverageMap& map = view.map();
  const Domain& d = map.domain();
  const int nx = d.sizeX(), ny = d.sizeY();
  const int s = std::max(1, width_ / std::max(1, nx));
  const double h = d.resolution();
  const auto& g = d.geometry();

  // Λ / 2Λ* in [0, 1] as 8 bits, image row 0 = the top of the domain (high y).
  cv::Mat grey(ny, nx, CV_8UC1), outside(ny, nx, CV_8UC1, cv::Scalar(0));
  for (int cy = 0; cy < ny; ++cy) {
    auto* row = grey.ptr<unsigned char>(ny - 1 - cy);
    auto* out = outside.ptr<unsigned char>(ny - 1 - cy);
    for (int cx = 0; cx < nx; ++cx) {
      const double v = map.value(cx, cy) / (2.0 * target_);
      row[cx] = static_cast<unsigned char>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5);
      if (!d.inside(cx, cy)) out[cx] = 255;
    }
  }
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_VIRIDIS);
  colour.setTo(cv::Scalar(90, 90, 90), outside);
  cv::Mat img;
  cv::resize(colour, img, cv::Size(nx * s, ny * s), 0, 0, cv::INTER_NEAREST);
  const int header = 24;
  cv::copyMakeBorder(img, img, header, 0, 0, 0, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));

  const double px = s / h;  // pixels per unit
  auto pixel = [&](const Vec2& p) {
    return cv::Point(static_cast<int>((p.x() - g.xMin) * px),
                     header + static_cast<int>((ny * h - (p.y() - g.yMin)) * px));
  };
  const std::vector<analysis::AgentView>& team = view.agents();
  std::vector<int> assigned;
  for (const auto& a : team) assigned.push_back(a.objectiveId);
  // Objectives: rhombi, filled when an agent has them.
  const int r = std::max(4, s * 2);
  for (const Objective& o : view.objectives()) {
    const cv::Point c = pixel(o.position);
    std::vector<cv::Point> rh = {{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}};
    const bool isAssigned = std::find(assigned.begin(), assigned.end(), o.id) != assigned.end();
    if (isAssigned) cv::fillConvexPoly(img, rh, cv::Scalar(255, 0, 255), cv::LINE_AA);
    cv::polylines(img, rh, true, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  double maxU = 0.0;
  for (const auto& a : team) maxU = std::max(maxU, a.u.norm());
  for (std::size_t i = 0; i < team.size(); ++i) {
    const analysis::AgentView& a = team[i];
    if (!a.seen || !analysis::isListed(agents, static_cast<int>(i))) continue;
    const cv::Point c = pixel(a.position);
    if (a.objectivePoint)
      cv::line(img, c, pixel(*a.objectivePoint), cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
    cv::circle(img, c, static_cast<int>(a.radius * px), cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    if (maxU > 0.0) {
      const Vec2 tip = a.position + a.u * (a.radius / maxU);
      cv::line(img, c, pixel(tip), cv::Scalar(0, 220, 0), 2, cv::LINE_AA);
    }
    cv::circle(img, c, std::max(3, s), cv::Scalar(0, 0, 255), cv::FILLED, cv::LINE_AA);
    cv::putText(img, std::to_string(i), c + cv::Point(5, -5), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  char text[160];
  std::snprintf(text, sizeof text, "t = %.1f   rms error %.3f   step %lld / %lld%s", map.time(),
                map.rmsError(), static_cast<long long>(view.tick()),
                static_cast<long long>(view.totalTicks()), view.synced() ? "" : "   (waiting)");
  cv::putText(img, text, cv::Point(6, 17), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  return img;
}

}  // namespace cov::view
