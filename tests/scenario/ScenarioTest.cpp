#include <cov/objectives/Assignment.h>
#include <cov/objectives/NearestUncoveredSelector.h>
#include <cov/scenario/Scenario.h>
#include <cov/util/Numbers.h>
#include <gtest/gtest.h>
#include <helpers/Domains.h>
#include <helpers/FreshDir.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace cov {
namespace {

namespace fs = std::filesystem;

std::string preset(const std::string& name) { return std::string(COV_SCENARIO_DIR) + "/" + name; }

/// A folder of its own under COV_TEST_TMP_DIR, emptied first.
fs::path tmpDir(const std::string& name) { return test::freshDir("scenario", name); }

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

/// A tiny grey PNG: the left half black, the right half white.
void writeHalfPng(const fs::path& p) {
  cv::Mat img(4, 4, CV_8UC1, cv::Scalar(0));
  img(cv::Rect(2, 0, 2, 4)).setTo(cv::Scalar(255));
  ASSERT_TRUE(cv::imwrite(p.string(), img));
}

/// The smallest valid scenario: one class of 6 agents, every other value a default.
const std::string kMinimal = "[team]\nclasses = robot\n[robot]\ncount = 6\n";

/// f must throw ScenarioError and its message contain every part.
void expectError(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no ScenarioError; expected one naming " << ::testing::PrintToString(parts);
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) {
      EXPECT_NE(msg.find(p), std::string::npos) << "message \"" << msg << "\" lacks " << p;
    }
  }
}

void expectTextError(const std::string& text, const std::vector<std::string>& parts,
                     const std::vector<std::string>& overrides = {}) {
  expectError([&] { Scenario::parse(text, "bad.ini", ".", overrides); }, parts);
}

void expectSamePower(const PowerParams& a, const PowerParams& b) {
  EXPECT_EQ(a.law, b.law);
  EXPECT_EQ(a.C, b.C);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.kMin, b.kMin);
  EXPECT_EQ(a.kMax, b.kMax);
  EXPECT_EQ(a.k, b.k);
}

void expectSameField(const FieldSpec& a, const FieldSpec& b) {
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.png, b.png);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
}

/// Every value but `file` and `name`, compared exactly.
void expectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.geometry.xMin, b.geometry.xMin);
  EXPECT_EQ(a.geometry.xMax, b.geometry.xMax);
  EXPECT_EQ(a.geometry.yMin, b.geometry.yMin);
  EXPECT_EQ(a.geometry.yMax, b.geometry.yMax);
  EXPECT_EQ(a.geometry.resolution, b.geometry.resolution);
  EXPECT_EQ(a.maskPng, b.maskPng);
  EXPECT_EQ(a.obstaclesPng, b.obstaclesPng);
  EXPECT_EQ(a.A, b.A);
  EXPECT_EQ(a.B, b.B);
  expectSameField(a.target, b.target);
  expectSameField(a.priority, b.priority);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.objectives.rule, b.objectives.rule);
  EXPECT_EQ(a.objectives.assignment, b.objectives.assignment);
  EXPECT_EQ(a.objectives.period, b.objectives.period);
  EXPECT_EQ(a.objectives.tolerance, b.objectives.tolerance);
  EXPECT_EQ(a.objectives.mergeDistance, b.objectives.mergeDistance);
  ASSERT_EQ(a.classes.size(), b.classes.size());
  for (std::size_t i = 0; i < a.classes.size(); ++i) {
    const AgentClass& x = a.classes[i];
    const AgentClass& y = b.classes[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.shape, y.shape);
    EXPECT_EQ(x.motion.maxSpeed, y.motion.maxSpeed);
    EXPECT_EQ(x.motion.beta, y.motion.beta);
    EXPECT_EQ(x.motion.radius, y.motion.radius);
    expectSamePower(x.power, y.power);
    EXPECT_EQ(x.kinematics.model, y.kinematics.model);
    EXPECT_EQ(x.kinematics.offset, y.kinematics.offset);
    EXPECT_EQ(x.kinematics.omegaMax, y.kinematics.omegaMax);
    EXPECT_EQ(x.headings, y.headings);
    EXPECT_EQ(x.count, y.count);
    EXPECT_EQ(x.bodyRadius, y.bodyRadius);
    ASSERT_EQ(x.starts.size(), y.starts.size());
    for (std::size_t j = 0; j < x.starts.size(); ++j) EXPECT_EQ(x.starts[j], y.starts[j]);
  }
  ASSERT_EQ(a.compare.size(), b.compare.size());
  for (std::size_t i = 0; i < a.compare.size(); ++i) expectSamePower(a.compare[i], b.compare[i]);
  EXPECT_EQ(a.safety.minSeparation, b.safety.minSeparation);
}

/// The values every preset shares (docs/MODEL.md §7).
void expectPaperCommon(const Scenario& s) {
  EXPECT_EQ(s.geometry.xMin, 0.0);
  EXPECT_EQ(s.geometry.xMax, 100.0);
  EXPECT_EQ(s.geometry.yMin, 0.0);
  EXPECT_EQ(s.geometry.yMax, 100.0);
  EXPECT_EQ(s.geometry.resolution, 1.0);
  EXPECT_TRUE(s.maskPng.empty());
  EXPECT_DOUBLE_EQ(s.A, -1.0 / 200.0);
  EXPECT_DOUBLE_EQ(s.B, 1.0 / 400.0);
  EXPECT_TRUE(s.target.png.empty());
  EXPECT_TRUE(s.priority.png.empty());
  EXPECT_EQ(s.priority.value, 1.0);
  EXPECT_EQ(s.dt, 0.1);
  EXPECT_EQ(s.duration, 1000.0);
  EXPECT_EQ(s.steps(), 10000U);
  EXPECT_EQ(s.objectives.rule, "blobs");
  EXPECT_EQ(s.objectives.assignment, "error_closest");
  EXPECT_EQ(s.objectives.period, 1.0);
  EXPECT_EQ(s.objectives.tolerance, 0.2);
  EXPECT_EQ(s.objectives.mergeDistance, 10.0);
  ASSERT_EQ(s.classes.size(), 1U);
  const AgentClass& c = s.classes[0];
  EXPECT_EQ(c.count, 6);
  EXPECT_EQ(s.agentCount(), 6);
  EXPECT_TRUE(c.starts.empty());  // random starts
  EXPECT_EQ(c.motion.radius, 10.0);
  EXPECT_EQ(c.motion.maxSpeed, 3.0);
  EXPECT_EQ(c.motion.beta, 0.2);
  EXPECT_EQ(c.shape, "quadratic");
  EXPECT_EQ(c.power.law, "variable");
  EXPECT_EQ(c.power.C, 120000.0);
  EXPECT_EQ(c.power.q, 1);
  EXPECT_EQ(c.power.kMin, 0.0);
  EXPECT_EQ(c.power.kMax, 3000.0);
}

