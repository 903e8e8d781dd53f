#include "app/Cli.h"

#include <iostream>

#ifndef AMOS_VERSION
#define AMOS_VERSION "0"
#endif
#ifndef AMOS_GIT_COMMIT
#define AMOS_GIT_COMMIT "unknown"
#endif

namespace amos::app {

std::map<std::string, CommandInfo>& commandRegistry() {
  static std::map<std::string, CommandInfo> registry;
  return registry;
}

std::string versionString() { return std::string("amos ") + AMOS_VERSION + " (commit " + AMOS_GIT_COMMIT + ")"; }

bool parseOptions(const std::string& command, const std::string& synopsis, const po::options_description& opts,
                  const std::vector<std::string>& args, po::variables_map& vm, const std::string& epilog) {
  po::options_description all(opts);
  all.add_options()("help,h", "show this help");
  try {
    po::store(po::command_line_parser(args).options(all).run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: amos " << command << " " << synopsis << "\n\n" << all << epilog;
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(command + ": " + e.what());
  }
  return true;
}

}  // namespace amos::app
