// No machine's directories in what a results directory or trial output records (issue #34):
// every absolute path in a JSON document's strings, whole or as a word of a sentence such as
// rho1_source's "/abs/weights.json at h = ...", rewritten relative to that directory (a data
// file as "data/REL"; common/Provenance.h). Readers take either form: a path is only shown.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace amos::records {

void relativizePaths(nlohmann::json& j, const std::string& dir);
std::string relativizePathsIn(const std::string& text, const std::string& dir);

}  // namespace amos::records
