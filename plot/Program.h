// Running the external tools the figures need (gnuplot, ffmpeg) in a given directory,
// with their messages captured for the error.
#pragma once

#include <string>
#include <vector>

namespace amos::reports {

// Runs argv[0] (looked up in PATH) with argv in `dir`; returns what it wrote to stdout and
// stderr. Throws std::runtime_error: "cannot run 'EXE' (not installed? HINT)" when it cannot be
// started, else "EXE failed (exit N) in DIR:" and its messages.
std::string runProgram(const std::vector<std::string>& argv, const std::string& dir, const std::string& hint);

// Whether `exe` could be started: a path (with a '/') that is executable, or a bare name
// found executable in a directory of PATH. Lets a command fail before any work.
bool programExists(const std::string& exe);

}  // namespace amos::reports
