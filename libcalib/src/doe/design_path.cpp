// Steepest ascent/descent along a first-order model's gradient, and the paper's manual stepping.
#include <cmath>

#include <fmt/core.h>

#include "demcal/calib/doe.hpp"
#include "design_util.hpp"

namespace demcal::calib {

Design steepest_path(const std::vector<Factor>& factors, const Eigen::VectorXd& coefficients, double step, int steps,
                     bool ascent) {
  detail::check_factors(factors);
  const auto k = static_cast<Eigen::Index>(factors.size());
  if (coefficients.size() != k)
    throw DesignError(fmt::format("steepest path: {} coefficients for {} factors", coefficients.size(), k));
  if (!(step > 0) || !std::isfinite(step)) throw DesignError("steepest path: step must be > 0 (coded units)");
  if (steps < 1) throw DesignError("steepest path: steps must be >= 1");
  if (!coefficients.allFinite()) throw DesignError("steepest path: coefficients must be finite");
  Eigen::Index lead = 0;
  const double biggest = coefficients.cwiseAbs().maxCoeff(&lead);
  if (biggest == 0) throw DesignError("steepest path: every coefficient is zero, there is no gradient to follow");
  // Box-Wilson: the leading factor moves `step`; factor j moves b_j / |b_lead| * step, so the
  // direction is the gradient (descent: its opposite).
  const Eigen::VectorXd direction = (ascent ? 1.0 : -1.0) * coefficients / biggest * step;
  Design d;
  d.kind = DesignKind::path;
  d.factors = factors;
  d.coded.resize(steps + 1, k);
  for (int i = 0; i <= steps; ++i) {
    d.coded.row(i) = (static_cast<double>(i) * direction).transpose();
    d.standard_order.push_back(i + 1);
    d.point_type.push_back(i == 0 ? "centre" : "path");
  }
  d.actual = detail::to_actual(factors, d.coded);
  d.description = fmt::format("steepest {} path, {} factors, {} steps of {} coded units in {}", ascent ? "ascent" : "descent",
                              k, steps, detail::format_number(step), factors[lead].name);
  return d;
}

Design stepping_path(const std::vector<Factor>& factors, const Eigen::VectorXd& start, const Eigen::VectorXd& step,
                     int runs) {
  detail::check_factors(factors);
  const auto k = static_cast<Eigen::Index>(factors.size());
  if (start.size() != k || step.size() != k)
    throw DesignError(fmt::format("stepping path: start has {} and step {} values for {} factors", start.size(),
                                  step.size(), k));
  if (runs < 2) throw DesignError("stepping path: runs must be >= 2");
  if (!start.allFinite() || !step.allFinite()) throw DesignError("stepping path: start and step must be finite");
  Design d;
  d.kind = DesignKind::path;
  d.factors = factors;
  d.actual.resize(runs, k);
  for (int i = 0; i < runs; ++i) {
    d.actual.row(i) = (start + static_cast<double>(i) * step).transpose();
    d.standard_order.push_back(i + 1);
    d.point_type.push_back("path");
  }
  d.coded = detail::to_coded(factors, d.actual);
  d.description = fmt::format("manual stepping path, {} factors, {} runs", k, runs);
  return d;
}

}  // namespace demcal::calib
