// Direct inverse: the parameter value whose simulated measurement equals the lab value.
//
// Where the sweep (sweep.hpp) fits a curve through a fixed grid, the solver simulates only where it
// needs to: it brackets the root between the bounds and shrinks the bracket by regula falsi with
// bisection safeguards until the measurement is within `tolerance` of the target. Every evaluation
// averages the same seeds (common random numbers), so the response is a deterministic, nearly
// smooth function of the parameter and the bracket is honest.
//
//   calib::SolveOptions o;
//   o.parameter = "interaction:Chicken:PMMA:static_friction";
//   o.lower = 0.1; o.upper = 0.9;
//   o.target = 18.6 * M_PI / 180;       // SI
//   o.test.repeats = 5;
//   calib::SolveResult r = calib::solve_parameter(deck, spec, o);
//   if (r.converged) use(r.estimate);   // r.simulations says what it cost
//
// With points_per_round > 1, several points of the bracket are simulated in each round.
#pragma once

#include <string>
#include <vector>

#include "demcal/calib/svg_plot.hpp"
#include "demcal/calib/virtual_test.hpp"

namespace demcal::calib {

struct SolveOptions {
  std::string parameter;   ///< parameter path (param_path.hpp)
  double lower = 0.0;      ///< SI, lower bound of the search
  double upper = 0.0;      ///< SI, upper bound (> lower)
  double target = 0.0;     ///< SI, the lab value of the test's measurement
  /// Stop when |measurement - target| <= tolerance (SI). 0 = 1 % of |target|.
  double tolerance = 0.0;
  /// Stop when the bracket is narrower than this (SI, parameter units). 0 = 1e-3 (upper - lower).
  double parameter_tolerance = 0.0;
  /// Limit on evaluations (each = `test.repeats` simulations), bounds included.
  int max_evaluations = 24;
  /// Points simulated per round inside the bracket (1..4): more points use more cores per round
  /// but take a different path to the root. A fixed number, never derived from the core count,
  /// so that results do not depend on `test.jobs` or the machine.
  int points_per_round = 1;
  /// Repeats, seed, jobs, progress (per evaluation batch), cache.
  TestOptions test;
  bool IsValid(std::string* error) const;
};

/// One simulated point: the parameter value and the averaged measurement there.
struct SolveEvaluation {
  double parameter = 0.0;  ///< SI
  Measurement measurement;
  double residual = 0.0;   ///< measurement - target, SI (NaN when every repeat failed)
};

struct SolveResult {
  std::string parameter;
  io::Dimension parameter_dimension = io::Dimension::dimensionless;
  std::string quantity, measurement_unit;
  io::Dimension measurement_dimension = io::Dimension::dimensionless;
  TestSpec spec;
  double target = 0.0, tolerance = 0.0;  ///< SI
  /// True when an evaluated point met the tolerance, or the bracket shrank below
  /// parameter_tolerance around a sign change.
  bool converged = false;
  /// False when the readings at the two bounds lay on one side of the target: then the
  /// estimate is the closer bound, and estimate_std_error and bracket are NaN.
  bool bracketed = true;
  std::string message;            ///< how it ended (bracket not found, tolerance met, ...)
  double estimate = 0.0;          ///< SI: the best point (smallest |residual|), or the bracket's
                                  ///< secant root when the bracket closed first
  double residual = 0.0;          ///< SI, at the best evaluated point
  /// SI: the measurement's standard error at the best point divided by the local slope (the
  /// uncertainty that the repeats' scatter leaves in the parameter); NaN without a slope.
  double estimate_std_error = 0.0;
  std::pair<double, double> bracket{0.0, 0.0};  ///< SI, final interval with a sign change
  std::vector<SolveEvaluation> evaluations;     ///< in the order simulated
  int simulations = 0;            ///< repeats simulated (cache hits included)
  double wall_time = 0.0;         ///< s

  std::string text() const;
  std::string json() const;
  /// Measurement against parameter: every evaluation, its spread, the target line and the estimate.
  Plot plot() const;
};

/// Find the parameter value in [lower, upper] at which the test's mean measurement equals the
/// target. Throws std::invalid_argument for bad options or an unknown path before anything runs.
/// When the bounds do not bracket the target (both measurements on one side), returns
/// converged = false, message saying which bound came closest and by how much.
SolveResult solve_parameter(const io::Deck& deck, const TestSpec& spec, const SolveOptions& options);

}  // namespace demcal::calib
