// Sweep, fit, invert: the seed paper's calibration step in one call.
//
// The paper (Song et al. 2025) runs a virtual test at evenly spaced values of one parameter, fits a
// curve through the (measured value, parameter) pairs and reads the parameter off at the lab value:
//
//   calib::SweepOptions o;
//   o.parameter = "interaction:Chicken:PMMA:static_friction";
//   o.values = calib::parse_value_range("0.1:0.5:0.05", io::Dimension::dimensionless);
//   o.model = calib::CurveModel::quadratic;   // nullopt: chosen by AICc
//   o.target = 18.6 * M_PI / 180;             // SI, the lab's sliding angle
//   o.test.repeats = 10;
//   calib::SweepResult s = calib::run_sweep(deck, spec, o);
//   std::cout << s.text();                    // table, fit, mu at 18.6 deg with its std error
//   s.plot().write("sweep.svg");
//
// Every point uses the same seeds (common random numbers), so the swept response is smooth and the
// fit sees the parameter's effect, not the draw of orientations. All points' repeats run in one
// pool (options.test.jobs threads).
//
// Units: the curve is fitted in display units, as the paper writes its equations: the measurement
// in the rig's unit (deg, mm), the parameter in its display unit (parameter_display_unit: MPa for a
// modulus, SI otherwise). Fields named *_si are SI.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "demcal/calib/fit.hpp"
#include "demcal/calib/svg_plot.hpp"
#include "demcal/calib/virtual_test.hpp"
#include "demcal/io/units.hpp"

namespace demcal::calib {

/// "FROM:TO:STEP" (each with an optional unit, e.g. "10deg:30deg:5deg") -> FROM, FROM + STEP, ...
/// up to TO inclusive (within 1e-9 of a step), SI. Also "V1,V2,V3" for a list. Throws
/// std::invalid_argument for malformed text, STEP <= 0, TO < FROM or more than 10000 values.
std::vector<double> parse_value_range(const std::string& text, io::Dimension dimension);

/// The unit parameters of a dimension are shown and fitted in: "MPa" for pressure, "deg" for
/// angles, "mm" for lengths, "g" for masses, "" (SI) otherwise.
std::string parameter_display_unit(io::Dimension dimension);

struct SweepOptions {
  /// Parameter path (param_path.hpp), e.g. "interaction:Chicken:PMMA:static_friction".
  std::string parameter;
  /// Values of the parameter, SI, in the order simulated (at least 2 distinct).
  std::vector<double> values;
  /// Repeats, seed, jobs, progress (counted over every simulation of the sweep), cache.
  TestOptions test;
  /// Curve model; nullopt = automatic choice by fit.criterion among fit.candidates.
  std::optional<CurveModel> model;
  FitOptions fit;
  /// Which way the curve is fitted.
  /// - parameter_of_measurement (the paper's): x = measured value, y = parameter; the estimate is
  ///   the curve evaluated at the target (predict), with the fit's standard error.
  /// - measurement_of_parameter: x = parameter, y = measurement (the response curve); the
  ///   estimate inverts it at the target (invert_curve), with the target's std carried through.
  enum class Direction { parameter_of_measurement, measurement_of_parameter };
  Direction direction = Direction::parameter_of_measurement;
  /// Fit only the values where every repeat succeeded. The repeats of every value share their
  /// seeds (common random numbers), so a value with some repeats failed is a mean over other
  /// seeds, and, where the failures are physical (a pile that stays in the funnel as a plug),
  /// over the least extreme of them: it is shown but not fitted. false: every value with at
  /// least one repeat is fitted.
  bool complete_points = false;
  /// What physics says of the response, when it says anything: a pile's angle does not fall as
  /// cohesion rises. With a trend, a fitted curve that runs the other way between the lowest and
  /// the highest fitted value (repeats too few to resolve a weak effect over the pieces' scatter)
  /// is not inverted: the estimate is read from the monotone (isotonic) regression of the fitted
  /// means, weighted by their repeats and joined by straight lines (SweepResult::monotone). A fit
  /// that runs the trend's way is used as without one. Only with measurement_of_parameter.
  enum class Trend { none, rising, falling };
  Trend trend = Trend::none;
  /// Lab value of the measurement, SI; nullopt = fit only.
  std::optional<double> target;
  /// Standard deviation of the lab value, SI (0 = exact); used by measurement_of_parameter.
  double target_std = 0.0;
  bool IsValid(std::string* error) const;
};

struct SweepPoint {
  double parameter = 0.0;  ///< SI
  Measurement measurement;
  bool fitted = false;     ///< false when every repeat failed, or any with complete_points (left out of the fit)
};

struct SweepResult {
  std::string parameter;
  io::Dimension parameter_dimension = io::Dimension::dimensionless;
  std::string parameter_unit;   ///< display unit of the parameter ("" = SI)
  std::string quantity;         ///< e.g. "sliding angle"
  std::string measurement_unit; ///< e.g. "deg"
  io::Dimension measurement_dimension = io::Dimension::dimensionless;
  TestSpec spec;
  SweepOptions::Direction direction = SweepOptions::Direction::parameter_of_measurement;
  std::vector<SweepPoint> points;
  /// The curve (display units). fit.converged = false with the reason in fit.message when fewer
  /// than 3 points succeeded or the fit failed.
  FitResult fit;
  std::optional<double> target_si;
  /// The parameter at the target, SI, and its standard error; nullopt without a target or when
  /// the curve does not reach it (estimate_message says why).
  std::optional<double> estimate_si;
  double estimate_std_error_si = 0.0;
  std::pair<double, double> estimate_interval_si{0.0, 0.0};  ///< confidence interval (fit.confidence)
  bool estimate_inside_range = false;  ///< false = extrapolated beyond the swept values
  std::string estimate_message;
  /// The monotone regression of the fitted means (display units: parameter, measurement) when the
  /// estimate was read from it (SweepOptions::trend against the fit's way); empty otherwise.
  std::vector<std::pair<double, double>> monotone;
  int simulations = 0;      ///< repeats simulated (cache hits included)
  double wall_time = 0.0;   ///< s

  /// The smallest and largest parameter values the fit used, SI ({inf, -inf} when none).
  std::pair<double, double> fitted_range_si() const;
  /// The response curve the estimate is read from, at parameter x (display units): the monotone
  /// regression joined by straight lines (held flat past its ends) when there is one, else the fit.
  double response(double x) const;
  /// Table of points (parameter, mean, std, repeats), the fit and the estimate.
  std::string text() const;
  std::string json() const;
  /// Every repeat (open circles), the means, the fitted curve and the target line.
  Plot plot() const;
};

/// Run the sweep: one virtual test per value (deck with the parameter set; spec as given), then the
/// fit and, with a target, the estimate. Throws std::invalid_argument for bad options, an unknown
/// parameter path (ParameterPathError) or a value the parameter does not accept, before anything
/// runs. A fit that cannot be made is reported in the result, not thrown.
SweepResult run_sweep(const io::Deck& deck, const TestSpec& spec, const SweepOptions& options);

}  // namespace demcal::calib
