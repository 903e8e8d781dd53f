// Reading a file amos wrote (a summary, a manifest, a time series, records), whole and with
// errors that name the file and, where there is one, the line: what the CSV series reader, the
// robot geometry and the report's input readers share.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace amos::reports {

// A malformed or unreadable input file; what() starts with "FILE:LINE: " (or "FILE: ").
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The whole file (up to common/ReadFile.h's line-file limit); InputError when unreadable.
std::string readWhole(const std::string& path);

// Splits on newlines (a trailing CR dropped); `complete` tells whether the text ended with one.
std::vector<std::string> splitLines(const std::string& text, bool* complete);

// A whole JSON file; a syntax error names file and line.
nlohmann::json readJsonFile(const std::string& path);

}  // namespace amos::reports
