// Shared builders for the unit tests.
#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/core/Domain.h>

#include <memory>

namespace cov::test {

/// A W×H domain at resolution h from the origin, every cell inside, Φ = 1, Λ* = target.
inline std::shared_ptr<Domain> squareDomain(double w, double h_ = 100.0, double target = 50.0,
                                            double resolution = 1.0) {
  auto d = std::make_shared<Domain>(Domain::Geometry{0.0, w, 0.0, h_, resolution});
  d->setTarget(target);
  return d;
}

/// The paper's constants (Section IV): A = −1/200, B = 1/400.
constexpr double kPaperA = -1.0 / 200.0;
constexpr double kPaperB = 1.0 / 400.0;

inline CoverageMap paperMap(std::shared_ptr<const Domain> d) {
  return CoverageMap(std::move(d), kPaperA, kPaperB);
}

}  // namespace cov::test

namespace cov::test {

/// Marks the cells [cx0, cx1] × [cy0, cy1] occupied (a wall, docs/MODEL.md §10).
inline void addWall(Domain& d, int cx0, int cy0, int cx1, int cy1) {
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx) d.setOccupied(cx, cy, true);
}

}  // namespace cov::test
