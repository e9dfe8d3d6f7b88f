// The deck's small look-ups (deck.hpp). Everything else about a deck is plain data.
#include "demcal/io/deck.hpp"

#include <algorithm>
#include <cmath>

namespace demcal::io {

const Material* Deck::material(const std::string& n) const {
  for (const auto& m : materials)
    if (m.name == n) return &m;
  return nullptr;
}

const ParticleType* Deck::particle_type(const std::string& n) const {
  for (const auto& t : particle_types)
    if (t.name == n) return &t;
  return nullptr;
}

const Interaction* Deck::interaction(const std::string& x, const std::string& y) const {
  for (const auto& i : interactions)
    if (i.same_pair(x, y)) return &i;
  return nullptr;
}

Interaction* Deck::interaction(const std::string& x, const std::string& y) {
  for (auto& i : interactions)
    if (i.same_pair(x, y)) return &i;
  return nullptr;
}

namespace {

/// Parameters (mu, sigma) of the underlying normal of a lognormal scale factor whose own mean is
/// m and standard deviation s: sigma^2 = ln(1 + s^2/m^2), mu = ln m - sigma^2 / 2.
void lognormal_parameters(double m, double s, double& mu, double& sigma) {
  sigma = std::sqrt(std::log1p((s * s) / (m * m)));
  mu = std::log(m) - 0.5 * sigma * sigma;
}

}  // namespace

// The extremes of the drawn value (a radius factor, or a volume factor under volume scaling).
static double smallest_drawn(const SizeDistribution& d) {
  switch (d.kind) {
    case SizeDistributionKind::fixed: return d.mean;
    case SizeDistributionKind::uniform: return d.min;
    case SizeDistributionKind::table: {
      double lo = std::numeric_limits<double>::infinity();
      for (const auto& e : d.table)
        if (e.fraction > 0) lo = std::min(lo, e.scale);
      return std::isfinite(lo) ? lo : d.mean;
    }
    case SizeDistributionKind::normal:
      return d.min > 0 ? std::max(d.min, d.mean - 3 * d.std) : d.mean - 3 * d.std;
    case SizeDistributionKind::lognormal: {
      if (d.std <= 0) return std::max(d.min, d.mean);
      double mu = 0, sigma = 0;
      lognormal_parameters(d.mean, d.std, mu, sigma);
      return std::max(d.min, std::exp(mu - 3 * sigma));
    }
  }
  return d.mean;
}

static double largest_drawn(const SizeDistribution& d) {
  switch (d.kind) {
    case SizeDistributionKind::fixed: return d.mean;
    case SizeDistributionKind::uniform: return d.max;
    case SizeDistributionKind::table: {
      double hi = -std::numeric_limits<double>::infinity();
      for (const auto& e : d.table)
        if (e.fraction > 0) hi = std::max(hi, e.scale);
      return std::isfinite(hi) ? hi : d.mean;
    }
    case SizeDistributionKind::normal: return std::min(d.max, d.mean + 3 * d.std);
    case SizeDistributionKind::lognormal: {
      if (d.std <= 0) return std::min(d.max, d.mean);
      double mu = 0, sigma = 0;
      lognormal_parameters(d.mean, d.std, mu, sigma);
      return std::min(d.max, std::exp(mu + 3 * sigma));
    }
  }
  return d.mean;
}

// Under volume scaling the drawn value is a volume factor; the scale is its cube root.
double SizeDistribution::smallest_scale() const {
  const double v = smallest_drawn(*this);
  return scaling == SizeScaling::volume ? std::cbrt(std::max(v, 0.0)) : v;
}

double SizeDistribution::largest_scale() const {
  const double v = largest_drawn(*this);
  return scaling == SizeScaling::volume ? std::cbrt(v) : v;
}

}  // namespace demcal::io
