// The accepted interval of a number read from a file, shared by the deck, lab and experiment
// readers (not installed): a diagnostic names the text of the range as what was expected.
#pragma once

#include <cmath>
#include <numbers>

#include "demcal/io/units.hpp"

namespace demcal::io::detail {

/// Inclusive/exclusive bounds of a value and the words for its message.
struct Range {
  double lo = -INFINITY, hi = INFINITY;
  bool lo_open = false, hi_open = false;
  const char* text = nullptr;  ///< e.g. "a value > 0"; nullptr = any finite value
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
};

constexpr Range kAny{};
constexpr Range kPositive{0.0, INFINITY, true, false, "a value > 0"};
constexpr Range kNonNegative{0.0, INFINITY, false, false, "a value >= 0"};
constexpr Range kPoisson{0.0, 0.5, false, true, "0 <= poisson < 0.5"};
constexpr Range kUnitFraction{0.0, 1.0, false, false, "a fraction in [0, 100] %"};
constexpr Range kAcuteAngle{0.0, std::numbers::pi / 2, true, true, "an angle between 0 and 90 deg"};
constexpr Range kStartAngle{0.0, std::numbers::pi / 2, false, true, "an angle in [0, 90) deg"};

/// A set-up value a kind of test takes (experiment-format.md, lab-format.md): its name,
/// dimension and range.
struct SetupSpec {
  const char* name;
  Dimension dimension;
  Range range;
};

}  // namespace demcal::io::detail
