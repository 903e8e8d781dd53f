#include "reports/RunDedup.h"
#include "common/Plural.h"
#include "records/SameRun.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

namespace amos::reports {

void dedupRuns(Inputs& in) {
  struct Where {
    std::size_t dir, rec;  // indices: stable while records are being dropped
  };
  std::map<std::pair<std::string, std::string>, Where> first;  // (experiment, key)
  std::set<std::pair<std::string, std::string>> seriesSeen;
  std::set<std::string> droppedSeries;  // directories of series kept only once
  for (std::size_t d = 0; d < in.results.size(); ++d) {
    ResultsDir& r = in.results[d];
    std::vector<Record> kept;
    std::map<std::string, long> again;  // file it is also in -> identical records
    long repeatedHere = 0;
    for (Record& R : r.records) {
      const auto id = std::make_pair(R.experiment, R.key);
      const auto it = first.find(id);
      if (it == first.end()) {
        first[id] = {d, kept.size()};
        kept.push_back(std::move(R));
        continue;
      }
      if (it->second.dir == d) {  // twice in one file (e.g. a resumed run raced): the first counts
        ++repeatedHere;
        continue;
      }
      const Record& F = in.results[it->second.dir].records[it->second.rec];
      if (!records::sameRun(F.j, R.j))
        throw InputError(R.where() + ": run '" + R.key + "' of experiment " + R.experiment +
                         " is recorded differently in " + F.where() +
                         " (results of two configurations or sessions); give only one of them");
      ++again[F.file];
    }
    r.records = std::move(kept);
    if (repeatedHere)
      in.notes.push_back(r.path + "/records.jsonl: " + amos::plural(repeatedHere, "record") +
                         (repeatedHere == 1 ? " repeats" : " repeat") + " a run key of the same file; the first of each counts");
    for (const auto& [file, n] : again)
      in.notes.push_back(r.path + ": " + amos::plural(n, "record") + (n == 1 ? " is" : " are") + " also in " + file +
                         " (identical: a merged directory and its shard?); each run counted once");
    std::vector<Series> series;
    for (Series& s : r.series)
      if (seriesSeen.insert({s.experiment, s.key}).second) series.push_back(std::move(s));
      else droppedSeries.insert(s.dir);
    r.series = std::move(series);
  }
  auto dropped = [&](const auto& o) { return droppedSeries.count(o.dir) > 0; };
  in.trials.erase(std::remove_if(in.trials.begin(), in.trials.end(), dropped), in.trials.end());
  in.learns.erase(std::remove_if(in.learns.begin(), in.learns.end(), dropped), in.learns.end());
}

}  // namespace amos::reports
