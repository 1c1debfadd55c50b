#include <cov/action/ActionShape.h>

namespace cov {

namespace {
template <class Shape>
std::unique_ptr<ActionShape> make() {
  return std::make_unique<Shape>();
}
}  // namespace

const Registry<ShapeMaker>& actionShapes() {
  static const Registry<ShapeMaker> shapes(
      "shape",
      {{QuadraticShape::kName, "σ = 3(1 − ρ²)² over the footprint, eq. (19)", make<QuadraticShape>},
       {DiskShape::kName, "σ = 1 over the footprint (a lawn mower)", make<DiskShape>}});
  return shapes;
}

std::unique_ptr<ActionShape> makeActionShape(const std::string& name) {
  return actionShapes().at(name).make();
}

}  // namespace cov
