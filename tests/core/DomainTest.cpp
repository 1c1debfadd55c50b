#include <cov/core/Domain.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <vector>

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

TEST(Domain, ReadsEveryKindOfPngAsOpenCvReadsItInGrey) {
  // Random pixels of every kind OpenCV writes: libcov's reader gives each cell the grey level
  // cv::imread(IMREAD_GRAYSCALE) gives its pixel (Λ* = 1 + grey over [1, 256]).
  cv::RNG rng(7);
  const auto random = [&](int type, double hi) {
    cv::Mat m(30, 40, type);
    rng.fill(m, cv::RNG::UNIFORM, 0.0, hi);
    return m;
  };
  const cv::Mat grey = random(CV_8UC1, 256.0);
  struct Kind {
    const char* name;
    cv::Mat image;
    std::vector<int> params;
  };
  const std::vector<Kind> kinds{
      {"grey 8", grey, {}},
      {"grey 16", random(CV_16UC1, 65536.0), {}},
      {"grey 1 (bilevel)", grey > 127, {cv::IMWRITE_PNG_BILEVEL, 1}},
      {"colour 8", random(CV_8UC3, 256.0), {}},
      {"colour 8 with alpha", random(CV_8UC4, 256.0), {}},
      {"colour 16", random(CV_16UC3, 65536.0), {}},
  };
  for (const Kind& k : kinds) {
    SCOPED_TRACE(k.name);
    const std::string path = std::string(COV_TEST_TMP_DIR) + "/domain_kind.png";
    ASSERT_TRUE(cv::imwrite(path, k.image, k.params));
    const cv::Mat expected = cv::imread(path, cv::IMREAD_GRAYSCALE);
    ASSERT_EQ(expected.type(), CV_8UC1);
    Domain d(Domain::Geometry{0, 40, 0, 30, 1.0});
    d.loadTargetPng(path, 1.0, 256.0);
    int differ = 0;
    for (int cy = 0; cy < 30; ++cy)
      for (int cx = 0; cx < 40; ++cx) {
        const double level = d.target(d.linearIndex(cx, cy)) - 1.0;
        ASSERT_NEAR(level, std::round(level), 1e-9);
        differ += std::lround(level) != expected.at<std::uint8_t>(29 - cy, cx);
      }
    EXPECT_EQ(differ, 0) << "of 1200 pixels";
  }
}

TEST(Domain, AFileThatIsNotAWholePngIsRefusedNamingIt) {
  const std::string dir = std::string(COV_TEST_TMP_DIR);
  std::ofstream(dir + "/domain_text.png") << "not a PNG\n";
  std::vector<std::uint8_t> bytes;
  ASSERT_TRUE(cv::imencode(".png", cv::Mat(30, 40, CV_8UC1, cv::Scalar(90)), bytes));
  const auto write = [&](const std::string& name, std::size_t n) {
    std::ofstream(dir + name, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(n));
  };
  write("/domain_whole.png", bytes.size());
  write("/domain_cut.png", bytes.size() / 2);
  Domain d(Domain::Geometry{0, 40, 0, 30, 1.0});
  d.loadTargetPng(dir + "/domain_whole.png", 1.0, 256.0);  // the whole file reads
  EXPECT_DOUBLE_EQ(d.target(0), 91.0);
  for (const char* name : {"/domain_text.png", "/domain_cut.png", "/domain_none.png"}) {
    try {
      d.loadTargetPng(dir + name, 1.0, 256.0);
      ADD_FAILURE() << name << " was read";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "Domain: cannot read image '" + dir + name + "'");
    }
  }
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
