#include <cov/report/Plots.h>
#include <gtest/gtest.h>
#include <helpers/FreshDir.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace cov::report {
namespace {

namespace fs = std::filesystem;

std::string freshDir(const std::string& name) { return test::freshDir("plots", name); }

void writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  std::ofstream out(fs::path(dir) / name);
  out << text;
  ASSERT_TRUE(out.good()) << name;
}

bool isNonEmptyPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  if (!in.read(sig, sizeof(sig))) return false;
  return std::memcmp(sig, "\x89PNG\r\n\x1a\n", sizeof(sig)) == 0 && fs::file_size(path) > 100;
}

// A 100 × 100 domain on a 2-unit grid, with a ring of NaN cells outside it, two agents
// (one outside D_x, as D_p = R² allows), one objective of each kind.
void writeSnapshot(const std::string& dir, const std::string& stem, double target) {
  std::string map;
  for (int j = -2; j < 52; ++j) {
    for (int i = -2; i < 52; ++i) {
      const double x = 2.0 * i + 1.0, y = 2.0 * j + 1.0;
      const bool inside = i >= 0 && i < 50 && j >= 0 && j < 50;
      const double lambda = target * (1.0 + 0.9 * std::sin(x / 15.0) * std::cos(y / 20.0));
      map += std::to_string(x) + " " + std::to_string(y) + " " +
             (inside ? std::to_string(lambda) : std::string("NaN")) + "\n";
    }
    map += "\n";
  }
  writeFile(dir, stem + "-map.dat", map);
  // cov-run may add the motion action (ux, uy): Fig. 1 draws it as a line from the agent.
  writeFile(dir, stem + "-agents.csv",
            "agent,x,y,radius,power,ux,uy\n0,30,40,10,480,2,1.5\n1,104,60,10,510,-0.5,-1\n");
  writeFile(dir, stem + "-objectives.csv", "id,x,y,cells,assigned\n0,70,20,40,1\n1,20,85,9,0\n");
  writeFile(dir, stem + "-domain.csv", "x,y\n0,0\n100,0\n100,100\n0,100\n0,0\n");
}

const char* const kTimeseriesHeader =
    "t,rms_error,mean_error,mean_power,objectives,lambda_min,lambda_q1,lambda_median,lambda_q3,"
    "lambda_max,lambda_mean\n";

// ê falling from Λ* to a steady value `steady` with time constant `tau`.
std::string timeseries(double target, double steady, double tau, double power) {
  std::string s = kTimeseriesHeader;
  double integral = 0.0;
  for (int k = 0; k <= 200; ++k) {
    const double t = 5.0 * k;
    const double e = steady + (target - steady) * std::exp(-t / tau) + 0.5 * std::sin(t / 7.0);
    integral += k ? 5.0 * e : 0.0;
    const double meanErr = k ? integral / t : e;
    const double p = k ? power * (1.0 - std::exp(-t / 40.0)) + 20.0 * std::sin(t / 3.0) : 0.0;
    s += std::to_string(t) + "," + std::to_string(e) + "," + std::to_string(meanErr) + "," +
         std::to_string(p) + ",3,0,30,48,60,120,47\n";
  }
  return s;
}

TEST(Plots, CoverageMapWritesAPng) {
  const std::string dir = freshDir("map");
  writeSnapshot(dir, "snapshot-t0200", 50.0);
  const PlotResult r = plotCoverageMap(dir, "snapshot-t0200", 50.0, "Coverage at t = 200");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.png, dir + "/snapshot-t0200.png");
  EXPECT_TRUE(isNonEmptyPng(r.png));
  EXPECT_TRUE(fs::exists(fs::path(dir) / "snapshot-t0200.gp"));
}

