#include "app/Cli.h"

#include <iostream>

#ifndef AMOS_VERSION
#define AMOS_VERSION "0"
#endif
#include "amos_git_commit.h"  // generated at build time (cmake/GitCommit.cmake)

namespace amos::app {

std::map<std::string, CommandInfo>& commandRegistry() {
  static std::map<std::string, CommandInfo> registry;
  return registry;
}

std::string gitCommit() { return AMOS_GIT_COMMIT; }
std::string versionString() { return std::string("amos ") + AMOS_VERSION + " (commit " + AMOS_GIT_COMMIT + ")"; }

bool parseOptions(const std::string& command, const std::string& synopsis, const po::options_description& opts,
                  const std::vector<std::string>& args, po::variables_map& vm, const std::string& epilog) {
  po::options_description all(opts);
  all.add_options()("help,h", "show this help");
  try {
    // "--out --json": boost would take the next option as the missing value; refuse it.
    for (size_t i = 0; i + 1 < args.size(); ++i) {
      const std::string& a = args[i];
      if (a.size() < 3 || a.rfind("--", 0) != 0 || a.find('=') != std::string::npos) continue;
      const po::option_description* d = all.find_nothrow(a.substr(2), true);
      const std::string& next = args[i + 1];
      if (d && d->semantic()->max_tokens() > 0 && next.size() > 2 && next.rfind("--", 0) == 0)
        throw UsageError(command + ": " + a + " is missing its value (got '" + next + "')");
    }
    // No positional arguments (an empty positional description makes boost refuse them).
    const po::parsed_options parsed =
        po::command_line_parser(args).options(all).positional(po::positional_options_description()).run();
    for (const po::option& opt : parsed.options) {
      if (opt.value.empty()) continue;
      const std::string& v = opt.value.front();
      if (v.empty()) throw UsageError(command + ": --" + opt.string_key + " needs a non-empty value");
      // boost wraps "-1" into an unsigned option (e.g. --seed) instead of refusing it.
      const po::option_description* d = all.find_nothrow(opt.string_key, false);
      if (d && v.rfind('-', 0) == 0 &&
          (dynamic_cast<const po::typed_value<unsigned long long>*>(d->semantic().get()) ||
           dynamic_cast<const po::typed_value<unsigned long>*>(d->semantic().get()) ||
           dynamic_cast<const po::typed_value<unsigned>*>(d->semantic().get())))
        throw UsageError(command + ": --" + opt.string_key + " must be a non-negative integer, got '" + v + "'");
    }
    po::store(parsed, vm);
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
