// A directory that stands for a list of report inputs (docs/reports.md, "A directory of
// results"): one that holds report_inputs.json, such as results/study/, so that
// `amos report results/study --out results/study/report` makes the study's bundle from the
// subdirectories that file names, as if each had been given on the command line.
#pragma once

#include <string>
#include <vector>

namespace amos::reports {

// The file that makes a directory a list of inputs.
inline constexpr const char* kInputListFile = "report_inputs.json";

// paths with every directory holding report_inputs.json replaced by the subdirectories its
// "inputs" array names, in that order, each spelled DIR/NAME (so the bundle names them as the
// explicit command would). Other paths are kept as given. A malformed file (or one that is
// not a regular file), an entry that is not a relative path below DIR, one that is not a
// directory, or one that is a list itself (lists do not nest) is an InputError naming the
// file and the entry.
std::vector<std::string> expandInputLists(const std::vector<std::string>& paths);

}  // namespace amos::reports
