// makeReport: reads the inputs, builds the sections of the table (reports/Sections.cpp) in a
// temporary directory, writes the pages and moves the bundle into place.
#include "reports/Report.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <new>
#include <nlohmann/json.hpp>

#include "common/DataDir.h"
#include "reports/Bundle.h"
#include "reports/Findings.h"
#include "reports/Inputs.h"
#include "reports/Pages.h"
#include "reports/PathNames.h"
#include "reports/Sections.h"

namespace amos::reports {
namespace fs = std::filesystem;
using nlohmann::json;

std::string defaultDescriptionPath() { return amos::dataDir() + "/amos2.json"; }

namespace {

bool isBundle(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_directory(p, ec)) return false;
  if (fs::is_empty(p, ec)) return true;
  try {
    const json m = readJsonFile((p / "manifest.json").string());
    return m.is_object() && m.contains("format") && m["format"] == "amos-report-1";
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception&) {
    return false;
  }
}


}  // namespace

ReportResult makeReport(const ReportOptions& o, std::ostream& log) {
  if (o.out.empty()) throw std::runtime_error("no bundle directory (--out)");
  fs::path out = fs::path(o.out);
  while (out.has_relative_path() && out.filename().empty()) out = out.parent_path();  // "dir/" -> "dir"
  std::error_code ec;
  if (fs::exists(out, ec) && !isBundle(out))
    throw std::runtime_error(out.string() + " exists and is not an amos report bundle; refusing to replace it");
  for (const std::string& i : o.inputs)  // the bundle would replace its own input
    if (fs::exists(out, ec) && fs::equivalent(fs::path(i), out, ec))
      throw std::runtime_error("--out " + out.string() + " is also an input (" + i +
                               "): the new bundle would replace it; write the bundle elsewhere");
  const Inputs in = readInputs(o.inputs);  // before anything is written

  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  fs::create_directories(parent);
  std::string tmpl = (parent / (out.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) throw std::runtime_error(tmpl + ": cannot create: " + std::strerror(errno));
  const fs::path tmp(buf.data());
  ReportResult res;
  try {
    Bundle b(tmp, o.gnuplot, o.stop, PathNames(o.inputs));
    const std::vector<Finding> findings = judgeClaims(loadStudyClaims(), in);
    const std::vector<Section> sorted = buildSections({in, o, b, findings});
    res.notices = in.notes;  // inputs read once, runs counted once
    for (const ResultsDir& r : in.results)
      for (const auto& n : r.partial_notices) res.notices.push_back(n);
    for (const Section& s : sorted) {
      if (!s.notice.empty()) res.notices.push_back(s.title + ": skipped, " + s.notice);
      else res.made.push_back(s.id);
    }
    for (const auto& n : res.notices) log << "amos report: notice: " << n << "\n";
    writePages(b, o, in, sorted, res.notices, findings);
    for (auto it = fs::recursive_directory_iterator(tmp); it != fs::recursive_directory_iterator(); ++it)
      if (it->is_regular_file()) res.files.push_back(fs::relative(it->path(), tmp).generic_string());
    std::sort(res.files.begin(), res.files.end());
    fs::permissions(tmp, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                             fs::perms::others_exec);
    b.checkStop();
    // Into place: an old bundle moves aside first, then goes.
    fs::path old;
    if (fs::exists(out, ec)) {
      std::string ot = (parent / (out.filename().string() + ".old-XXXXXX")).string();
      std::vector<char> ob(ot.begin(), ot.end());
      ob.push_back('\0');
      if (!mkdtemp(ob.data())) throw std::runtime_error(ot + ": cannot create: " + std::strerror(errno));
      old = fs::path(ob.data()) / "bundle";
      fs::rename(out, old);
    }
    fs::rename(tmp, out);
    if (!old.empty()) fs::remove_all(old.parent_path(), ec);
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
  return res;
}


}  // namespace amos::reports
