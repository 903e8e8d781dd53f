// amos: the command-line entry point. Subcommands live in *Command.cpp.
#include <iostream>
#include <map>
#include <functional>
#include <string>
#include <vector>

#include "app/Cli.h"

namespace {

const char* kUsage =
    "usage: amos <command> [options]   (amos <command> --help for its options)\n"
    "commands:\n"
    "  trial    run one trial of AMOS II on the Simbody model\n"
    "  bench    measure the simulation's real-time factor and memory\n"
    "options: --help, --version\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace amos::app;
  const std::map<std::string, std::function<int(const std::vector<std::string>&)>> commands = {
      {"trial", trialCommand}, {"bench", benchCommand}};
  if (argc < 2) {
    std::cerr << "amos: missing command\n" << kUsage;
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (cmd == "--version") {
    std::cout << versionString() << "\n";
    return 0;
  }
  const auto it = commands.find(cmd);
  if (it == commands.end()) {
    std::cerr << "amos: unknown command '" << cmd << "'\n" << kUsage;
    return 2;
  }
  try {
    return it->second(std::vector<std::string>(argv + 2, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "amos " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "amos " << cmd << ": error: " << e.what() << "\n";
    return 1;
  }
}
