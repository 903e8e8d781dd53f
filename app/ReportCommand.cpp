// amos report: a report bundle (index.html, README.md, tables, gnuplot figures) from result
// files; the work is in reports/ (docs/reports.md).
#include <csignal>
#include <iostream>

#include "app/BridgeApp.h"
#include "app/Cli.h"
#include "app/RunSupport.h"
#include "model/Description.h"
#include "reports/InputList.h"
#include "reports/Inputs.h"
#include "reports/Report.h"
#include "common/Plural.h"

namespace amos::app {

int reportCommand(const std::vector<std::string>& args);
const CommandRegistration kReportRegistration{"report", "a report bundle (tables and figures) from result files",
                                              reportCommand};

int reportCommand(const std::vector<std::string>& args) {
  po::options_description o("report options");
  o.add_options()
      ("out", po::value<std::string>(), "the bundle directory to write (replaced atomically if it is an earlier bundle)")
      ("description", po::value<std::string>(), "robot description for the climbing picture (default: the trial's, else data/amos2.json)")
      ("gnuplot", po::value<std::string>()->default_value("gnuplot"), "the gnuplot executable")
      ("allow-dirty", "write under the repository's results/ from a build with uncommitted changes (the manifest says so)");
  // RESULTS... are positional: every argument that is neither an option nor an option's value.
  std::vector<std::string> opts, inputs;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") {
      inputs.insert(inputs.end(), args.begin() + static_cast<std::ptrdiff_t>(i) + 1, args.end());
      break;
    }
    if (a.rfind("-", 0) == 0 && a.size() > 1) {
      opts.push_back(a);
      const bool takesValue = a == "--out" || a == "--description" || a == "--gnuplot";
      if (takesValue && i + 1 < args.size()) opts.push_back(args[++i]);
    } else {
      inputs.push_back(a);
    }
  }
  po::variables_map vm;
  const std::string epilog =
      "\nRESULTS are directories: results of amos run (manifest.json, records.jsonl), or the --out\n"
      "directories of amos trial, amos learn and amos validate, or a directory holding report_inputs.json,\n"
      "which stands for the subdirectories it lists (results/study). Each table and figure is made from the\n"
      "matching results and skipped with a notice where they are absent (docs/reports.md).\n"
      "Needs gnuplot (Debian: gnuplot-nox).\n";
  if (!parseOptions("report", "RESULTS... --out BUNDLE [options]", o, opts, vm, epilog)) return 0;
  if (inputs.empty()) throw UsageError("report: give at least one RESULTS directory");
  if (!vm.count("out")) throw UsageError("report: missing --out BUNDLE");

  reports::ReportOptions ro;
  ro.inputs = reports::expandInputLists(inputs);
  ro.out = vm["out"].as<std::string>();
  if (vm.count("description")) {
    ro.description = vm["description"].as<std::string>();
    model::loadDescription(ro.description);  // a bad file is an error even when no figure needs it
  }
  ro.gnuplot = vm["gnuplot"].as<std::string>();
  ro.generator = versionString();
  ro.dirty_build = dirtyBuildAllowed("report", ro.out, vm.count("allow-dirty") > 0);
  // SIGINT/SIGTERM/SIGHUP: makeReport stops at its next file and removes its temporary bundle.
  StopSignals signals;
  ro.stop = &StopSignals::flag();
  reports::ReportResult r;
  try {
    r = reports::makeReport(ro, std::cerr);
  } catch (const amos::Interrupted& e) {  // also while the inputs are read
    std::cerr << "amos report: stopped by " << StopSignals::name(StopSignals::signal()) << ": " << e.what()
              << "\n";
    return 128 + StopSignals::signal();
  }
  std::cout << "wrote " << ro.out << ": " << amos::plural(r.made.size(), "section") << " (";
  for (std::size_t i = 0; i < r.made.size(); ++i) std::cout << (i ? ", " : "") << r.made[i];
  std::cout << "), " << amos::plural(r.files.size(), "file") << ", " << amos::plural(r.notices.size(), "notice") << "\n";
  return 0;
}

}  // namespace amos::app
