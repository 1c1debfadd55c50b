#include <cov/objectives/BlobObjectiveSelector.h>
#include <cov/objectives/NearestUncoveredSelector.h>
#include <gtest/gtest.h>
#include <helpers/Domains.h>
#include <helpers/MapBuilders.h>

#include <numeric>
#include <stdexcept>

namespace cov {
namespace {

using test::fillRect;
using test::mapWith;

std::vector<int> idsOf(const std::vector<Objective>& objectives) {
  std::vector<int> ids;
  for (const Objective& o : objectives) ids.push_back(o.id);
  return ids;
}

std::size_t totalCells(const std::vector<Objective>& objectives) {
  std::size_t n = 0;
  for (const Objective& o : objectives) n += o.cells;
  return n;
}

// Two squares of uncovered cells on a covered 20×20 map (Λ* = 50):
// A = [2, 5]² (16 cells, centroid pixel (3.5, 3.5)), B = [12, 14] × [10, 12] (9 cells, centroid
// (13, 11)). Their centroids are 12.1 apart, more than R = 10.
std::vector<double> twoSquares(const Domain& d) {
  std::vector<double> v = test::coveredValues(d);
  fillRect(d, v, 2, 2, 5, 5);
  fillRect(d, v, 12, 10, 14, 12);
  return v;
}

TEST(BlobObjectiveSelector, TwoSeparatedSquaresGiveTwoObjectivesAtTheirCentroids) {
  auto d = test::squareDomain(20, 20, 50.0);
  const CoverageMap map = mapWith(d, twoSquares(*d), 7.0);
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(map, {Vec2(0, 0)}, out);

  const auto& o = s.objectives();
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(s.lastBlobPasses(), 1);  // both centroids fall in their blobs: no erosion
  // Raster order of the components: A (rows from 2) before B (rows from 10).
  EXPECT_EQ(o[0].id, 0);
  EXPECT_DOUBLE_EQ(o[0].position.x(), 4.0);  // xMin + (3.5 + 0.5)·h
  EXPECT_DOUBLE_EQ(o[0].position.y(), 4.0);
  EXPECT_EQ(o[0].cell, (CellIndex{4, 4}));
  EXPECT_EQ(o[0].cells, 16u);
  EXPECT_DOUBLE_EQ(o[0].error, 16 * 2500.0);  // Φ (Λ* − 0)² h² per cell
  EXPECT_DOUBLE_EQ(o[0].born, 7.0);
  EXPECT_EQ(o[1].id, 1);
  EXPECT_DOUBLE_EQ(o[1].position.x(), 13.5);
  EXPECT_DOUBLE_EQ(o[1].position.y(), 11.5);
  EXPECT_EQ(o[1].cell, (CellIndex{13, 11}));
  EXPECT_EQ(o[1].cells, 9u);
  EXPECT_DOUBLE_EQ(o[1].error, 9 * 2500.0);

  EXPECT_EQ(s.ownerOf(2, 2), 0);
  EXPECT_EQ(s.ownerOf(14, 12), 1);
  EXPECT_EQ(s.ownerOf(8, 8), -1);  // covered

  // One agent: the larger error, A.
  ASSERT_EQ(out.size(), 1u);
  ASSERT_TRUE(out[0].point);
  EXPECT_EQ(out[0].objectiveId, 0);
  EXPECT_DOUBLE_EQ(out[0].point->x(), 4.0);
}

TEST(BlobObjectiveSelector, AnObjectiveLiesWhereTheTeamsBodyFits) {
  // A wall at cx = 10 (x ∈ [10, 11)) on a covered 20×20 map, and an uncovered strip
  // cx = 6..9 beside it, the whole height: centroid pixel (7.5, 9.5), so the objective is at
  // (8, 10) in cell (8, 10). A body of radius 1.5 centred in cell 8 (x = 8.5) would touch the
  // wall (1.5 from it): the objective goes to the strip's cell nearest the centroid where it
  // fits, x = 7 (2.5 from the wall), y = 9 (ties with 10, first in raster order).
  auto d = test::squareDomain(20, 20, 50.0);
  test::addWall(*d, 10, 0, 10, 19);
  std::vector<double> v = test::coveredValues(*d);
  fillRect(*d, v, 6, 0, 9, 19);
  const CoverageMap map = mapWith(d, v, 1.0);
  std::vector<ObjectiveAssignment> out;

  BlobObjectiveSelector free{ObjectiveParams{}};
  free.update(map, {Vec2(0, 0)}, out);
  ASSERT_EQ(free.objectives().size(), 1u);
  EXPECT_EQ(free.objectives()[0].cell, (CellIndex{8, 10}));
  EXPECT_EQ(free.objectives()[0].position, Vec2(8.0, 10.0));

  ObjectiveParams p;
  p.bodyRadius = 1.5;
  BlobObjectiveSelector body{p};
  body.update(map, {Vec2(0, 0)}, out);
  ASSERT_EQ(body.objectives().size(), 1u);
  EXPECT_EQ(body.objectives()[0].cell, (CellIndex{7, 9}));
  EXPECT_EQ(body.objectives()[0].position, Vec2(7.5, 9.5));
  EXPECT_EQ(body.objectives()[0].cells, 80u);  // the blob is the same
  EXPECT_EQ(body.ownerOf(7, 9), 0);
  ASSERT_TRUE(out[0].point);
  EXPECT_EQ(*out[0].point, Vec2(7.5, 9.5));
}

TEST(BlobObjectiveSelector, WorldPositionFollowsTheGridOriginAndResolution) {
  // 20×20 cells of h = 0.5 from (−5, 10); cells [2, 5]² uncovered: centroid pixel (3.5, 3.5).
  auto d = std::make_shared<Domain>(Domain::Geometry{-5.0, 5.0, 10.0, 20.0, 0.5});
  d->setTarget(50.0);
  std::vector<double> v = test::coveredValues(*d);
  fillRect(*d, v, 2, 2, 5, 5);
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, v), {}, out);
  ASSERT_EQ(s.objectives().size(), 1u);
  const Objective& o = s.objectives()[0];
  EXPECT_DOUBLE_EQ(o.position.x(), -5.0 + 4.0 * 0.5);
  EXPECT_DOUBLE_EQ(o.position.y(), 10.0 + 4.0 * 0.5);
  EXPECT_DOUBLE_EQ(o.error, 16 * 2500.0 * 0.25);  // h² = 0.25 units² per cell
  EXPECT_TRUE(out.empty());
}