TEST(Plots, CoverageMapDrawsAUnicyclesBodyAndHeading) {
  // body_x, body_y, theta (writeSnapshot, for unicycles; NaN for a single integrator): an
  // arrow from the body along the heading, with and without the motion action's columns.
  for (const std::string& action : {std::string(",ux,uy"), std::string()}) {
    const std::string dir = freshDir("map-heading" + action.substr(0, 3));
    writeSnapshot(dir, "s", 50.0);
    const std::string u1 = action.empty() ? "" : ",2,1.5", u2 = action.empty() ? "" : ",-0.5,-1";
    writeFile(dir, "s-agents.csv",
              "agent,x,y,radius,power" + action + ",body_x,body_y,theta\n0,30,40,10,480" + u1 +
                  ",29.5,40,0\n1,60,60,10,510" + u2 + ",NaN,NaN,NaN\n");
    const PlotResult r = plotCoverageMap(dir, "s", 50.0, "Coverage at t = 200");
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_TRUE(isNonEmptyPng(r.png));
    std::ifstream gp(fs::path(dir) / "s.gp");
    std::string script, line;
    while (std::getline(gp, line)) script += line + "\n";
    EXPECT_NE(script.find("body and heading"), std::string::npos);
    EXPECT_NE(script.find(action.empty() ? "using 5:6:(5*cos($7))" : "using 7:8:(5*cos($9))"),
              std::string::npos);
  }
}

TEST(Plots, CoverageMapWithoutAgentsOrObjectivesStillDraws) {
  const std::string dir = freshDir("map-empty");
  writeSnapshot(dir, "s", 50.0);
  writeFile(dir, "s-agents.csv", "agent,x,y,radius,power\n");
  writeFile(dir, "s-objectives.csv", "id,x,y,cells,assigned\n");
  const PlotResult r = plotCoverageMap(dir, "s", 50.0, "Coverage at t = 0");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(isNonEmptyPng(r.png));
}

TEST(Plots, QuotesAndSpacesInPathsAndTitlesSurvive) {
  const std::string dir = freshDir("it's a dir");
  writeSnapshot(dir, "snap 'quoted'", 50.0);
  const PlotResult r = plotCoverageMap(dir, "snap 'quoted'", 50.0, "Robot's map_1 ^2 {x}");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(isNonEmptyPng(r.png));
}

TEST(Plots, Fig2WritesAPng) {
  const std::string dir = freshDir("fig2");
  writeFile(dir, "timeseries.csv", timeseries(50.0, 11.0, 60.0, 500.0));
  std::string box = "t,min,q1,median,q3,max,mean\n";
  for (int t : {0, 50, 100, 200, 400, 600, 800, 1000})
    box += std::to_string(t) + (t == 0 ? ",0,0,0,0,0,0\n" : ",5,38,49,61,110,50\n");
  writeFile(dir, "box.csv", box);
  const PlotResult r =
      plotFig2(dir, "timeseries.csv", "box.csv", 50.0, "Simulation 1: variable power, Λ* = 50");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.png, dir + "/fig2.png");
  EXPECT_TRUE(isNonEmptyPng(r.png));
}

// Interleaved by time (all agents at t, then all at t + dt), the order cov-run writes.
TEST(Plots, Fig3WritesAPngFromInterleavedRows) {
  const std::string dir = freshDir("fig3");
  std::string m = "t,agent,total,global,local\n";
  for (int k = 0; k <= 200; ++k)
    for (int a = 0; a < 6; ++a) {
      const double t = 5.0 * k;
      const double g = 1.5 * (1.0 + std::cos(t / (40.0 + 10.0 * a))) * std::exp(-t / 500.0);
      const double l = 1.0 + 0.8 * std::sin(t / 9.0 + a);
      m += std::to_string(t) + "," + std::to_string(a) + "," + std::to_string(0.8 * (g + l)) + "," +
           std::to_string(g) + "," + std::to_string(l) + "\n";
    }
  writeFile(dir, "motion.csv", m);
  const PlotResult r = plotFig3(dir, "motion.csv", 6, "Simulation 1: motion action");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(isNonEmptyPng(r.png));
}

TEST(Plots, Fig3AcceptsRowsGroupedByAgent) {
  const std::string dir = freshDir("fig3-grouped");
  std::string m = "t,agent,total,global,local\n";
  for (int a = 1; a <= 2; ++a)
    for (int k = 0; k <= 10; ++k) m += std::to_string(k) + "," + std::to_string(a) + ",2,1,1.5\n";
  writeFile(dir, "motion.csv", m);
  const PlotResult r = plotFig3(dir, "motion.csv", 2, "two agents");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(isNonEmptyPng(r.png));
}

