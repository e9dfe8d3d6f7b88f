// A sweep's estimate read from the monotone regression of its means, for a response physics says
// is monotone when the fitted curve runs the other way (SweepOptions::trend; internal to libcalib).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "demcal/calib/sweep.hpp"

namespace demcal::calib {

struct MonotoneReading {
  std::vector<std::pair<double, double>> curve;  ///< (parameter, measurement), display units
  std::optional<double> x;                       ///< the parameter at the target, display units
  double std_error = 0.0;
  std::pair<double, double> interval{0.0, 0.0};
  std::string message;                           ///< how x was read, or why there is none
};

/// The fitted points' means (weighted by their successful repeats) made monotone by
/// isotonic_regression, joined by straight lines, and read at `target` (display units): the first
/// crossing from the lowest parameter. The standard error carries the pooled scatter of the repeats
/// about their means (each end of the crossing segment a mean over its pooled block) and the
/// target's own std through the segment's slope.
MonotoneReading read_monotone(const std::vector<SweepPoint>& points, double parameter_factor,
                              double measurement_factor, bool rising, double target, double target_std,
                              double confidence);

/// The curve at x (straight lines between its points, held flat past its ends).
double evaluate_monotone(const std::vector<std::pair<double, double>>& curve, double x);

}  // namespace demcal::calib