TEST(BlobObjectiveSelector, ToleranceBoundaryCountsAsCovered) {
  // Λ = 40: Λ* − Λ = 10 = 𝔗·Λ*, covered (≤). One cell at Λ = 39 is uncovered.
  auto d = test::squareDomain(10, 10, 50.0);
  std::vector<double> v(d->cellCount(), 40.0);
  v[d->linearIndex(3, 3)] = 39.0;
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, v), {Vec2(9, 9)}, out);
  ASSERT_EQ(s.objectives().size(), 1u);
  EXPECT_EQ(s.objectives()[0].cells, 1u);
  EXPECT_DOUBLE_EQ(s.objectives()[0].error, 11.0 * 11.0);
  EXPECT_DOUBLE_EQ(s.objectives()[0].position.x(), 3.5);
}

TEST(BlobObjectiveSelector, ObjectivesPersistWithTheirIdsAcrossUpdates) {
  auto d = test::squareDomain(20, 20, 50.0);
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, twoSquares(*d), 1.0), {}, out);
  s.update(mapWith(d, twoSquares(*d), 2.0), {}, out);
  EXPECT_EQ(idsOf(s.objectives()), (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(s.objectives()[0].born, 1.0);
  EXPECT_EQ(s.lastBlobPasses(), 0);  // everything uncovered is already in Π
}

TEST(BlobObjectiveSelector, PartlyCoveredObjectiveKeepsItsIdAndPoints) {
  auto d = test::squareDomain(20, 20, 50.0);
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  std::vector<double> v = twoSquares(*d);
  s.update(mapWith(d, v), {}, out);
  v[d->linearIndex(2, 2)] = 50.0;  // a corner of A, not its centroid cell
  s.update(mapWith(d, v), {}, out);
  ASSERT_EQ(idsOf(s.objectives()), (std::vector<int>{0, 1}));
  // π_j is kept whole (the paper releases points only with their objective); the covered
  // corner adds no error.
  EXPECT_EQ(s.objectives()[0].cells, 16u);
  EXPECT_DOUBLE_EQ(s.objectives()[0].error, 15 * 2500.0);
  EXPECT_EQ(s.ownerOf(2, 2), 0);
}

TEST(BlobObjectiveSelector, CoveredObjectiveIsDropped) {
  auto d = test::squareDomain(20, 20, 50.0);
  std::vector<double> v = test::coveredValues(*d);
  fillRect(*d, v, 2, 2, 5, 5);
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, v, 0.0), {}, out);
  ASSERT_EQ(idsOf(s.objectives()), (std::vector<int>{0}));
  ASSERT_EQ(s.objectives()[0].cell, (CellIndex{4, 4}));

  v[d->linearIndex(4, 4)] = 50.0;  // ψ_0's cell becomes covered (lines 1–5)
  s.update(mapWith(d, v, 1.0), {}, out);
  // ψ_0 is gone and its 15 uncovered points, released, form a new blob: centroid pixel
  // (16·3.5 − 4)/15 = 52/15 in both axes, whose cell (3, 3) is in the blob.
  ASSERT_EQ(idsOf(s.objectives()), (std::vector<int>{1}));
  const Objective& o = s.objectives()[0];
  EXPECT_NEAR(o.position.x(), 52.0 / 15.0 + 0.5, 1e-12);
  EXPECT_NEAR(o.position.y(), 52.0 / 15.0 + 0.5, 1e-12);
  EXPECT_EQ(o.cell, (CellIndex{3, 3}));
  EXPECT_EQ(o.cells, 15u);
  EXPECT_DOUBLE_EQ(o.born, 1.0);
  EXPECT_EQ(s.ownerOf(4, 4), -1);
}

