// read_monotone (monotone_reading.hpp).
#include "calibrate/monotone_reading.hpp"

#include <algorithm>
#include <cmath>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <fmt/format.h>

namespace demcal::calib {

double evaluate_monotone(const std::vector<std::pair<double, double>>& curve, double x) {
  if (curve.empty()) return NAN;
  if (x <= curve.front().first) return curve.front().second;
  for (std::size_t i = 1; i < curve.size(); ++i)
    if (x <= curve[i].first) {
      const auto [x0, y0] = curve[i - 1];
      const auto [x1, y1] = curve[i];
      return x1 > x0 ? y0 + (y1 - y0) * (x - x0) / (x1 - x0) : y1;
    }
  return curve.back().second;
}

MonotoneReading read_monotone(const std::vector<SweepPoint>& points, double pf, double mf, bool rising,
                              double target, double target_std, double confidence) {
  std::vector<const SweepPoint*> fitted;
  for (const SweepPoint& p : points)
    if (p.fitted) fitted.push_back(&p);
  std::sort(fitted.begin(), fitted.end(),
            [](const SweepPoint* a, const SweepPoint* b) { return a->parameter < b->parameter; });
  MonotoneReading r;
  if (fitted.size() < 2) {
    r.message = "the monotone regression needs at least 2 fitted values";
    return r;
  }
  std::vector<double> y, w;
  double pooled = 0.0;  // sum of squares of the repeats about their means, and its dof
  int dof = 0;
  for (const SweepPoint* p : fitted) {
    const Measurement& m = p->measurement;
    y.push_back(m.value / mf);
    w.push_back(m.repeats_ok);
    pooled += (m.repeats_ok - 1) * std::pow(m.std_dev / mf, 2);
    dof += m.repeats_ok - 1;
  }
  const std::vector<double> iso = isotonic_regression(y, w, rising);
  // The repeats behind each value: its whole pooled block (equal fitted values in a run).
  std::vector<double> block_weight(iso.size());
  for (std::size_t i = 0; i < iso.size();) {
    std::size_t j = i;
    double total = 0.0;
    while (j < iso.size() && iso[j] == iso[i]) total += w[j++];
    std::fill(block_weight.begin() + i, block_weight.begin() + j, total);
    i = j;
  }
  for (std::size_t i = 0; i < iso.size(); ++i) r.curve.emplace_back(fitted[i]->parameter / pf, iso[i]);

  const double variance = dof > 0 ? pooled / dof : 0.0;
  for (std::size_t i = 0; i + 1 < iso.size(); ++i) {
    const double y0 = iso[i] - target, y1 = iso[i + 1] - target;
    const bool crosses = y0 == 0 || (y1 != 0 && (y0 < 0) != (y1 < 0));
    if (!crosses) continue;  // a target met at the far end is the next segment's start
    const auto [x0, v0] = r.curve[i];
    const auto [x1, v1] = r.curve[i + 1];
    // t = 0 when the segment starts at the target (or two values repeat one parameter).
    const double t = y0 == 0 || x1 == x0 ? 0.0 : y0 / (y0 - y1);
    const double slope = x1 > x0 ? (v1 - v0) / (x1 - x0) : 0.0;
    r.x = x0 + t * (x1 - x0);
    const double var_y = std::pow(1 - t, 2) * variance / block_weight[i] +
                         std::pow(t, 2) * variance / block_weight[i + 1] + target_std * target_std;
    r.std_error = slope != 0 ? std::sqrt(var_y) / std::abs(slope) : NAN;  // flat: the target spans a block
    const double q = dof > 0 ? boost::math::quantile(boost::math::students_t(dof), 0.5 + confidence / 2)
                             : boost::math::quantile(boost::math::normal(), 0.5 + confidence / 2);
    r.interval = {*r.x - q * r.std_error, *r.x + q * r.std_error};
    r.message = fmt::format("read from the monotone regression of the means, joined by straight lines, "
                            "between {:.4g} and {:.4g}",
                            x0, x1);
    return r;
  }
  // Touching the target only at the last value counts as reaching it.
  if (iso.back() == target) {
    r.x = r.curve.back().first;
    r.message = "read from the monotone regression of the means at its last value";
    return r;
  }
  r.message = fmt::format("the monotone regression of the means runs from {:.5g} to {:.5g}, "
                          "not reaching the target {:.5g}",
                          iso.front(), iso.back(), target);
  return r;
}

}  // namespace demcal::calib
