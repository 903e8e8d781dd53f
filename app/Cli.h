// Shared command-line plumbing: usage errors (exit 2) versus runtime failures (exit 1).
#pragma once

#include <boost/program_options.hpp>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace amos::app {

namespace po = boost::program_options;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Parses args (without the subcommand) into vm; --help prints usage and returns false.
bool parseOptions(const std::string& command, const std::string& synopsis, const po::options_description& opts,
                  const std::vector<std::string>& args, po::variables_map& vm, const std::string& epilog = "");

std::string versionString();  // "amos 0.1.0 (commit abc123)"
std::string gitCommit();      // "abc123": the source tree's commit when amos was built

// Subcommands register themselves at static-initialisation time, one per *Command.cpp:
//   static const CommandRegistration reg{"trial", "run one trial", trialCommand};
using CommandFn = int (*)(const std::vector<std::string>& args);
struct CommandInfo {
  std::string summary;
  CommandFn run;
};
std::map<std::string, CommandInfo>& commandRegistry();
struct CommandRegistration {
  CommandRegistration(const std::string& name, const std::string& summary, CommandFn fn) {
    commandRegistry()[name] = {summary, fn};
  }
};

}  // namespace amos::app
