// A trial's time series and the other CSV files amos writes (timeseries.csv, learning.csv,
// tables), read into numeric columns with file:line errors.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "plot/InputFile.h"

namespace amos::reports {

// A CSV file with a header line. Numeric columns hold NaN for empty or nan fields;
// columns named in `text` keep their strings. A last line without its newline (a run that
// was killed mid-write) is skipped with a notice.
struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::map<std::string, int> col;
  std::vector<std::vector<double>> rows;
  std::map<std::string, std::vector<std::string>> text;  // text column -> one value per row
  std::vector<int> lines;                                // source line of each row
  std::string skipped_partial;                           // notice, empty if none

  bool has(const std::string& name) const { return col.count(name) > 0; }
  int index(const std::string& name) const;  // throws InputError naming the file
  double at(std::size_t row, const std::string& name) const { return rows[row][index(name)]; }
};
CsvTable readCsv(const std::string& path, const std::vector<std::string>& text_columns = {});

}  // namespace amos::reports