void expectCompare(const Scenario& s, const std::vector<double>& constants) {
  ASSERT_EQ(s.compare.size(), constants.size() + 1);
  EXPECT_EQ(s.compare[0].law, "variable");
  EXPECT_EQ(s.compare[0].C, 120000.0);
  EXPECT_EQ(s.compare[0].kMax, 3000.0);
  for (std::size_t i = 0; i < constants.size(); ++i) {
    EXPECT_EQ(s.compare[i + 1].law, "constant");
    EXPECT_EQ(s.compare[i + 1].k, constants[i]);
  }
}

TEST(Scenario, PaperSim1LoadsThePaperValues) {
  const Scenario s = Scenario::load(preset("paper-sim1.ini"));
  EXPECT_EQ(s.name, "paper-sim1");
  expectPaperCommon(s);
  EXPECT_EQ(s.target.value, 50.0);
  EXPECT_TRUE(s.compare.empty());
}

TEST(Scenario, PaperSim2LoadsTargetOf100) {
  const Scenario s = Scenario::load(preset("paper-sim2.ini"));
  EXPECT_EQ(s.name, "paper-sim2");
  expectPaperCommon(s);
  EXPECT_EQ(s.target.value, 100.0);
  EXPECT_TRUE(s.compare.empty());
}

TEST(Scenario, PaperSim3ComparesVariableWithConstantPowers) {
  const Scenario s = Scenario::load(preset("paper-sim3.ini"));
  expectPaperCommon(s);
  EXPECT_EQ(s.target.value, 50.0);
  expectCompare(s, {100, 300, 500, 700, 900});
}

TEST(Scenario, PaperSim4ComparesVariableWithConstantPowers) {
  const Scenario s = Scenario::load(preset("paper-sim4.ini"));
  expectPaperCommon(s);
  EXPECT_EQ(s.target.value, 100.0);
  expectCompare(s, {200, 600, 1000, 1400, 1800});
}

TEST(Scenario, DefaultsAreThePaperSim1Values) {
  const Scenario s = Scenario::parse(kMinimal, "<memory>");
  expectPaperCommon(s);
  EXPECT_EQ(s.target.value, 50.0);
  EXPECT_EQ(s.seed, 1U);
  EXPECT_EQ(s.file, "<memory>");
}

TEST(Scenario, HeterogeneousTeamParses) {
  const std::string text =
      "[team]\nclasses = scout, heavy\n"
      "[scout]\ncount = 4\nradius = 5\nmax_speed = 6\nshape = disk\n"
      "[heavy]\nstarts = \"10 20; 30.5 40 ; 50 60\"\nradius = 15\nbeta = 0.5\n"
      "power = constant\nK = 800\n";
  const Scenario s = Scenario::parse(text, "team.ini");
  ASSERT_EQ(s.classes.size(), 2U);
  const AgentClass& scout = s.classes[0];
  const AgentClass& heavy = s.classes[1];
  EXPECT_EQ(scout.name, "scout");
  EXPECT_EQ(scout.count, 4);
  EXPECT_TRUE(scout.starts.empty());
  EXPECT_EQ(scout.motion.radius, 5.0);
  EXPECT_EQ(scout.motion.maxSpeed, 6.0);
  EXPECT_EQ(scout.shape, "disk");
  EXPECT_EQ(scout.power.law, "variable");
  EXPECT_EQ(heavy.name, "heavy");
  EXPECT_EQ(heavy.count, 3);  // from the starts
  ASSERT_EQ(heavy.starts.size(), 3U);
  EXPECT_EQ(heavy.starts[1], Vec2(30.5, 40));
  EXPECT_EQ(heavy.starts[2], Vec2(50, 60));
  EXPECT_EQ(heavy.motion.radius, 15.0);
  EXPECT_EQ(heavy.motion.beta, 0.5);
  EXPECT_EQ(heavy.motion.maxSpeed, 3.0);
  EXPECT_EQ(heavy.power.law, "constant");
  EXPECT_EQ(heavy.power.k, 800.0);
  EXPECT_EQ(s.agentCount(), 7);
  EXPECT_EQ(s.objectives.mergeDistance, 5.0);  // the smallest radius of the team
}

TEST(Scenario, CommentsQuotesAndBlanksAreStripped) {
  const std::string text = kMinimal +
                           "[mission]\ndt = 0.05   # half the paper's\n"
                           "duration = \"200\" ; quoted\nseed=  42  \n"
                           "[objectives]\nrule = nearest_uncovered#not-a-comment-free\n";
  expectTextError(text,
                  {"bad.ini", "[objectives]", "rule", "nearest_uncovered#not-a-comment-free"});
  const Scenario s =
      Scenario::parse(kMinimal +
                          "[mission]\ndt = 0.05   # half\nduration = \"200\" ; quoted\n"
                          "seed=  42  \n",
                      "c.ini");
  EXPECT_EQ(s.dt, 0.05);
  EXPECT_EQ(s.duration, 200.0);
  EXPECT_EQ(s.seed, 42U);
  EXPECT_EQ(s.steps(), 4000U);
}

