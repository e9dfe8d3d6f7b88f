// Scale factors from size distributions with portable transforms (see size_sampling.hpp).
#include "demcal/io/size_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace demcal::io {
namespace {

constexpr int kCapTries = 1000;        // redraws to land inside the caps before clamping
constexpr int kWeightTries = 100000;   // mass-basis rejection rounds (acceptance is >= a few %)

[[noreturn]] void bad(const std::string& why) {
  throw std::invalid_argument("size distribution: " + why);
}

/// A draw of `draw()` inside [lo, hi] and > 0, by rejection; clamped after kCapTries.
template <class Draw>
double capped(Draw draw, double lo, double hi, double fallback) {
  double x = 0.0;
  for (int i = 0; i < kCapTries; ++i) {
    x = draw();
    if (x > 0.0 && x >= lo && x <= hi) return x;
  }
  x = std::clamp(x, lo, hi);
  return x > 0.0 ? x : std::clamp(fallback, lo, hi);
}

/// The drawn value (a length scale, or a volume factor under scaling "volume"), with number-basis
/// weights x^-k (k = 0 for basis number).
double draw_value(const SizeDistribution& d, std::mt19937_64& rng, double k) {
  switch (d.kind) {
    case SizeDistributionKind::fixed:
      return d.mean;
    case SizeDistributionKind::normal: {
      const double lo = std::max(d.min, 0.0);
      auto one = [&] { return d.mean + d.std * standard_normal(rng); };
      if (k == 0.0) return capped(one, lo, d.max, d.mean);
      // Number density ∝ normal(x) x^-k: draw from the (capped) normal, accept with (L/x)^k <= 1.
      const double L = d.min > 0.0 ? d.min : d.mean - 3.0 * d.std;
      if (!(L > 0.0)) bad("a mass-basis normal needs a positive lower cap (min) or mean > 3 std");
      double x = d.mean;
      for (int i = 0; i < kWeightTries; ++i) {
        x = capped(one, std::max(lo, L), d.max, d.mean);
        if (uniform01(rng) < std::pow(L / x, k)) return x;
      }
      return x;
    }
    case SizeDistributionKind::lognormal: {
      // E[x] = exp(mu + sigma²/2) = mean, Var[x] = (exp(sigma²) - 1) mean² = std². Weighting the
      // density by x^-k is again lognormal with mu - k sigma² (complete the square in ln x).
      const double sigma2 = std::log1p(d.std * d.std / (d.mean * d.mean));
      const double mu = std::log(d.mean) - sigma2 / 2.0 - k * sigma2;
      const double sigma = std::sqrt(sigma2);
      return capped([&] { return std::exp(mu + sigma * standard_normal(rng)); }, d.min, d.max,
                    std::exp(mu));
    }
    case SizeDistributionKind::uniform: {
      const double a = d.min, b = d.max, u = uniform01(rng);
      if (k == 0.0) return a + (b - a) * u;
      if (!(a > 0.0)) bad("a mass-basis uniform distribution needs min > 0");
      // Inverse CDF of the density ∝ x^-k on [a, b].
      if (k == 1.0) return a * std::pow(b / a, u);
      const double e = 1.0 - k, ae = std::pow(a, e), be = std::pow(b, e);
      return std::clamp(std::pow(ae + u * (be - ae), 1.0 / e), a, b);
    }
    case SizeDistributionKind::table: {
      double total = 0.0;
      for (const auto& t : d.table) total += t.fraction * std::pow(t.scale, -k);
      const double target = uniform01(rng) * total;
      double cum = 0.0;
      const SizeTableEntry* last = nullptr;
      for (const auto& t : d.table) {
        if (t.fraction <= 0.0) continue;
        last = &t;
        cum += t.fraction * std::pow(t.scale, -k);
        if (target < cum) return t.scale;
      }
      return last->scale;  // target == total up to rounding
    }
  }
  bad("unknown kind");
}

void validate(const SizeDistribution& d) {
  using K = SizeDistributionKind;
  if ((d.kind == K::fixed || d.kind == K::normal || d.kind == K::lognormal) &&
      (!(d.mean > 0.0) || !std::isfinite(d.mean)))
    bad("mean must be positive and finite, got " + std::to_string(d.mean));
  if (!(d.std >= 0.0) || !std::isfinite(d.std)) bad("std must be >= 0 and finite");
  if (!(d.min <= d.max) || std::isnan(d.min)) bad("min must not exceed max");
  if (d.kind == K::uniform && (!(d.min >= 0.0) || !std::isfinite(d.max)))
    bad("uniform needs 0 <= min <= max < inf");
  if (d.kind == K::table) {
    bool any = false;
    for (const auto& t : d.table) {
      if (!(t.scale > 0.0) || !std::isfinite(t.scale)) bad("table scales must be positive and finite");
      if (!(t.fraction >= 0.0) || !std::isfinite(t.fraction)) bad("table fractions must be >= 0");
      any = any || t.fraction > 0.0;
    }
    if (!any) bad("a table needs at least one entry with a positive fraction");
  }
}

}  // namespace

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

double standard_normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1], so the log is finite
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double sample_scale(const SizeDistribution& d, std::mt19937_64& rng) {
  validate(d);
  const bool volume = d.scaling == SizeScaling::volume;
  const double k = d.basis == SizeBasis::mass ? (volume ? 1.0 : 3.0) : 0.0;
  const double x = draw_value(d, rng, k);
  return volume ? std::cbrt(x) : x;
}

}  // namespace demcal::io
