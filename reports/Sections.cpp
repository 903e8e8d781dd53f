// The section table (reports/Sections.h).
#include "reports/Sections.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace amos::reports {

const std::vector<SectionEntry>& sectionTable() {
  static const std::vector<SectionEntry> table = {
      {"table1", 8, table1Section},
      {"fig14", 9, fig14Section},
      {"energy-sweep", 10, energySweepSection},
      {"energy-breakdown", 11, breakdownSection},
      {"energy-phases", 11, phasesSection},  // after the breakdown, which it splits by phase
      {"fig12", 6, heatmapSection},
      {"transfer", 6, transferSection},  // after Fig. 12, whose wave column it compares with
      {"fig9", 3, fig9Section},
      {"fig10", 4, fig10Section},
      {"fig8", 2, learningSection},
      {"fig11", 5, complexSection},
      {"climb", 7, climbSection},
      {"validation", 12, validationSection},
      {"fig6b", 1, cpgSection},
      // Last to build (it reuses the others' computations), first on the pages.
      {"summary", 0, summarySection},
  };
  return table;
}

std::vector<Section> buildSections(const SectionInput& si) {
  std::vector<std::pair<int, Section>> made;
  for (const SectionEntry& e : sectionTable())
    if (std::optional<Section> s = e.build(si)) {
      if (s->id != e.id) throw std::logic_error("section table: row " + std::string(e.id) + " built section " + s->id);
      made.push_back({e.order, std::move(*s)});
    }
  std::stable_sort(made.begin(), made.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Section> out;
  for (auto& [order, s] : made) out.push_back(std::move(s));
  return out;
}

}  // namespace amos::reports