TEST(Scenario, UnknownSectionIsAnError) {
  expectTextError(kMinimal + "[objectivs]\nrule = blobs\n", {"bad.ini", "[objectivs]", "unknown"});
}

TEST(Scenario, UnknownKeyIsAnError) {
  expectTextError(kMinimal + "[mission]\ndtt = 0.1\n", {"bad.ini", "[mission]", "dtt", "\"0.1\""});
  expectTextError(kMinimal + "[robot]\nradious = 4\n", {"bad.ini", "[robot]", "radious", "\"4\""});
}

TEST(Scenario, KeyOutsideAnySectionIsAnError) {
  expectTextError("dt = 0.1\n" + kMinimal, {"bad.ini", "dt", "0.1", "outside any section"});
}

TEST(Scenario, GarbageLineAndRepeatedKeyAreErrors) {
  expectTextError(kMinimal + "[mission]\ndt 0.1\n", {"bad.ini", "line 6", "dt 0.1"});
  expectTextError(kMinimal + "[mission]\ndt = 0.1\nDT = 0.2\n", {"bad.ini", "dt", "twice"});
  expectTextError(kMinimal + "[mission\n", {"bad.ini", "[mission", "section"});
}

TEST(Scenario, MissingFileIsAnError) {
  const std::string path = (tmpDir("missing") / "nowhere.ini").string();
  expectError([&] { Scenario::load(path); }, {"nowhere.ini", "cannot open"});
}

TEST(Scenario, WrongTypeIsAnError) {
  expectTextError(kMinimal + "[mission]\ndt = abc\n",
                  {"bad.ini", "[mission]", "dt", "\"abc\"", "number"});
  expectTextError(kMinimal + "[robot]\nq = 1.5\n",
                  {"bad.ini", "[robot]", "q", "\"1.5\"", "integer"});
  expectTextError("[team]\nclasses = robot\n[robot]\ncount = 1.5\n",
                  {"bad.ini", "[robot]", "count", "\"1.5\"", "integer"});
  expectTextError(kMinimal + "[mission]\nseed = -3\n", {"bad.ini", "[mission]", "seed", "\"-3\""});
  expectTextError(kMinimal + "[mission]\ndt = nan\n", {"bad.ini", "[mission]", "dt", "\"nan\""});
  expectTextError(kMinimal + "[coverage]\ntarget_map = a.png\ntarget_range = \"1 x\"\n",
                  {"bad.ini", "[coverage]", "target_map", "a.png"});
}

TEST(Scenario, TrailingGarbageIsAnError) {
  expectTextError(kMinimal + "[robot]\nmax_speed = 3 x\n",
                  {"bad.ini", "[robot]", "max_speed", "\"3 x\""});
  expectTextError(kMinimal + "[mission]\nseed = 7abc\n",
                  {"bad.ini", "[mission]", "seed", "\"7abc\""});
  expectTextError("[team]\nclasses = robot\n[robot]\nstarts = \"1 2 3\"\n",
                  {"bad.ini", "[robot]", "starts", "\"1 2 3\""});
}

TEST(Scenario, OutOfRangeIsAnError) {
  struct Case {
    std::string section, key, value, why;
  };
  const std::vector<Case> cases{
      {"mission", "dt", "-0.1", "must be > 0"},
      {"mission", "duration", "0.01", ">= dt"},
      {"coverage", "A", "0.005", "< 0"},
      {"coverage", "B", "0", "> 0"},
      {"coverage", "target", "-50", "> 0"},
      {"coverage", "priority", "1.5", "(0, 1]"},
      {"objectives", "tolerance", "1", "[0, 1)"},
      {"objectives", "period", "0", "> 0"},
      {"objectives", "merge_distance", "-1", "> 0"},
      {"domain", "resolution", "0", "> 0"},
      {"domain", "x_max", "-5", "x_min < x_max"},
      {"robot", "radius", "0", "> 0"},
      {"robot", "max_speed", "-1", ">= 0"},
      {"robot", "beta", "0", "> 0"},
      {"robot", "C", "-1", "> 0"},
      {"robot", "q", "0", ">= 1"},
      {"robot", "K_min", "-1", ">= 0"},
      {"robot", "K_max", "-1", ">= K_min"},
      {"robot", "count", "0", ">= 1"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.section + "." + c.key);
    const std::string base = c.key == "count" ? "[team]\nclasses = robot\n" : kMinimal;
    expectTextError(base + "[" + c.section + "]\n" + c.key + " = " + c.value + "\n",
                    {"bad.ini", "[" + c.section + "]", c.key, "\"" + c.value + "\"", c.why});
  }
  expectTextError(kMinimal + "[robot]\npower = constant\nK = -5\n", {"[robot]", "K", "\"-5\""});
  expectTextError(kMinimal + "[compare]\npower = variable -100\n",
                  {"bad.ini", "[compare]", "power", "-100"});
  expectTextError("[team]\nclasses = robot\n[robot]\nstarts = \"10 10; 150 10\"\n",
                  {"bad.ini", "[robot]", "starts", "150 10", "outside"});
}