TEST(BlobObjectiveSelector, CloseObjectivesAreMergedOnTheNextUpdate) {
  // Squares [2, 4]² and [8, 10] × [2, 4]: centroids (3.5, 3.5) and (9.5, 3.5), 6 apart.
  auto d = test::squareDomain(30, 30, 50.0);
  std::vector<double> v = test::coveredValues(*d);
  fillRect(*d, v, 2, 2, 4, 4);
  fillRect(*d, v, 8, 2, 10, 4);
  const CoverageMap map = mapWith(d, v);

  ObjectiveParams p;
  p.mergeDistance = 10.0;
  BlobObjectiveSelector s{p};
  std::vector<ObjectiveAssignment> out;
  s.update(map, {}, out);
  // Both are born in the same pass: the merge test runs on existing objectives only.
  ASSERT_EQ(idsOf(s.objectives()), (std::vector<int>{0, 1}));

  s.update(map, {}, out);
  // The younger, id 1, is dropped and its points released; being a blob of their own they come
  // back in the same pass as a new objective (id 2): the churn docs/MODEL.md §6 describes.
  EXPECT_EQ(idsOf(s.objectives()), (std::vector<int>{0, 2}));
  EXPECT_DOUBLE_EQ(s.objectives()[0].position.x(), 3.5);
  EXPECT_DOUBLE_EQ(s.objectives()[1].position.x(), 9.5);

  // Farther apart than the merge distance: nothing is dropped.
  p.mergeDistance = 5.0;
  BlobObjectiveSelector far{p};
  far.update(map, {}, out);
  far.update(map, {}, out);
  EXPECT_EQ(idsOf(far.objectives()), (std::vector<int>{0, 1}));
}

TEST(BlobObjectiveSelector, BlobsAcrossTheRowChunksAndAtTheLastCell) {
  // A 23×5 grid: the pass over a row takes 16 cells, then 4, then the last 3 one by one.
  // A = [14, 17] × {1} straddles the first two steps; B = [19, 22] × {4} the last two, and
  // ends at the grid's last cell. Λ = 10 on both: Φ (Λ* − Λ)² h² = 1600 per cell.
  auto d = test::squareDomain(23, 5, 50.0);
  std::vector<double> v = test::coveredValues(*d);
  fillRect(*d, v, 14, 1, 17, 1, 10.0);
  fillRect(*d, v, 19, 4, 22, 4, 10.0);
  const CoverageMap map = mapWith(d, v);
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(map, {}, out);
  const auto& o = s.objectives();
  ASSERT_EQ(idsOf(o), (std::vector<int>{0, 1}));
  // Centroid pixels (15.5, 1) → cell (16, 1) and (20.5, 4) → cell (21, 4).
  EXPECT_DOUBLE_EQ(o[0].position.x(), 16.0);
  EXPECT_DOUBLE_EQ(o[0].position.y(), 1.5);
  EXPECT_EQ(o[0].cell, (CellIndex{16, 1}));
  EXPECT_DOUBLE_EQ(o[1].position.x(), 21.0);
  EXPECT_DOUBLE_EQ(o[1].position.y(), 4.5);
  EXPECT_EQ(o[1].cell, (CellIndex{21, 4}));
  for (const Objective& j : o) {
    EXPECT_EQ(j.cells, 4u);
    EXPECT_DOUBLE_EQ(j.error, 4 * 1600.0);
  }
  EXPECT_EQ(s.ownerOf(13, 1), -1);
  EXPECT_EQ(s.ownerOf(14, 1), 0);
  EXPECT_EQ(s.ownerOf(17, 1), 0);
  EXPECT_EQ(s.ownerOf(18, 4), -1);
  EXPECT_EQ(s.ownerOf(22, 4), 1);

  // The centroids are √34 ≈ 5.8 apart, less than R = 10: B is dropped, its cells (the grid's
  // last ones among them) released, and they come back as id 2 with the same cells and error.
  s.update(map, {}, out);
  ASSERT_EQ(idsOf(o), (std::vector<int>{0, 2}));
  EXPECT_EQ(o[1].cell, (CellIndex{21, 4}));
  EXPECT_EQ(o[1].cells, 4u);
  EXPECT_DOUBLE_EQ(o[0].error, 4 * 1600.0);
  EXPECT_DOUBLE_EQ(o[1].error, 4 * 1600.0);
  EXPECT_EQ(s.ownerOf(19, 4), 1);
  EXPECT_EQ(s.ownerOf(22, 4), 1);
  EXPECT_EQ(s.ownerOf(16, 1), 0);
}

