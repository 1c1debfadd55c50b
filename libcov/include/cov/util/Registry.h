// The strategies a scenario chooses by name (action shapes, power laws, objective rules,
// assignments): each factory keeps a Registry beside it, and the scenario parser (its errors
// list the valid names), the factory and the programs' --help all read that one list.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cov {

/// Names joined by `separator`: {"a", "b"}, " or " → "a or b".
inline std::string joinNames(const std::vector<std::string>& names, const std::string& separator) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

/// One strategy: the name a scenario gives it, one line saying what it is, and what makes it
/// (a factory function, or the value that stands for it).
template <class Maker>
struct Strategy {
  std::string name;
  std::string description;
  Maker make;
};

/// The strategies of one kind, in the order help texts list them.
template <class Maker>
class Registry {
 public:
  /// @param kind what a strategy is, for messages ("shape", "power law")
  Registry(std::string kind, std::vector<Strategy<Maker>> strategies)
      : kind_(std::move(kind)), strategies_(std::move(strategies)) {}

  const std::string& kind() const { return kind_; }
  const std::vector<Strategy<Maker>>& strategies() const { return strategies_; }

  /// The strategy named `name` (exact spelling), or null.
  const Strategy<Maker>* find(const std::string& name) const {
    for (const Strategy<Maker>& s : strategies_)
      if (s.name == name) return &s;
    return nullptr;
  }
  /// The same. @throw std::invalid_argument `unknown KIND "NAME" (known: a, b)`.
  const Strategy<Maker>& at(const std::string& name) const {
    if (const Strategy<Maker>* s = find(name)) return *s;
    throw std::invalid_argument("unknown " + kind_ + " \"" + name +
                                "\" (known: " + namesText(", ") + ")");
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Strategy<Maker>& s : strategies_) out.push_back(s.name);
    return out;
  }
  /// The names joined by `separator`: "quadratic or disk".
  std::string namesText(const std::string& separator) const {
    return joinNames(names(), separator);
  }
  /// The length of the longest name.
  std::size_t nameWidth() const {
    std::size_t width = 0;
    for (const Strategy<Maker>& s : strategies_) width = std::max(width, s.name.size());
    return width;
  }
  /// One line per strategy, the descriptions in a column after names padded to `width`
  /// (at least nameWidth()): "    quadratic  σ = ...\n".
  std::string help(std::size_t width = 0) const {
    width = std::max(width, nameWidth());
    std::string out;
    for (const Strategy<Maker>& s : strategies_)
      out += "    " + s.name + std::string(width + 2 - s.name.size(), ' ') + s.description + "\n";
    return out;
  }

 private:
  std::string kind_;
  std::vector<Strategy<Maker>> strategies_;
};

}  // namespace cov
