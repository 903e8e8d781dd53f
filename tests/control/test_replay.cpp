// Replays the recording from the original simulation (flat ground, c = 0.03, sensor
// noise, realistic foot transitions, nonzero BY_ori) and compares all 19 commands.
#include <gtest/gtest.h>

#include "Harness.h"
#include "VectorData.h"

using namespace amos::control;
using namespace amos::control::test;

TEST(ReplayVector, OriginalSimulationCommandsBitExact) {
  const Table in = loadTable("replay_inputs.csv");
  const Table want = loadTable("replay_commands.csv");
  const ControllerConfig cfg = ControllerConfig::original(0.03);
  ControllerState s = makeState(cfg);
  size_t next = 0;
  long tcErrorFlags = 0, searchSteps = 0, noContact = 0;
  for (size_t k = 0; k < in.rows.size(); ++k) {
    const auto& r = in.rows[k];
    OriginalSensors o;
    // Stored thresholded (see make_data.py): 1.0/0.0 lie on the same side of the
    // controller's thresholds as the recorded raw values.
    for (int l = 0; l < amos::kLegs; ++l) {
      o.fs[l] = r[in.col("fc" + std::to_string(l))];
      o.ir[l] = r[in.col("ir" + std::to_string(l))];
      o.angle[l] = r[in.col("tc" + std::to_string(l))];
      noContact += o.fs[l] == 0.0;
    }
    o.us = {r[in.col("usR")], r[in.col("usL")]};
    o.by_ori = r[in.col("s119")];
    stepOriginal(cfg, s, o);
    for (double e : s.acc_error) searchSteps += e > 0.1;
    for (int l = 0; l < amos::kLegs; ++l) tcErrorFlags += s.tc_error[l] > 0.0;
    if (next < want.rows.size() && want.rows[next][0] == static_cast<double>(k)) {
      for (int m = 0; m < amos::kMotors; ++m)
        EXPECT_EQ(s.cmd.cmd[m], want.rows[next][m + 1]) << "row " << k << " " << amos::motorName(m);
      ++next;
    }
  }
  EXPECT_EQ(next, want.rows.size());
  // The trace exercises the searching reflex and the (right-side) steering, which the
  // synthetic vectors do not. The elevator is only armed here (TC error flags; IR stays
  // below 0.4 and the TC trigger never meets an angle > 0.4 in swing): its effect is
  // covered by the unit test ElevatorReflex.LiftsOnlyInSwing.
  EXPECT_GT(noContact, 500);
  EXPECT_GT(searchSteps, 0);
  EXPECT_GT(tcErrorFlags, 0);
  EXPECT_NE(s.steer[0], s.steer[1]);
}
