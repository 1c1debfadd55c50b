#pragma once

// The checks of a figure's input files, made before gnuplot runs: gnuplot only warns about
// a column name it cannot find and then draws an empty curve, so the check is done here,
// where it can name the file and the column. Internal to cov::report.

#include <string>
#include <vector>

namespace cov::report::plot {

/// A CSV file's header and rows, fields trimmed of blanks and quotes.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  /// The index of the column `name`, -1 when there is none.
  int column(const std::string& name) const;
};

/// Reads `<dir>/<file>` into `table` and checks that its header holds `required` (and, with
/// `needRows`, that a data row follows). @return an empty string when all is well, else what
/// is wrong, naming the file and the column
std::string readCsv(const std::string& dir, const std::string& file,
                    const std::vector<std::string>& required, bool needRows, CsvTable& table);

/// The map is whitespace-separated "x y lambda", read by gnuplot: checks only that it exists
/// and that its first record has three fields. @return as readCsv
std::string checkMapFile(const std::string& dir, const std::string& file);

}  // namespace cov::report::plot
