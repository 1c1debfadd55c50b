// A fresh, empty folder per test under the test executable's scratch folder (the compile
// definition COV_TEST_TMP_DIR), so that a file left by another test can never make one pass.
#pragma once

#include <filesystem>
#include <string>

namespace cov::test {

/// COV_TEST_TMP_DIR/area/name, emptied and made.
inline std::string freshDir(const std::string& area, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(COV_TEST_TMP_DIR) / area / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace cov::test
