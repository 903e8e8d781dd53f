// The one hasher of amos: 64-bit FNV-1a. As 16 hex digits, the fingerprints recorded with
// results (the configuration of a run, the description, electrical parameters and weights
// table it used), so that a resumed or merged run can tell whether its inputs changed; as a
// number, the seeds of an experiment's runs (experiments/Experiment.h, runSeed).
#pragma once

#include <cstdint>
#include <string>

namespace amos::records {

std::uint64_t fnv1a64(const std::string& bytes);
// fnv1a64 as 16 hex digits.
std::string fnv1aHex(const std::string& bytes);
// fnv1aHex of a file's bytes (read with the JSON file size limit, common/ReadFile.h);
// throws std::runtime_error naming the file if it cannot be read.
std::string fileHash(const std::string& path);

}  // namespace amos::records
