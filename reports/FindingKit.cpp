// The rules' shared helpers (reports/FindingKit.h).
#include "reports/FindingKit.h"

#include <algorithm>
#include <cmath>

#include "plot/Gnuplot.h"
#include "records/JsonFields.h"
#include "reports/SectionKit.h"

namespace amos::reports::findings {

namespace {
// The ranks of v, 1-based; tied values share their mean rank.
std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> idx(v.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[idx[k]] = (static_cast<double>(i + j) / 2) + 1;
    i = j + 1;
  }
  return r;
}
}  // namespace

double param(const json& rule, const char* k, double fallback) {
  const double v = records::numberOr(rule, k);
  return std::isfinite(v) ? v : fallback;
}
std::string text(const json& rule, const char* k, const std::string& fallback) {
  return rule.contains(k) && rule[k].is_string() ? rule[k].get<std::string>() : fallback;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 3 || x.size() != y.size()) return kNaN;
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const Stat sx = stat(rx), sy = stat(ry);
  if (!(sx.sd > 0) || !(sy.sd > 0)) return kNaN;
  double c = 0;
  for (std::size_t i = 0; i < rx.size(); ++i) c += (rx[i] - sx.mean) * (ry[i] - sy.mean);
  return c / (static_cast<double>(rx.size() - 1) * sx.sd * sy.sd);
}

std::string quick(const Inputs& in, const std::string& experiment) {
  return quickRun(in, experiment) ? "; quick run, not the study's protocol" : "";
}
const char* verdict(bool agrees) { return agrees ? kAgrees : kDeparts; }
Finding notRun(Finding f, const std::string& what) {
  f.verdict = kNotRun;
  f.model = "not among these inputs (" + what + ")";
  f.n = "–";
  return f;
}
Finding tooFew(Finding f, const std::string& what, const std::string& n) {
  f.verdict = kTooFew;
  f.model = what;
  f.n = n;
  return f;
}
std::string withUnit(const Stat& st, const char* fmt, const std::string& unit) {
  if (st.n == 0 || !std::isfinite(st.mean)) return "–";
  return num(st.mean, fmt) + (std::isfinite(st.sd) ? " ± " + num(st.sd, fmt) + " " + unit : " " + unit + " (n = 1)");
}
std::string cm(double h_m) { return heightCm(h_m) + " cm"; }

double highest(const HeatmapCells& hc, const std::string& cfg, const std::string& gait) {
  double best = kNaN;
  if (!hc.by.count(cfg)) return best;
  for (const auto& [k, c] : hc.by.at(cfg))
    if (k.second == gait && 2 * c.ok > c.n && !(best >= k.first)) best = k.first;
  return best;
}
std::string heatN(const HeatmapCells& hc) {
  std::vector<int> ns;
  for (const auto& [cfg, cells] : hc.by)
    for (const auto& [k, c] : cells) ns.push_back(c.n);
  return nText(ns, "trial", "cell");
}

}  // namespace amos::reports::findings
