// Reading what amos writes: results directories (docs/results.md), single-trial outputs
// (amos trial --out), learning runs (amos learn --out) and validations (amos validate --out).
// Every parse error names the file and, where there is one, the line.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plot/SeriesCsv.h"  // InputError, readJsonFile, CsvTable (the series reader)

namespace amos::reports {

struct Record {
  std::string file;
  int line = 0;
  std::string key, experiment, kind, outcome;
  nlohmann::json j;
  // params.NAME as a number (NaN when absent or not a number).
  double param(const std::string& name) const;
  std::string paramText(const std::string& name) const;  // "" when absent
  double num(const std::string& name) const;              // top-level number or NaN
  std::string where() const { return file + ":" + std::to_string(line); }
};

// One kept time series of a results directory (series/<key>/...).
struct Series {
  std::string dir;    // directory holding the files
  std::string key;    // path below series/
  std::string experiment;  // of the record that names it, "" if none does
  bool learning = false;   // learning.csv (else timeseries.csv)
};

struct ResultsDir {
  std::string path;
  nlohmann::json manifest;  // null when absent
  std::vector<Record> records;
  nlohmann::json weights;   // null when absent
  std::string weights_path;
  std::vector<Series> series;
  std::vector<std::string> partial_notices;
};

struct TrialOutput {  // amos trial --out DIR, or a kept trial series
  std::string dir, label;
  nlohmann::json summary;  // null when absent
};

struct LearnOutput {  // amos learn --out DIR, or a kept learning series
  std::string dir, label;
  nlohmann::json summary;
};

struct ValidationOutput {  // amos validate --out DIR
  std::string dir;
  nlohmann::json summary;
};

struct CpgOutput {  // amos cpg --out DIR: the CPG's rhythm against c (Fig. 6B)
  std::string dir;
  nlohmann::json doc;  // cpg_rhythm.json
};

struct Inputs {
  std::vector<ResultsDir> results;
  std::vector<CpgOutput> cpgs;
  std::vector<TrialOutput> trials;
  std::vector<LearnOutput> learns;
  std::vector<ValidationOutput> validations;
  std::vector<std::string> recognised;  // one line per input path: "PATH: what"
  std::vector<std::string> notes;       // inputs read once, runs counted once (RunDedup.h)
};

// Recognises every path (see docs/reports.md) and reads its small files; large time series
// are read when a figure needs them. A directory given twice is read once, each run counted
// once (dedupRuns), a report bundle is refused. Throws InputError.
Inputs readInputs(const std::vector<std::string>& paths);

// Gait name of a record (params.gait, else from params.c), "" if neither.
std::string gaitOf(const Record& r);
// The gaits of the study (world/Gaits.h) in order of c; index or -1.
const std::vector<std::string>& gaitNames();
int gaitIndex(const std::string& name);

}  // namespace amos::reports
