// Where results were made from (issue #34): a build with uncommitted changes does not write
// into the repository's results/ (what is committed there must be remakeable from a commit),
// and the paths a results directory or trial output records are relative to it, not to the
// machine that made it.
#pragma once

#include <string>

namespace amos {

// The source tree's results/ (beside the data/ the build was configured from).
std::string repositoryResultsDir();

// Whether `path` is `dir` or inside it, compared once both are resolved as far as they exist.
bool isUnder(const std::string& path, const std::string& dir);

// A commit string of cmake/GitCommit.cmake made from changed tracked sources.
bool isDirtyCommit(const std::string& commit);

// Why `command` may not write into `out` from a build of `commit` ("" when it may): a -dirty
// build writing under `results_dir`. The message names the override flag.
std::string dirtyRefusal(const std::string& command, const std::string& commit, const std::string& out,
                         const std::string& results_dir);

// A path as a results directory or trial output `dir` records it: a file inside the data
// directory as "data/REL" (recordedDataPath), anything else relative to `dir`.
std::string pathRelativeTo(const std::string& path, const std::string& dir);

// The file a recorded path names, read back from `dir`: absolute as it is (older records),
// relative to `dir` when that exists, else "data/REL" in the data directory.
std::string resolveRecordedPath(const std::string& recorded, const std::string& dir);

}  // namespace amos
