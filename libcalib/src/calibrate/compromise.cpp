// The value of one parameter that several tests ask for together (compromise.hpp).
#include "demcal/calib/compromise.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace demcal::calib {

namespace {

/// A sweep's response curve in SI: reading (SI) at parameter x (SI).
struct Curve {
  const SweepResult* sweep;
  double pf, mf;  // display factors of the parameter and the measurement
  double at(double x) const { return sweep->response(x / pf) * mf; }
  double slope(double x, double h) const { return (at(x + h) - at(x - h)) / (2 * h); }
};

/// Why a sweep cannot take part, or "".
std::string unusable(const SweepResult& s, const std::string& path) {
  if (s.parameter != path) return fmt::format("the sweeps vary different parameters ({} and {})", path, s.parameter);
  if (s.direction != SweepOptions::Direction::measurement_of_parameter)
    return "a compromise reads response curves (x = parameter), not the paper's parameter = f(reading)";
  if (!s.target_si) return fmt::format("the {} sweep has no lab value", s.quantity);
  if (s.monotone.empty() && (!s.fit.converged || s.fit.parameters.size() == 0))
    return fmt::format("the {} sweep has no curve ({})", s.quantity, s.fit.message);
  return "";
}

/// First order: the minimum satisfies F(x, theta) = sum_i w_i f_i'(x) (f_i(x) - lab_i) = 0
/// (w_i = 1 / tolerance_i^2), so dx/dtheta_i = -(dF/dtheta_i) / (dF/dx), with
/// dF/dtheta_i = w_i (df_i'/dtheta_i r_i + f_i' df_i/dtheta_i) and
/// dF/dx = sum_i w_i (f_i'' r_i + f_i'^2) (r_i = f_i - lab_i): the slopes' errors count where the
/// tests disagree, which is where a compromise is used. Var x = sum_i g_i^T C_i g_i over each fit's
/// covariance C_i. NaN when a curve is a monotone regression or has no covariance.
double standard_error(const std::vector<SweepResult>& sweeps, const std::vector<Curve>& curves, const Compromise& c,
                      double lo, double hi) {
  const double x = c.estimate_si, h = 1e-4 * (hi - lo);
  const double xs = std::clamp(x, lo + h, hi - h);  // central differences inside the range
  double dfdx = 0;
  std::vector<Eigen::VectorXd> dfdtheta;
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    const FitResult& fit = sweeps[i].fit;
    if (!sweeps[i].monotone.empty() || fit.covariance.size() == 0 || !fit.covariance.allFinite()) return NAN;
    const double pf = curves[i].pf, mf = curves[i].mf;
    const double w = 1 / (c.terms[i].tolerance_si * c.terms[i].tolerance_si);
    const double r = c.terms[i].reading_si - c.terms[i].target_si;
    const double slope = curves[i].slope(xs, h);
    const double second = (curves[i].at(xs + h) - 2 * curves[i].at(xs) + curves[i].at(xs - h)) / (h * h);
    dfdx += w * (second * r + slope * slope);
    // Gradients of the reading and of its slope in the fit's parameters, in SI (display units
    // inside the fit: reading = mf f(x / pf)).
    const Eigen::VectorXd g = mf * fit.parameter_gradient(x / pf);
    const Eigen::VectorXd gs =
        (mf / pf) * (fit.parameter_gradient((xs + h) / pf) - fit.parameter_gradient((xs - h) / pf)) / (2 * h / pf);
    dfdtheta.push_back(w * (gs * r + slope * g));
  }
  if (!(std::abs(dfdx) > 0)) return NAN;
  double variance = 0;
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    const Eigen::VectorXd d = dfdtheta[i] / dfdx;
    variance += d.dot(sweeps[i].fit.covariance * d);
  }
  return std::sqrt(variance);
}

}  // namespace

