#include <cov/action/ActionShape.h>

#include <stdexcept>

namespace cov {

std::unique_ptr<ActionShape> makeActionShape(const std::string& name) {
  if (name == "quadratic") return std::make_unique<QuadraticShape>();
  if (name == "disk") return std::make_unique<DiskShape>();
  throw std::invalid_argument("makeActionShape(): unknown shape \"" + name +
                              "\" (known: quadratic, disk)");
}

}  // namespace cov
