#include "diagnose/pile_noise.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace demcal::calib::diagnose_detail {

namespace {

/// Points inside the recorded pile, in x order.
std::vector<std::size_t> pile_points(const Observations& obs) {
  std::vector<std::size_t> order(obs.x.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return obs.x[a] < obs.x[b]; });
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < obs.y.size(); ++i)
    if (obs.y[i] > 3.0 * obs.sigma[i]) lo = std::min(lo, obs.x[i]), hi = std::max(hi, obs.x[i]);
  std::vector<std::size_t> out;
  if (!(hi >= lo)) return out;
  const double margin = 0.1 * (hi - lo);
  for (auto i : order)
    if (obs.x[i] >= lo - margin && obs.x[i] <= hi + margin) out.push_back(i);
  return out;
}

}  // namespace

PileNoise pile_noise(const Observations& obs, const Prediction& p) {
  const std::size_t R = p.trials.size();
  if (R < 2) throw std::invalid_argument("the pile's scatter needs at least two simulated piles");
  const std::vector<std::size_t> in = pile_points(obs);
  PileNoise out;
  out.pile_points = static_cast<int>(in.size());
  if (in.size() < 2) return out;
  // Pooled over the piles: the scatter, and the autocorrelation of the deviations at each lag.
  const std::size_t max_lag = std::max<std::size_t>(1, in.size() / 4);
  std::vector<double> acf(max_lag + 1, 0.0);
  for (const auto& t : p.trials)
    for (std::size_t k = 0; k < in.size(); ++k) {
      const double d = t[in[k]] - p.y[in[k]];
      for (std::size_t l = 0; l <= max_lag && l <= k; ++l) acf[l] += d * (t[in[k - l]] - p.y[in[k - l]]);
    }
  const double n = static_cast<double>(in.size());
  out.scatter = std::sqrt(acf[0] / (n * static_cast<double>(R - 1)));
  if (!(acf[0] > 0)) {
    out.effective_points = n;
    return out;
  }
  // The decorrelation length: the first lag where the correlation falls below 1/e.
  std::size_t length = max_lag;
  for (std::size_t l = 1; l <= max_lag; ++l) {
    const double rho = acf[l] / acf[0] * n / (n - static_cast<double>(l));
    if (l == 1) out.correlation = std::clamp(rho, -1.0, 1.0);
    if (rho < std::exp(-1.0)) {
      length = l;
      break;
    }
  }
  out.decorrelation_points = static_cast<double>(length);
  out.effective_points = std::max(2.0, n / static_cast<double>(length));
  return out;
}

void apply_pile_noise(Observations& obs, const PileNoise& noise) {
  const double R = std::max(1, obs.repeats);
  const double s2 = (1.0 + 1.0 / R) * noise.scatter * noise.scatter;
  for (double& s : obs.sigma) s = std::sqrt(s * s + s2);
  // Points outside the pile agree at 0 in both and add nothing: the independent points are those
  // of the pile, and the chi-square of all n points stands for that many.
  if (noise.pile_points > 0) {
    obs.effective_points = noise.effective_points;
    obs.chi2_weight = noise.effective_points / noise.pile_points;
    obs.decorrelation = std::max(1, static_cast<int>(std::lround(noise.decorrelation_points)));
  }
}

}  // namespace demcal::calib::diagnose_detail
