// app/'s commands name what moved from app/ to sim/ (#15) unqualified, as before the move:
// every sim/ header includes this, so app code keeps its spelling (TrialSpec, runTrial, ...).
#pragma once

namespace amos::sim {}
namespace amos::app {
using namespace amos::sim;
}
