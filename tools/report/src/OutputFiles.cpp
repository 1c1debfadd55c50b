#include <cov/report/OutputFiles.h>
#include <cov/report/TextFile.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>

namespace cov::report {

namespace {
std::ofstream openOut(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  f << std::setprecision(10);
  return f;
}

bool isConstant(const std::string& power) { return power != "variable"; }
}  // namespace

std::string settingLabel(const std::string& power) {
  return isConstant(power) ? "K" + power : power;
}

std::string settingTitle(const std::string& power) {
  return isConstant(power) ? "K=" + power : power;
}

std::string defaultOutputDir(const std::string& name) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + name + "-" + stamp;
}

std::vector<double> timesAtFractions(double duration, std::initializer_list<double> fractions) {
  std::vector<double> out;
  for (double x : fractions) out.push_back(std::round(x * duration * 10.0) / 10.0);
  return out;
}

std::vector<double> boxPlotTimes(double duration) {
  return timesAtFractions(duration, {0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 1.0});
}

double pictureTarget(const Scenario& scenario) {
  return scenario.target.png.empty() ? scenario.target.value : scenario.target.hi;
}

void writeSummaryJson(const std::string& path, const std::string& scenario,
                      const std::vector<std::uint64_t>& seeds,
                      const std::vector<SettingSummary>& settings) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario;
  j["seeds"] = seeds;
  j["settings"] = nlohmann::ordered_json::array();
  for (const SettingSummary& s : settings) {
    nlohmann::ordered_json o;
    if (isConstant(s.power))
      o["power"] = std::stod(s.power);
    else
      o["power"] = s.power;
    o["runs"] = s.runs;
    o["steady_error"] = s.steadyError;
    o["steady_error_std"] = s.steadyErrorStd;
    o["min_error"] = s.minError;
    o["min_error_time"] = s.minErrorTime;
    o["time_to_steady"] = s.timeToSteady;
    o["integrated_error"] = s.integratedError;
    o["mean_power"] = s.meanPower;
    o["mean_power_steady"] = s.meanPowerSteady;
    o["path_length"] = s.pathLength;
    o["wall_seconds"] = s.wallSeconds;
    o["mean_objectives"] = s.meanObjectives;
    o["min_separation"] = s.minSeparation;  // null when not measured (NaN) or for one agent
    o["avoidance_active_fraction"] = s.avoidanceActiveFraction;
    o["metrics_missing"] = s.metricsMissing;
    o["obstacle_incursions"] = s.obstacleIncursions;
    j["settings"].push_back(o);
  }
  auto f = openOut(path);
  f << j.dump(2) << "\n";
}

void writeTimeseriesCsv(const std::string& path, const SettingSummary& s) {
  auto f = openOut(path);
  f << "t,rms_error,mean_error,mean_power,objectives,lambda_min,lambda_q1,lambda_median,"
       "lambda_q3,lambda_max,lambda_mean\n";
  // One row per distribution time: the curves are read at the step with that time.
  std::size_t i = 0;
  for (const DistributionSample& d : s.distribution) {
    while (i + 1 < s.time.size() && s.time[i] < d.time - 1e-9) ++i;
    const BoxStats& b = d.box;
    f << s.time[i] << ',' << s.rmsError[i] << ',' << s.meanError[i] << ',' << s.meanPowerCurve[i]
      << ',' << s.objectives[i] << ',' << b.min << ',' << b.q1 << ',' << b.median << ',' << b.q3
      << ',' << b.max << ',' << b.mean << '\n';
  }
}

void writeBoxCsv(const std::string& path, const SettingSummary& s,
                 const std::vector<double>& times) {
  auto f = openOut(path);
  f << "t,min,q1,median,q3,max,mean\n";
  for (double t : times) {
    const auto it = std::min_element(
        s.distribution.begin(), s.distribution.end(),
        [t](const auto& a, const auto& b) { return std::abs(a.time - t) < std::abs(b.time - t); });
    if (it == s.distribution.end()) continue;
    const BoxStats& b = it->box;
    f << it->time << ',' << b.min << ',' << b.q1 << ',' << b.median << ',' << b.q3 << ',' << b.max
      << ',' << b.mean << '\n';
  }
}

void writeSettingsCsv(const std::string& path, const std::vector<SettingSummary>& settings) {
  auto f = openOut(path);
  f << "power,integrated_error,path_length,steady_error,mean_power_steady\n";
  for (const auto& s : settings)
    f << settingTitle(s.power) << ',' << s.integratedError << ',' << s.pathLength << ','
      << s.steadyError << ',' << s.meanPowerSteady << '\n';
}

int snapshotBlock(const Domain& d) {
  const int side = std::max(d.sizeX(), d.sizeY());
  return std::max(1, (side + kSnapshotMaxSide - 1) / kSnapshotMaxSide);
}

