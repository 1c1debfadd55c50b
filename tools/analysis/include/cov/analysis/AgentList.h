#pragma once

#include <string>
#include <vector>

namespace cov::analysis {

/// The agents a picture of the team draws (--agents I,J,... of cov-analyze and cov-view).
/// @throw UsageError naming `option` and the item that is not a whole number >= 0
std::vector<int> parseAgentList(const std::string& option, const std::string& list);

/// Whether agent `id` is drawn: it is listed, or the list is empty (all).
bool isListed(const std::vector<int>& agents, int id);

}  // namespace cov::analysis
