// invert_curve: solve f(x) = y_target on a fitted curve and propagate the uncertainty.
//
// Root finding is generic (the models are smooth but not all invertible in closed form): scan
// g(x) = f(x) - y_target on a fine grid over the search window, bracket every sign change and
// polish it with TOMS 748. A root where the curve only touches the target without crossing it is
// missed, which is the right answer for a calibration: there the inverse is ill-conditioned anyway.
//
// Uncertainty: the root x*(p) is defined implicitly by f(x*, p) = y_target, so
// dx*/dp = -(df/dp) / (df/dx), and var(x*) = (dx*/dp)^T C (dx*/dp) + (sigma_target / (df/dx))^2.
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/tools/roots.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "demcal/calib/fit.hpp"

namespace demcal::calib {
namespace {

/// Sign changes of g on a grid of `intervals` steps over [lo, hi], polished to full precision.
template <class G>
std::vector<double> find_roots(const G& g, double lo, double hi, int intervals) {
  std::vector<double> roots;
  double x0 = lo, g0 = g(lo);
  if (g0 == 0) roots.push_back(lo);
  for (int i = 1; i <= intervals; ++i) {
    const double x1 = lo + (hi - lo) * i / intervals;
    const double g1 = g(x1);
    if (g1 == 0) {
      roots.push_back(x1);
    } else if (std::isfinite(g0) && std::isfinite(g1) && g0 != 0 && (g0 < 0) != (g1 < 0)) {
      std::uintmax_t iters = 100;
      const auto bracket = boost::math::tools::toms748_solve(g, x0, x1, g0, g1,
                                                             boost::math::tools::eps_tolerance<double>(50), iters);
      roots.push_back(0.5 * (bracket.first + bracket.second));
    }
    x0 = x1;
    g0 = g1;
  }
  return roots;
}

}  // namespace

Inversion invert_curve(const FitResult& fit, double y_target, double y_target_std, double confidence) {
  if (fit.parameters.size() != parameter_count(fit.model) || fit.dof < 1)
    throw FitError("cannot invert: the fit has no parameters (" + fit.message + ")");
  if (!std::isfinite(y_target)) throw FitError(fmt::format("cannot invert at y = {}", y_target));
  if (!(y_target_std >= 0)) throw FitError(fmt::format("y_target_std must be >= 0; got {}", y_target_std));
  if (!(confidence > 0 && confidence < 1)) throw FitError(fmt::format("confidence must be in (0, 1); got {}", confidence));

  const double range = fit.x_max - fit.x_min;
  double lo = fit.x_min - range, hi = fit.x_max + range;
  if (fit.model == CurveModel::power) lo = std::max(lo, 1e-3 * fit.x_min);  // x^b needs x > 0
  auto g = [&](double x) { return fit.evaluate(x) - y_target; };
  std::vector<double> roots = find_roots(g, lo, hi, 3000);
  roots.erase(std::unique(roots.begin(), roots.end(), [&](double a, double b) { return std::abs(a - b) < 1e-12 * range; }),
              roots.end());
  if (roots.empty()) {
    double ymin = std::numeric_limits<double>::infinity(), ymax = -ymin;
    for (int i = 0; i <= 300; ++i) {
      const double v = fit.evaluate(lo + (hi - lo) * i / 300);
      ymin = std::min(ymin, v);
      ymax = std::max(ymax, v);
    }
    throw FitError(fmt::format(
        "no x in [{:.6g}, {:.6g}] (the data range extended by its width on each side) gives y = {:.6g}: the fitted "
        "curve covers y in [{:.6g}, {:.6g}] there",
        lo, hi, y_target, ymin, ymax));
  }

  const double tol = 1e-12 * range;
  auto inside = [&](double x) { return x >= fit.x_min - tol && x <= fit.x_max + tol; };
  std::vector<double> in;
  std::copy_if(roots.begin(), roots.end(), std::back_inserter(in), inside);
  Inversion inv;
  if (!in.empty()) {
    // The observation whose y is nearest the target anchors the choice among several roots.
    std::size_t anchor = 0;
    for (std::size_t i = 1; i < fit.y.size(); ++i)
      if (std::abs(fit.y[i] - y_target) < std::abs(fit.y[anchor] - y_target)) anchor = i;
    const double xa = fit.x.empty() ? 0.5 * (fit.x_min + fit.x_max) : fit.x[anchor];
    inv.x = *std::min_element(in.begin(), in.end(),
                              [&](double a, double b) { return std::abs(a - xa) < std::abs(b - xa); });
    inv.inside_data_range = true;
    inv.message = in.size() == 1 ? "one root in the data range"
                                 : fmt::format("{} roots in the data range; chose the one nearest x = {:.6g}, the "
                                               "observation closest to the target",
                                               in.size(), xa);
  } else {
    auto distance = [&](double x) { return x < fit.x_min ? fit.x_min - x : x - fit.x_max; };
    inv.x = *std::min_element(roots.begin(), roots.end(),
                              [&](double a, double b) { return distance(a) < distance(b); });
    inv.message = fmt::format("extrapolated: the root lies {:.3g} outside the data range [{:.6g}, {:.6g}]",
                              distance(inv.x), fit.x_min, fit.x_max);
  }
  for (double r : roots)
    if (r != inv.x) inv.other_roots.push_back(r);

  inv.slope = fit.derivative(inv.x);
  const Eigen::VectorXd dxdp = -fit.parameter_gradient(inv.x) / inv.slope;
  const double var = dxdp.dot(fit.covariance * dxdp) + std::pow(y_target_std / inv.slope, 2);
  inv.std_error = std::sqrt(std::max(0.0, var));
  const double t = boost::math::quantile(
      boost::math::complement(boost::math::students_t(fit.dof), 0.5 * (1.0 - confidence)));
  inv.interval = {inv.x - t * inv.std_error, inv.x + t * inv.std_error};
  return inv;
}

}  // namespace demcal::calib