void writeSnapshot(const std::string& dir, const std::string& stem, const CoverageMap& map,
                   const std::vector<SnapshotAgent>& agents,
                   const std::vector<Objective>& objectives,
                   const std::vector<int>& assignedObjectiveIds) {
  const Domain& d = map.domain();
  {
    TextFile f(dir + "/" + stem + "-map.dat");  // three numbers a line, "%.6g" each
    // Blocks of b × b cells, the mean of Λ over their cells inside D_x (NaN: none), at the
    // blocks' centres on a regular grid (a partial last block is drawn whole). b = 1 up to
    // kSnapshotMaxSide cells a side: each cell as it is.
    const int b = snapshotBlock(d);
    const double h = d.resolution();
    const auto& g = d.geometry();
    for (int by = 0; by * b < d.sizeY(); ++by) {
      for (int bx = 0; bx * b < d.sizeX(); ++bx) {
        double sum = 0.0;
        int inside = 0;
        for (int cy = by * b; cy < std::min(d.sizeY(), (by + 1) * b); ++cy)
          for (int cx = bx * b; cx < std::min(d.sizeX(), (bx + 1) * b); ++cx)
            if (d.inside(cx, cy)) {
              sum += map.value(cx, cy);
              ++inside;
            }
        f.number(g.xMin + (bx + 0.5) * b * h, 6).put(' ');
        f.number(g.yMin + (by + 0.5) * b * h, 6).put(' ');
        if (inside > 0)
          f.number(b == 1 ? sum : sum / inside, 6).put('\n');
        else
          f.text("NaN\n");
      }
      f.put('\n');
    }
    f.close();
  }
  {
    auto f = openOut(dir + "/" + stem + "-agents.csv");
    const bool bodies = std::any_of(agents.begin(), agents.end(),
                                    [](const SnapshotAgent& a) { return a.body.has_value(); });
    f << "agent,x,y,radius,power" << (bodies ? ",body_x,body_y,theta" : "") << "\n";
    for (std::size_t i = 0; i < agents.size(); ++i) {
      f << i << ',' << agents[i].position.x() << ',' << agents[i].position.y() << ','
        << agents[i].radius << ',' << agents[i].power;
      if (const std::optional<Pose>& b = agents[i].body)
        f << ',' << b->p.x() << ',' << b->p.y() << ',' << b->theta;
      else if (bodies)
        f << ",NaN,NaN,NaN";
      f << '\n';
    }
  }
  {
    auto f = openOut(dir + "/" + stem + "-objectives.csv");
    f << "id,x,y,cells,assigned\n";
    for (const Objective& o : objectives) {
      const bool assigned = std::find(assignedObjectiveIds.begin(), assignedObjectiveIds.end(),
                                      o.id) != assignedObjectiveIds.end();
      f << o.id << ',' << o.position.x() << ',' << o.position.y() << ',' << o.cells << ','
        << (assigned ? 1 : 0) << '\n';
    }
  }
  if (d.hasObstacles()) {  // the occupied cells' centres and half side, for Fig. 1
    auto f = openOut(dir + "/" + stem + "-obstacles.csv");
    f << "x,y,half\n";
    for (int cy = 0; cy < d.sizeY(); ++cy)
      for (int cx = 0; cx < d.sizeX(); ++cx)
        if (d.occupied(cx, cy)) {
          const Vec2 c = d.cellCentre(cx, cy);
          f << c.x() << ',' << c.y() << ',' << 0.5 * d.resolution() << '\n';
        }
  }
  {
    const auto& g = d.geometry();
    auto f = openOut(dir + "/" + stem + "-domain.csv");
    f << "x,y\n"
      << g.xMin << ',' << g.yMin << '\n'
      << g.xMax << ',' << g.yMin << '\n'
      << g.xMax << ',' << g.yMax << '\n'
      << g.xMin << ',' << g.yMax << '\n'
      << g.xMin << ',' << g.yMin << '\n';
  }
}

void printSummaryTable(std::ostream& os, const std::vector<SettingSummary>& settings) {
  char line[256];
  std::snprintf(line, sizeof line, "%-9s %5s %15s %14s %9s %8s %8s %9s %8s %8s\n", "power", "runs",
                "steady ê (±sd)", "min ê (at t)", "t_steady", "ē(end)", "mean K", "K(t≥60%)",
                "path", "wall s");
  os << line;
  for (const auto& s : settings) {
    char steady[32], minE[32];
    std::snprintf(steady, sizeof steady, "%.2f ± %.2f", s.steadyError, s.steadyErrorStd);
    std::snprintf(minE, sizeof minE, "%.2f (%.0f)", s.minError, s.minErrorTime);
    std::snprintf(line, sizeof line, "%-9s %5d %16s %14s %9.0f %8.2f %8.0f %9.0f %8.0f %8.3f\n",
                  s.power.c_str(), s.runs, steady, minE, s.timeToSteady, s.integratedError,
                  s.meanPower, s.meanPowerSteady, s.pathLength, s.wallSeconds);
    os << line;
  }
}

}  // namespace cov::report
