// BlobScan (BlobObjectiveSelector.h): π⁰ scanned over the map's changed tiles only gives what
// a scan of every cell gives, bit for bit, on seeded runs (docs/MODEL.md §6).
#include <cov/mission/Mission.h>
#include <cov/objectives/BlobObjectiveSelector.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace cov {
namespace {

Scenario team(double side, int agents, double duration, std::uint64_t seed) {
  Scenario s;
  s.file = "<test>";
  s.name = "test";
  s.geometry = {0.0, side, 0.0, side, 1.0};
  s.duration = duration;
  s.seed = seed;
  AgentClass c;
  c.name = "robot";
  c.count = agents;
  s.classes.push_back(c);
  return s;
}

// Two selectors beside a running mission, updated on its map every time unit: the same
// objectives (every field, bit for bit), owners and assignments at every update. Returns the
// share of the tiles the incremental one scanned, over the updates after the first.
double compareAlongARun(const Scenario& s) {
  Mission m(s);
  BlobObjectiveSelector incremental{s.objectives, BlobLabelling::automatic, BlobScan::incremental};
  BlobObjectiveSelector full{s.objectives, BlobLabelling::automatic, BlobScan::full};
  std::vector<ObjectiveAssignment> a, b;
  const std::size_t tiles = static_cast<std::size_t>(m.map().tilesX() * m.map().tilesY());
  std::size_t scanned = 0, updates = 0;
  const Domain& d = m.map().domain();
  while (!m.done()) {
    if (m.stepIndex() % 10 == 0) {
      incremental.update(m.map(), m.positions(), a);
      full.update(m.map(), m.positions(), b);
      const std::string at = "t = " + std::to_string(m.time());
      EXPECT_EQ(full.lastTilesScanned(), tiles) << at;
      if (m.stepIndex() > 0) {
        scanned += incremental.lastTilesScanned();
        ++updates;
      }
      const auto& x = incremental.objectives();
      const auto& y = full.objectives();
      EXPECT_EQ(x.size(), y.size()) << at;
      for (std::size_t j = 0; j < std::min(x.size(), y.size()); ++j) {
        EXPECT_EQ(x[j].id, y[j].id) << at;
        EXPECT_EQ(x[j].position.x(), y[j].position.x()) << at;
        EXPECT_EQ(x[j].position.y(), y[j].position.y()) << at;
        EXPECT_EQ(x[j].cell.cx, y[j].cell.cx) << at;
        EXPECT_EQ(x[j].cell.cy, y[j].cell.cy) << at;
        EXPECT_EQ(x[j].cells, y[j].cells) << at;
        EXPECT_EQ(x[j].error, y[j].error) << at;
        EXPECT_EQ(x[j].born, y[j].born) << at;
      }
      int ownersDiffer = 0;
      for (int cy = 0; cy < d.sizeY(); ++cy)
        for (int cx = 0; cx < d.sizeX(); ++cx)
          ownersDiffer += incremental.ownerOf(cx, cy) != full.ownerOf(cx, cy) ? 1 : 0;
      EXPECT_EQ(ownersDiffer, 0) << at;
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].objectiveId, b[i].objectiveId) << at;
        EXPECT_EQ(a[i].point.has_value(), b[i].point.has_value()) << at;
        if (a[i].point && b[i].point) {
          EXPECT_EQ(a[i].point->x(), b[i].point->x()) << at;
          EXPECT_EQ(a[i].point->y(), b[i].point->y()) << at;
        }
      }
      if (::testing::Test::HasFailure()) return 1.0;  // the first update that differs
    }
    m.step();
  }
  return static_cast<double>(scanned) / static_cast<double>(updates * tiles);
}

// Sim 1 (6 agents, 100 × 100: 7 × 7 tiles, the last ones partial) over 1500 time units, past
// the map's renormalisation at about t = 1380 (a new generation: every tile again), then 300;
// 20 agents on 300 × 300 over 200 time units; two seeds.
TEST(BlobScan, TheChangedTilesGiveWhatEveryCellGives) {
  for (const std::uint64_t seed : {1u, 2u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const double sim1 = compareAlongARun(team(100.0, 6, seed == 1 ? 1500.0 : 300.0, seed));
    const double wide = compareAlongARun(team(300.0, 20, 200.0, seed));
    if (HasFailure()) return;
    // The incremental scan did leave tiles out (measured: see the README's Speed table).
    EXPECT_LT(sim1, 0.9);
    EXPECT_LT(wide, 0.6);
    std::printf("seed %llu: tiles scanned %.3f (Sim 1), %.3f (20 agents, 300 x 300)\n",
                static_cast<unsigned long long>(seed), sim1, wide);
  }
}

}  // namespace
}  // namespace cov
