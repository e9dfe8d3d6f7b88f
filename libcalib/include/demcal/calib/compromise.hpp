// One parameter, several lab tests that it moves: the value that misses them least together.
//
// A sweep reads a parameter off one test. When two tests each move the same coefficient (a
// peanut's rolling friction moves both its roll on a peanut board and the angle of a peanut pile),
// each read alone gives its own value, and the one read last is kept while the other test's row
// misses. The compromise sweeps the parameter through every test (run_sweep, response curves:
// x = parameter) and keeps the value that minimises
//
//   J(x) = sum_i ((f_i(x) - lab_i) / tolerance_i)^2
//
// over the range every curve was fitted on: each miss counted in units of its own tolerance, as
// Design-Expert's multi-response optimisation weighs responses by what each may miss. J = 0 where
// the curves agree; where they do not, the value sits between their readings, nearer the one
// whose curve is steeper in tolerances.
//
//   std::vector<calib::SweepResult> sweeps = {run_sweep(deck, roll, o1), run_sweep(deck, pile, o2)};
//   calib::Compromise c = calib::compromise(sweeps, {0.0047, 1.0 * M_PI / 180});
//   // c.estimate_si, c.terms[i].reading_si, c.terms[i].misses (in tolerances)
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "demcal/calib/sweep.hpp"

namespace demcal::calib {

/// One test at the compromise value.
struct CompromiseTerm {
  double target_si = 0.0;     ///< the lab value
  double tolerance_si = 0.0;  ///< what the test may miss by (> 0)
  double reading_si = 0.0;    ///< the test's response curve at the compromise value
  /// Standard error of that reading, from the fit's covariance (delta method); NaN when the
  /// reading comes from a monotone regression or a fit without a covariance.
  double reading_std_error_si = 0.0;
  /// (reading - target) / tolerance: within the tolerance when |misses| <= 1.
  double misses = 0.0;
};

struct Compromise {
  bool ok = false;
  std::string message;  ///< what was found, or why there is no value
  double estimate_si = 0.0;
  /// First order in every fit's parameters (their covariance) through the minimum's condition
  /// sum_i w_i f_i'(x) (f_i(x) - lab_i) = 0 (w_i = 1 / tolerance_i^2), the slopes' errors
  /// included; the lab values are taken as exact. NaN when a curve is a monotone regression or
  /// has no covariance, and at an end of the range, where the condition does not hold.
  double estimate_std_error_si = 0.0;
  /// The common fitted range (SI) the minimum was searched in: the overlap of every sweep's. NaN
  /// when there is none (no overlap, or a sweep refused before it). compromise_plot draws the
  /// curves over it: a Compromise put together by hand needs it set to be plotted.
  double range_lo_si = NAN, range_hi_si = NAN;
  bool at_range_end = false;   ///< the minimum lies on an end of that range
  double cost = 0.0;           ///< J at the estimate
  std::vector<CompromiseTerm> terms;  ///< in the order of the sweeps
};

/// The compromise of sweeps of one parameter (same path, each with a target and a response curve,
/// SweepOptions::Direction::measurement_of_parameter), each miss weighed by its tolerance (SI, in
/// the sweep's measurement dimension, > 0). The minimum is searched on a grid of 2000 intervals of
/// the range every sweep fitted, then refined by golden section. A sweep without a target or a
/// usable curve, mismatched sizes or non-positive tolerances give ok = false and say why.
Compromise compromise(const std::vector<SweepResult>& sweeps, const std::vector<double>& tolerances_si);

/// Each test's miss in its tolerances against the parameter: its response curve over the common
/// range and its swept means, the band -1 .. +1 where a test is within its tolerance, and the
/// value kept. Needs the sweeps `c` was computed from (c.ok).
Plot compromise_plot(const std::vector<SweepResult>& sweeps, const Compromise& c);

}  // namespace demcal::calib
