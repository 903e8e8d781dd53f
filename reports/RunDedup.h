// Each run counted once across the inputs of amos report (docs/reports.md): the same run
// found again, identical, in another results directory (a merged directory and one of its
// shards, as `amos report RESULTS/*` over the Slurm layout gives) is dropped with a note;
// a different record of the same run (experiment and key) is an error naming both places.
#pragma once

#include "reports/Inputs.h"

namespace amos::reports {

// Drops repeated records and kept series from in.results (and their trial and learning
// outputs from in.trials, in.learns); appends one note per pair of directories to
// in.notes. Within one records.jsonl the first record of a key counts (as amos run).
// Throws InputError on a conflict.
void dedupRuns(Inputs& in);

}  // namespace amos::reports
