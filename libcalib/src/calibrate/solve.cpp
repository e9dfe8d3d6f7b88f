// Direct inverse (solve.hpp): bracket, then regula falsi with bisection safeguards, several points
// per round when there are more threads than repeats.
#include "demcal/calib/solve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "demcal/calib/param_path.hpp"
#include "demcal/calib/sweep.hpp"
#include "calibrate/parameter_cases.hpp"
#include "json_number.hpp"

namespace demcal::calib {

namespace {

/// Points to simulate next inside the bracket [a, b] with residuals fa, fb of opposite signs.
/// The regula-falsi root, kept 5 % of the width away from the ends (a root at an end makes no
/// progress), or the midpoint when the last round did not halve the bracket; with k > 1, the
/// remaining points split the bracket evenly.
std::vector<double> next_points(double a, double fa, double b, double fb, int k, bool bisect) {
  const double w = b - a;
  double x = bisect ? a + w / 2 : a - fa * w / (fb - fa);
  x = std::clamp(x, a + 0.05 * w, b - 0.05 * w);
  std::vector<double> pts{x};
  for (int i = 1; i < k; ++i) {
    const double p = a + w * i / k;
    if (std::abs(p - x) > 0.02 * w) pts.push_back(p);
  }
  return pts;
}

}  // namespace

bool SolveOptions::IsValid(std::string* error) const {
  std::string e;
  if (parameter.empty()) e = "no parameter path given";
  else if (!std::isfinite(lower) || !std::isfinite(upper) || !(upper > lower))
    e = fmt::format("bounds must be finite with lower < upper, got {} .. {}", lower, upper);
  else if (!std::isfinite(target)) e = "the target must be finite";
  else if (!(tolerance >= 0) || !(parameter_tolerance >= 0)) e = "tolerances must be >= 0";
  else if (max_evaluations < 3) e = fmt::format("max_evaluations must be >= 3, got {}", max_evaluations);
  else if (points_per_round < 1 || points_per_round > 4) e = fmt::format("points_per_round must be 1..4, got {}", points_per_round);
  else test.IsValid(&e);
  if (error) *error = e;
  return e.empty();
}

SolveResult solve_parameter(const io::Deck& deck, const TestSpec& spec, const SolveOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const Rig* rig = find_rig(spec.kind);
  if (!rig) throw std::invalid_argument(fmt::format("unknown test '{}'", spec.kind));

  SolveResult r;
  r.parameter = options.parameter;
  r.parameter_dimension = parameter_dimension(deck, options.parameter);
  r.quantity = std::string(rig->quantity);
  r.measurement_unit = std::string(rig->display_unit);
  r.measurement_dimension = rig->dimension;
  r.spec = spec;
  r.target = options.target;
  r.tolerance = options.tolerance > 0 ? options.tolerance : 0.01 * std::abs(options.target);
  const double xtol = options.parameter_tolerance > 0 ? options.parameter_tolerance : 1e-3 * (options.upper - options.lower);
  const auto evaluate = [&](const std::vector<double>& values) {
    std::vector<Measurement> ms = run_virtual_tests(cases_at(deck, spec, options.parameter, values), options.test);
    for (std::size_t i = 0; i < ms.size(); ++i) {
      r.simulations += static_cast<int>(ms[i].repeats.size());
      const double res = ms[i].repeats_ok > 0 ? ms[i].value - options.target : std::numeric_limits<double>::quiet_NaN();
      r.evaluations.push_back({values[i], std::move(ms[i]), res});
    }
  };
  const auto finish = [&](bool converged, std::string message) {
    r.converged = converged;
    r.message = std::move(message);
    r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };

  // The bounds first: cases_at throws for a bound the parameter does not accept, before any run.
  evaluate({options.lower, options.upper});
  const double f_lo = r.evaluations[0].residual, f_hi = r.evaluations[1].residual;
  const double mf = io::display_factor(r.measurement_unit, r.measurement_dimension);
  const std::string unit = r.measurement_unit.empty() ? "" : " " + r.measurement_unit;
  if (!std::isfinite(f_lo) || !std::isfinite(f_hi))
    return finish(false, fmt::format("every repeat failed at the {} bound: {}", std::isfinite(f_lo) ? "upper" : "lower",
                                     r.evaluations[std::isfinite(f_lo) ? 1 : 0].measurement.repeats.front().failure));
  if (f_lo * f_hi > 0) {
    const bool lo_closer = std::abs(f_lo) < std::abs(f_hi);
    r.bracketed = false;
    r.estimate = lo_closer ? options.lower : options.upper;
    r.residual = lo_closer ? f_lo : f_hi;
    r.estimate_std_error = std::numeric_limits<double>::quiet_NaN();
    r.bracket = {r.estimate_std_error, r.estimate_std_error};
    return finish(false, fmt::format("the bounds do not bracket the target {:.5g}{}: the {} gives {:.5g}{} at {:.5g} and "
                                     "{:.5g}{} at {:.5g}; widen the bounds on the side of the {} bound",
                                     options.target / mf, unit, r.quantity, r.evaluations[0].measurement.value / mf, unit,
                                     options.lower, r.evaluations[1].measurement.value / mf, unit, options.upper,
                                     lo_closer ? "lower" : "upper"));
  }

  const int per_round = std::clamp(options.points_per_round, 1, 4);
  double a = options.lower, fa = f_lo, b = options.upper, fb = f_hi;
  bool bisect = false;
  std::string end;
  bool converged = false;
  while (true) {
    const auto best = std::min_element(r.evaluations.begin(), r.evaluations.end(), [](const auto& p, const auto& q) {
      return std::abs(p.residual) < std::abs(q.residual) || std::isnan(q.residual);
    });
    r.estimate = best->parameter;
    r.residual = best->residual;
    if (std::abs(best->residual) <= r.tolerance) {
      converged = true;
      end = fmt::format("within the tolerance {:.3g}{} of the target", r.tolerance / mf, unit);
      break;
    }
    if (b - a <= xtol) {
      converged = true;
      r.estimate = a - fa * (b - a) / (fb - fa);
      end = fmt::format("bracket narrower than {:.3g}: the response steps across the target there", xtol);
      break;
    }
    const int left = options.max_evaluations - static_cast<int>(r.evaluations.size());
    if (left <= 0) {
      end = fmt::format("stopped after {} evaluations without meeting the tolerance", r.evaluations.size());
      break;
    }
    const double width = b - a;
    evaluate(next_points(a, fa, b, fb, std::min(per_round, left), bisect));
    // The narrowest interval with a sign change among everything simulated inside [a, b].
    std::vector<std::pair<double, double>> pts;
    for (const auto& e : r.evaluations)
      if (e.parameter >= a && e.parameter <= b) pts.emplace_back(e.parameter, e.residual);
    std::sort(pts.begin(), pts.end());
    if (std::any_of(pts.begin(), pts.end(), [](const auto& p) { return std::isnan(p.second); })) {
      end = "every repeat failed at a point inside the bracket (see the evaluations)";
      break;
    }
    double best_w = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
      if (pts[i].second * pts[i + 1].second <= 0 && pts[i + 1].first - pts[i].first < best_w) {
        best_w = pts[i + 1].first - pts[i].first;
        a = pts[i].first; fa = pts[i].second;
        b = pts[i + 1].first; fb = pts[i + 1].second;
      }
    bisect = (b - a) > 0.5 * width;  // regula falsi stalls on one side: halve next time
  }
  r.bracket = {a, b};
  const double slope = (fb - fa) / (b - a);
  const auto at = std::min_element(r.evaluations.begin(), r.evaluations.end(), [&](const auto& p, const auto& q) {
    return std::abs(p.parameter - r.estimate) < std::abs(q.parameter - r.estimate);
  });
  r.estimate_std_error = slope != 0 ? at->measurement.std_error / std::abs(slope) : std::numeric_limits<double>::quiet_NaN();
  // With common random numbers the response is smooth in the parameter, so the search meets a
  // tolerance on its own seeds' mean even when those repeats know the true mean far less well (a
  // roll on a cluster board scattering by 76 mm, 200 repeats, a 1.9 mm tolerance): say so, with
  // the repeats that would know the mean to the tolerance, as a validation would ask for.
  // Only where the tolerance was met (a bracket that narrowed past xtol did not meet it, and its
  // estimate is interpolated): there the point nearest the estimate is the one that met it.
  const Measurement& m = at->measurement;
  const bool met = converged && std::abs(r.residual) <= r.tolerance;
  if (met && r.tolerance > 0 && m.half_width_95() > r.tolerance)
    end += fmt::format("; but its {} repeats know the mean only to +- {:.3g}{} (95 %): the target is met on these "
                       "seeds, and about {} repeats would know the mean to the tolerance",
                       m.repeats_ok, m.half_width_95() / mf, unit, m.repeats_for_half_width(r.tolerance));
  return finish(converged, end);
}

std::string SolveResult::text() const {
  const double mf = io::display_factor(measurement_unit, measurement_dimension);
  const std::string pu = parameter_display_unit(parameter_dimension);
  const double pf = io::display_factor(pu, parameter_dimension);
  const std::string mu = measurement_unit.empty() ? "" : " " + measurement_unit;
  std::string s = fmt::format("solve {} for {} = {:.5g}{} ({} test)\n", parameter, quantity, target / mf, mu, spec.kind);
  s += fmt::format("  {:>4}  {:>14}  {:>16}  {:>10}  {}\n", "#", pu.empty() ? "value" : pu, quantity,
                   "std", "repeats");
  int i = 0;
  for (const auto& e : evaluations)
    s += fmt::format("  {:>4}  {:>14.6g}  {:>16.5g}  {:>10.3g}  {}\n", ++i, e.parameter / pf, e.measurement.value / mf,
                     e.measurement.std_dev / mf, e.measurement.repeats_ok);
  s += fmt::format("{}: {}\n", converged ? "converged" : "NOT converged", message);
  s += fmt::format("estimate {} = {:.5g}{} +- {:.2g} (residual {:.3g}{}, bracket {:.5g} .. {:.5g})\n", parameter,
                   estimate / pf, pu.empty() ? "" : " " + pu, estimate_std_error / pf, residual / mf, mu,
                   bracket.first / pf, bracket.second / pf);
  s += fmt::format("{} evaluations, {} simulations, wall time {:.3g} s\n", evaluations.size(), simulations, wall_time);
  return s;
}

std::string SolveResult::json() const {
  using nlohmann::ordered_json;
  ordered_json j;
  j["parameter"] = parameter;
  j["quantity"] = quantity;
  j["measurement_unit"] = measurement_unit;
  j["target_si"] = target;
  j["tolerance_si"] = tolerance;
  j["converged"] = converged;
  j["message"] = message;
  j["estimate_si"] = finite_or_null(estimate);
  j["estimate_std_error_si"] = finite_or_null(estimate_std_error);
  j["residual_si"] = finite_or_null(residual);
  j["bracketed"] = bracketed;
  j["bracket_si"] = {finite_or_null(bracket.first), finite_or_null(bracket.second)};
  j["evaluations"] = ordered_json::array();
  for (const auto& e : evaluations)
    j["evaluations"].push_back({{"parameter_si", e.parameter},
                                {"residual_si", finite_or_null(e.residual)},
                                {"measurement", ordered_json::parse(e.measurement.json())}});
  j["simulations"] = simulations;
  j["wall_time"] = wall_time;
  return j.dump(2) + "\n";
}

Plot SolveResult::plot() const {
  const double mf = io::display_factor(measurement_unit, measurement_dimension);
  const std::string pu = parameter_display_unit(parameter_dimension);
  const double pf = io::display_factor(pu, parameter_dimension);
  Plot plot;
  plot.title = fmt::format("{} test: solving {}", spec.kind, parameter);
  plot.x_label = parameter + (pu.empty() ? "" : " [" + pu + "]");
  plot.y_label = quantity + " [" + measurement_unit + "]";
  std::vector<double> rx, ry, mx, my;
  for (const auto& e : evaluations) {
    for (const auto& rep : e.measurement.repeats)
      if (rep.ok) { rx.push_back(e.parameter / pf); ry.push_back(rep.result.value / mf); }
    if (e.measurement.repeats_ok > 0) { mx.push_back(e.parameter / pf); my.push_back(e.measurement.value / mf); }
  }
  PlotSeries& reps = plot.add_scatter("repeats", rx, ry);
  reps.hollow = true;
  reps.marker_radius = 2.5;
  plot.add_scatter("mean of repeats", mx, my);
  plot.add_horizontal_line(target / mf, fmt::format("target {:.4g} {}", target / mf, measurement_unit));
  PlotSeries& est = plot.add_scatter(fmt::format("estimate {:.4g}", estimate / pf), {estimate / pf}, {(target + residual) / mf});
  est.marker_radius = 6;
  est.color = "#d62728";
  return plot;
}

}  // namespace demcal::calib
