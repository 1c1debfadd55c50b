// The fuzz mutator: seeded, deterministic edits of valid encoded messages (tests/README.md
// "Fuzzing"). Typed edits go through the decoded message (Fields.h) and its own encode();
// byte edits work on the encoding, whose array counts are found by encoding the message with
// a count of 0 and of 1 (countOffsets): no layout is written here.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "Fields.h"

namespace cov::fuzz {

/// A valid encoded message, and where its array counts are in it (int32, big-endian).
struct Seed {
  std::vector<std::uint8_t> bytes;
  std::vector<int> countOffsets;
};

/// The encoding of m (the generated encode(), fingerprint first).
template <class Msg>
std::vector<std::uint8_t> encoded(const Msg& m) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}

namespace detail {
// Visits only the counts, with their order.
template <class F>
struct CountVisitor {
  F f;
  int index{0};
  template <class T>
  void operator()(T&) {}
  void count(std::int32_t& c) { f(index++, c); }
};
template <class F>
CountVisitor<F> countVisitor(F f) {
  return CountVisitor<F>{f};
}
}  // namespace detail

/// Byte offsets of the array counts of m's encoding: for each count, the first byte where
/// the encodings with that count at 0 and at 1 differ (its lowest byte) minus 3. Everything
/// before the count is m's own, so the offset holds in m's encoding.
template <class Msg>
std::vector<int> countOffsets(const Msg& m) {
  int counts = 0;
  Msg probe = m;
  auto counter = detail::countVisitor([&](int, std::int32_t&) { ++counts; });
  visitFields(probe, counter);
  std::vector<int> offsets;
  for (int k = 0; k < counts; ++k) {
    std::vector<std::uint8_t> e[2];
    for (std::int32_t value = 0; value < 2; ++value) {
      Msg a = m;
      auto set = detail::countVisitor([&](int i, std::int32_t& c) {
        if (i == k) c = value;
      });
      visitFields(a, set);
      net::fitArrays(a);
      e[value] = encoded(a);
    }
    std::size_t d = 0;
    while (d < e[0].size() && d < e[1].size() && e[0][d] == e[1][d]) ++d;
    offsets.push_back(static_cast<int>(d) - 3);
  }
  return offsets;
}

template <class Msg>
Seed makeSeed(const Msg& m) {
  return Seed{encoded(m), countOffsets(m)};
}

/// Seeded edits. The same seed gives the same inputs from the same seeds, on any machine
/// (std::mt19937_64, and no standard distribution: their results are not portable).
class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::uint64_t next() { return rng_(); }
  /// Uniform in [0, n), n > 0 (the modulo bias is irrelevant here).
  std::uint64_t below(std::uint64_t n) { return rng_() % n; }

  /// One fuzzed input of type Msg from `seed` into `out`: the seed unchanged (a valid
  /// message again, as a duplicate would be), a typed edit of one field (an interesting
  /// value: 0, -1, 2^31-1, 2^63-1, NaN, inf, ...) or one count with its arrays, each maybe
  /// followed by a byte edit, or 1 to 3 byte edits (bit flips, byte sets, insertions,
  /// deletions, truncation, an array count rewritten, a splice from `other`, an interesting
  /// value over 4 or 8 bytes anywhere).
  template <class Msg>
  void mutate(const Seed& seed, const Seed& other, std::vector<std::uint8_t>& out) {
    const std::uint64_t r = below(100);
    if (r < 5) {
      out = seed.bytes;
      return;
    }
    if (r < 55) {
      Msg m;
      m.decode(seed.bytes.data(), 0, static_cast<int>(seed.bytes.size()));
      if (r < 45)
        editField(m);
      else
        editCount(m);
      out = encoded(m);
      if (below(10) < 3) editBytes(seed, other, out);
      return;
    }
    out = seed.bytes;
    const std::uint64_t edits = 1 + below(3);
    for (std::uint64_t i = 0; i < edits; ++i) editBytes(seed, other, out);
  }

  /// One byte edit of `out` (an encoding of `seed`, maybe edited already).
  void editBytes(const Seed& seed, const Seed& other, std::vector<std::uint8_t>& out);

  std::int64_t interestingInt64(std::int64_t now);
  std::int32_t interestingInt32(std::int32_t now);
  std::int8_t interestingInt8(std::int8_t now);
  double interestingDouble(double now);
  std::string interestingString(const std::string& now);

 private:
  // Sets one field, drawn uniformly among every numeric and string field of m.
  template <class Msg>
  void editField(Msg& m) {
    Picker count{this, -1, 0};
    visitFields(m, count);
    if (count.seen == 0) return;
    Picker set{this, static_cast<int>(below(static_cast<std::uint64_t>(count.seen))), 0};
    visitFields(m, set);
  }
  // Sets one array count to a small value (at most twice it, + 4: the arrays are resized to
  // it, consistently, so that the encoding is whole: byte edits make counts that lie).
  template <class Msg>
  void editCount(Msg& m) {
    int counts = 0;
    auto counter = detail::countVisitor([&](int, std::int32_t&) { ++counts; });
    visitFields(m, counter);
    if (counts == 0) return editField(m);
    const int k = static_cast<int>(below(static_cast<std::uint64_t>(counts)));
    auto set = detail::countVisitor([&](int i, std::int32_t& c) {
      if (i == k)
        c = static_cast<std::int32_t>(below(2 * static_cast<std::uint64_t>(std::max(c, 0)) + 5));
    });
    visitFields(m, set);
    net::fitArrays(m);
  }

  // Counts the fields (target < 0) or sets the target-th one.
  struct Picker {
    Mutator* mutator;
    int target;
    int seen;
    void operator()(std::int64_t& x) {
      at(x, [&] { x = mutator->interestingInt64(x); });
    }
    void operator()(std::int32_t& x) {
      at(x, [&] { x = mutator->interestingInt32(x); });
    }
    void operator()(std::int8_t& x) {
      at(x, [&] { x = mutator->interestingInt8(x); });
    }
    void operator()(double& x) {
      at(x, [&] { x = mutator->interestingDouble(x); });
    }
    void operator()(std::string& x) {
      at(x, [&] { x = mutator->interestingString(x); });
    }
    void count(std::int32_t&) {}  // counts: editCount
    template <class T, class F>
    void at(T&, F set) {
      if (target < 0)
        ++seen;
      else if (seen++ == target)
        set();
    }
  };

  std::mt19937_64 rng_;
};

}  // namespace cov::fuzz
