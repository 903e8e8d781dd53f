// Running the external tools the figures need (gnuplot, ffmpeg) in a given directory,
// with their messages captured for the error.
#pragma once

#include <string>
#include <vector>

namespace amos::reports {

// Runs argv[0] (a bare name looked up in PATH; a relative path from the caller's working
// directory, not from `dir`) with argv in `dir`; returns what it wrote to stdout and stderr.
// Throws std::runtime_error: "cannot run 'EXE': WHY" when it cannot be started (the real
// cause: not found in PATH (not installed? HINT), no such file, not executable, ...), else
// "EXE failed (exit N) in DIR:" and its messages.
std::string runProgram(const std::vector<std::string>& argv, const std::string& dir, const std::string& hint);

// Whether `exe` could be started: a path (with a '/') that is executable, or a bare name
// found executable in a directory of PATH. Lets a command fail before any work.
bool programExists(const std::string& exe);
// Why `exe` could not be started ("" if it could): the message runProgram throws.
std::string programProblem(const std::string& exe, const std::string& hint);
// A relative path with a '/' made absolute against the working directory; others unchanged.
std::string absoluteProgram(const std::string& exe);

}  // namespace amos::reports
