#include "Mutator.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace cov::fuzz {

namespace {

template <class T>
T pick(Mutator& m, std::initializer_list<T> values) {
  return *(values.begin() + m.below(values.size()));
}

void putBigEndian(std::vector<std::uint8_t>& out, std::size_t at, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes && at + static_cast<std::size_t>(i) < out.size(); ++i)
    out[at + static_cast<std::size_t>(i)] =
        static_cast<std::uint8_t>(value >> (8 * (bytes - 1 - i)));
}

std::uint64_t bitsOf(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

}  // namespace

std::int64_t Mutator::interestingInt64(std::int64_t now) {
  using L = std::numeric_limits<std::int64_t>;
  switch (below(4)) {
    case 0:
      return static_cast<std::int64_t>(next());
    case 1:
      return now + static_cast<std::int64_t>(below(5)) - 2;
    default:
      return pick<std::int64_t>(*this, {0, -1, 1, L::max(), L::min(), 2147483647LL, -2147483648LL,
                                        1LL << 62, 1LL << 32, 4294967295LL});
  }
}

std::int32_t Mutator::interestingInt32(std::int32_t now) {
  using L = std::numeric_limits<std::int32_t>;
  switch (below(4)) {
    case 0:
      return static_cast<std::int32_t>(next());
    case 1:
      return static_cast<std::int32_t>(static_cast<std::int64_t>(now) +
                                       static_cast<std::int64_t>(below(5)) - 2);
    default:
      return pick<std::int32_t>(*this, {0, -1, 1, L::max(), L::min(), 65535, 65536, 4096, 4097});
  }
}

std::int8_t Mutator::interestingInt8(std::int8_t) {
  return pick<std::int8_t>(*this, {0, 1, -1, 2, 5, 6, 127, -128});
}

double Mutator::interestingDouble(double now) {
  using L = std::numeric_limits<double>;
  switch (below(4)) {
    case 0: {
      const std::uint64_t b = next();
      double x;
      std::memcpy(&x, &b, sizeof x);
      return x;
    }
    case 1:
      return now * pick<double>(*this, {-1.0, 2.0, 1e6, 1e-6, 1.0 + 1e-15});
    default:
      return pick<double>(*this, {L::quiet_NaN(), -L::quiet_NaN(), L::infinity(), -L::infinity(),
                                  0.0, -0.0, L::max(), L::lowest(), L::min(), L::denorm_min(),
                                  1e300, -1e300, 9.2233720368547758e18});
  }
}

std::string Mutator::interestingString(const std::string& now) {
  switch (below(5)) {
    case 0:
      return "";
    case 1:
      return std::string(1 + below(300), static_cast<char>('a' + below(26)));
    case 2: {
      std::string s = now;
      if (!s.empty()) s[below(s.size())] = static_cast<char>(next());
      return s;
    }
    case 3:
      return now + now;
    default:
      return pick<const char*>(*this, {"cov-sim", "cov-coordinator", "cov-agent-0", "cov-agent-5",
                                       "cov-agent-6", "cov-agent--1", "cov-launch", "memq", "cov"});
  }
}

void Mutator::editBytes(const Seed& seed, const Seed& other, std::vector<std::uint8_t>& out) {
  if (out.empty()) {
    out.push_back(static_cast<std::uint8_t>(next()));
    return;
  }
  const std::size_t size = out.size();
  switch (below(8)) {
    case 0: {  // bit flips
      const std::uint64_t flips = 1 + below(4);
      for (std::uint64_t i = 0; i < flips; ++i)
        out[below(size)] ^= static_cast<std::uint8_t>(1u << below(8));
      break;
    }
    case 1: {  // byte sets
      const std::uint64_t sets = 1 + below(4);
      for (std::uint64_t i = 0; i < sets; ++i)
        out[below(size)] = below(2) ? static_cast<std::uint8_t>(next())
                                    : pick<std::uint8_t>(*this, {0x00, 0xff, 0x7f, 0x80, 0x01});
      break;
    }
    case 2: {  // insertion
      const std::size_t at = below(size + 1);
      std::vector<std::uint8_t> bytes(1 + below(16));
      for (auto& b : bytes) b = static_cast<std::uint8_t>(next());
      out.insert(out.begin() + static_cast<std::ptrdiff_t>(at), bytes.begin(), bytes.end());
      break;
    }
    case 3: {  // deletion
      const std::size_t at = below(size);
      const std::size_t n = std::min<std::size_t>(size - at, 1 + below(16));
      out.erase(out.begin() + static_cast<std::ptrdiff_t>(at),
                out.begin() + static_cast<std::ptrdiff_t>(at + n));
      break;
    }
    case 4:  // truncation
      out.resize(below(size));
      break;
    case 5: {  // an array count that lies about what follows
      if (seed.countOffsets.empty()) break;
      const int at = seed.countOffsets[below(seed.countOffsets.size())];
      if (at < 0) break;
      std::uint32_t now = 0;
      for (int i = 0; i < 4 && static_cast<std::size_t>(at + i) < size; ++i)
        now = (now << 8) | out[static_cast<std::size_t>(at + i)];
      const std::int64_t c = static_cast<std::int32_t>(now);
      const std::int64_t value =
          below(3) == 0 ? interestingInt32(static_cast<std::int32_t>(c))
                        : pick<std::int64_t>(*this, {-1, 0, c + 1, c - 1, 2 * c, 1 << 30,
                                                     std::numeric_limits<std::int32_t>::max()});
      putBigEndian(out, static_cast<std::size_t>(at), static_cast<std::uint64_t>(value), 4);
      break;
    }
    case 6: {  // a splice from another valid message of the type
      if (other.bytes.empty()) break;
      const std::size_t from = below(other.bytes.size());
      const std::size_t n = std::min<std::size_t>(other.bytes.size() - from, 1 + below(64));
      const std::size_t at = below(size);
      out.resize(std::max(size, at + n));
      std::copy_n(other.bytes.begin() + static_cast<std::ptrdiff_t>(from), n,
                  out.begin() + static_cast<std::ptrdiff_t>(at));
      break;
    }
    default: {  // an interesting value over 4 or 8 bytes anywhere
      const std::size_t at = below(size);
      if (below(2))
        putBigEndian(out, at, static_cast<std::uint32_t>(interestingInt32(0)), 4);
      else
        putBigEndian(out, at,
                     below(2) ? static_cast<std::uint64_t>(interestingInt64(0))
                              : bitsOf(interestingDouble(1.0)),
                     8);
      break;
    }
  }
}

}  // namespace cov::fuzz