TEST(BlobObjectiveSelector, UShapeIsSplitByErosionIntoObjectivesInsideIt) {
  // Arms [2, 6] × [2, 20] and [19, 23] × [2, 20] (95 cells each), bar [7, 18] × [2, 3] (24).
  // Centroid pixel (12.5, 2150/214 = 10.05): cell (13, 10), not in the U. One erosion removes
  // the bar and leaves the arms' cores [3, 5] × [3, 19] and [20, 22] × [3, 19], centroids (4, 11)
  // and (21, 11), inside.
  auto d = test::squareDomain(26, 24, 50.0);
  std::vector<double> v = test::coveredValues(*d);
  fillRect(*d, v, 2, 2, 6, 20);
  fillRect(*d, v, 19, 2, 23, 20);
  fillRect(*d, v, 7, 2, 18, 3);
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, v), {}, out);

  EXPECT_EQ(s.lastBlobPasses(), 2);
  const auto& o = s.objectives();
  ASSERT_EQ(o.size(), 2u);
  EXPECT_DOUBLE_EQ(o[0].position.x(), 4.5);
  EXPECT_DOUBLE_EQ(o[0].position.y(), 11.5);
  EXPECT_DOUBLE_EQ(o[1].position.x(), 21.5);
  EXPECT_DOUBLE_EQ(o[1].position.y(), 11.5);
  for (std::size_t j = 0; j < o.size(); ++j) {
    EXPECT_EQ(v[d->linearIndex(o[j].cell.cx, o[j].cell.cy)], 0.0) << "ψ_" << j << " off the U";
    EXPECT_EQ(s.ownerOf(o[j].cell.cx, o[j].cell.cy), static_cast<int>(j));
  }
  // Eroded points to the nearest core: each arm whole, bar columns 7–12 left, 13–18 right.
  EXPECT_EQ(o[0].cells, 95u + 12u);
  EXPECT_EQ(o[1].cells, 95u + 12u);
  EXPECT_EQ(s.ownerOf(12, 2), 0);
  EXPECT_EQ(s.ownerOf(13, 3), 1);
}

TEST(BlobObjectiveSelector, BlobTouchingTheBorderTerminatesAndGivesObjectives) {
  // The same U, pushed against the edges of a 23×19 grid: arms [0, 4] × [0, 18] and
  // [18, 22] × [0, 18], bar [5, 17] × [0, 1]. Centroid pixel (11, 1723/216 = 7.98), off the U.
  // With a zero border the edge rows and columns erode like any other: cores [1, 3] × [1, 17]
  // and [19, 21] × [1, 17], centroids (2, 9) and (20, 9). (OpenCV's default border keeps the
  // edge pixels and would give other centroids, after more passes.)
  auto d = test::squareDomain(23, 19, 50.0);
  std::vector<double> v = test::coveredValues(*d);
  fillRect(*d, v, 0, 0, 4, 18);
  fillRect(*d, v, 18, 0, 22, 18);
  fillRect(*d, v, 5, 0, 17, 1);
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, v), {Vec2(-5, -5)}, out);

  EXPECT_EQ(s.lastBlobPasses(), 2);
  const auto& o = s.objectives();
  ASSERT_EQ(o.size(), 2u);
  EXPECT_DOUBLE_EQ(o[0].position.x(), 2.5);
  EXPECT_DOUBLE_EQ(o[0].position.y(), 9.5);
  EXPECT_DOUBLE_EQ(o[1].position.x(), 20.5);
  EXPECT_DOUBLE_EQ(o[1].position.y(), 9.5);
  EXPECT_EQ(totalCells(o), 216u);
  ASSERT_TRUE(out[0].point);
}

