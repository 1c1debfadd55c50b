// cov_lcm_reference SCENARIO.ini [--seed N] [--set s.k=v ...]: the in-process Mission's
// metrics at full precision, in cov-launch's metrics.csv format, for exact comparisons.
#include <cov/mission/Mission.h>
#include <cov/scenario/Scenario.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  try {
    std::string path;
    std::vector<std::string> overrides;
    std::optional<std::uint64_t> seed;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--seed" && i + 1 < argc)
        seed = std::strtoull(argv[++i], nullptr, 10);
      else if (a == "--set" && i + 1 < argc)
        overrides.emplace_back(argv[++i]);
      else
        path = a;
    }
    const cov::Scenario sc = cov::Scenario::load(path, overrides);
    cov::Mission m(sc, cov::Mission::Options{seed, std::nullopt});
    m.run();
    std::printf("t,rms_error,error,mean_error,mean_power,objectives\n");
    for (const cov::MetricsSample& s : m.metrics().samples())
      std::printf("%.17g,%.17g,%.17g,%.17g,%.17g,%d\n", s.time, s.rmsError, s.error, s.meanError,
                  s.meanPower, s.objectives);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cov_lcm_reference: error: %s\n", e.what());
    return 1;
  }
}
