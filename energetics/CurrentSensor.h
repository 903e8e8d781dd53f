// The robot's built-in current sensor (BICS): a ZAP 25 Hall sensor (37 mV/A around a
// 2.5 V offset) read by an 8-bit ADC with a 5 V reference, sampled once per control step:
//   I = (count * 5/256 - 2.5) / 0.037 A,  count in 0..255 (saturating).
// One count is 5/256/0.037 = 0.528 A.
#pragma once

#include <random>

#include "energetics/ServoElectrical.h"

namespace amos::energetics {

class CurrentSensor {
 public:
  explicit CurrentSensor(const CurrentSensorParams& p = {});

  const CurrentSensorParams& params() const { return p_; }
  int maxCount() const { return max_count_; }
  double ampsPerCount() const;          // LSB in amperes
  double decode(int count) const;       // count -> A (count clamped into 0..max)
  int encode(double amps) const;        // A -> nearest count, saturating, no noise
  // A -> count with the configured Gaussian noise (noise_counts_sd) drawn from rng.
  int encode(double amps, std::mt19937_64& rng) const;
  double minCurrent() const { return decode(0); }
  double maxCurrent() const { return decode(max_count_); }

 private:
  CurrentSensorParams p_;
  int max_count_;
};

}  // namespace amos::energetics
