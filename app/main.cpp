// amos: the command-line entry point. Each subcommand lives in its *Command.cpp and
// registers itself (see Cli.h).
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "app/BridgeApp.h"
#include "app/Cli.h"
#include "app/MemoryReserve.h"
#include "common/StopFlag.h"

namespace {

// One column for the summaries, two spaces after the longest name: help2man reads each line
// as a table row only when name and summary are apart by at least two spaces.
void usage(std::ostream& out) {
  const auto& registry = amos::app::commandRegistry();
  std::size_t width = 0;
  for (const auto& entry : registry) width = std::max(width, entry.first.size());
  out << "usage: amos <command> [options]   (amos <command> --help for its options)\n\ncommands:\n";
  for (const auto& [name, info] : registry) out << "  " << name << std::string(width + 2 - name.size(), ' ') << info.summary << "\n";
  out << "\noptions: --help, --version\n";
}

// stdout that could not be written (a full device, a closed pipe) is a failure: the
// output is what the user asked for. Flushed and closed here so that a deferred error
// (ENOSPC on close) is seen too.
int finishStdout(int code) {
  errno = 0;
  std::cout.flush();  // synced with stdio: fflush(stdout), errno from its write
  bool bad = !std::cout;
  int err = bad ? errno : 0;
  if (std::fflush(stdout) != 0) bad = true, err = errno;
  if (std::ferror(stdout)) bad = true;
  if (std::fclose(stdout) != 0) bad = true, err = err ? err : errno;
  if (!bad) return code;
  std::cerr << "amos: error: cannot write the output to stdout" << (err ? std::string(": ") + std::strerror(err) : "")
            << "\n";
  return code == 0 ? 1 : code;
}

int runMain(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) {
  // A write beyond RLIMIT_FSIZE (ulimit -f) fails with EFBIG instead of killing the process
  // (SIGXFSZ's default): every writer then takes its write-error path (records cut back to
  // a whole record, the manifest marked incomplete, the file named).
  std::signal(SIGXFSZ, SIG_IGN);
  amos::app::installMemoryReserve(argc > 1 ? argv[1] : "");  // bad_alloc: a message, not std::terminate
  return finishStdout(runMain(argc, argv));
}

namespace {

int runMain(int argc, char** argv) {
  using namespace amos::app;
  if (argc < 2) {
    std::cerr << "amos: missing command\n";
    usage(std::cerr);
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    usage(std::cout);
    return 0;
  }
  if (cmd == "--version") {
    std::cout << versionString() << "\n";
    return 0;
  }
  const auto& registry = commandRegistry();
  const auto it = registry.find(cmd);
  if (it == registry.end()) {
    std::cerr << "amos: unknown command '" << cmd << "'\n";
    usage(std::cerr);
    return 2;
  }
  try {
    return it->second.run(std::vector<std::string>(argv + 2, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "amos " << e.what() << "\n";
    return 2;
  } catch (const amos::Interrupted& e) {  // a read given up for a stop signal (common/StopFlag.h)
    const int sig = StopSignals::signal();
    std::cerr << "amos " << cmd << ": stopped by " << StopSignals::name(sig) << ": " << e.what() << "\n";
    return 128 + (sig > 0 ? sig : SIGTERM);
  } catch (const std::bad_alloc&) {
    // Fixed text: building a message may itself need memory that is not there.
    std::cerr << "amos " << cmd << ": error: out of memory (std::bad_alloc): the address-space limit (ulimit -v) or the "
                 "machine's memory is exhausted\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "amos " << cmd << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace
