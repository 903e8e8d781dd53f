// A results directory (docs/results.md): records.jsonl appended one complete line per
// finished run (write(2) with O_APPEND, then fsync; a failed append is cut off again),
// manifest.json and the tables written atomically.
#pragma once

#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace amos::app {

struct RecordsFile {
  std::vector<nlohmann::json> records;  // in file order
  std::vector<std::string> duplicates;  // keys seen more than once
  bool had_partial_line = false;        // a trailing line without its newline (skipped)
  long partial_bytes = 0;
};

// Reads DIR/records.jsonl (absent: no records). A trailing partial line is skipped (and,
// with truncate_partial, cut off the file). Any other line that is not a JSON object with a
// non-empty string "key" (and, when present, an object "params" and a string "outcome") is
// an error (std::runtime_error) naming the file and the line.
RecordsFile readRecords(const std::string& path, bool truncate_partial);
// The same reading, streamed: fn gets each record in file order and the result holds none,
// so memory is one line and the keys seen, not the file (resume, checks).
RecordsFile forEachRecord(const std::string& path, bool truncate_partial, const std::function<void(nlohmann::json&&)>& fn);

// Appends records to a records.jsonl; thread-safe.
class RecordWriter {
 public:
  explicit RecordWriter(const std::string& path);
  ~RecordWriter();
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;
  // One line, then fsync; all or nothing: a failed or short write (ENOSPC, EIO, EFBIG) is
  // cut back (ftruncate) to the last complete record and throws WriteError (AtomicFile.h)
  // naming the file and the errno text. false: closed, nothing written.
  bool append(const nlohmann::json& record);
  // No append after this (the run is stopping); waits for one in progress.
  void close();
  long appended();  // records appended by this writer

 private:
  std::string path_;
  int fd_ = -1;
  long appended_ = 0;
  std::mutex mutex_;
};

std::string utcNow();         // 2014-01-30T12:00:00Z
nlohmann::json machineInfo();  // hostname, cores (usable by this process), hardware threads, os
int usableCores();             // CPUs in this process's affinity mask (>= 1)

nlohmann::json readJsonFile(const std::string& path);  // throws naming the file

// DIR/manifest.json of a results directory: a JSON object with string "experiment" and
// "config_hash", an object "config", and the other fields amos run and merge use of the right
// type when present (started, git_commit, amos_version: string; shard, finished, merged:
// string or null;
// complete: bool; sessions: array; seeds, seeds.runs: objects). Throws std::runtime_error
// naming the file and the field.
nlohmann::json readManifest(const std::string& path);
bool fileExists(const std::string& path);

}  // namespace amos::app
