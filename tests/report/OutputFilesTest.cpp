#include <cov/report/OutputFiles.h>
#include <gtest/gtest.h>
#include <helpers/FreshDir.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace cov::report {
namespace {

namespace fs = std::filesystem;

std::string freshDir(const std::string& name) { return test::freshDir("output-files", name); }

// The data lines of a -map.dat (x, y, value), blank lines left out.
std::vector<std::string> mapLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

// A map whose Λ is the cell's column cx (row-major values), some cells outside D_x.
CoverageMap columnMap(std::shared_ptr<Domain> d) {
  CoverageMap m(d, -0.005, 0.0025);
  std::vector<double> v(d->cellCount());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<double>(i % d->sizeX());
  m.setValues(v, 0.0);
  return m;
}

// Up to kSnapshotMaxSide cells a side every cell is a line as it is; 1001 × 10 cells go by
// blocks of ⌈1001/500⌉ = 3: 334 × 4 blocks at the blocks' centres, each the mean of its cells
// inside D_x (cx 0, 1, 2: 1; cx 3, 4, 5: 4), a block with no cell inside NaN, the partial
// last block (cx 999, 1000) the mean of its two cells (999.5).
TEST(OutputFiles, ASnapshotOfALargeGridIsDrawnByBlocks) {
  auto small = std::make_shared<Domain>(Domain::Geometry{0, 500, 0, 2, 1});
  EXPECT_EQ(snapshotBlock(*small), 1);
  const std::string d1 = freshDir("small");
  writeSnapshot(d1, "s", columnMap(small), {}, {}, {});
  const std::vector<std::string> one = mapLines(d1 + "/s-map.dat");
  ASSERT_EQ(one.size(), 1000u);
  EXPECT_EQ(one[0], "0.5 0.5 0");
  EXPECT_EQ(one[501], "1.5 1.5 1");

  auto large = std::make_shared<Domain>(Domain::Geometry{0, 1001, 0, 10, 1});
  for (int cy = 3; cy < 6; ++cy)
    for (int cx = 3; cx < 6; ++cx) large->setInside(cx, cy, false);  // block (1, 1)
  ASSERT_EQ(snapshotBlock(*large), 3);
  const std::string d2 = freshDir("large");
  writeSnapshot(d2, "s", columnMap(large), {}, {}, {});
  const std::vector<std::string> blocks = mapLines(d2 + "/s-map.dat");
  ASSERT_EQ(blocks.size(), 334u * 4u);
  EXPECT_EQ(blocks[0], "1.5 1.5 1");
  EXPECT_EQ(blocks[1], "4.5 1.5 4");
  EXPECT_EQ(blocks[333], "1000.5 1.5 999.5");
  EXPECT_EQ(blocks[334], "1.5 4.5 1");
  EXPECT_EQ(blocks[335], "4.5 4.5 NaN");
}

}  // namespace
}  // namespace cov::report
