#pragma once

#include <cov/core/CoveragePatch.h>
#include <cov/core/Domain.h>
#include <cov/core/Types.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace cov {

/// The coverage field Λ(t, x) over a Domain, evolving by eq. (1): ∂Λ/∂t = A·Λ + B·α.
///
/// Stored as Λ = s(t)·M, M an MRPT grid with the Domain's geometry (its row-major index), with
/// one global scale s (docs/ARCHITECTURE.md): decaying the whole field over a step is one
/// multiplication of s, O(1); a write of Λ at a cell writes M += ΔΛ / s. When s falls below
/// kRenormaliseBelow it is folded back into M (one pass over the grid, every
/// ln(1/kRenormaliseBelow)/|A| time units: about 1400 at A = −1/200).
///
/// The squared error e (eq. 2) is kept up to date on every write, from three running sums,
/// so reading it is O(1) too:  e = h²·(S0 − 2 s S1 + s² S2), S0 = ΣΦΛ*², S1 = ΣΦΛ*M, S2 = ΣΦM².
class CoverageMap {
 public:
  static constexpr double kRenormaliseBelow = 1e-3;

  /// An uncovered map (Λ = 0) at time 0.
  /// @throw std::invalid_argument when A ≥ 0 (eq. (1) needs A < 0 for stability) or domain is null.
  CoverageMap(std::shared_ptr<const Domain> domain, double A, double B);
  // Copies are deep (a replica, a snapshot); moves take M without copying it. A moved-from map
  // may only be assigned to or destroyed.

  const Domain& domain() const { return *domain_; }
  const std::shared_ptr<const Domain>& domainPtr() const { return domain_; }
  double A() const { return a_; }
  double B() const { return b_; }
  double time() const { return time_; }  //!< [time units]

  /// The stored grid M and the scale s with Λ = s·M, for loops that read many cells.
  const double* storage() const { return m_.cells(); }
  double scale() const { return scale_; }

  /// Λ at a cell (0 for cells outside D_x).
  double value(std::size_t index) const { return scale_ * m_.cells()[index]; }
  double value(int cx, int cy) const { return value(domain_->linearIndex(cx, cy)); }

  /// The gain that turns an action α held over dt into its deposit, by the exact solution of
  /// eq. (1) (docs/MODEL.md §4): ΔΛ = α · (B/−A)·(1 − e^{A·dt}).
  double depositGain(double dt) const;

  /// Decays Λ over dt (Λ ← Λ·e^{A·dt}) and advances the time. O(1), amortised.
  void advance(double dt);
  /// The same up to the absolute time t ≥ time(): a caller that counts steps keeps its times
  /// exact (t = t0 + k·dt) instead of accumulating dt's rounding.
  void advanceTo(double t);

  /// Adds a patch, aged from its stamp to the map's time: ΔΛ = increment·e^{A·(t − stamp)}.
  /// Cells off the grid or outside D_x are skipped. Costs O(patch area).
  void applyPatch(const CoveragePatch& patch);

  /// Adds ΔΛ at one cell at the current time; the cell must be inside D_x.
  void addAt(std::size_t index, double delta) {
    ++tileWrites_[tileOf(index)];
    const double dm = delta * invScale_;
    double& cell = m_.cells()[index];
    const double m = cell;
    const double w = domain_->phi(index);
    s1_ += w * domain_->target(index) * dm;
    s2_ += w * (2.0 * m + dm) * dm;
    cell = m + dm;
  }

  /// What changed where, for readers that redo only the changed part (the objectives' scan,
  /// docs/MODEL.md §6): the grid in tiles of kTile × kTile cells (row-major, tilesX() a row),
  /// each with a count of the writes into it (patches, addAt), and the map's generation,
  /// which changes whenever every cell may have changed otherwise (a renormalisation, new
  /// values, a copy: a copy's writes are not the original's). Between two reads with the same
  /// generation and a tile's count unchanged, its cells' stored M are the same and Λ = s·M of
  /// each has only decayed (s never grows within a generation).
  static constexpr int kTileShift = 4;
  static constexpr int kTile = 1 << kTileShift;
  int tilesX() const { return tilesX_; }
  int tilesY() const { return tilesY_; }
  std::uint32_t tileWrites(std::size_t tile) const { return tileWrites_[tile]; }
  std::uint64_t generation() const { return generation_.id; }

  /// e = ∫_{D_x} Φ·(Λ* − Λ)² dx (eq. 2), from the running sums: O(1).
  double squaredError() const;
  /// The same, summed cell by cell: O(cells). For checks and tests.
  double squaredErrorExact() const;
  /// ê = sqrt(e / ∫Φ dx), the RMS error (eq. 17 as docs/MODEL.md §2 reads it). O(1).
  double rmsError() const;

  /// Λ for every cell inside D_x, in index order. Allocates; not for the hot path.
  std::vector<double> insideValues() const;
  /// Λ for every cell (0 outside D_x), row-major.
  void copyValues(std::vector<double>& out) const;
  /// Overwrites Λ with row-major values at the map's time (keyframes). Cells outside D_x are
  /// forced to 0. @throw std::invalid_argument on a size mismatch.
  void setValues(const std::vector<double>& values, double time);

 private:
  void renormalise();
  std::size_t tileOf(std::size_t index) const {
    const auto sx = static_cast<std::size_t>(domain_->sizeX());
    return ((index / sx) >> kTileShift) * static_cast<std::size_t>(tilesX_) +
           ((index % sx) >> kTileShift);
  }
  // A number no other map or state has had: new on construction, copy and copy assignment;
  // a move takes it with the cells.
  struct Generation {
    std::uint64_t id{next()};
    Generation() = default;
    Generation(const Generation&) : id(next()) {}
    Generation(Generation&& o) noexcept : id(o.id) {}
    Generation& operator=(const Generation&) {
      id = next();
      return *this;
    }
    Generation& operator=(Generation&& o) noexcept {
      id = o.id;
      return *this;
    }
    ~Generation() = default;
    static std::uint64_t next();
  };

  std::shared_ptr<const Domain> domain_;
  double a_;
  double b_;
  double time_{0.0};
  double scale_{1.0};
  double invScale_{1.0};
  ScalarGrid m_;  // M
  double s1_{0.0};
  double s2_{0.0};
  int tilesX_{0};
  int tilesY_{0};
  std::vector<std::uint32_t> tileWrites_;
  Generation generation_;
};

}  // namespace cov
