// JSON has no NaN or infinity: calibration results write them as null (internal to libcalib).
#pragma once

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

namespace demcal::calib {

/// v, or null when v is not finite.
inline nlohmann::ordered_json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

/// The inverse: null reads back as NaN.
inline double number_or_nan(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

}  // namespace demcal::calib
