// cov_fuzz: the long fuzz run (tests/README.md "Fuzzing"), not a test. For each message type,
// N inputs through the decoders (an Endpoint as the nodes subscribe) and N through the real
// nodes of running missions; the wall time, the counters, the missions, and the resident set
// before, halfway and after (memory bounded: it must not grow with N). A step of the team
// that takes more than --hang seconds is a hang: the inputs of that step are written to
// cov-fuzz-hang-<type>.bin (each a 4-byte big-endian length, then the bytes) and it exits 3.
//   cov_fuzz [--inputs N] [--seed S] [--type NAME] [--batch B] [--hang S] [--write-corpus DIR]
#include <cov/net/Clock.h>
#include <cov/util/CommandLine.h>
#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "Drivers.h"

using namespace cov;
using namespace cov::fuzz;

namespace {

struct Options {
  long inputs{1000000};
  std::uint64_t seed{1};
  std::string type;
  int batch{32};
  int hang{10};
  std::string corpusDir;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return optionValue(argc, argv, i); };
    if (a == "-h" || a == "--help") throw HelpRequested{};
    if (a == "--inputs")
      o.inputs = parseInteger(a, value(), 1);
    else if (a == "--seed")
      o.seed = static_cast<std::uint64_t>(parseInteger(a, value(), 0));
    else if (a == "--type") {
      o.type = value();
      if (!messageType(o.type)) throw UsageError("--type: no message type \"" + o.type + "\"");
    } else if (a == "--batch")
      o.batch = static_cast<int>(parseInteger(a, value(), 1));
    else if (a == "--hang")
      o.hang = static_cast<int>(parseInteger(a, value(), 1));
    else if (a == "--write-corpus")
      o.corpusDir = value();
    else
      throw UsageError("unknown option " + a);
  }
  return o;
}

// The inputs of the step under way, for the SIGALRM handler (a hang): it only reads them,
// with write(2), and leaves by _exit.
const std::vector<std::vector<std::uint8_t>>* gBatch = nullptr;
volatile std::size_t gHeld = 0;  // the inputs of the batch this step has
char gHangFile[256];

extern "C" void onHang(int) {
  const int fd = ::open(gHangFile, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0 && gBatch) {
    for (std::size_t k = 0; k < gHeld; ++k) {
      const std::vector<std::uint8_t>& in = (*gBatch)[k];
      const auto n = static_cast<std::uint32_t>(in.size());
      const std::uint8_t len[4] = {static_cast<std::uint8_t>(n >> 24),
                                   static_cast<std::uint8_t>(n >> 16),
                                   static_cast<std::uint8_t>(n >> 8), static_cast<std::uint8_t>(n)};
      if (::write(fd, len, 4) != 4 || ::write(fd, in.data(), in.size()) < 0) break;
    }
    ::close(fd);
  }
  static const char msg[] = "cov_fuzz: a step of the team hung; its inputs are in the hang file\n";
  if (::write(2, msg, sizeof msg - 1) < 0) _exit(3);
  _exit(3);
}

// Seeds as files, one folder per type: a libFuzzer corpus (cov_fuzz_<type> DIR/<type>).
void writeCorpus(const Corpus& corpus, const std::string& dir) {
  for (const auto& t : messageTypes()) {
    const std::filesystem::path folder = std::filesystem::path(dir) / t->name();
    std::filesystem::create_directories(folder);
    int k = 0;
    for (const Seed& s : corpus.seeds(*t)) {
      std::ofstream f(folder / ("seed-" + std::to_string(k++)), std::ios::binary);
      f.write(reinterpret_cast<const char*>(s.bytes.data()),
              static_cast<std::streamsize>(s.bytes.size()));
    }
  }
  std::cout << "corpus written to " << dir << "/<type>/\n";
}

}  // namespace

int main(int argc, char** argv) {
  const std::string usage =
      "usage: cov_fuzz [--inputs N] [--seed S] [--type NAME] [--batch B] [--write-corpus DIR]\n"
      "  --inputs N          inputs per type and driver (1000000)\n"
      "  --seed S            the mutator's and the missions' seed (1)\n"
      "  --type NAME         one message type only (tick_t, command_t, ...)\n"
      "  --batch B           inputs between two steps of the team (32)\n"
      "  --hang S            a step longer than S seconds is a hang (10)\n"
      "  --write-corpus DIR  write the seeds, DIR/<type>/seed-K, and stop\n";
  return runMain("cov_fuzz", usage, [&] {
    const Options o = parse(argc, argv);
    const Scenario sc = fuzzScenario();
    const Corpus corpus(sc, o.seed, 64);
    if (!o.corpusDir.empty()) {
      writeCorpus(corpus, o.corpusDir);
      return 0;
    }
    std::printf("%-17s %-8s %9s %9s %9s %9s %8s %9s %9s %9s\n", "type", "driver", "inputs",
                "received", "rejected", "wall s", "missions", "RSS0 KiB", "RSS½ KiB", "RSS1 KiB");
    for (const auto& t : messageTypes()) {
      if (!o.type.empty() && o.type != t->name()) continue;
      const std::vector<Seed>& seeds = corpus.seeds(*t);
      std::vector<std::uint8_t> in;
      for (int pass = 0; pass < 2; ++pass) {
        Mutator m(o.seed * 1000 + static_cast<std::uint64_t>(pass));
        const long rss0 = residentKiB();
        long rssHalf = 0;
        const double t0 = net::nowSeconds();
        net::Counters c;
        int missions = 0;
        if (pass == 0) {
          const auto decoder = t->decoder(corpus.mission(), fuzzLimits(sc));
          for (long i = 0; i < o.inputs; ++i) {
            t->mutate(m, seeds[m.below(seeds.size())], seeds[m.below(seeds.size())], in);
            decoder->feed(in.data(), in.size());
            if (i == o.inputs / 2) rssHalf = residentKiB();
          }
          c = decoder->counters();
        } else {
          MissionDriver driver(sc, o.seed);
          std::vector<std::vector<std::uint8_t>> batch(static_cast<std::size_t>(o.batch));
          std::snprintf(gHangFile, sizeof gHangFile, "cov-fuzz-hang-%s.bin", t->name());
          gBatch = &batch;
          std::signal(SIGALRM, onHang);
          std::size_t held = 0;
          auto step = [&] {
            gHeld = held;
            alarm(static_cast<unsigned>(o.hang));
            driver.step();
            alarm(0);
            held = 0;
          };
          for (long i = 0; i < o.inputs; ++i) {
            t->mutate(m, seeds[m.below(seeds.size())], seeds[m.below(seeds.size())], batch[held]);
            driver.inject(t->channel(), batch[held].data(), batch[held].size());
            if (++held == batch.size()) step();
            if (i == o.inputs / 2) rssHalf = residentKiB();
          }
          step();
          c = driver.counters();
          missions = driver.missions();
        }
        std::printf("%-17s %-8s %9ld %9lld %9lld %9.1f %8d %9ld %9ld %9ld\n", t->name(),
                    pass == 0 ? "decoder" : "nodes", o.inputs, static_cast<long long>(c.received),
                    static_cast<long long>(c.rejected()), net::nowSeconds() - t0, missions, rss0,
                    rssHalf, residentKiB());
        std::fflush(stdout);
      }
    }
    return 0;
  });
}
