#include <cov/report/Summary.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace cov::report {

namespace {
// Mean of samples[i].f over the indices whose time is ≥ from (the last part of a run);
// sample 0 holds no step, so the mean power skips it.
template <class F>
double tailMean(const std::vector<MetricsSample>& s, double from, std::size_t first, F f) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = first; i < s.size(); ++i)
    if (s[i].time >= from - 1e-9) {
      sum += f(s[i]);
      ++n;
    }
  return n ? sum / static_cast<double>(n) : 0.0;
}
}  // namespace

void SettingAccumulator::add(const RunResult& run) {
  const auto& s = run.samples;
  if (s.size() < 2) throw std::invalid_argument("SettingAccumulator: a run needs two samples");
  if (runs_ == 0) {
    time_.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) time_[i] = s[i].time;
    rms_.assign(s.size(), 0.0);
    meanErr_.assign(s.size(), 0.0);
    powerSum_.assign(s.size(), 0.0);
    objectives_.assign(s.size(), 0.0);
    dist_ = run.distribution;
    for (auto& d : dist_) d.box = BoxStats{};
  } else if (s.size() != time_.size() || run.distribution.size() != dist_.size()) {
    throw std::invalid_argument("SettingAccumulator: runs of one setting differ in length");
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    rms_[i] += s[i].rmsError;
    meanErr_[i] += s[i].meanError;
    powerSum_[i] += s[i].meanPower;
    objectives_[i] += s[i].objectives;
  }
  for (std::size_t k = 0; k < dist_.size(); ++k) {
    BoxStats& a = dist_[k].box;
    const BoxStats& b = run.distribution[k].box;
    a.min += b.min;
    a.q1 += b.q1;
    a.median += b.median;
    a.q3 += b.q3;
    a.max += b.max;
    a.mean += b.mean;
  }
  const double t0 = s.front().time, t1 = s.back().time;
  steadyPerRun_.push_back(tailMean(s, t1 - 0.2 * (t1 - t0), 0, [](auto& x) { return x.rmsError; }));
  integrated_ += s.back().meanError;
  meanPower_ += tailMean(s, t0, 1, [](auto& x) { return x.meanPower; });
  meanPowerSteady_ += tailMean(s, t1 - 0.4 * (t1 - t0), 1, [](auto& x) { return x.meanPower; });
  objMean_ += tailMean(s, t0, 1, [](auto& x) { return double(x.objectives); });
  if (!run.pathLengths.empty())
    path_ += std::accumulate(run.pathLengths.begin(), run.pathLengths.end(), 0.0) /
             static_cast<double>(run.pathLengths.size());
  wall_ += run.wallSeconds;
  metricsMissing_ += run.metricsMissing;
  obstacleIncursions_ += run.obstacleIncursions;
  minSeparation_ = std::fmin(minSeparation_, run.minSeparation);  // the measured ones
  avoidanceActive_ += run.avoidanceActiveSteps;
  agentSteps_ += run.agentSteps;
  ++runs_;
}

SettingSummary SettingAccumulator::finish() const {
  if (runs_ == 0) throw std::logic_error("SettingAccumulator::finish(): no run");
  const double n = runs_;
  SettingSummary r;
  r.power = power_;
  r.runs = runs_;
  r.time = time_;
  auto mean = [n](const std::vector<double>& v) {
    std::vector<double> m(v.size());
    std::transform(v.begin(), v.end(), m.begin(), [n](double x) { return x / n; });
    return m;
  };
  r.rmsError = mean(rms_);
  r.meanError = mean(meanErr_);
  r.meanPowerCurve = mean(powerSum_);
  r.objectives = mean(objectives_);
  r.distribution = dist_;
  for (auto& d : r.distribution) {
    BoxStats& b = d.box;
    b.min /= n, b.q1 /= n, b.median /= n, b.q3 /= n, b.max /= n, b.mean /= n;
  }

  r.steadyError = std::accumulate(steadyPerRun_.begin(), steadyPerRun_.end(), 0.0) / n;
  double var = 0.0;
  for (double x : steadyPerRun_) var += (x - r.steadyError) * (x - r.steadyError);
  r.steadyErrorStd = runs_ > 1 ? std::sqrt(var / (n - 1.0)) : 0.0;

  const auto minIt = std::min_element(r.rmsError.begin(), r.rmsError.end());
  r.minError = *minIt;
  r.minErrorTime = r.time[static_cast<std::size_t>(minIt - r.rmsError.begin())];
  r.timeToSteady = r.time.back();
  for (std::size_t i = 0; i < r.rmsError.size(); ++i)
    if (std::abs(r.rmsError[i] - r.steadyError) <= 0.1 * r.steadyError) {
      r.timeToSteady = r.time[i];
      break;
    }
  r.integratedError = integrated_ / n;
  r.meanPower = meanPower_ / n;
  r.meanPowerSteady = meanPowerSteady_ / n;
  r.pathLength = path_ / n;
  r.wallSeconds = wall_ / n;
  r.meanObjectives = objMean_ / n;
  r.metricsMissing = metricsMissing_;
  r.obstacleIncursions = obstacleIncursions_;
  r.minSeparation = minSeparation_;
  r.avoidanceActiveFraction =
      agentSteps_ > 0 ? static_cast<double>(avoidanceActive_) / static_cast<double>(agentSteps_)
                      : 0.0;
  return r;
}

SettingSummary summariseRun(const RunResult& run) {
  SettingAccumulator a(run.power);
  a.add(run);
  return a.finish();
}

}  // namespace cov::report
