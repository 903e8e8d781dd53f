// LRC, elevator reflex (one unit per leg): when the leg meets an obstacle during swing,
// lift it higher. Triggers (any of): the leg's preprocessed IR > 0.9; its foot contact
// signal at exactly -1; and, as in the original, for the CTr joint its forward model's
// negative error > 6.5, for the TC joint the TC error flag (CTr high although the foot
// is in contact, from the previous step). Acts only in the swing phase (TC signal
// rising): CTr := 1.0 (up), FTi := 0.7, TC shifted back by 0.8 if its angle > 0.4.
#pragma once

#include <array>

#include "robot/RobotIO.h"

namespace amos::control {

struct ElevatorInputs {
  std::array<double, kLegs> ir{};         // preprocessed IR (0/1)
  std::array<double, kLegs> fs{};         // preprocessed foot contact
  std::array<double, kLegs> error_neg{};  // searching-reflex negative error, per leg
  std::array<double, kLegs> tc_error{};   // TC error flags of the previous step
  std::array<double, kLegs> delta_tc{};   // change of the TC signal (swing when > 0)
  std::array<double, kMotors> angle{};    // normalized joint angle sensors
};

// Applies the reflex to the 18 leg commands in place.
void applyElevatorReflex(const ElevatorInputs& in, std::array<double, kMotors>& cmd);

// TC error flag per leg: CTr command > 0.8 while the foot is in contact (fs < -0.99).
std::array<double, kLegs> tcErrorFlags(const std::array<double, kMotors>& cmd,
                                       const std::array<double, kLegs>& fs);

}  // namespace amos::control