Compromise compromise(const std::vector<SweepResult>& sweeps, const std::vector<double>& tolerances_si) {
  Compromise out;
  if (sweeps.size() < 2 || sweeps.size() != tolerances_si.size()) {
    out.message = fmt::format("a compromise needs two or more sweeps, each with a tolerance ({} sweeps, {} tolerances)",
                              sweeps.size(), tolerances_si.size());
    return out;
  }
  std::vector<Curve> curves;
  double lo = -INFINITY, hi = INFINITY;
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    const SweepResult& s = sweeps[i];
    if (const std::string why = unusable(s, sweeps.front().parameter); !why.empty()) {
      out.message = why;
      return out;
    }
    if (!(tolerances_si[i] > 0) || !std::isfinite(tolerances_si[i])) {
      out.message = fmt::format("the {} sweep's tolerance is {}: expected a finite value > 0", s.quantity,
                                tolerances_si[i]);
      return out;
    }
    curves.push_back({&s, io::display_factor(s.parameter_unit, s.parameter_dimension),
                      io::display_factor(s.measurement_unit, s.measurement_dimension)});
    const auto [a, b] = s.fitted_range_si();
    lo = std::max(lo, a);
    hi = std::min(hi, b);
  }
  if (!(lo < hi)) {
    out.message = "the sweeps' fitted ranges do not overlap";
    return out;
  }
  out.range_lo_si = lo;
  out.range_hi_si = hi;
  const auto cost = [&](double x) {
    double j = 0;
    for (std::size_t i = 0; i < curves.size(); ++i) {
      const double m = (curves[i].at(x) - *sweeps[i].target_si) / tolerances_si[i];
      j += m * m;
    }
    return j;
  };
  // A grid finds the basin (a monotone regression's curve has kinks, a cubic's cost two minima),
  // golden section then pins the minimum within it.
  constexpr int kGrid = 2000;
  int best = 0;
  double best_cost = INFINITY;
  for (int k = 0; k <= kGrid; ++k)
    if (const double j = cost(lo + (hi - lo) * k / kGrid); j < best_cost) best_cost = j, best = k;
  double a = lo + (hi - lo) * std::max(0, best - 1) / kGrid, b = lo + (hi - lo) * std::min(kGrid, best + 1) / kGrid;
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a), fc = cost(c), fd = cost(d);
  for (int it = 0; it < 200 && b - a > 1e-14 * std::max(1.0, std::abs(a) + std::abs(b)); ++it) {
    if (fc < fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = cost(c);
    else a = c, c = d, fc = fd, d = a + g * (b - a), fd = cost(d);
  }
  double x = (a + b) / 2;
  for (const double end : {lo, hi})  // the grid's end point itself, when the minimum is there
    if (cost(end) <= cost(x)) x = end;
  out.estimate_si = x;
  out.cost = cost(x);
  if (!std::isfinite(out.cost)) {
    out.message = "the curves give no finite miss anywhere in the common range";
    return out;
  }
  out.at_range_end = x == lo || x == hi;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const SweepResult& s = sweeps[i];
    CompromiseTerm t;
    t.target_si = *s.target_si;
    t.tolerance_si = tolerances_si[i];
    t.reading_si = curves[i].at(x);
    t.misses = (t.reading_si - t.target_si) / t.tolerance_si;
    t.reading_std_error_si = NAN;
    if (s.monotone.empty() && s.fit.covariance.size() > 0)
      t.reading_std_error_si = predict(s.fit, x / curves[i].pf).std_error * curves[i].mf;
    out.terms.push_back(t);
  }
  out.estimate_std_error_si = out.at_range_end ? NAN : standard_error(sweeps, curves, out, lo, hi);
  out.ok = true;
  std::string misses;
  for (std::size_t i = 0; i < out.terms.size(); ++i)
    misses += fmt::format("{}{} {:+.2f}", i ? ", " : "", sweeps[i].quantity, out.terms[i].misses);
  out.message = fmt::format("misses in tolerances: {}{}", misses,
                            out.at_range_end ? " (at an end of the swept range)" : "");
  return out;
}

Plot compromise_plot(const std::vector<SweepResult>& sweeps, const Compromise& c) {
  Plot p;
  if (sweeps.empty() || c.terms.size() != sweeps.size()) return p;
  const SweepResult& first = sweeps.front();
  const double pf = io::display_factor(first.parameter_unit, first.parameter_dimension);
  const std::string pu = first.parameter_unit.empty() ? "" : " [" + first.parameter_unit + "]";
  p.title = "Compromise on " + first.parameter;
  p.x_label = first.parameter + pu;
  p.y_label = "(reading - lab) / tolerance (within it: -1 .. +1)";
  const double lo = c.range_lo_si, hi = c.range_hi_si;
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    const SweepResult& s = sweeps[i];
    const CompromiseTerm& t = c.terms[i];
    const double mf = io::display_factor(s.measurement_unit, s.measurement_dimension);
    std::vector<double> x, y, mx, my;
    for (int k = 0; k <= 200; ++k) {
      const double v = lo + (hi - lo) * k / 200;
      x.push_back(v / pf);
      y.push_back((s.response(v / pf) * mf - t.target_si) / t.tolerance_si);
    }
    for (const SweepPoint& q : s.points)
      if (q.fitted) mx.push_back(q.parameter / pf), my.push_back((q.measurement.value - t.target_si) / t.tolerance_si);
    const std::string name = s.quantity + " (" + s.spec.kind + " " + s.spec.particle + " on " + s.spec.surface + ")";
    // A test's means in its curve's colour (the plot's palette would give each series the next one).
    const char* colour = plot_colour(i);
    p.add_line(name, x, y).color = colour;
    PlotSeries& means = p.add_scatter("", mx, my);
    means.color = colour;
    means.hollow = true;
  }
  // Unlabelled, so that the legend (which lists labelled lines) stays small: the axis says it.
  p.add_horizontal_line(1, "");
  p.add_horizontal_line(-1, "");
  p.add_vertical_line(c.estimate_si / pf, fmt::format("kept {:.4g}", c.estimate_si / pf));
  return p;
}

}  // namespace demcal::calib