TEST(BlobObjectiveSelector, ErodedPointsGoToTheNearestBlob) {
  // Dumbbell: squares [2, 6]² and [15, 19] × [2, 6], a bar [7, 14] × {2} along their bottom.
  // Centroid pixel (10.5, 216/58): cell (11, 4), off the shape. After one erosion: cores
  // [3, 5]² and [16, 18] × [3, 5]; the 58 − 18 = 40 eroded points go to the nearer core: each
  // square's rim to its own, bar columns 7–10 left (nearest core column 5), 11–14 right (16).
  auto d = test::squareDomain(24, 10, 50.0);
  std::vector<double> v = test::coveredValues(*d);
  fillRect(*d, v, 2, 2, 6, 6);
  fillRect(*d, v, 15, 2, 19, 6);
  fillRect(*d, v, 7, 2, 14, 2);
  const std::size_t uncoveredCells = 25 + 25 + 8;
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, v), {}, out);

  const auto& o = s.objectives();
  ASSERT_EQ(o.size(), 2u);
  EXPECT_DOUBLE_EQ(o[0].position.x(), 4.5);
  EXPECT_DOUBLE_EQ(o[1].position.x(), 17.5);
  EXPECT_EQ(o[0].cells, 29u);
  EXPECT_EQ(o[1].cells, 29u);
  EXPECT_EQ(totalCells(o), uncoveredCells);
  EXPECT_DOUBLE_EQ(o[0].error + o[1].error, uncoveredCells * 2500.0);
  EXPECT_EQ(s.ownerOf(2, 6), 0);  // a rim corner
  EXPECT_EQ(s.ownerOf(10, 2), 0);
  EXPECT_EQ(s.ownerOf(11, 2), 1);
  EXPECT_EQ(s.ownerOf(19, 2), 1);
  EXPECT_EQ(s.ownerOf(10, 5), -1);  // covered, never claimed
}

TEST(BlobObjectiveSelector, ErodedPointsFarFromEveryBlobStillGoToTheNearest) {
  // A square [2, 6]² and, 40 cells away, the diagonal pair (45, 10), (46, 9): centroid pixel
  // (45.5, 9.5) → cell (46, 10), off the pair, and one erosion removes both. Their nearest
  // objective point is farther than the first search windows: the search must widen.
  auto d = test::squareDomain(60, 20, 50.0);
  std::vector<double> v = test::coveredValues(*d);
  fillRect(*d, v, 2, 2, 6, 6);
  v[d->linearIndex(45, 10)] = 0.0;
  v[d->linearIndex(46, 9)] = 0.0;
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, v), {}, out);
  ASSERT_EQ(s.objectives().size(), 1u);
  EXPECT_EQ(s.objectives()[0].cells, 25u + 2u);
  EXPECT_EQ(s.ownerOf(45, 10), 0);
  EXPECT_EQ(s.ownerOf(46, 9), 0);
}

TEST(BlobObjectiveSelector, CellsOutsideTheDomainAreNeverBlobs) {
  // Columns 0–4 outside D_x; Λ = 0 everywhere: the blob is columns 5–9, centroid (7, 4.5).
  auto d = test::squareDomain(10, 10, 50.0);
  for (int cy = 0; cy < 10; ++cy) {
    for (int cx = 0; cx < 5; ++cx) d->setInside(cx, cy, false);
  }
  const CoverageMap map = test::paperMap(d);
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(map, {}, out);
  ASSERT_EQ(s.objectives().size(), 1u);
  EXPECT_DOUBLE_EQ(s.objectives()[0].position.x(), 7.5);
  EXPECT_DOUBLE_EQ(s.objectives()[0].position.y(), 5.0);
  EXPECT_EQ(s.objectives()[0].cell, (CellIndex{7, 5}));
  EXPECT_EQ(s.objectives()[0].cells, 50u);
  EXPECT_EQ(s.ownerOf(2, 2), -1);
}

