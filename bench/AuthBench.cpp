// The cost of the team key per message (docs/ARCHITECTURE.md "Authentication"): sealing on
// publication and checking on reception, HMAC-SHA512-256 over the channel and the encoding,
// for the sizes of the team's messages.
#include <benchmark/benchmark.h>
#include <cov/net/TeamKey.h>

#include <vector>

namespace {

using cov::net::kSealBytes;
using cov::net::TeamKey;

const TeamKey& benchKey() {
  static const TeamKey key(std::array<std::uint8_t, cov::net::kKeyBytes>{42});
  return key;
}

// Encodings of these sizes: a status (~110 B), a tick of 6 agents (~700 B), a delta of a
// 13 × 13 footprint (~1.5 KB), a keyframe tile of 64 × 64 cells (~33 KB).
void BM_Seal(benchmark::State& state) {
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(state.range(0)) + kSealBytes, 7);
  for (auto _ : state) {
    benchKey().seal("COV_DELTA", buf.data(), buf.size() - kSealBytes);
    benchmark::DoNotOptimize(buf.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(BM_Seal)->Arg(110)->Arg(700)->Arg(1500)->Arg(33000)->Unit(benchmark::kMicrosecond);

void BM_Check(benchmark::State& state) {
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(state.range(0)) + kSealBytes, 7);
  benchKey().seal("COV_DELTA", buf.data(), buf.size() - kSealBytes);
  for (auto _ : state)
    benchmark::DoNotOptimize(benchKey().check("COV_DELTA", buf.data(), buf.size()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(BM_Check)->Arg(110)->Arg(700)->Arg(1500)->Arg(33000)->Unit(benchmark::kMicrosecond);

}  // namespace
