// Directories made as `mkdir -p` does and file checks, with errors that name the path: what
// the results store and the commands share.
#pragma once

#include <string>
#include <vector>

namespace amos::records {

// mkdir -p; throws std::runtime_error naming the directory.
void makeDirectories(const std::string& dir);

// Throws std::runtime_error naming the file unless its directory exists and is writable and
// the file is not a directory (to refuse an output path before any work is done, e.g. before
// a robot is driven).
void checkCanCreate(const std::string& file);

// The names in a directory (without . and ..), sorted; none for an absent one. Throws
// std::runtime_error naming it if it is not a directory or cannot be read.
std::vector<std::string> directoryEntries(const std::string& dir);

}  // namespace amos::records
