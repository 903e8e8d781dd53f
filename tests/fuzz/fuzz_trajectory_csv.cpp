// Recorded trajectories for the energetics replay (energetics::readTrajectoryCsv reads a
// path: the input is written to a scratch file). Accepted rows must be consistent.
#include "energetics/Replay.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const energetics::ElectricalParams params;
  const std::string& path = fuzz::writeScratch(data, size, ".csv");
  const auto loaded = fuzz::loadOrRefused(path, [&] { return energetics::readTrajectoryCsv(path, params); });
  if (!loaded) return 0;
  const energetics::RecordedTrajectory& tr = *loaded;
  const std::size_t n = tr.time_s.size();
  AMOS_FUZZ_CHECK(n > 0);
  for (const auto* v : {&tr.duty, &tr.torque_nm, &tr.omega_rad_s, &tr.command, &tr.joint_rad})
    AMOS_FUZZ_CHECK(v->empty() || v->size() == n);
  AMOS_FUZZ_CHECK(tr.measured_current_a.empty() || tr.measured_current_a.size() == n);
  return 0;
}
