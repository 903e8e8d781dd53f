// The error of a simulation that left the physically meaningful region, in a header of its
// own (no Simbody) so that the trial judge (sim/TrialJudge.h) can tell it from other errors
// without the Simbody headers.
#pragma once

#include <stdexcept>

namespace amos::model {

// The simulation left the physically meaningful region (NaN/Inf, runaway speeds).
class Diverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace amos::model
