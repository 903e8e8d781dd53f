#include "bridge/RobotLog.h"
#include "common/PartialLine.h"
#include "common/ReadFile.h"
#include "common/SplitFields.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace amos::bridge {
namespace {

double parseNumber(const std::string& s, const std::string& where, const std::string& col, bool allow_nan) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end == s.c_str() || *end != '\0' || errno == ERANGE)
    throw std::runtime_error(where + ": column " + col + ": '" + s + "' is not a number");
  if (std::isnan(v) && !allow_nan) throw std::runtime_error(where + ": column " + col + ": NaN");
  if (std::isinf(v)) throw std::runtime_error(where + ": column " + col + ": infinite");
  return v;
}

}  // namespace

RobotLog readRobotLog(const std::string& path, const bridge::SerialConfig& cfg) {
  std::string text = readFileLimited(path, kLineFileLimit);
  // A last record without its newline is what a crash of the logger leaves: skipped (and
  // reported by the caller), as amos run and amos report skip a partial last line. A
  // header without its newline is still read (nothing else to go on).
  const long partial = dropPartialLastLine(text);
  std::istringstream in(std::move(text));
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ":1: empty file (no header)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.empty()) throw std::runtime_error(path + ":1: empty header line");
  const std::vector<std::string> header = splitFields(line);
  std::map<std::string, int> col;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i].empty()) throw std::runtime_error(path + ":1: column " + std::to_string(i + 1) + " has an empty name");
    if (col.count(header[i])) throw std::runtime_error(path + ":1: column " + header[i] + " appears twice");
    col[header[i]] = static_cast<int>(i);
  }
  auto need = [&](const std::string& name) {
    const auto it = col.find(name);
    if (it == col.end()) throw std::runtime_error(path + ":1: missing column " + name + " (not an amos robot log?)");
    return it->second;
  };
  const int ct = need("t_s"), cc = need("cycle"), cf = need("fresh"), cr = need("current_raw"), ca = need("current_a");
  std::array<int, kMotors> cm{}, cq{};
  int nq = 0;
  for (int m = 0; m < kMotors; ++m) {
    cm[m] = need("cmd_" + motorName(m));
    const auto it = col.find("q_" + motorName(m));
    cq[m] = it == col.end() ? -1 : it->second;
    nq += cq[m] >= 0;
  }
  if (nq != 0 && nq != kMotors)
    throw std::runtime_error(path + ":1: joint angle columns q_* are incomplete (" + std::to_string(nq) + " of 19)");

  RobotLog log;
  log.partial_bytes = partial;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = path + ":" + std::to_string(lineno);
    if (line.empty()) {
      if (in.peek() == EOF) break;  // a trailing empty line
      throw std::runtime_error(where + ": empty line");
    }
    const std::vector<std::string> f = splitFields(line);
    if (f.size() != header.size())
      throw std::runtime_error(where + ": " + std::to_string(f.size()) + " fields, the header has " +
                               std::to_string(header.size()) + " (truncated or damaged record)");
    const double t = parseNumber(f[ct], where, "t_s", false);
    if (!log.t.empty() && !(t > log.t.back()))
      throw std::runtime_error(where + ": t_s " + f[ct] + " does not increase");
    const double cyc = parseNumber(f[cc], where, "cycle", false);
    if (!(cyc >= 0 && cyc <= 9.0e15) || cyc != std::floor(cyc))
      throw std::runtime_error(where + ": column cycle: must be a whole number >= 0, got " + f[cc]);
    const double fr = parseNumber(f[cf], where, "fresh", false);
    if (fr != 0 && fr != 1) throw std::runtime_error(where + ": column fresh: must be 0 or 1, got " + f[cf]);
    const double raw = parseNumber(f[cr], where, "current_raw", false);
    if (raw < 0 || raw > 255 || raw != std::floor(raw))
      throw std::runtime_error(where + ": column current_raw: must be an ADC count 0..255, got " + f[cr]);
    log.t.push_back(t);
    log.cycle.push_back(static_cast<long long>(cyc));
    log.fresh.push_back(static_cast<int>(fr));
    log.raw.push_back(static_cast<int>(raw));
    parseNumber(f[ca], where, "current_a", false);  // checked; the count is the measurement
    log.current.push_back(cfg.current.amps(static_cast<int>(raw)));
    MotorFrame m;
    for (int k = 0; k < kMotors; ++k) {
      m.cmd[k] = parseNumber(f[cm[k]], where, "cmd_" + motorName(k), true);  // NaN: sent as 0; clipped by the codec
    }
    log.cmd.push_back(m);
    if (nq) {
      std::array<double, kMotors> q{};
      for (int k = 0; k < kMotors; ++k) q[k] = parseNumber(f[cq[k]], where, "q_" + motorName(k), false);
      log.q.push_back(q);
    }
  }
  if (in.bad()) throw std::runtime_error(path + ": read error");
  if (log.t.size() < 2) throw std::runtime_error(path + ": fewer than 2 records");
  bool any_cmd = false;
  for (const MotorFrame& m : log.cmd)
    for (double c : m.cmd) any_cmd = any_cmd || !std::isnan(c);
  if (!any_cmd)
    throw std::runtime_error(path + ": no commands logged (every cmd_ is NaN: a log of amos log?); nothing to predict from");
  return log;
}

double logPeriod(const RobotLog& log, const std::string& path) {
  if (log.t.size() < 2) throw std::runtime_error(path + ": fewer than 2 records");
  std::vector<double> dt;
  for (std::size_t k = 0; k + 1 < log.t.size(); ++k) dt.push_back(log.t[k + 1] - log.t[k]);
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  const double median = dt[dt.size() / 2];
  if (!(median >= 1e-3 && median <= 1.0)) {
    std::ostringstream os;
    os << path << ": column t_s: the median record spacing is " << median
       << " s; a control period must be in [0.001, 1] s (1..1000 Hz)";
    throw std::runtime_error(os.str());
  }
  // The schedule's rate is a whole number of Hz; the median carries clock jitter.
  const double hz = std::round(1.0 / median);
  return hz >= 1 && std::fabs(hz * median - 1.0) < 0.005 ? 1.0 / hz : median;
}

}  // namespace amos::bridge
