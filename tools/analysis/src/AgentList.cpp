#include <cov/analysis/AgentList.h>
#include <cov/util/CommandLine.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cov::analysis {

std::vector<int> parseAgentList(const std::string& option, const std::string& list) {
  std::vector<int> ids;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const double id = parseNumber(option, item);
    if (id < 0 || id != std::floor(id))
      throw UsageError(option + " \"" + item + "\": not an agent id");
    ids.push_back(static_cast<int>(id));
  }
  return ids;
}

bool isListed(const std::vector<int>& agents, int id) {
  return agents.empty() || std::find(agents.begin(), agents.end(), id) != agents.end();
}

}  // namespace cov::analysis
