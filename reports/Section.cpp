// Cell formatting shared by every section and the two table renderings.
#include "reports/Section.h"

#include <cmath>

#include "plot/Gnuplot.h"

namespace amos::reports {

Stat stat(const std::vector<double>& v) { return records::stats(v); }
std::string pm(const Stat& s, const char* fmt) {
  if (s.n == 0 || !std::isfinite(s.mean)) return "–";
  return num(s.mean, fmt) + (std::isfinite(s.sd) ? " ± " + num(s.sd, fmt) : " (n = 1)");
}

std::string html(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string mdCell(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

std::string Table::md() const {
  std::string s = "|";
  for (const auto& h : header) s += " " + mdCell(h) + " |";
  s += "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) s += i ? "---:|" : "---|";
  s += "\n";
  for (const auto& r : rows) {
    s += "|";
    for (const auto& c : r) s += " " + mdCell(c) + " |";
    s += "\n";
  }
  return s;
}
std::string Table::htmlTable() const {
  std::string s = "<table>\n<tr>";
  for (const auto& h : header) s += "<th>" + html(h) + "</th>";
  s += "</tr>\n";
  for (const auto& r : rows) {
    s += "<tr>";
    for (const auto& c : r) s += "<td>" + html(c) + "</td>";
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

}  // namespace amos::reports
