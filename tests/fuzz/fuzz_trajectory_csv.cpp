// Recorded trajectories for the energetics replay (energetics::readTrajectoryCsv reads a
// path: the input is written to a scratch file). Accepted rows must be consistent.
#include "energetics/Replay.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const energetics::ElectricalParams params;
  const std::string& path = fuzz::writeScratch(data, size, ".csv");
  try {
    const energetics::RecordedTrajectory tr = energetics::readTrajectoryCsv(path, params);
    const std::size_t n = tr.time_s.size();
    AMOS_FUZZ_CHECK(n > 0);
    for (const auto* v : {&tr.duty, &tr.torque_nm, &tr.omega_rad_s, &tr.command, &tr.joint_rad})
      AMOS_FUZZ_CHECK(v->empty() || v->size() == n);
    AMOS_FUZZ_CHECK(tr.measured_current_a.empty() || tr.measured_current_a.size() == n);
  } catch (const std::runtime_error& e) {
    AMOS_FUZZ_CHECK(std::string(e.what()).rfind(path, 0) == 0);  // names the file
  }
  return 0;
}
