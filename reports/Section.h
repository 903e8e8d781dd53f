// What a report section is: its tables, figures, remarks and files, as the pages
// (reports/Pages) write them; and the formatting of the cells (mean ± SD, HTML, Markdown)
// that every section shares.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "records/Stats.h"

namespace amos::reports {

inline const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Statistics: mean and sample standard deviation (n - 1), SD NaN for n < 2 (records/Stats.h).
using Stat = records::Stats;
Stat stat(const std::vector<double>& v);
// "mean ± SD" in FMT, "mean (n = 1)" without an SD, "–" without values.
std::string pm(const Stat& s, const char* fmt);
std::string html(const std::string& s);    // HTML-escaped
std::string mdCell(const std::string& s);  // '|' escaped for a Markdown cell

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string md() const;         // a Markdown table
  std::string htmlTable() const;  // an HTML <table>
};

struct Figure {
  std::string id, title, caption;
  int width_px = 0;  // layout width (kSingleColumnPx, kDoubleColumnPx): the HTML shows the PNG at it
};

struct Section {
  std::string id, title, sentence;
  std::string notice;  // non-empty: skipped, with this reason
  std::vector<Figure> figures;
  std::vector<Table> tables;
  std::vector<std::string> table_notes;  // a sentence before each table (by index; "" or missing: none)
  std::vector<std::pair<std::string, std::string>> files;  // (label, relative path)
  std::vector<std::string> remarks;                        // extra sentences (e.g. notices inside a made section)
  std::vector<std::pair<std::string, std::string>> animations;  // (title, relative path of a GIF)
};

}  // namespace amos::reports
