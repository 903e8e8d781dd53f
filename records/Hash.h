// The one hasher of amos: 64-bit FNV-1a as 16 hex digits, for the fingerprints recorded
// with results (the configuration of a run, the description, electrical parameters and
// weights table it used) so that a resumed or merged run can tell whether its inputs changed.
#pragma once

#include <string>

namespace amos::records {

std::string fnv1aHex(const std::string& bytes);
// fnv1aHex of a file's bytes (read with the JSON file size limit, common/ReadFile.h);
// throws std::runtime_error naming the file if it cannot be read.
std::string fileHash(const std::string& path);

}  // namespace amos::records
