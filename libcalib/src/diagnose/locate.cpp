#include "diagnose/locate.hpp"

#include <algorithm>
#include <cmath>

#include <boost/math/distributions/normal.hpp>

namespace demcal::calib::diagnose_detail {
namespace {

double normal_sf(double x) { return boost::math::cdf(boost::math::complement(boost::math::normal(), x)); }

}  // namespace

double mean_test_p(const std::vector<double>& z) {
  if (z.empty()) return 1.0;
  double s = 0;
  for (double v : z) s += v;
  const double stat = std::abs(s) / std::sqrt(static_cast<double>(z.size()));
  return std::min(1.0, 2.0 * normal_sf(stat));
}

double runs_test_p(const std::vector<double>& z) {
  double n1 = 0, n2 = 0, runs = 0;
  int prev = 0;
  for (double v : z) {
    if (v == 0.0) continue;
    const int sgn = v > 0 ? 1 : -1;
    (sgn > 0 ? n1 : n2) += 1;
    if (sgn != prev) runs += 1;
    prev = sgn;
  }
  if (n1 < 2 || n2 < 2) {
    // All of one sign: as unlikely as a single run of n fair coin flips.
    const double n = n1 + n2;
    return n >= 2 ? std::min(1.0, std::pow(0.5, n - 1)) : 1.0;
  }
  const double n = n1 + n2;
  const double mean = 2 * n1 * n2 / n + 1;
  const double var = 2 * n1 * n2 * (2 * n1 * n2 - n) / (n * n * (n - 1));
  if (!(var > 0)) return 1.0;
  return normal_sf((mean - runs - 0.5) / std::sqrt(var));  // continuity-corrected, fewer runs
}

std::vector<LocatedWindow> locate(const Observations& obs, const std::vector<Phase>& phases,
                                  const std::vector<double>& z, double alpha, double scale) {
  struct Seg {
    const Phase* phase;
    std::vector<double> z;  ///< the residuals tested (every decorrelation-th point)
    int points = 0;         ///< every point inside
  };
  std::vector<Seg> segs;
  for (const auto& ph : phases) {
    Seg s{&ph, {}, 0};
    // Correlated points (a pile's profile) are thinned to one per decorrelation length, so that
    // the tests see independent residuals.
    int skip = 0;
    for (std::size_t i = 0; i < obs.x.size(); ++i) {
      const double x = obs.x[i];
      const bool inside = ph.closed ? (x >= ph.from && x <= ph.to)
                                    : (x >= ph.from && x < ph.to) || (x == ph.to && &ph == &phases.back());
      s.points += inside;
      if (inside && skip-- <= 0) {
        s.z.push_back(z[i]);
        skip = obs.decorrelation - 1;
      }
    }
    if (s.z.size() >= 3) segs.push_back(std::move(s));
  }
  std::vector<LocatedWindow> out;
  if (segs.empty()) return out;
  const double level = alpha / static_cast<double>(segs.size());
  for (const auto& s : segs) {
    std::vector<double> scaled = s.z;
    for (double& v : scaled) v /= std::max(1.0, scale);
    const double p = std::min(mean_test_p(scaled), runs_test_p(s.z));
    if (p >= level) continue;
    LocatedWindow w;
    w.from = s.phase->from * obs.x_factor;
    w.to = s.phase->to * obs.x_factor;
    w.unit = obs.x_unit;
    w.what = s.phase->what;
    w.points = s.points;
    double sum = 0;
    for (double v : s.z) sum += v;
    w.mean_z = sum / static_cast<double>(s.z.size());
    w.p_value = p;
    out.push_back(w);
  }
  return out;
}

}  // namespace demcal::calib::diagnose_detail
