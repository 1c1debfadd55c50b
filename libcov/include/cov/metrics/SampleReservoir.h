#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace cov {

/// A bounded sample of a stream of values for its quantiles (a process's latencies over a
/// mission that may never end): the first `capacity` values are kept as they are, so the
/// quantiles are exact up to there; after that each new value replaces a random kept one with
/// probability capacity/seen (reservoir sampling), so the kept values stay a uniform sample of
/// all those seen. Memory capacity·8 bytes, whatever the stream's length; add() is O(1) and
/// allocates nothing after the first `capacity` values. Seeded: the same stream, the same sample.
class SampleReservoir {
 public:
  explicit SampleReservoir(std::size_t capacity) : capacity_(capacity) {}

  void add(double x) {
    ++seen_;
    if (kept_.size() < capacity_) {
      kept_.push_back(x);
      return;
    }
    const std::uint64_t j = std::uniform_int_distribution<std::uint64_t>(0, seen_ - 1)(rng_);
    if (j < capacity_) kept_[static_cast<std::size_t>(j)] = x;
  }
  /// The quantile at p of the kept values (cov::quantile); 0 when none was added.
  double quantile(double p) const;
  std::uint64_t seen() const { return seen_; }
  std::size_t kept() const { return kept_.size(); }

 private:
  std::size_t capacity_;
  std::vector<double> kept_;
  std::uint64_t seen_{0};
  std::mt19937_64 rng_{0x5eed};
};

}  // namespace cov