TEST(BlobObjectiveSelector, NothingUncoveredGivesNoPoint) {
  auto d = test::squareDomain(10, 10, 50.0);
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, test::coveredValues(*d)), {Vec2(1, 1), Vec2(50, -3)}, out);
  EXPECT_TRUE(s.objectives().empty());
  ASSERT_EQ(out.size(), 2u);
  for (const ObjectiveAssignment& a : out) {
    EXPECT_FALSE(a.point);
    EXPECT_EQ(a.objectiveId, -1);
  }
}

TEST(BlobObjectiveSelector, NoObjectiveFallsBackToTheNearestUncoveredCell) {
  // Two diagonal cells (5, 6) and (6, 5): centroid pixel (5.5, 5.5) → cell (6, 6), not in the
  // blob; one erosion removes both. No objective: each agent heads for its nearest one.
  auto d = test::squareDomain(12, 12, 50.0);
  std::vector<double> v = test::coveredValues(*d);
  v[d->linearIndex(5, 6)] = 0.0;
  v[d->linearIndex(6, 5)] = 0.0;
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, v), {Vec2(0, 10), Vec2(20, 0)}, out);
  EXPECT_TRUE(s.objectives().empty());
  EXPECT_EQ(s.ownerOf(5, 6), -1);
  ASSERT_EQ(out.size(), 2u);
  ASSERT_TRUE(out[0].point);
  ASSERT_TRUE(out[1].point);
  EXPECT_EQ(*out[0].point, Vec2(5.5, 6.5));
  EXPECT_EQ(*out[1].point, Vec2(6.5, 5.5));
  EXPECT_EQ(out[0].objectiveId, -1);
  EXPECT_EQ(out[1].objectiveId, -1);
}

TEST(BlobObjectiveSelector, AgentsGetObjectivesByTheNamedRule) {
  // Objectives A (error 40000, at (4, 4)) and B (22500, at (13.5, 11.5)); three agents.
  // error_closest: A to agent 1 (on it), B to agent 0 (next to it), then again A to agent 2.
  auto d = test::squareDomain(20, 20, 50.0);
  BlobObjectiveSelector s{ObjectiveParams{}};
  std::vector<ObjectiveAssignment> out;
  s.update(mapWith(d, twoSquares(*d)), {Vec2(13, 11), Vec2(4, 4), Vec2(0, 19)}, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].objectiveId, 1);
  EXPECT_EQ(out[1].objectiveId, 0);
  EXPECT_EQ(out[2].objectiveId, 0);
  ASSERT_TRUE(out[0].point);
  EXPECT_EQ(*out[0].point, Vec2(13.5, 11.5));
}

TEST(BlobObjectiveSelector, RejectsBadParameters) {
  ObjectiveParams p;
  p.tolerance = 1.5;
  EXPECT_THROW(BlobObjectiveSelector{p}, std::invalid_argument);
  p = ObjectiveParams{};
  p.mergeDistance = -1.0;
  EXPECT_THROW(BlobObjectiveSelector{p}, std::invalid_argument);
  p = ObjectiveParams{};
  p.assignment = "closest";
  EXPECT_THROW(BlobObjectiveSelector{p}, std::invalid_argument);
}

// makeObjectiveSelector (ObjectiveSelector.h) builds this class and NearestUncoveredSelector.
TEST(BlobObjectiveSelector, FactoryBuildsTheNamedRules) {
  ObjectiveParams p;
  p.rule = "blobs";
  auto blobs = makeObjectiveSelector(p);
  EXPECT_EQ(blobs->name(), "blobs");
  EXPECT_NE(dynamic_cast<BlobObjectiveSelector*>(blobs.get()), nullptr);
  p.rule = "nearest_uncovered";
  p.assignment = "error_over_distance";
  auto nearest = makeObjectiveSelector(p);
  EXPECT_EQ(nearest->name(), "nearest_uncovered");
  EXPECT_NE(dynamic_cast<NearestUncoveredSelector*>(nearest.get()), nullptr);
}

TEST(BlobObjectiveSelector, FactoryRejectsUnknownRuleOrAssignment) {
  ObjectiveParams p;
  p.rule = "blob";
  try {
    makeObjectiveSelector(p);
    FAIL() << "no exception for rule \"blob\"";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("\"blob\""), std::string::npos) << what;
    EXPECT_NE(what.find("nearest_uncovered"), std::string::npos) << what;
  }
  p.rule = "nearest_uncovered";  // checked even where the rule does not use it
  p.assignment = "closest";
  try {
    makeObjectiveSelector(p);
    FAIL() << "no exception for assignment \"closest\"";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("\"closest\""), std::string::npos) << what;
    EXPECT_NE(what.find("error_over_distance"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace cov
