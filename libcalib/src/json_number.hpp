// JSON has no NaN or infinity: calibration results write them as null (internal to libcalib).
#pragma once

#include <cmath>

#include <nlohmann/json.hpp>

namespace demcal::calib {

/// v, or null when v is not finite.
inline nlohmann::ordered_json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace demcal::calib
