#include <cov/core/Domain.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

namespace cov {
namespace {

TEST(Domain, GeometryAndCellCentres) {
  Domain d(Domain::Geometry{-5.0, 5.0, 0.0, 4.0, 0.5});
  EXPECT_EQ(d.sizeX(), 20);
  EXPECT_EQ(d.sizeY(), 8);
  EXPECT_DOUBLE_EQ(d.cellArea(), 0.25);
  EXPECT_DOUBLE_EQ(d.cellCentre(0, 0).x(), -4.75);
  EXPECT_DOUBLE_EQ(d.cellCentre(3, 2).y(), 1.25);
  EXPECT_EQ(d.linearIndex(3, 2), 3u + 2u * 20u);
  EXPECT_DOUBLE_EQ(d.phiIntegral(), 10.0 * 4.0);
}

TEST(Domain, CellAtRejectsPointsOffTheGridOnEverySide) {
  Domain d(Domain::Geometry{0.0, 10.0, 0.0, 10.0, 1.0});
  ASSERT_TRUE(d.cellAt({0.2, 9.9}).has_value());
  EXPECT_EQ(*d.cellAt({0.2, 9.9}), (CellIndex{0, 9}));
  EXPECT_FALSE(d.cellAt({-0.5, 5.0}));  // MRPT's x2idx would truncate this to cell 0
  EXPECT_FALSE(d.cellAt({5.0, -0.01}));
  EXPECT_FALSE(d.cellAt({10.0, 5.0}));
  EXPECT_FALSE(d.cellAt({5.0, 10.5}));
}

TEST(Domain, RejectsBadFieldsAndGeometry) {
  EXPECT_THROW(Domain(Domain::Geometry{0, 10, 0, 10, 0.0}), std::invalid_argument);
  EXPECT_THROW(Domain(Domain::Geometry{0, 0, 0, 10, 1.0}), std::invalid_argument);
  Domain d(Domain::Geometry{0, 10, 0, 10, 1.0});
  EXPECT_THROW(d.setPhi(0.0), std::invalid_argument);
  EXPECT_THROW(d.setPhi(1.5), std::invalid_argument);
  EXPECT_THROW(d.setTarget(-1.0), std::invalid_argument);
  EXPECT_THROW(d.loadPhiPng("/nonexistent.png", 0.1, 1.0), std::runtime_error);
}

TEST(Domain, SettingACellOffTheGridThrowsNamingTheCallAndTheCell) {
  // 3 × 2 cells: cx in [0, 3), cy in [0, 2); one step past each edge is refused, and nothing
  // is written (every cell stays inside and free).
  Domain d(Domain::Geometry{0, 3, 0, 2, 1.0});
  for (const CellIndex c : {CellIndex{-1, 0}, CellIndex{3, 0}, CellIndex{0, -1}, CellIndex{0, 2}}) {
    EXPECT_THROW(d.setInside(c.cx, c.cy, false), std::out_of_range) << c.cx << ", " << c.cy;
    EXPECT_THROW(d.setOccupied(c.cx, c.cy, true), std::out_of_range) << c.cx << ", " << c.cy;
  }
  EXPECT_EQ(d.insideCount(), 6u);
  EXPECT_FALSE(d.hasObstacles());
  try {
    d.setOccupied(3, 1, true);
    ADD_FAILURE() << "no throw";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "Domain::setOccupied(): cell (3, 1) is off the 3x2 grid");
  }
  try {
    d.setInside(0, 2, true);
    ADD_FAILURE() << "no throw";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "Domain::setInside(): cell (0, 2) is off the 3x2 grid");
  }
}

TEST(Domain, MaskAndFieldsFromPngsWithTheTopRowAtHighY) {
  // 4×2 image: top row black-white-black-white, bottom row all white.
  cv::Mat img(2, 4, CV_8U, cv::Scalar(255));
  img.at<std::uint8_t>(0, 0) = 0;
  img.at<std::uint8_t>(0, 2) = 0;
  const std::string path = std::string(COV_TEST_TMP_DIR) + "/domain_mask.png";
  ASSERT_TRUE(cv::imwrite(path, img));
  Domain d(Domain::Geometry{0, 4, 0, 2, 1.0});
  d.loadMaskPng(path);
  EXPECT_FALSE(d.inside(0, 1));  // image row 0 is the top of the domain: cy = 1
  EXPECT_TRUE(d.inside(1, 1));
  EXPECT_FALSE(d.inside(2, 1));
  EXPECT_TRUE(d.inside(0, 0));
  EXPECT_EQ(d.insideCount(), 6u);
  d.loadTargetPng(path, 20.0, 100.0);
  EXPECT_DOUBLE_EQ(d.target(d.linearIndex(0, 1)), 20.0);
  EXPECT_DOUBLE_EQ(d.target(d.linearIndex(1, 1)), 100.0);
  // ∫Φ Λ*² over the 6 inside cells, all at Λ* = 100.
  EXPECT_DOUBLE_EQ(d.uncoveredError(), 6 * 1e4);
}

TEST(Domain, ObstaclesLeaveDxAndAreKeptApartFromTheMask) {
  // 4×2 image, one pixel a cell: the top row's first pixel black (occupied), the rest white.
  cv::Mat img(2, 4, CV_8U, cv::Scalar(255));
  img.at<std::uint8_t>(0, 0) = 0;
  const std::string path = std::string(COV_TEST_TMP_DIR) + "/domain_obstacles.png";
  ASSERT_TRUE(cv::imwrite(path, img));
  Domain d(Domain::Geometry{0, 4, 0, 2, 1.0});
  EXPECT_FALSE(d.hasObstacles());
  d.setInside(3, 0, false);  // masked out, free: not covered, may be driven over
  d.loadObstaclesPng(path);
  EXPECT_TRUE(d.hasObstacles());
  EXPECT_EQ(d.occupiedCount(), 1u);
  EXPECT_TRUE(d.occupied(0, 1));  // image row 0 is the top: cy = 1
  EXPECT_FALSE(d.inside(0, 1));
  EXPECT_FALSE(d.occupied(3, 0));
  EXPECT_FALSE(d.inside(3, 0));
  EXPECT_EQ(d.insideCount(), 6u);
  EXPECT_DOUBLE_EQ(d.phiIntegral(), 6.0);
  // An occupied cell stays out of D_x whatever the mask says.
  d.setInside(0, 1, true);
  EXPECT_FALSE(d.inside(0, 1));
  EXPECT_FALSE(d.occupied(-1, 0));  // off the grid: not occupied

  Domain other(Domain::Geometry{0, 8, 0, 2, 1.0});  // 8×2 cells: the 4×2 image is refused
  EXPECT_THROW(other.loadObstaclesPng(path), std::invalid_argument);
}

}  // namespace
}  // namespace cov
