// Writing a bundle's pages (README.md, index.html, manifest.json) from its sections, with the
// provenance of the inputs; the sections' own files are written by their builders.
#pragma once

#include <string>
#include <vector>

#include "reports/Bundle.h"
#include "reports/Findings.h"
#include "reports/Inputs.h"
#include "reports/Report.h"
#include "reports/Section.h"

namespace amos::reports {

// The links under a figure: SVG, PDF, PNG, script, then its data files (`data`: ", "-separated).
std::string figureLinks(const Figure& f, const std::string& data, bool md);

// One section in Markdown ("## title", sentence, remarks, figures, each table after its note,
// files), as README.md shows it.
std::string sectionMd(const Section& s, const Bundle& b);

// The findings open both pages; the sections follow in page order, those skipped (and the
// notices) at the end, before the provenance.
void writePages(Bundle& b, const ReportOptions& o, const Inputs& in, const std::vector<Section>& secs,
                const std::vector<std::string>& notices, const std::vector<Finding>& findings);

}  // namespace amos::reports
