// The bundle's pages: README.md and index.html (sections, notices, provenance) and
// manifest.json, from the built sections (reports/Pages.h).
#include "reports/Pages.h"

#include <nlohmann/json.hpp>
#include <sstream>

namespace amos::reports {
using nlohmann::json;

// Provenance: the manifests of the results the bundle was made from.
namespace {
struct Provenance {
  std::string md, html;
  json j = json::array();
};
Provenance provenance(const Inputs& in) {
  Provenance p;
  Table tab{{"input", "experiment", "version", "commit", "shard", "started", "finished", "machine", "records"}, {}};
  auto str = [](const json& m, const char* k) {
    if (!m.is_object() || !m.contains(k) || m[k].is_null()) return std::string("–");
    return m[k].is_string() ? m[k].get<std::string>() : m[k].dump();
  };
  std::string details_md, details_html;
  for (const ResultsDir& r : in.results) {
    auto either = [&](const char* a, const char* b) { return str(r.manifest, a) != "–" ? str(r.manifest, a) : str(r.manifest, b); };
    tab.rows.push_back({r.path, str(r.manifest, "experiment"), either("amos_version", "version"), either("git_commit", "commit"),
                        str(r.manifest, "shard"), str(r.manifest, "started"), str(r.manifest, "finished"),
                        r.manifest.is_object() && r.manifest.contains("machine") && r.manifest["machine"].is_object() &&
                                r.manifest["machine"].contains("hostname")
                            ? str(r.manifest["machine"], "hostname") + " (" + str(r.manifest["machine"], "cores") + " cores)"
                            : str(r.manifest, "machine"),
                        std::to_string(r.records.size())});
    const std::string text = r.manifest.is_null() ? "(no manifest.json)" : r.manifest.dump(2);
    details_md += "\n`" + r.path + "/manifest.json` (configuration and seeds):\n\n```json\n" + text + "\n```\n";
    details_html += "<details><summary>" + html(r.path) + "/manifest.json (configuration, seeds)</summary><pre>" + html(text) +
                    "</pre></details>\n";
    p.j.push_back({{"input", r.path}, {"type", "results"}, {"manifest", r.manifest}});
  }
  auto single = [&](const std::string& dir, const std::string& type, const json& sm) {
    tab.rows.push_back({dir, type, str(sm, "version"), "–", "–", "–", "–", "–", "–"});
    json small = json::object();
    if (sm.is_object())
      for (const char* k : {"version", "obstacle", "seed", "c", "mu", "bjc", "rho1", "omega", "outcome", "converged", "log",
                            "method", "controller"})
        if (sm.contains(k)) small[k] = sm[k];
    const std::string text = small.dump(2);
    details_md += "\n`" + dir + "` (" + type + "):\n\n```json\n" + text + "\n```\n";
    details_html += "<details><summary>" + html(dir) + " (" + html(type) + ")</summary><pre>" + html(text) + "</pre></details>\n";
    p.j.push_back({{"input", dir}, {"type", type}, {"summary", small}});
  };
  for (const TrialOutput& t : in.trials)
    if (t.label == t.dir) single(t.dir, "trial", t.summary);
  for (const LearnOutput& l : in.learns)
    if (l.label == l.dir) single(l.dir, "learn", l.summary);
  for (const ValidationOutput& v : in.validations) single(v.dir, "validate", v.summary);
  p.md = tab.md() + details_md;
  p.html = tab.htmlTable() + details_html;
  return p;
}

}  // namespace

std::string figureLinks(const Figure& f, const std::string& data, bool md) {
  std::vector<std::pair<std::string, std::string>> l = {
      {"SVG", "figures/" + f.id + ".svg"}, {"PDF", "figures/" + f.id + ".pdf"}, {"PNG", "figures/" + f.id + ".png"},
      {"gnuplot script", "figures/" + f.id + ".gp"}};
  std::stringstream ss(data);
  std::string item;
  while (std::getline(ss, item, ',')) {
    while (!item.empty() && item.front() == ' ') item.erase(0, 1);
    l.push_back({item, "figures/" + item});
  }
  std::string s;
  for (const auto& [label, path] : l)
    s += (s.empty() ? "" : md ? " · " : " · ") +
         (md ? "[" + label + "](" + path + ")" : "<a href=\"" + html(path) + "\">" + html(label) + "</a>");
  return s;
}

std::string sectionMd(const Section& s, const Bundle& b) {
  std::ostringstream md;
  md << "\n## " << s.title << "\n\n";
  if (!s.notice.empty()) {
    md << "> **Skipped:** " << s.notice << ".\n";
    return md.str();
  }
  md << s.sentence << "\n";
  for (const auto& r : s.remarks) md << "\n" << r << "\n";
  for (const Figure& f : s.figures)
    md << "\n![" << f.title << "](figures/" << f.id << ".png)\n\n" << figureLinks(f, b.dataOf(f.id), true) << "\n";
  for (const auto& [title, path] : s.animations) md << "\n![" << title << "](" << path << ")\n";
  for (std::size_t i = 0; i < s.tables.size(); ++i) {
    if (i < s.table_notes.size() && !s.table_notes[i].empty()) md << "\n" << s.table_notes[i] << "\n";
    md << "\n" << s.tables[i].md();
  }
  if (!s.files.empty()) {
    std::string a;
    for (const auto& [label, path] : s.files) a += (a.empty() ? "" : " · ") + ("[" + label + "](" + path + ")");
    md << "\nFiles: " << a << "\n";
  }
  return md.str();
}

void writePages(Bundle& b, const ReportOptions& o, const Inputs& in, const std::vector<Section>& sorted,
                const std::vector<std::string>& notices, const std::vector<Finding>& findings) {
  const Provenance prov = provenance(in);
  // What was made first; what was skipped after it, where it does not hide the findings.
  std::vector<Section> secs;
  for (int skipped = 0; skipped < 2; ++skipped)
    for (const Section& s : sorted)
      if (s.notice.empty() != static_cast<bool>(skipped)) secs.push_back(s);
  std::ostringstream md, h;
  md << "# AMOS II study report\n\n"
     << "Made by " << o.generator << " with `amos report` from:\n\n";
  for (const auto& r : in.recognised) md << "- " << r << "\n";
  md << "\nEvery figure is in `figures/` as SVG, PNG and PDF next to the gnuplot script and the CSV data it plots; "
        "to restyle one, edit its script (or `figures/style.gp` for all) and run e.g. `cd figures && gnuplot fig12.gp`. "
        "Tables are in `tables/`. Files are described in docs/reports.md of amos.\n";
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>AMOS II study report</title>\n<style>\n"
    << "body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;max-width:1150px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}\n"
    << "h1{font-size:1.7em}h2{font-size:1.3em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}\n"
    << "img{max-width:100%;height:auto;border:1px solid #eee}figure{margin:1em 0}figcaption{font-size:.95em;color:#333}\n"
    << "table{border-collapse:collapse;margin:.8em 0;font-size:.9em}td,th{border:1px solid #ccc;padding:.25em .55em;text-align:right}\n"
    << "td:first-child,th:first-child{text-align:left}th{background:#f3f3f3}.notice{background:#fff4d6;border-left:4px solid #e69f00;padding:.4em .8em}\n"
    << "pre{background:#f7f7f7;padding:.6em;overflow-x:auto;font-size:.85em}nav a{margin-right:.8em}.files{font-size:.9em}\n"
    << "td.agrees{color:#006d2c}td.departs{color:#b2182b}table.findings td{text-align:left;vertical-align:top}\n"
    << "</style>\n</head>\n<body>\n<h1>AMOS II study report</h1>\n<p>Made by " << html(o.generator)
    << " with <code>amos report</code> from:</p>\n<ul>\n";
  for (const auto& r : in.recognised) h << "<li>" << html(r) << "</li>\n";
  h << "</ul>\n<p>Every figure is in <code>figures/</code> as SVG, PNG and PDF next to the gnuplot script and the CSV data it "
       "plots; to restyle one, edit its script (or <code>figures/style.gp</code> for all) and run e.g. "
       "<code>cd figures &amp;&amp; gnuplot fig12.gp</code>. Tables are in <code>tables/</code>.</p>\n<nav>";
  if (!findings.empty()) h << "<a href=\"#findings\">Findings</a>";
  for (const Section& s : secs) h << "<a href=\"#" << s.id << "\">" << html(s.title.substr(0, s.title.find(':'))) << "</a>";
  if (!notices.empty()) h << "<a href=\"#notices\">Notices</a>";
  h << "<a href=\"#provenance\">Provenance</a></nav>\n";
  if (!findings.empty()) {
    md << "\n" << findingsMd(findings, "index.html");
    h << findingsHtml(findings);
  }
  for (const Section& s : secs) {
    md << sectionMd(s, b);
    h << "<h2 id=\"" << s.id << "\">" << html(s.title) << "</h2>\n";
    if (!s.notice.empty()) {
      h << "<p class=\"notice\"><strong>Skipped:</strong> " << html(s.notice) << ".</p>\n";
      continue;
    }
    h << "<p>" << html(s.sentence) << "</p>\n";
    for (const auto& r : s.remarks) h << "<p>" << html(r) << "</p>\n";
    for (const Figure& f : s.figures)
      h << "<figure><a href=\"figures/" << f.id << ".svg\"><img src=\"figures/" << f.id << ".png\" alt=\"" << html(f.title) << "\""
        << (f.width_px > 0 ? " width=\"" + std::to_string(f.width_px) + "\"" : std::string())  // its layout size, not the PNG's 2x pixels
        << "></a>\n<figcaption class=\"files\">" << figureLinks(f, b.dataOf(f.id), false) << "</figcaption></figure>\n";
    for (const auto& [title, path] : s.animations)
      h << "<figure><img src=\"" << html(path) << "\" alt=\"" << html(title) << "\"></figure>\n";
    for (std::size_t i = 0; i < s.tables.size(); ++i) {
      if (i < s.table_notes.size() && !s.table_notes[i].empty()) h << "<p>" << html(s.table_notes[i]) << "</p>\n";
      h << s.tables[i].htmlTable();
    }
    if (!s.files.empty()) {
      std::string c;
      for (const auto& [label, path] : s.files)
        c += (c.empty() ? "" : " · ") + ("<a href=\"" + html(path) + "\">" + html(label) + "</a>");
      h << "<p class=\"files\">Files: " << c << "</p>\n";
    }
  }
  if (!notices.empty()) {
    md << "\n## Notices\n\n";
    h << "<h2 id=\"notices\">Notices</h2>\n<ul>\n";
    for (const auto& n : notices) {
      md << "- " << n << "\n";
      h << "<li class=\"notice\">" << html(n) << "</li>\n";
    }
    h << "</ul>\n";
  }
  md << "\n## Provenance\n\nThe manifests of the results this bundle was made from (version, commit, configuration, seeds, "
        "dates):\n\n"
     << prov.md;
  h << "<h2 id=\"provenance\">Provenance</h2>\n<p>The manifests of the results this bundle was made from (version, commit, "
       "configuration, seeds, dates):</p>\n"
    << prov.html << "</body>\n</html>\n";
  b.write("README.md", md.str());
  b.write("index.html", h.str());

  json m = {{"format", "amos-report-1"}, {"generator", o.generator}, {"inputs", in.recognised}, {"sources", prov.j}};
  json sj = json::array();
  for (const Section& s : secs) {
    json e = {{"id", s.id}, {"title", s.title}, {"made", s.notice.empty()}};
    if (!s.notice.empty()) e["notice"] = s.notice;
    json figs = json::array();
    for (const Figure& f : s.figures) figs.push_back(f.id);
    e["figures"] = figs;
    sj.push_back(e);
  }
  m["sections"] = sj;
  if (o.dirty_build) m["dirty_build"] = true;
  json fj = json::array();
  for (const Finding& f : findings)
    fj.push_back({{"id", f.id}, {"section", f.section}, {"verdict", f.verdict}, {"model", f.model}, {"n", f.n}});
  m["findings"] = fj;
  m["notices"] = notices;
  b.write("manifest.json", m.dump(2) + "\n");
}

}  // namespace amos::reports
