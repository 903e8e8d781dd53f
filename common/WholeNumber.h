// A whole number in a JSON file, written either way: 20 or 20.0 (a value that a script or
// another JSON writer made a double) are the same count; 20.5, 1e300 and text are not.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

namespace amos {

// The value as an integer if it is a number with no fractional part within
// [-2^63, 2^63) (unsigned values up to 2^64 too, as uint64 when asked); nullopt otherwise.
inline std::optional<std::int64_t> wholeNumber(const nlohmann::json& v) {
  if (v.is_number_unsigned()) {
    const std::uint64_t u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(INT64_MAX)) return std::nullopt;
    return static_cast<std::int64_t>(u);
  }
  if (v.is_number_integer()) return v.get<std::int64_t>();
  if (!v.is_number_float()) return std::nullopt;
  const double d = v.get<double>();
  // 9.2e18 = 2^63: the largest double below it converts exactly
  if (!std::isfinite(d) || d != std::floor(d) || d < -9.2e18 || d > 9.2e18) return std::nullopt;
  return static_cast<std::int64_t>(d);
}

inline std::optional<std::uint64_t> wholeUnsignedNumber(const nlohmann::json& v) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  const auto w = wholeNumber(v);
  if (!w || *w < 0) return std::nullopt;
  return static_cast<std::uint64_t>(*w);
}

}  // namespace amos
