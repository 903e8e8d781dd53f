#include "experiments/ResultsStore.h"
#include "common/StopFlag.h"
#include "common/ParseJson.h"
#include "common/LineReader.h"
#include "common/ReadFile.h"

#include "records/AtomicFile.h"
#include "records/NoFollow.h"

#include <fcntl.h>
#include <sched.h>
#include <sys/stat.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace amos::app {

RecordsFile forEachRecord(const std::string& path, bool truncate_partial, const std::function<void(nlohmann::json&&)>& fn) {
  RecordsFile out;
  if (truncate_partial) records::refuseLink(path);  // the writer's own read: it cuts and appends
  struct stat st {};
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (!exists && errno == ENOENT) return out;
  if (exists && S_ISDIR(st.st_mode)) throw std::runtime_error(path + ": is a directory");
  // A device or a pipe would read as some or no records (/dev/null: none) and cannot be
  // appended to safely.
  if (exists && !S_ISREG(st.st_mode)) throw std::runtime_error(path + ": not a regular file");
  std::map<std::string, int> seen;
  const LinesRead lines = forEachLine(path, kLineFileLimit, [&](std::string_view l, long line, bool complete) {
    if (!complete) return;  // a partial last line: skipped (and cut off below)
    if (line % 4096 == 0) throwIfStopRequested(path + ": reading (at line " + std::to_string(line) + ")");  // promptly
    if (l.empty()) return;
    const std::string where = path + ":" + std::to_string(line);
    nlohmann::json j;
    try {
      j = parseJson(std::string(l), where);
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(where + ": not a JSON record (" + e.what() + ")");
    }
    if (!j.is_object() || !j.contains("key") || !j["key"].is_string())
      throw std::runtime_error(where + ": a record needs a string \"key\"");
    if (j["key"].get<std::string>().empty()) throw std::runtime_error(where + ": empty \"key\"");
    if (j.contains("params") && !j["params"].is_object())
      throw std::runtime_error(where + ": \"params\" must be an object");
    if (j.contains("outcome") && !j["outcome"].is_string())
      throw std::runtime_error(where + ": \"outcome\" must be a string");
    if (seen[j["key"].get<std::string>()]++ == 1) out.duplicates.push_back(j["key"].get<std::string>());
    fn(std::move(j));
  });
  if (lines.partial > 0) {
    out.had_partial_line = true;
    out.partial_bytes = static_cast<long>(lines.partial);
    if (truncate_partial && ::truncate(path.c_str(), static_cast<off_t>(lines.bytes)) != 0)
      throw std::runtime_error(path + ": cannot cut off the partial last line: " + std::strerror(errno));
  }
  return out;
}

RecordsFile readRecords(const std::string& path, bool truncate_partial) {
  std::vector<nlohmann::json> records;
  RecordsFile out = forEachRecord(path, truncate_partial, [&](nlohmann::json&& j) { records.push_back(std::move(j)); });
  out.records = std::move(records);
  return out;
}

RecordWriter::RecordWriter(const std::string& path) : path_(path) {
  fd_ = records::openNoFollow(path, O_WRONLY | O_APPEND | O_CREAT);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open for appending: " + std::strerror(errno));
}

RecordWriter::~RecordWriter() {
  if (fd_ >= 0) ::close(fd_);
}

bool RecordWriter::append(const nlohmann::json& record) {
  const std::string line = record.dump() + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ < 0) return false;
  // This process owns the directory (OwnerLock), so the end of the file is the end of its
  // last complete record: a failure cuts back to it, never leaving a fragment that the
  // next record would be glued onto.
  const off_t before = ::lseek(fd_, 0, SEEK_END);
  if (before < 0) throw records::WriteError(path_ + ": cannot append a record: " + std::strerror(errno));
  auto fail = [&](int err) {
    std::string cut = " (cut back to its last complete record)";
    if (::ftruncate(fd_, before) != 0)
      cut = " (and cutting back the partial record failed: " + std::string(std::strerror(errno)) +
            "; the next resume discards it)";
    // No later append may land behind this one (a fragment, if the cut failed): the writer
    // closes, and the records of runs still in flight are dropped like those of a stop.
    ::close(fd_);
    fd_ = -1;
    return records::WriteError(path_ + ": cannot append a record: " + std::strerror(err) + cut);
  };
  size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw fail(n < 0 ? errno : ENOSPC);
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd_) != 0 && errno != EINVAL) throw fail(errno);
  ++appended_;
  return true;
}

void RecordWriter::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

long RecordWriter::appended() {
  std::lock_guard<std::mutex> lock(mutex_);
  return appended_;
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

int usableCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n > 0) return n;
  }
  const unsigned h = std::thread::hardware_concurrency();
  return h > 0 ? static_cast<int>(h) : 1;
}

nlohmann::json machineInfo() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  struct utsname u {};
  ::uname(&u);
  return {{"hostname", host},
          {"cores", usableCores()},
          {"hardware_threads", std::thread::hardware_concurrency()},
          {"os", std::string(u.sysname) + " " + u.release + " " + u.machine}};
}

nlohmann::json readJsonFile(const std::string& path) {
  const std::string text = readFileLimited(path, kJsonFileLimit);
  try {
    return parseJson(text, path);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
}

nlohmann::json readManifest(const std::string& path) {
  nlohmann::json m = readJsonFile(path);
  auto bad = [&](const std::string& field, const std::string& why) {
    return std::runtime_error(path + ": " + field + ": " + why + " (not a manifest of amos run?)");
  };
  if (!m.is_object()) throw std::runtime_error(path + ": expected a JSON object (not a manifest of amos run?)");
  for (const char* k : {"experiment", "config_hash"})
    if (!m.contains(k) || !m[k].is_string()) throw bad(k, "missing or not a string");
  if (!m.contains("config") || !m["config"].is_object()) throw bad("config", "missing or not an object");
  if (m.contains("format") && m["format"] != "amos-results-1") throw bad("format", "must be \"amos-results-1\"");
  for (const char* k : {"started", "git_commit", "amos_version"})
    if (m.contains(k) && !m[k].is_string()) throw bad(k, "must be a string");
  for (const char* k : {"shard", "finished", "merged"})
    if (m.contains(k) && !m[k].is_string() && !m[k].is_null()) throw bad(k, "must be a string or null");
  if (m.contains("complete") && !m["complete"].is_boolean()) throw bad("complete", "must be true or false");
  if (m.contains("sessions") && !m["sessions"].is_array()) throw bad("sessions", "must be an array");
  if (m.contains("seeds")) {
    if (!m["seeds"].is_object()) throw bad("seeds", "must be an object");
    if (m["seeds"].contains("runs") && !m["seeds"]["runs"].is_object()) throw bad("seeds.runs", "must be an object");
  }
  return m;
}

bool fileExists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

}  // namespace amos::app
