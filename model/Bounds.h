// Bounds shared by the command line and the files that set the same quantities (issue 16,
// class 4): a value `amos trial --max-step` refuses must be refused in a robot description
// and an experiment file too, with one definition for both.
#pragma once

namespace amos::model {

struct Bound {
  double lo, hi;
  const char* text;  // "[lo, hi] unit", for messages
  bool contains(double v) const { return v >= lo && v <= hi; }  // false for NaN
};

// Largest integration step: below 1e-5 s a trial takes hours (1e-8 never ends; ~5e-11
// overflows the substep count); above 0.01 s the contacts are unstable.
inline constexpr Bound kMaxStepS{1e-5, 0.01, "[1e-5, 0.01] s"};
// Control loop rate, and the same as a period.
inline constexpr Bound kControlRateHz{1, 1000, "[1, 1000] Hz"};
inline constexpr Bound kControlPeriodS{1e-3, 1, "[0.001, 1] s"};
// Sensor noise amplitude (fraction of full scale).
inline constexpr Bound kSensorNoise{0, 0.5, "[0, 0.5]"};
// Gravity: 0 lets the robot float and makes weight-normalised results (specific resistance,
// stall checks) divide by zero; 100 m/s^2 is ten Earths.
inline constexpr Bound kGravity{0.1, 100, "[0.1, 100] m/s^2"};

}  // namespace amos::model
