#include "plot/SeriesCsv.h"
#include "common/SplitFields.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <limits>

namespace amos::reports {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

bool parseNumber(const std::string& s, double* out) {
  if (s.empty() || s == "nan" || s == "NaN" || s == "-nan") {
    *out = kNaN;
    return true;
  }
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') return false;
  *out = v;
  return true;
}

}  // namespace

int CsvTable::index(const std::string& name) const {
  const auto it = col.find(name);
  if (it == col.end()) throw InputError(path + ":1: missing column " + name);
  return it->second;
}

CsvTable readCsv(const std::string& path, const std::vector<std::string>& text_columns) {
  CsvTable t;
  t.path = path;
  const std::string text = readWhole(path);
  bool complete = true;
  std::vector<std::string> lines = splitLines(text, &complete);
  if (lines.empty() || lines[0].empty()) throw InputError(path + ":1: empty file (no header line)");
  if (!complete && lines.size() > 1) {
    t.skipped_partial = path + ":" + std::to_string(lines.size()) + ": last line has no newline (an interrupted write); skipped";
    lines.pop_back();
  } else if (!complete) {
    throw InputError(path + ":1: header line without newline (an interrupted write)");
  }
  t.header = splitFields(lines[0]);
  std::vector<bool> isText(t.header.size(), false);
  for (std::size_t i = 0; i < t.header.size(); ++i) {
    if (t.header[i].empty()) throw InputError(path + ":1: column " + std::to_string(i + 1) + " has an empty name");
    if (t.col.count(t.header[i])) throw InputError(path + ":1: column " + t.header[i] + " appears twice");
    t.col[t.header[i]] = static_cast<int>(i);
    isText[i] = std::find(text_columns.begin(), text_columns.end(), t.header[i]) != text_columns.end();
    if (isText[i]) t.text[t.header[i]];
  }
  for (std::size_t li = 1; li < lines.size(); ++li) {
    const std::string& line = lines[li];
    const std::string where = path + ":" + std::to_string(li + 1);
    if (line.empty()) {
      if (li + 1 == lines.size()) break;
      throw InputError(where + ": empty line");
    }
    const std::vector<std::string> f = splitFields(line);
    if (f.size() != t.header.size())
      throw InputError(where + ": " + std::to_string(f.size()) + " fields, the header has " + std::to_string(t.header.size()));
    std::vector<double> row(f.size(), kNaN);
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (isText[i]) {
        t.text[t.header[i]].push_back(f[i]);
        continue;
      }
      if (!parseNumber(f[i], &row[i])) throw InputError(where + ": column " + t.header[i] + ": '" + f[i] + "' is not a number");
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(static_cast<int>(li + 1));
  }
  return t;
}

}  // namespace amos::reports
