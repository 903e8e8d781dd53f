// The one table of a bundle's sections: {id, page order, builder}. makeReport builds them in
// the table's order (which also decides which input error is reported first) and writes
// the pages in page order. A new figure is one builder file in reports/sections/ and one
// row here.
#pragma once

#include <optional>
#include <vector>

#include "reports/sections/Builders.h"

namespace amos::reports {

struct SectionEntry {
  const char* id;  // the section's id (HTML anchor, manifest)
  int order;       // place on the pages: as the paper's experiments, energy last
  std::optional<Section> (*build)(const SectionInput&);
};

const std::vector<SectionEntry>& sectionTable();

// Every section of the table built from these inputs, in page order.
std::vector<Section> buildSections(const SectionInput& si);

}  // namespace amos::reports
