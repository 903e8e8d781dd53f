// When two records are the same run: one run computed twice (a 5-trial directory and the
// 20-trial run that repeats its first runs; a budget raised by amos merge --time-limit) has
// the same results but other timings. The readers of several results directories (amos merge,
// amos report) count such records once; records that differ in anything else are a conflict.
#pragma once

#include <nlohmann/json.hpp>

namespace amos::records {

// The fields that measure the computer, not the run: its wall-clock and CPU time.
inline constexpr const char* kTimingFields[] = {"wall_s", "cpu_s"};

// a and b are equal apart from their timing fields.
bool sameRun(const nlohmann::json& a, const nlohmann::json& b);

}  // namespace amos::records