TEST(Plots, Fig5WritesAPng) {
  const std::string dir = freshDir("fig5");
  const std::vector<std::string> labels{"variable", "K=100", "K=300", "K=500", "K=700", "K=900"};
  std::vector<std::string> files;
  const double steady[] = {8, 30, 16, 9, 12, 17}, tau[] = {40, 300, 150, 90, 70, 60};
  for (std::size_t i = 0; i < labels.size(); ++i) {
    files.push_back("timeseries-" + std::to_string(i) + ".csv");
    writeFile(dir, files.back(), timeseries(50.0, steady[i], tau[i], 500.0));
  }
  writeFile(dir, "settings.csv",
            "power,integrated_error,path_length,steady_error,mean_power_steady\n"
            "variable,14.2,1210,8,499\n100,36.5,610,30,100\n300,24.1,980,16,300\n"
            "500,17.3,1490,9,500\n700,18.0,1930,12,700\n900,21.4,2350,17,900\n");
  const PlotResult r = plotFig5(dir, labels, files, "settings.csv", "Simulation 3: Λ* = 50");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(isNonEmptyPng(r.png));
}

TEST(Plots, MissingDataFileIsAFailureNotAThrow) {
  const std::string dir = freshDir("missing");
  writeSnapshot(dir, "s", 50.0);
  fs::remove(fs::path(dir) / "s-map.dat");
  PlotResult r;
  EXPECT_NO_THROW(r = plotCoverageMap(dir, "s", 50.0, "t = 0"));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("s-map.dat"), std::string::npos) << r.message;

  EXPECT_NO_THROW(r = plotFig2(dir, "nope.csv", "box.csv", 50.0, "x"));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("missing input file"), std::string::npos) << r.message;
}

TEST(Plots, HeaderWithoutAColumnIsAFailure) {
  const std::string dir = freshDir("bad-header");
  writeFile(dir, "motion.csv", "t,agent,total,global\n0,0,1,1\n");
  const PlotResult r = plotFig3(dir, "motion.csv", 1, "x");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("\"local\""), std::string::npos) << r.message;
}

TEST(Plots, TooFewAgentsInTheFileIsAFailure) {
  const std::string dir = freshDir("few-agents");
  writeFile(dir, "motion.csv", "t,agent,total,global,local\n0,0,1,1,1\n1,0,1,1,1\n");
  const PlotResult r = plotFig3(dir, "motion.csv", 3, "x");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("expected 3"), std::string::npos) << r.message;
}

// gnuplot's own error reaches the caller: rows that are not numbers pass the header check
// here, but gnuplot's `stats` finds no valid data point and stops.
TEST(Plots, GnuplotErrorIsReportedWithItsLog) {
  const std::string dir = freshDir("gnuplot-error");
  writeFile(dir, "timeseries.csv", std::string(kTimeseriesHeader) + "a,b,c,d,e,f,g,h,i,j,k\n");
  writeFile(dir, "box.csv", "t,min,q1,median,q3,max,mean\n0,1,2,3,4,5,3\n");
  PlotResult r;
  EXPECT_NO_THROW(r = plotFig2(dir, "timeseries.csv", "box.csv", 50.0, "x"));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("gnuplot failed"), std::string::npos) << r.message;
  EXPECT_TRUE(fs::exists(fs::path(dir) / "fig2.gp.log"));
  EXPECT_FALSE(fs::exists(r.png)) << "a half-drawn page must not be left behind";
}

TEST(Plots, MissingGnuplotIsReported) {
  const std::string dir = freshDir("no-gnuplot");
  writeSnapshot(dir, "s", 50.0);
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", "/nonexistent", 1);
  const PlotResult r = plotCoverageMap(dir, "s", 50.0, "t = 0");
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("gnuplot not found: apt-get install gnuplot-nox"), std::string::npos)
      << r.message;
}

TEST(Plots, MisuseThrows) {
  const std::string dir = freshDir("misuse");
  EXPECT_THROW(plotFig5(dir, {}, {}, "settings.csv", "x"), std::invalid_argument);
  EXPECT_THROW(plotFig5(dir, {"a"}, {"a.csv", "b.csv"}, "settings.csv", "x"),
               std::invalid_argument);
  EXPECT_THROW(plotFig3(dir, "motion.csv", 0, "x"), std::invalid_argument);
  EXPECT_THROW(plotCoverageMap(dir, "", 50.0, "x"), std::invalid_argument);
  EXPECT_THROW(plotCoverageMap(dir, "s", 50.0, "two\nlines"), std::invalid_argument);
}

}  // namespace
}  // namespace cov::report
