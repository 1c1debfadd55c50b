#include "scenario/ScenarioIni.h"

#include <cov/scenario/Scenario.h>
#include <cov/util/Numbers.h>

#include <algorithm>
#include <cctype>
#include <sstream>

namespace cov {
namespace {

bool isBlank(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::string trim(const std::string& s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && isBlank(s[b])) ++b;
  while (e > b && isBlank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> splitWords(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (isBlank(c) || c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

}  // namespace

ScenarioIni::ScenarioIni(const std::string& text, std::string origin,
                         const std::vector<std::string>& overrides)
    : origin_(std::move(origin)) {
  scanLines(text);
  try {
    cfg_.setContent(text);
  } catch (const std::exception& e) {
    // MRPT's preprocessor (${VAR}, @define, $eval{}) throws on its own errors.
    throw ScenarioError(origin_ + ": " + e.what());
  }
  for (const std::string& o : overrides) {
    const auto bad = [&](const std::string& why) {
      throw ScenarioError(origin_ + ": override \"" + o + "\": " + why +
                          " (expected section.key=value)");
    };
    const std::size_t eq = o.find('=');
    if (eq == std::string::npos) bad("no '='");
    const std::string lhs = o.substr(0, eq);
    const std::size_t dot = lhs.find('.');
    if (dot == std::string::npos) bad("no '.' between section and key");
    const std::string sec = trim(lhs.substr(0, dot));
    const std::string key = trim(lhs.substr(dot + 1));
    if (sec.empty()) bad("empty section");
    if (key.empty()) bad("empty key");
    if (std::any_of(sec.begin(), sec.end(), [](char c) { return c == '[' || c == ']'; }) ||
        std::any_of(key.begin(), key.end(), isBlank)) {
      bad("malformed section or key");
    }
    if (!hasSection(sec)) createdBy_.emplace(lower(sec), o);
    overrides_[{lower(sec), lower(key)}] = o;
    cfg_.write(sec, key, o.substr(eq + 1));
  }
}

std::string ScenarioIni::lower(const std::string& s) {
  std::string out = s;
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// MRPT skips a line it does not understand and keeps the last of two equal keys without a
// word; both hide typos, so they are refused here, before MRPT reads the text.
void ScenarioIni::scanLines(const std::string& text) const {
  std::istringstream in(text);
  std::string line;
  std::string section;
  std::map<std::pair<std::string, std::string>, int> seen;
  bool continued = false;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string t = trim(line);
    const bool wasContinued = continued;
    continued = !t.empty() && t.back() == '\\';
    if (wasContinued || t.empty() || t[0] == '#' || t[0] == ';' || t[0] == '@') continue;
    const std::string where = origin_ + ": line " + std::to_string(n) + " \"" + t + "\": ";
    if (t[0] == '[') {
      if (t.back() != ']' || trim(t.substr(1, t.size() - 2)).empty()) {
        throw ScenarioError(where + "malformed section header (expected [name])");
      }
      section = lower(trim(t.substr(1, t.size() - 2)));
      continue;
    }
    const std::size_t eq = t.find('=');
    if (eq == std::string::npos || trim(t.substr(0, eq)).empty()) {
      throw ScenarioError(where + "neither [section], key = value nor a comment");
    }
    const auto id = std::make_pair(section, lower(trim(t.substr(0, eq))));
    const auto [it, fresh] = seen.emplace(id, n);
    if (!fresh) {
      throw ScenarioError(where + "[" + section + "] " + id.second + " is given twice (lines " +
                          std::to_string(it->second) + " and " + std::to_string(n) + ")");
    }
  }
}

std::vector<std::string> ScenarioIni::sections() const {
  std::vector<std::string> s;
  cfg_.getAllSections(s);
  return s;
}

std::vector<std::string> ScenarioIni::keys(const std::string& section) const {
  std::vector<std::string> k;
  cfg_.getAllKeys(section, k);
  return k;
}

bool ScenarioIni::hasSection(const std::string& section) const {
  const std::string l = lower(section);
  const auto all = sections();
  return std::any_of(all.begin(), all.end(), [&](const std::string& s) { return lower(s) == l; });
}

bool ScenarioIni::has(const std::string& section, const std::string& key) const {
  return hasSection(section) && cfg_.keyExists(section, key);
}

std::string ScenarioIni::rawValue(const std::string& section, const std::string& key) const {
  return cfg_.read_string(section, key, "", false);
}

std::optional<std::string> ScenarioIni::clean(const std::string& raw) {
  bool quoted = false;
  std::size_t end = raw.size();
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const char c = raw[i];
    if (c == '"') {
      quoted = !quoted;
    } else if (!quoted && (c == '#' || c == ';') && (i == 0 || isBlank(raw[i - 1]))) {
      end = i;
      break;
    }
  }
  if (quoted) return std::nullopt;
  std::string v = trim(raw.substr(0, end));
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"' && v.find('"', 1) == v.size() - 1) {
    v = trim(v.substr(1, v.size() - 2));
  }
  return v;
}

std::optional<std::string> ScenarioIni::value(const std::string& section,
                                              const std::string& key) const {
  if (!has(section, key)) return std::nullopt;
  const std::string raw = rawValue(section, key);
  const auto v = clean(raw);
  if (!v) {
    std::string msg =
        origin_ + ": [" + section + "] " + key + " = " + trim(raw) + ": unbalanced double quote";
    const std::string o = overrideOf(section, key);
    if (!o.empty()) msg += " (set by override \"" + o + "\")";
    throw ScenarioError(msg);
  }
  return v;
}

double ScenarioIni::getDouble(const std::string& section, const std::string& key,
                              double fallback) const {
  const auto v = value(section, key);
  if (!v) return fallback;
  const auto d = numberFromText(*v);
  if (!d) fail(section, key, "must be a number");
  return *d;
}

long long ScenarioIni::getInt(const std::string& section, const std::string& key,
                              long long fallback) const {
  const auto v = value(section, key);
  if (!v) return fallback;
  const auto i = integerFromText<long long>(*v);
  if (!i) fail(section, key, "must be an integer");
  return *i;
}

std::uint64_t ScenarioIni::getUint64(const std::string& section, const std::string& key,
                                     std::uint64_t fallback) const {
  const auto v = value(section, key);
  if (!v) return fallback;
  const auto u = integerFromText<std::uint64_t>(*v);
  if (!u) fail(section, key, "must be an integer >= 0");
  return *u;
}

std::string ScenarioIni::getString(const std::string& section, const std::string& key,
                                   const std::string& fallback) const {
  const auto v = value(section, key);
  return v ? *v : fallback;
}

std::vector<std::string> ScenarioIni::getWords(const std::string& section,
                                               const std::string& key) const {
  const auto v = value(section, key);
  return v ? splitWords(*v) : std::vector<std::string>{};
}

std::vector<double> ScenarioIni::getNumbers(const std::string& section, const std::string& key,
                                            std::size_t n) const {
  std::vector<double> out;
  for (const std::string& w : getWords(section, key)) {
    const auto d = numberFromText(w);
    if (!d) fail(section, key, "\"" + w + "\" is not a number");
    out.push_back(*d);
  }
  if (out.size() != n) fail(section, key, "must be " + std::to_string(n) + " numbers");
  return out;
}

std::vector<std::pair<double, double>> ScenarioIni::getPoints(const std::string& section,
                                                              const std::string& key) const {
  std::vector<std::pair<double, double>> out;
  const std::string v = getString(section, key, "");
  std::istringstream in(v);
  std::string item;
  while (std::getline(in, item, ';')) {
    if (trim(item).empty()) continue;
    const auto w = splitWords(item);
    std::optional<double> x;
    std::optional<double> y;
    if (w.size() == 2) {
      x = numberFromText(w[0]);
      y = numberFromText(w[1]);
    }
    if (!x || !y) {
      fail(section, key,
           "point " + std::to_string(out.size() + 1) + " \"" + trim(item) +
               "\" must be two numbers \"x y\" (points separated by ';')");
    }
    out.emplace_back(*x, *y);
  }
  return out;
}

std::string ScenarioIni::overrideOf(const std::string& section, const std::string& key) const {
  const auto it = overrides_.find({lower(section), lower(key)});
  return it == overrides_.end() ? std::string{} : it->second;
}

std::string ScenarioIni::overrideCreating(const std::string& section) const {
  const auto it = createdBy_.find(lower(section));
  return it == createdBy_.end() ? std::string{} : it->second;
}

void ScenarioIni::fail(const std::string& section, const std::string& key,
                       const std::string& why) const {
  std::string v;
  try {
    v = value(section, key).value_or("");
  } catch (const ScenarioError&) {
    v = trim(rawValue(section, key));
  }
  std::string msg = origin_ + ": [" + section + "] " + key + " = \"" + v + "\": " + why;
  const std::string o = overrideOf(section, key);
  if (!o.empty()) msg += " (set by override \"" + o + "\")";
  throw ScenarioError(msg);
}

void ScenarioIni::failSection(const std::string& section, const std::string& why) const {
  std::string msg = origin_ + ": [" + section + "]: " + why;
  const std::string o = overrideCreating(section);
  if (!o.empty()) msg += " (created by override \"" + o + "\")";
  throw ScenarioError(msg);
}

void ScenarioIni::failMissing(const std::string& section, const std::string& key,
                              const std::string& why) const {
  throw ScenarioError(origin_ + ": [" + section + "] " + key + ": " + why);
}

}  // namespace cov
