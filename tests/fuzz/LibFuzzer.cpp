// cov_fuzz_<type> (COV_FUZZ=ON, clang): libFuzzer's inputs through the same drivers as
// cov_fuzz: each input goes to the decoder (an Endpoint as the nodes subscribe) and to the
// real nodes of a running mission, on the type's channel, before one step of the team. The
// mutations are the project's (Mutator, over the input when it decodes, else over a seed of
// a real mission), so libFuzzer explores from whole messages; its own byte mutations and the
// coverage feedback come on top. tests/README.md "Fuzzing".
//   cov_fuzz --write-corpus corpus && cov_fuzz_tick_t corpus/tick_t -max_total_time=60
#include <algorithm>
#include <cstring>

#include "Drivers.h"

using namespace cov;
using namespace cov::fuzz;

namespace {

struct State {
  const MessageType& type = *messageType(COV_FUZZ_TYPE);
  Scenario scenario = fuzzScenario();
  Corpus corpus{scenario, 1, 64};
  std::unique_ptr<DecoderDriver> decoder = type.decoder(corpus.mission(), fuzzLimits(scenario));
  MissionDriver mission{scenario, 1};
};

State& state() {
  static State s;
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  State& s = state();
  s.decoder->feed(data, size);
  s.mission.inject(s.type.channel(), data, size);
  s.mission.step();
  return 0;
}

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t maxSize, unsigned int seed) {
  State& s = state();
  Mutator m(seed);
  const std::vector<Seed>& seeds = s.corpus.seeds(s.type);
  Seed from = seeds[m.below(seeds.size())];
  try {
    from = s.type.seedOf(data, size);  // the input itself, when it is a whole message
  } catch (const std::exception&) {
  }
  std::vector<std::uint8_t> out;
  s.type.mutate(m, from, seeds[m.below(seeds.size())], out);
  const std::size_t n = std::min(out.size(), maxSize);
  std::memcpy(data, out.data(), n);
  return n;
}
