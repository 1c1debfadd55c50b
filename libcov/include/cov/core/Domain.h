#pragma once

#include <cov/core/Types.h>

#include <optional>
#include <string>
#include <vector>

namespace cov {

/// The static description of the area to cover: the grid geometry, which cells belong to
/// D_x (the mask), the priority Φ(x) ∈ (0, 1] and the desired coverage Λ*(x) > 0.
///
/// Φ and Λ* are maps, constant by default. The domain never changes during a mission, so
/// maps share it through a std::shared_ptr<const Domain>.
class Domain {
 public:
  /// Geometry of the grid [units]. The extent is rounded to whole cells by MRPT.
  struct Geometry {
    double xMin{0.0};        //!< [units]
    double xMax{100.0};      //!< [units]
    double yMin{0.0};        //!< [units]
    double yMax{100.0};      //!< [units]
    double resolution{1.0};  //!< cell side h [units]
  };

  /// A domain with every cell inside, Φ = 1 and Λ* = 1.
  /// @throw std::invalid_argument on an empty extent or a non-positive resolution.
  explicit Domain(const Geometry& g);

  const Geometry& geometry() const { return geometry_; }
  int sizeX() const { return sizeX_; }
  int sizeY() const { return sizeY_; }
  std::size_t cellCount() const { return static_cast<std::size_t>(sizeX_) * sizeY_; }
  double resolution() const { return geometry_.resolution; }
  double cellArea() const { return geometry_.resolution * geometry_.resolution; }  //!< [units²]

  std::size_t linearIndex(int cx, int cy) const {
    return static_cast<std::size_t>(cx) + static_cast<std::size_t>(cy) * sizeX_;
  }
  /// Centre of a cell [units].
  Vec2 cellCentre(int cx, int cy) const {
    return {geometry_.xMin + (cx + 0.5) * geometry_.resolution,
            geometry_.yMin + (cy + 0.5) * geometry_.resolution};
  }
  Vec2 cellCentre(std::size_t index) const {
    return cellCentre(static_cast<int>(index % sizeX_), static_cast<int>(index / sizeX_));
  }
  /// The cell that holds p, or nothing when p is off the grid (also for negative offsets,
  /// which MRPT's x2idx would truncate to cell 0).
  std::optional<CellIndex> cellAt(const Vec2& p) const;
  bool onGrid(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < sizeX_ && cy < sizeY_; }

  /// Whether a cell belongs to D_x.
  bool inside(std::size_t index) const { return mask_.data()[index] != 0; }
  bool inside(int cx, int cy) const { return onGrid(cx, cy) && inside(linearIndex(cx, cy)); }
  std::size_t insideCount() const { return insideCount_; }

  double phi(std::size_t index) const { return phi_.data()[index]; }
  double target(std::size_t index) const { return target_.data()[index]; }

  /// Whether Φ and Λ* each take one value over D_x (the paper's scenarios): the hot loops
  /// then factor them out of their sums and read only Λ. uniformPhi() and uniformTarget()
  /// are those values, meaningful only when uniformFields() is true.
  bool uniformFields() const { return uniformFields_; }
  double uniformPhi() const { return uniformPhi_; }
  double uniformTarget() const { return uniformTarget_; }

  /// ∫_{D_x} Φ dx [units²], the normaliser of the RMS error ê (docs/MODEL.md §2).
  double phiIntegral() const { return phiIntegral_; }
  /// ∫_{D_x} Φ Λ*² dx, the error e of an uncovered domain.
  double uncoveredError() const { return uncoveredError_; }

  // Raw row-major arrays for the hot loops (cellCount() entries each).
  const double* phiData() const { return phi_.data().data(); }
  const double* targetData() const { return target_.data().data(); }
  const double* inverseTargetData() const { return invTarget_.data(); }  //!< 1/Λ*, for eq. (12)
  const std::uint8_t* maskData() const { return mask_.data().data(); }
  /// 1.0 inside D_x, 0.0 outside: the mask as a weight, for loops without branches.
  const double* insideWeightData() const { return insideWeight_.data(); }

  /// @throw std::invalid_argument when value is not in (0, 1].
  void setPhi(double value);
  /// @throw std::invalid_argument when value is not > 0.
  void setTarget(double value);
  /// Φ from a grey-level PNG: black → lo, white → hi, stretched to the grid (nearest pixel).
  /// Row 0 of the image is the top of the domain (high y).
  /// @throw std::runtime_error on a missing or unreadable file; std::invalid_argument when
  ///        [lo, hi] is not within (0, 1].
  void loadPhiPng(const std::string& path, double lo, double hi);
  /// Λ* from a grey-level PNG, as loadPhiPng, with 0 < lo ≤ hi.
  void loadTargetPng(const std::string& path, double lo, double hi);
  /// The mask from a PNG: pixels darker than mid-grey are outside D_x.
  void loadMaskPng(const std::string& path);
  /// Sets one cell in or out of D_x (an occupied cell stays out).
  void setInside(int cx, int cy, bool in);

  /// The obstacles from a PNG of exactly sizeX() × sizeY() pixels, one a cell (row 0 at
  /// high y): pixels darker than mid-grey are occupied. An occupied cell leaves D_x (no
  /// coverage) and may not be entered (docs/MODEL.md §10); a cell the mask leaves out may be.
  /// @throw std::runtime_error on an unreadable file; std::invalid_argument on another size.
  void loadObstaclesPng(const std::string& path);
  /// Marks one cell occupied (and out of D_x) or free (its D_x flag is left as it is).
  void setOccupied(int cx, int cy, bool occupied);
  /// Whether any cell is occupied: without obstacles the laws are the paper's, bit for bit.
  bool hasObstacles() const { return occupiedCount_ > 0; }
  std::size_t occupiedCount() const { return occupiedCount_; }
  /// Whether a cell is occupied; cells off the grid are not.
  bool occupied(std::size_t index) const { return occupied_[index] != 0; }
  bool occupied(int cx, int cy) const { return onGrid(cx, cy) && occupied(linearIndex(cx, cy)); }

 private:
  void loadGreyPng(const std::string& path, double lo, double hi, ScalarGrid& out) const;
  void refreshSums();
  /// linearIndex(cx, cy). @throw std::out_of_range naming `caller` when the cell is off the grid.
  std::size_t checkedIndex(const char* caller, int cx, int cy) const;

  Geometry geometry_;
  int sizeX_{0};
  int sizeY_{0};
  ScalarGrid phi_;
  ScalarGrid target_;
  MaskGrid mask_;
  std::vector<std::uint8_t> occupied_;  // 1 = occupied, cellCount() entries
  std::size_t occupiedCount_{0};
  std::vector<double> invTarget_;
  std::vector<double> insideWeight_;
  std::size_t insideCount_{0};
  double phiIntegral_{0.0};
  double uncoveredError_{0.0};
  bool uniformFields_{true};
  double uniformPhi_{1.0};
  double uniformTarget_{1.0};
};

}  // namespace cov
