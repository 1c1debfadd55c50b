// Private helper of Scenario: the checked reading of one INI text (MRPT's CConfigFileMemory).
#pragma once

#include <mrpt/config/CConfigFileMemory.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cov {

/// An INI text with the overrides applied, read value by value. Every read is strict: the
/// whole value must parse, else ScenarioError names origin, section, key, value (and the
/// override that set it, if one did).
///
/// Values are cleaned before they are parsed: a `#` or `;` that starts the value or follows
/// a blank, outside double quotes, starts a comment; blanks around are dropped; one pair of
/// enclosing double quotes is removed. MRPT itself keeps inline comments (docs/PLATFORM.md).
///
/// MRPT matches sections and keys without regard to case, so this class does too.
class ScenarioIni {
 public:
  /// @throw ScenarioError on a line that is neither a section, a key = value nor a comment,
  ///        on a key given twice in a section, on a malformed override.
  ScenarioIni(const std::string& text, std::string origin,
              const std::vector<std::string>& overrides);

  const std::string& origin() const { return origin_; }

  /// Section names as the file spells them ("" holds keys written before any section).
  std::vector<std::string> sections() const;
  std::vector<std::string> keys(const std::string& section) const;
  bool hasSection(const std::string& section) const;
  bool has(const std::string& section, const std::string& key) const;

  /// The cleaned value; nothing when the key is absent.
  std::optional<std::string> value(const std::string& section, const std::string& key) const;

  // Typed reads: `fallback` when the key is absent, else the parsed value.
  double getDouble(const std::string& section, const std::string& key, double fallback) const;
  long long getInt(const std::string& section, const std::string& key, long long fallback) const;
  std::uint64_t getUint64(const std::string& section, const std::string& key,
                          std::uint64_t fallback) const;
  std::string getString(const std::string& section, const std::string& key,
                        const std::string& fallback) const;
  /// Words separated by blanks or commas.
  std::vector<std::string> getWords(const std::string& section, const std::string& key) const;
  /// Exactly `n` numbers separated by blanks or commas.
  std::vector<double> getNumbers(const std::string& section, const std::string& key,
                                 std::size_t n) const;
  /// Points "x1 y1; x2 y2; ...".
  std::vector<std::pair<double, double>> getPoints(const std::string& section,
                                                   const std::string& key) const;

  /// @throw ScenarioError "<origin>: [section] key = "value": why" (plus the override).
  [[noreturn]] void fail(const std::string& section, const std::string& key,
                         const std::string& why) const;
  /// @throw ScenarioError "<origin>: [section]: why" (plus the override that created it).
  [[noreturn]] void failSection(const std::string& section, const std::string& why) const;
  /// @throw ScenarioError "<origin>: [section] key: why", for a key that is absent.
  [[noreturn]] void failMissing(const std::string& section, const std::string& key,
                                const std::string& why) const;

  /// The override that set a key ("" when the file did).
  std::string overrideOf(const std::string& section, const std::string& key) const;
  /// The first override that names a section the file lacks ("" when none did).
  std::string overrideCreating(const std::string& section) const;

  /// `s` in lower case: how sections and keys are matched (MRPT's rule, see above).
  static std::string lower(const std::string& s);
  /// Removes comments, blanks and one pair of enclosing quotes. @throw on an open quote.
  static std::optional<std::string> clean(const std::string& raw);

 private:
  void scanLines(const std::string& text) const;
  std::string rawValue(const std::string& section, const std::string& key) const;

  std::string origin_;
  mrpt::config::CConfigFileMemory cfg_;
  std::map<std::pair<std::string, std::string>, std::string> overrides_;  // (sec, key) lower
  std::map<std::string, std::string> createdBy_;  // section lower → override
};

}  // namespace cov
