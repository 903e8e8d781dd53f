#include "energetics/CurrentSensor.h"

#include <cmath>
#include <stdexcept>

namespace amos::energetics {

CurrentSensor::CurrentSensor(const CurrentSensorParams& p) : p_(p) {
  if (p_.adc_bits < 1 || p_.adc_bits > 16 || !(p_.vref_v > 0) || !(p_.sensitivity_v_per_a > 0) ||
      !(p_.noise_counts_sd >= 0))
    throw std::invalid_argument("CurrentSensor: invalid parameters");
  max_count_ = (1 << p_.adc_bits) - 1;
}

double CurrentSensor::ampsPerCount() const {
  return p_.vref_v / static_cast<double>(1 << p_.adc_bits) / p_.sensitivity_v_per_a;
}

double CurrentSensor::decode(int count) const {
  if (count < 0) count = 0;
  if (count > max_count_) count = max_count_;
  const double volts = count * p_.vref_v / static_cast<double>(1 << p_.adc_bits);
  return (volts - p_.offset_v) / p_.sensitivity_v_per_a;
}

int CurrentSensor::encode(double amps) const {
  if (std::isnan(amps)) throw std::invalid_argument("CurrentSensor::encode: NaN current");
  const double volts = p_.offset_v + amps * p_.sensitivity_v_per_a;
  const double c = std::round(volts * static_cast<double>(1 << p_.adc_bits) / p_.vref_v);
  if (c <= 0) return 0;
  if (c >= max_count_) return max_count_;
  return static_cast<int>(c);
}

int CurrentSensor::encode(double amps, std::mt19937_64& rng) const {
  if (!(p_.noise_counts_sd > 0)) return encode(amps);
  std::normal_distribution<double> n(0.0, p_.noise_counts_sd);
  // Noise in amperes before quantisation, so it dithers the ADC like the real one.
  return encode(amps + n(rng) * ampsPerCount());
}

}  // namespace amos::energetics
