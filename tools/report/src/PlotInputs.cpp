#include "PlotInputs.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "Gnuplot.h"

namespace cov::report::plot {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\"");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\"");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(trim(field));
  return out;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

std::string readCsv(const std::string& dir, const std::string& file,
                    const std::vector<std::string>& required, bool needRows, CsvTable& table) {
  const std::string path = joinPath(dir, file);
  std::ifstream in(path);
  if (!in) return "missing input file '" + path + "'";
  std::string line;
  while (std::getline(in, line) && trim(line).empty()) {
  }
  if (trim(line).empty()) return "input file '" + path + "' is empty";
  table.header = splitCsv(line);
  for (const auto& name : required)
    if (table.column(name) < 0)
      return "input file '" + path + "': header \"" + trim(line) + "\" lacks column \"" + name +
             "\"";
  while (std::getline(in, line))
    if (!trim(line).empty()) table.rows.push_back(splitCsv(line));
  if (needRows && table.rows.empty()) return "input file '" + path + "' has no data rows";
  return "";
}

std::string checkMapFile(const std::string& dir, const std::string& file) {
  const std::string path = joinPath(dir, file);
  std::ifstream in(path);
  if (!in) return "missing input file '" + path + "'";
  std::string line;
  while (std::getline(in, line)) {
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::istringstream ss(t);
    std::string a, b, c;
    if (!(ss >> a >> b >> c))
      return "input file '" + path + "': expected records \"x y lambda\", got \"" + t + "\"";
    return "";
  }
  return "input file '" + path + "' has no data rows";
}

}  // namespace cov::report::plot
