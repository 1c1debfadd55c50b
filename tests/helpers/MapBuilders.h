// Builders of coverage maps with a chosen covered / uncovered pattern, for the objective tests.
#pragma once

#include <cov/core/CoverageMap.h>
#include <cov/core/Domain.h>
#include <helpers/Domains.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace cov::test {

/// Λ for a map over d: Λ = Λ* (covered, zero error) everywhere, row-major.
inline std::vector<double> coveredValues(const Domain& d) {
  std::vector<double> v(d.cellCount());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = d.target(i);
  return v;
}

/// Sets Λ = value on the cells [cx0, cx1] × [cy0, cy1] (inclusive).
inline void fillRect(const Domain& d, std::vector<double>& v, int cx0, int cy0, int cx1, int cy1,
                     double value = 0.0) {
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) v[d.linearIndex(cx, cy)] = value;
  }
}

/// A map over d at time 0 with the given values.
inline CoverageMap mapWith(const std::shared_ptr<const Domain>& d, const std::vector<double>& v,
                           double time = 0.0) {
  CoverageMap m = paperMap(d);
  m.setValues(v, time);
  return m;
}

/// Values from a picture: one string per row, the FIRST string is the TOP row (cy = H − 1), as
/// the picture is seen with y up; '#' is uncovered (Λ = 0), anything else covered (Λ = Λ*).
inline std::vector<double> valuesFromPicture(const Domain& d,
                                             const std::vector<std::string>& picture) {
  if (picture.size() != static_cast<std::size_t>(d.sizeY())) {
    throw std::invalid_argument("valuesFromPicture(): row count differs from sizeY");
  }
  std::vector<double> v = coveredValues(d);
  for (int line = 0; line < d.sizeY(); ++line) {
    const std::string& row = picture[static_cast<std::size_t>(line)];
    if (row.size() != static_cast<std::size_t>(d.sizeX())) {
      throw std::invalid_argument("valuesFromPicture(): a row's length differs from sizeX");
    }
    const int cy = d.sizeY() - 1 - line;
    for (int cx = 0; cx < d.sizeX(); ++cx) {
      if (row[static_cast<std::size_t>(cx)] == '#') v[d.linearIndex(cx, cy)] = 0.0;
    }
  }
  return v;
}

}  // namespace cov::test
