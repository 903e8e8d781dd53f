// Where amos's data files (robot description, servo constants, experiments, learned
// weights) are, so that a built and an installed amos both find them.
#pragma once

#include <string>

namespace amos {

// In this order: $AMOS_DATA_DIR if set and non-empty; the installed data directory next to
// the running executable (EXE_DIR/../share/amos, as `cmake --install` and the .deb lay it
// out) if it holds amos2.json; the source tree's data/ the build was configured from.
std::string dataDir();

// How a data file's path is written into records and manifests: a file inside dataDir() as
// "data/REL" (the data directory's own name in the source tree), so that records made in one
// checkout or install do not carry that machine's directories; any other path as given.
// With $AMOS_DATA_DIR set its files are "data/REL" too: the fingerprints beside the paths
// (and the manifest's command) tell a changed file from the shipped one.
std::string recordedDataPath(const std::string& path);

// Where the installed layout is looked for, for the running executable ("" if unknown).
std::string installedDataDir();

}  // namespace amos