TEST(Scenario, NumbersThatWouldOverflowOrNeedMoreMemoryThanTheMachineHasAreRefused) {
  struct Case {
    std::string text;
    std::vector<std::string> parts;
  };
  const std::vector<Case> cases{
      // 1000 / 1e-300 = 1e303 steps; 1e12 / 0.1 = 1e13 steps: more than 2^40 = 1.1e12.
      {"[mission]\ndt = 1e-300\n",
       {"[mission]", "dt", "\"1e-300\"", "1e+303 steps", "2^40",
        "must be >= 9.094947017729282e-10"}},
      {"[mission]\nduration = 1e12\n",
       {"[mission]", "duration", "\"1e12\"", "1e+13 steps", "must be <= 109951162777.6"}},
      // 31623² ≈ 10^9 cells at 72 bytes: 72 GB, more than any test machine has available; the
      // key named is the one furthest from its default (x_max: 316 times 100).
      {"[domain]\nx_max = 31623\ny_max = 31623\nresolution = 1\n",
       {"[domain]", "x_max", "\"31623\"", "1000014129 cells", "72 bytes per cell", "MemAvailable"}},
      // The same number of cells by a fine resolution names the resolution.
      {"[domain]\nresolution = 0.0031623\n",
       {"[domain]", "resolution", "\"0.0031623\"", "1000014129 cells", "MemAvailable"}},
      // Λ can reach K_max·B/(−A) = 3000·1e308·200: over 10^4 cells the squared error must stay
      // below 1e290, so Λ ≤ 1e143 and B ≤ 1e143/(3000·200) = 1.6667e137; with A = −1e−300,
      // Λ reaches 3000·(1/400)·1e300 = 7.5e300: A must be <= −7.5/1e143.
      {"[coverage]\nB = 1e308\n",
       {"[coverage]", "B", "\"1e308\"", "K·B/(−A) = inf", "must be <= 1.66666666666666"}},
      {"[coverage]\nA = -1e-300\n",
       {"[coverage]", "A", "\"-1e-300\"", "K = 3000", "must be <= -7.4999999999999"}},
      {"[coverage]\ntarget = 1e200\n", {"[coverage]", "target", "\"1e200\"", "<= 1e+143"}},
      {"[robot]\nradius = 1e308\n", {"[robot]", "radius", "\"1e308\"", "patches", "MemAvailable"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    std::vector<std::string> parts = c.parts;
    parts.push_back("bad.ini");
    expectTextError(kMinimal + c.text, parts);
  }
  // Just inside the limits: a mission of 2^40 steps, Λ* = 1e143, a footprint as large as the
  // domain.
  EXPECT_NO_THROW(Scenario::parse(kMinimal + "[mission]\nduration = 109951162777.6\n", "ok.ini"));
  EXPECT_NO_THROW(Scenario::parse(kMinimal + "[coverage]\ntarget = 1e143\n", "ok.ini"));
  EXPECT_NO_THROW(Scenario::parse(kMinimal + "[robot]\nradius = 100\n", "ok.ini"));
}

TEST(Scenario, CountStartsMismatchIsAnError) {
  expectTextError("[team]\nclasses = robot\n[robot]\ncount = 3\nstarts = \"1 1; 2 2\"\n",
                  {"bad.ini", "[robot]", "count", "\"3\"", "number of starts (2)"});
  expectTextError("[team]\nclasses = robot\n[robot]\nradius = 3\n",
                  {"bad.ini", "[robot]", "count", "starts"});
}

TEST(Scenario, MissingTeamOrListedClassIsAnError) {
  expectTextError("[mission]\ndt = 0.1\n", {"bad.ini", "[team]", "missing"});
  expectTextError("[team]\nclasses = robot scout\n[robot]\ncount = 1\n",
                  {"bad.ini", "[team]", "classes", "\"robot scout\"", "[scout]"});
  expectTextError("[team]\nclasses = robot robot\n[robot]\ncount = 1\n",
                  {"bad.ini", "[team]", "classes", "twice"});
}

TEST(Scenario, UnknownShapePowerRuleIsAnError) {
  expectTextError(kMinimal + "[robot]\nshape = square\n",
                  {"bad.ini", "[robot]", "shape", "\"square\""});
  expectTextError(kMinimal + "[robot]\npower = adaptive\n",
                  {"bad.ini", "[robot]", "power", "\"adaptive\""});
  expectTextError(kMinimal + "[objectives]\nrule = random\n",
                  {"bad.ini", "[objectives]", "rule", "\"random\""});
  expectTextError(kMinimal + "[objectives]\nassignment = greedy\n",
                  {"bad.ini", "[objectives]", "assignment", "\"greedy\""});
  expectTextError(kMinimal + "[compare]\npower = variable fast\n",
                  {"bad.ini", "[compare]", "power", "fast"});
  expectTextError(kMinimal + "[robot]\nK = 500\n",
                  {"bad.ini", "[robot]", "K", "\"500\"", "power = constant"});
}

// The parser, the factories and --help read one registry per strategy (cov/util/Registry.h):
// every registered name parses and makes the strategy of that name, and the error for an
// unknown one lists every registered name.
TEST(Scenario, StrategyNamesComeFromTheFactoriesRegistries) {
  ASSERT_EQ(actionShapes().names(), (std::vector<std::string>{"quadratic", "disk"}));
  for (const std::string& n : actionShapes().names()) {
    SCOPED_TRACE(n);
    const Scenario s = Scenario::parse(kMinimal + "[robot]\nshape = " + n + "\n", "ok.ini");
    EXPECT_EQ(s.classes[0].shape, n);
    EXPECT_EQ(makeActionShape(n)->name(), n);
  }
  ASSERT_EQ(powerLaws().names(), (std::vector<std::string>{"variable", "constant"}));
  for (const std::string& n : powerLaws().names()) {
    SCOPED_TRACE(n);
    const Scenario s = Scenario::parse(kMinimal + "[robot]\npower = " + n + "\n", "ok.ini");
    EXPECT_EQ(s.classes[0].power.law, n);
    EXPECT_NE(makePowerLaw(s.classes[0].power), nullptr);
  }
  ASSERT_EQ(objectiveRules().names(), (std::vector<std::string>{"blobs", "nearest_uncovered"}));
  for (const std::string& n : objectiveRules().names()) {
    SCOPED_TRACE(n);
    const Scenario s = Scenario::parse(kMinimal + "[objectives]\nrule = " + n + "\n", "ok.ini");
    EXPECT_EQ(s.objectives.rule, n);
    EXPECT_EQ(makeObjectiveSelector(s.objectives)->name(), n);
  }
  ASSERT_EQ(assignmentRules().names(),
            (std::vector<std::string>{"error_closest", "error_over_distance"}));
  for (const std::string& n : assignmentRules().names()) {
    SCOPED_TRACE(n);
    const Scenario s =
        Scenario::parse(kMinimal + "[objectives]\nassignment = " + n + "\n", "ok.ini");
    EXPECT_EQ(s.objectives.assignment, n);
    EXPECT_EQ(assignmentRuleName(assignmentRuleFromName(n)), n);
  }

  expectTextError(kMinimal + "[robot]\nshape = square\n", {"must be quadratic or disk"});
  expectTextError(kMinimal + "[robot]\npower = adaptive\n", {"must be variable or constant"});
  expectTextError(kMinimal + "[objectives]\nrule = random\n",
                  {"must be blobs or nearest_uncovered"});
  expectTextError(kMinimal + "[objectives]\nassignment = greedy\n",
                  {"must be error_closest or error_over_distance"});
  try {
    makeActionShape("square");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown shape \"square\" (known: quadratic, disk)");
  }
}

TEST(Scenario, StrategiesHelpListsEveryNameWithItsDescription) {
  const std::string help = scenarioStrategiesHelp();
  for (const char* key : {"[<class>] shape\n", "[<class>] power\n", "[objectives] rule\n",
                          "[objectives] assignment\n"})
    EXPECT_NE(help.find(key), std::string::npos) << key;
  // Every name at the start of its line, its description after the common column (the
  // longest name, "error_over_distance", 19 characters, plus 2 blanks).
  const auto expectLine = [&](const std::string& name, const std::string& description) {
    const std::string line =
        "    " + name + std::string(21 - name.size(), ' ') + description + "\n";
    EXPECT_NE(help.find(line), std::string::npos) << line;
  };
  for (const auto& s : actionShapes().strategies()) expectLine(s.name, s.description);
  for (const auto& s : powerLaws().strategies()) expectLine(s.name, s.description);
  for (const auto& s : objectiveRules().strategies()) expectLine(s.name, s.description);
  for (const auto& s : assignmentRules().strategies()) expectLine(s.name, s.description);
  expectLine("quadratic", "σ = 3(1 − ρ²)² over the footprint, eq. (19)");
}

// 𝔗 ∈ [0, 1) for the scenario and for every objective rule alike (kToleranceRange): 0 and the
// largest double below 1 are taken, 1 and the largest double below 0 are not.
TEST(Scenario, ToleranceRangeIsTheSelectorsRange) {
  const double belowOne = std::nextafter(1.0, 0.0);
  const double belowZero = std::nextafter(0.0, -1.0);
  const auto parseTolerance = [](double t) {
    return Scenario::parse(kMinimal + "[objectives]\ntolerance = " + shortestText(t) + "\n",
                           "t.ini");
  };
  EXPECT_EQ(parseTolerance(0.0).objectives.tolerance, 0.0);
  EXPECT_EQ(parseTolerance(belowOne).objectives.tolerance, belowOne);
  for (const double t : {1.0, belowZero, 1.5}) {
    SCOPED_TRACE(t);
    expectError([&] { parseTolerance(t); },
                {"[objectives]", "tolerance", "\"" + shortestText(t) + "\"", "must be in [0, 1)"});
  }
  for (const std::string& rule : objectiveRules().names()) {
    SCOPED_TRACE(rule);
    ObjectiveParams p;
    p.rule = rule;
    for (const double t : {0.0, belowOne}) {
      p.tolerance = t;
      EXPECT_NO_THROW(makeObjectiveSelector(p)) << t;
    }
    for (const double t : {1.0, belowZero, std::nan("")}) {
      p.tolerance = t;
      EXPECT_THROW(makeObjectiveSelector(p), std::invalid_argument) << t;
    }
  }

  // At the bounds the test of Section III still separates cells: with 𝔗 = 0 a cell just
  // short of Λ* = 50 is uncovered and one at Λ* is covered; just below 1, a cell at Λ = 0 is
  // still uncovered (at 𝔗 = 1 it would not be, nor would any other).
  CoverageMap map = test::paperMap(test::squareDomain(2.0, 1.0));
  map.setValues({std::nextafter(50.0, 0.0), 50.0}, 0.0);
  EXPECT_TRUE(isUncovered(map, 0, 0.0));
  EXPECT_FALSE(isUncovered(map, 1, 0.0));
  map.setValues({0.0, 1e-9}, 0.0);
  EXPECT_TRUE(isUncovered(map, 0, belowOne));
  EXPECT_FALSE(isUncovered(map, 1, belowOne));
}

TEST(Scenario, UnloadablePngIsAnError) {
  const fs::path dir = tmpDir("badpng");
  writeText(dir / "notapng.png", "this is not an image");
  const std::string base = (dir).string();
  expectError([&] { Scenario::parse(kMinimal + "[domain]\nmask = absent.png\n", "m.ini", base); },
              {"m.ini", "[domain]", "mask", "\"absent.png\"", "no such file"});
  expectError([&] { Scenario::parse(kMinimal + "[domain]\nmask = notapng.png\n", "m.ini", base); },
              {"m.ini", "[domain]", "mask", "\"notapng.png\"", "cannot load"});
  writeHalfPng(dir / "half.png");
  expectError(
      [&] { Scenario::parse(kMinimal + "[coverage]\ntarget_map = half.png\n", "m.ini", base); },
      {"m.ini", "[coverage]", "target_range", "missing"});
}

TEST(Scenario, ObstaclesAreLoadedAndTheirBadInputsNamed) {
  // A 10 × 10 grid; the image has a 4 × 4 occupied block at cells x 3..6, y 3..6.
  const fs::path dir = tmpDir("obstacles");
  cv::Mat img(10, 10, CV_8UC1, cv::Scalar(255));
  img(cv::Rect(3, 3, 4, 4)).setTo(cv::Scalar(0));
  ASSERT_TRUE(cv::imwrite((dir / "block.png").string(), img));
  ASSERT_TRUE(cv::imwrite((dir / "small.png").string(), cv::Mat(5, 10, CV_8UC1, cv::Scalar(255))));
  ASSERT_TRUE(cv::imwrite((dir / "full.png").string(), cv::Mat(10, 10, CV_8UC1, cv::Scalar(0))));
  const std::string base = dir.string();
  const std::string grid = "[domain]\nx_max = 10\ny_max = 10\n";
  const Scenario s = Scenario::parse(kMinimal + grid + "obstacles = block.png\n", "o.ini", base);
  EXPECT_EQ(s.obstaclesPng, (dir / "block.png").lexically_normal().string());
  const auto d = s.buildDomain();
  EXPECT_EQ(d->occupiedCount(), 16u);
  EXPECT_TRUE(d->occupied(3, 3));
  EXPECT_FALSE(d->inside(6, 6));
  EXPECT_EQ(d->insideCount(), 84u);
  expectSameScenario(s, Scenario::parse(s.dump(), s.file));

  expectError([&] { Scenario::parse(kMinimal + grid + "obstacles = small.png\n", "o.ini", base); },
              {"o.ini", "[domain]", "obstacles", "small.png", "10x5 pixels", "10x10 cells"});
  expectError([&] { Scenario::parse(kMinimal + grid + "obstacles = full.png\n", "o.ini", base); },
              {"o.ini", "[domain]", "obstacles", "full.png", "no free cell"});
  expectError([&] { Scenario::parse(kMinimal + grid + "obstacles = none.png\n", "o.ini", base); },
              {"o.ini", "[domain]", "obstacles", "none.png", "no such file"});
  // A start at (5, 5) is inside the block; (2.5, 2.5) is free.
  expectError(
      [&] {
        Scenario::parse("[team]\nclasses = robot\n[robot]\nstarts = 2.5 2.5; 5 5\n" + grid +
                            "obstacles = block.png\n",
                        "o.ini", base);
      },
      {"o.ini", "[robot]", "starts", "\"2.5 2.5; 5 5\"", "(5, 5)", "occupied", "block.png"});
  // A body of radius 1.5 at (2.5, 2.5) reaches x = 4 > 3, the block: refused; 0.5 fits.
  expectError(
      [&] {
        Scenario::parse("[team]\nclasses = robot\n[robot]\nstarts = 2.5 2.5\nbody_radius = 1.5\n" +
                            grid + "obstacles = block.png\n",
                        "o.ini", base);
      },
      {"o.ini", "[robot]", "starts", "(2.5, 2.5)", "radius 1.5", "occupied"});
  const Scenario bodied =
      Scenario::parse("[team]\nclasses = robot\n[robot]\nstarts = 2.5 2.5\nbody_radius = 0.5\n" +
                          grid + "obstacles = block.png\n",
                      "o.ini", base);
  EXPECT_EQ(bodied.classes[0].bodyRadius, 0.5);
  EXPECT_EQ(bodied.objectives.bodyRadius, 0.5);  // the team's largest
  EXPECT_EQ(Scenario::parse(bodied.dump(), "o.ini").classes[0].bodyRadius, 0.5);
  expectError([&] { Scenario::parse(kMinimal + "body_radius = -1\n", "o.ini", base); },
              {"o.ini", "[robot]", "body_radius", "\"-1\"", ">= 0"});
  const Scenario sighted = Scenario::parse(kMinimal + "line_of_sight = true\n", "o.ini", base);
  EXPECT_TRUE(sighted.classes[0].lineOfSight);
  EXPECT_TRUE(Scenario::parse(sighted.dump(), "o.ini").classes[0].lineOfSight);
  EXPECT_FALSE(s.classes[0].lineOfSight);
  expectError([&] { Scenario::parse(kMinimal + "line_of_sight = maybe\n", "o.ini", base); },
              {"o.ini", "[robot]", "line_of_sight", "\"maybe\"", "true or false"});
  EXPECT_NO_THROW(Scenario::parse(
      "[team]\nclasses = robot\n[robot]\nstarts = 2.5 2.5\n" + grid + "obstacles = block.png\n",
      "o.ini", base));
}

TEST(Scenario, OverridesChangeValues) {
  const Scenario s = Scenario::load(
      preset("paper-sim1.ini"), {"coverage.target=75", "mission.duration=20.5", "ROBOT.Count=3",
                                 "objectives.rule=nearest_uncovered", "compare.power=variable 250",
                                 "robot.power=constant", "robot.K=600 # comment"});
  EXPECT_EQ(s.target.value, 75.0);
  EXPECT_EQ(s.duration, 20.5);
  EXPECT_EQ(s.steps(), 205U);
  EXPECT_EQ(s.classes.at(0).count, 3);
  EXPECT_EQ(s.objectives.rule, "nearest_uncovered");
  EXPECT_EQ(s.classes.at(0).power.law, "constant");
  EXPECT_EQ(s.classes.at(0).power.k, 600.0);
  ASSERT_EQ(s.compare.size(), 2U);
  EXPECT_EQ(s.compare[1].k, 250.0);
  EXPECT_EQ(s.dt, 0.1);  // untouched

  // The team itself can be changed: a new class named by an override.
  const Scenario t = Scenario::parse(kMinimal, "o.ini", ".",
                                     {"team.classes=robot scout", "scout.starts=5 5; 6 6"});
  ASSERT_EQ(t.classes.size(), 2U);
  EXPECT_EQ(t.classes[1].count, 2);
}

TEST(Scenario, BadOverrideIsAnError) {
  expectTextError(kMinimal, {"bad.ini", "mission.dt", "'='"}, {"mission.dt"});
  expectTextError(kMinimal, {"bad.ini", "dt=0.1", "'.'"}, {"dt=0.1"});
  expectTextError(kMinimal, {"bad.ini", ".dt=0.1"}, {".dt=0.1"});
  expectTextError(kMinimal, {"bad.ini", "mission.=0.1"}, {"mission.=0.1"});
  expectTextError(kMinimal, {"bad.ini", "[misson]", "misson.dt=0.1"}, {"misson.dt=0.1"});
  expectTextError(kMinimal, {"bad.ini", "[mission]", "dtt", "mission.dtt=0.1"},
                  {"mission.dtt=0.1"});
  expectTextError(kMinimal, {"bad.ini", "[mission]", "dt", "\"-1\"", "mission.dt=-1"},
                  {"mission.dt=-1"});
}

TEST(Scenario, DumpRoundTrips) {
  for (const char* name : {"paper-sim1.ini", "paper-sim2.ini", "paper-sim3.ini", "paper-sim4.ini",
                           "office.ini", "field-with-obstacles.ini"}) {
    SCOPED_TRACE(name);
    const Scenario s = Scenario::load(preset(name));
    expectSameScenario(s, Scenario::parse(s.dump(), s.file));
  }
  const fs::path dir = tmpDir("dump");
  writeHalfPng(dir / "half.png");
  const std::string text =
      "[domain]\nx_min = -10.25\nx_max = 33.3\ny_min = 1e-3\ny_max = 20\nresolution = 0.1\n"
      "mask = half.png\n"
      "[coverage]\nA = -0.0123456789\nB = 0.3\ntarget_map = half.png\ntarget_range = 20 80\n"
      "priority_map = half.png\npriority_range = 0.25 1\n"
      "[mission]\ndt = 0.01\nduration = 12.34\nseed = 18446744073709551615\n"
      "[objectives]\nrule = nearest_uncovered\nassignment = error_over_distance\nperiod = 2.5\n"
      "tolerance = 0\nmerge_distance = 7.77\n"
      "[team]\nclasses = a b\n"
      "[a]\nstarts = \"0.1 0.2; 3.3 4.4\"\nradius = 2.2\nmax_speed = 0\nbeta = 0.7\n"
      "shape = disk\nC = 1.5e5\nq = 3\nK_min = 10\nK_max = 20\n"
      "[b]\ncount = 9\npower = constant\nK = 321.5\nkinematics = unicycle\noffset = 0.25\n"
      "omega_max = 1.5\nheadings = \"0 1 -1 2 -2 3 -3 0.125 4\"\n"
      "[compare]\npower = 0 variable 1.25\n";
  const Scenario s = Scenario::parse(text, "rich.ini", dir.string());
  EXPECT_EQ(s.seed, 18446744073709551615ULL);
  EXPECT_EQ(s.target.png, (dir / "half.png").lexically_normal().string());
  const Scenario back = Scenario::parse(s.dump(), "rich.ini", "/nonexistent-folder");
  expectSameScenario(s, back);
  EXPECT_EQ(back.dump(), s.dump());
}

TEST(Scenario, KinematicsKeysParseWithTheirDefaults) {
  const Scenario si = Scenario::parse(kMinimal, "<memory>");
  EXPECT_EQ(si.classes[0].kinematics.model, "single_integrator");
  EXPECT_FALSE(si.classes[0].kinematics.unicycle());
  const Scenario u = Scenario::parse(kMinimal + "kinematics = unicycle\n", "<memory>");
  EXPECT_TRUE(u.classes[0].kinematics.unicycle());
  EXPECT_EQ(u.classes[0].kinematics.offset, 0.5);
  EXPECT_EQ(u.classes[0].kinematics.omegaMax, 2.0);
  const Scenario v =
      Scenario::parse(kMinimal, "<memory>", ".",
                      {"robot.kinematics=unicycle", "robot.offset=0.75", "robot.omega_max=3.5"});
  EXPECT_EQ(v.classes[0].kinematics.offset, 0.75);
  EXPECT_EQ(v.classes[0].kinematics.omegaMax, 3.5);
  EXPECT_TRUE(v.classes[0].headings.empty());  // random
  const Scenario h = Scenario::parse(
      "[team]\nclasses = robot\n[robot]\nstarts = \"1 2; 3 4\"\nkinematics = unicycle\n"
      "headings = \"1.5, -0.25\"\n",
      "<memory>");
  EXPECT_EQ(h.classes[0].headings, (std::vector<double>{1.5, -0.25}));
}

TEST(Scenario, BadKinematicsKeysAreErrors) {
  expectTextError(
      kMinimal + "kinematics = diff_drive\n",
      {"bad.ini", "[robot]", "kinematics", "diff_drive", "single_integrator or unicycle"});
  expectTextError(kMinimal + "kinematics = unicycle\noffset = 0\n",
                  {"bad.ini", "[robot]", "offset", "\"0\"", "must be > 0"});
  expectTextError(kMinimal + "kinematics = unicycle\noffset = -0.5\n",
                  {"[robot]", "offset", "-0.5", "must be > 0"});
  expectTextError(kMinimal + "kinematics = unicycle\nomega_max = 0\n",
                  {"[robot]", "omega_max", "must be > 0"});
  expectTextError(kMinimal + "kinematics = unicycle\nomega_max = fast\n",
                  {"[robot]", "omega_max", "fast"});
  // The unicycle's keys mean nothing to a single integrator: a forgotten kinematics line.
  expectTextError(kMinimal + "offset = 0.5\n",
                  {"[robot]", "offset", "only with kinematics = unicycle"});
  expectTextError(kMinimal + "omega_max = 2\n",
                  {"[robot]", "omega_max", "only with kinematics = unicycle"});
  expectTextError(kMinimal + "headings = \"0 0 0 0 0 0\"\n",
                  {"[robot]", "headings", "only with kinematics = unicycle"});
  expectTextError(kMinimal + "kinematics = unicycle\nheadings = \"0 1\"\n",
                  {"bad.ini", "[robot]", "headings", "\"0 1\"", "must be 6 numbers"});
  expectTextError(kMinimal + "kinematics = unicycle\nheadings = \"0 1 2 3 4 north\"\n",
                  {"[robot]", "headings", "north", "is not a number"});
}

TEST(Scenario, SafetyKeysAreReadAndChecked) {
  const Scenario none = Scenario::parse(kMinimal, "ok.ini");
  EXPECT_FALSE(none.safety.enabled());  // no [safety]: no filter, the paper's points
  EXPECT_EQ(none.classes[0].bodyRadius, 0.0);
  const Scenario s = Scenario::parse(
      kMinimal + "[robot]\nbody_radius = 1\n[safety]\nmin_separation = 2.5\n", "ok.ini");
  EXPECT_EQ(s.classes[0].bodyRadius, 1.0);
  EXPECT_EQ(s.safety.minSeparation, 2.5);
  EXPECT_TRUE(s.safety.enabled());
  expectSameScenario(s, Scenario::parse(s.dump(), s.file));
  EXPECT_NE(s.dump().find("[safety]\nmin_separation = 2.5\n"), std::string::npos);
  EXPECT_NE(s.dump().find("body_radius = 1\n"), std::string::npos);
  // Exactly the two bodies side by side is allowed: they touch, they do not overlap.
  EXPECT_NO_THROW(Scenario::parse(
      kMinimal + "[robot]\nbody_radius = 1.25\n[safety]\nmin_separation = 2.5\n", "ok.ini"));

  expectTextError(kMinimal + "[robot]\nbody_radius = -1\n",
                  {"bad.ini", "[robot]", "body_radius", "\"-1\"", ">= 0"});
  expectTextError(kMinimal + "[safety]\nmin_separation = 0\n",
                  {"bad.ini", "[safety]", "min_separation", "\"0\"", "> 0"});
  expectTextError(kMinimal + "[safety]\nmin_separation = -2\n",
                  {"bad.ini", "[safety]", "min_separation", "\"-2\"", "> 0"});
  expectTextError(kMinimal + "[safety]\nmax_gap = 1\n",
                  {"bad.ini", "[safety]", "max_gap", "unknown key", "min_separation"});
  // The two largest bodies: 1 of [robot] (6 of them) and 1 of [robot] again.
  expectTextError(kMinimal + "[robot]\nbody_radius = 1\n[safety]\nmin_separation = 1.5\n",
                  {"bad.ini", "[safety]", "min_separation", "\"1.5\"", "must be >= 2", "overlap"});
  // A team of one big robot and small ones: the big one and one small one.
  const std::string mixed =
      "[team]\nclasses = big small\n[big]\ncount = 1\nbody_radius = 3\n"
      "[small]\ncount = 4\nbody_radius = 0.5\n";
  EXPECT_NO_THROW(Scenario::parse(mixed + "[safety]\nmin_separation = 3.5\n", "ok.ini"));
  expectTextError(mixed + "[safety]\nmin_separation = 3.4\n",
                  {"[safety]", "min_separation", "must be >= 3.5", "[big]", "[small]"});
  // Explicit starts closer than d_min could never be kept apart.
  expectTextError(
      "[team]\nclasses = robot\n[robot]\nstarts = \"10 10; 11 11\"\n[safety]\n"
      "min_separation = 2\n",
      {"bad.ini", "[robot]", "starts", "(11, 11)", "(10, 10)", "min_separation = 2"});
  // Unicycles: d_min + 2·(ℓ + ℓ) = 2 + 2 = 4 (their controlled points may face each other).
  const std::string unicycles =
      "[team]\nclasses = robot\n[robot]\nkinematics = unicycle\noffset = 0.5\n"
      "starts = \"10 10; 13.9 10\"\n[safety]\nmin_separation = 2\n";
  expectTextError(unicycles, {"[robot]", "starts", "(13.9, 10)", "must be >= 4", "offsets"});
}

TEST(Scenario, DumpOfAClassBuiltWithStartsAndNoCountParsesBack) {
  // A class made in code: two starts, count left at 0. Its size is the starts' number.
  Scenario s = Scenario::load(preset("paper-sim1.ini"));
  s.classes[0].count = 0;
  s.classes[0].starts = {Vec2(1.5, 2.5), Vec2(30, 40)};
  const Scenario back = Scenario::parse(s.dump(), s.file);
  ASSERT_EQ(back.classes.size(), 1u);
  EXPECT_EQ(back.classes[0].size(), 2);
  EXPECT_EQ(back.classes[0].starts, s.classes[0].starts);
}

TEST(Scenario, PngPathsAreRelativeToTheScenarioFolder) {
  const fs::path dir = tmpDir("relative");
  fs::create_directories(dir / "maps");
  writeHalfPng(dir / "maps" / "half.png");
  writeText(dir / "s.ini", kMinimal +
                               "[domain]\nx_max = 4\ny_max = 4\nmask = maps/half.png\n"
                               "[coverage]\ntarget_map = maps/half.png\ntarget_range = 10 30\n");
  const Scenario s = Scenario::load((dir / "s.ini").string());
  EXPECT_EQ(s.maskPng, (dir / "maps" / "half.png").lexically_normal().string());

  const auto d = s.buildDomain();
  ASSERT_EQ(d->sizeX(), 4);
  ASSERT_EQ(d->sizeY(), 4);
  EXPECT_FALSE(d->inside(0, 0));  // black: outside
  EXPECT_TRUE(d->inside(3, 0));
  EXPECT_EQ(d->insideCount(), 8U);
  EXPECT_DOUBLE_EQ(d->target(d->linearIndex(0, 2)), 10.0);
  EXPECT_DOUBLE_EQ(d->target(d->linearIndex(3, 2)), 30.0);
  EXPECT_DOUBLE_EQ(d->phi(0), 1.0);
}

TEST(Scenario, BuildDomainUsesConstantFields) {
  const std::string text = kMinimal +
                           "[coverage]\ntarget = 70\npriority = 0.5\n"
                           "[domain]\nx_max = 10\ny_max = 5\nresolution = 0.5\n";
  const Scenario s = Scenario::parse(text, "c.ini");
  const auto d = s.buildDomain();
  EXPECT_EQ(d->sizeX(), 20);
  EXPECT_EQ(d->sizeY(), 10);
  EXPECT_EQ(d->insideCount(), 200U);
  EXPECT_DOUBLE_EQ(d->target(17), 70.0);
  EXPECT_DOUBLE_EQ(d->phi(17), 0.5);
}

}  // namespace
}  // namespace cov
