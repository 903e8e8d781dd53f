// Outputs are created and opened without following a symbolic link: a link planted (or left)
// inside a results or trial directory (.lock, tables/, series/, records.jsonl, a .part file)
// would send the write wherever it points, overwriting a file outside. The directory given
// by the user (--out DIR) may itself be a link; what amos creates inside it may not.
#pragma once

#include <sys/types.h>

#include <fstream>
#include <string>

#include "records/AtomicFile.h"

namespace amos::records {

// A link where an output goes: refused, naming the path. A WriteError, so that a command
// stops as on a failed write (nothing written through the link).
struct LinkRefused : WriteError {
  explicit LinkRefused(const std::string& path);
};

// Throws LinkRefused if path is a symbolic link (dangling or not); anything else passes.
void refuseLink(const std::string& path);

// open(2) with O_NOFOLLOW added; a link is LinkRefused, other failures return -1 (errno).
// Opened for writing, a FIFO never blocks: without a reader it is a WriteError at once; with
// one it is refused (WriteError) unless fifo_ok (a stream such as amos robot's log).
int openNoFollow(const std::string& path, int flags, mode_t mode = 0644, bool fifo_ok = false);

// The stream opened (mode: out, trunc or app) on path, created first without following a
// link; throws LinkRefused, or std::runtime_error naming the path and the errno text.
void openOutput(std::ofstream& s, const std::string& path, std::ios::openmode mode = std::ios::out | std::ios::trunc);

// mkdir -p of root (the user's directory: links followed there), then of each component of
// rel inside it, none of which may be a link (LinkRefused) or leave root ("..").
void makeDirectoriesInside(const std::string& root, const std::string& rel);

}  // namespace amos::records
