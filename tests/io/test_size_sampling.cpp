// Size sampling: moments of 20000 draws with a fixed seed against the distributions' own moments,
// within about 4 standard errors (so a correct sampler fails with probability < 1e-4 per check, and
// being deterministic it either always passes or always fails).
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "demcal/io/size_sampling.hpp"

using namespace demcal::io;

namespace {

constexpr int N = 20000;

struct Stats {
  double mean = 0, std = 0, lo = INFINITY, hi = -INFINITY;
  double mass_mean = 0, mass_std = 0;  // weighted by x³ (mass of a particle of scale x)
};

Stats draw(const SizeDistribution& d, unsigned long seed = 42) {
  std::mt19937_64 rng(seed);
  std::vector<double> x(N);
  for (double& v : x) v = sample_scale(d, rng);
  Stats s;
  double w = 0;
  for (double v : x) {
    s.mean += v / N;
    s.lo = std::min(s.lo, v);
    s.hi = std::max(s.hi, v);
    s.mass_mean += v * v * v * v;
    w += v * v * v;
  }
  s.mass_mean /= w;
  for (double v : x) {
    s.std += (v - s.mean) * (v - s.mean) / (N - 1);
    s.mass_std += v * v * v * (v - s.mass_mean) * (v - s.mass_mean) / w;
  }
  s.std = std::sqrt(s.std);
  s.mass_std = std::sqrt(s.mass_std);
  return s;
}

SizeDistribution dist(SizeDistributionKind k, double mean, double std) {
  SizeDistribution d;
  d.kind = k;
  d.mean = mean;
  d.std = std;
  return d;
}

}  // namespace

TEST_CASE("size sampling: the portable uniform and normal transforms", "[size]") {
  std::mt19937_64 a(3), b(3);
  double sum = 0, sum2 = 0, lo = 1, hi = 0;
  for (int i = 0; i < N; ++i) {
    const double u = uniform01(a);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    const double z = standard_normal(b);
    sum += z;
    sum2 += z * z;
  }
  CHECK(lo >= 0.0);
  CHECK(hi < 1.0);
  CHECK(std::abs(sum / N) < 4 / std::sqrt(N));
  CHECK(std::abs(std::sqrt(sum2 / N) - 1) < 4 / std::sqrt(2.0 * N));
  // Exactly two generator outputs per normal deviate.
  std::mt19937_64 c(9), e(9);
  standard_normal(c);
  e.discard(2);
  CHECK(c() == e());
}

TEST_CASE("size sampling: normal, with and without caps", "[size]") {
  auto d = dist(SizeDistributionKind::normal, 1.0, 0.1);
  const Stats s = draw(d);
  CHECK(std::abs(s.mean - 1.0) < 4 * 0.1 / std::sqrt(N));
  CHECK(std::abs(s.std / 0.1 - 1) < 4 / std::sqrt(2.0 * N));
  d.min = 0.9;
  d.max = 1.1;
  const Stats c = draw(d);
  CHECK(c.lo >= 0.9);
  CHECK(c.hi <= 1.1);
  CHECK(std::abs(c.mean - 1.0) < 4 * 0.054 / std::sqrt(N));
  // A normal truncated at ±1 sigma: std = sigma sqrt(1 - 2 phi(1) / (2 Phi(1) - 1)).
  const double phi1 = std::exp(-0.5) / std::sqrt(2 * std::numbers::pi), Phi = std::erf(1 / std::sqrt(2.0));
  const double expect = 0.1 * std::sqrt(1 - 2 * phi1 / Phi);
  CHECK(std::abs(c.std / expect - 1) < 0.03);
  // Caps far in the tail: 1000 misses, then the clamp.
  d.min = 2.0;
  d.max = 3.0;
  std::mt19937_64 rng(1);
  CHECK(sample_scale(d, rng) == 2.0);
}

TEST_CASE("size sampling: lognormal by the scale's own mean and std", "[size]") {
  const auto d = dist(SizeDistributionKind::lognormal, 1.2, 0.3);
  const Stats s = draw(d);
  CHECK(s.lo > 0);
  CHECK(std::abs(s.mean - 1.2) < 4 * 0.3 / std::sqrt(N));
  CHECK(std::abs(s.std / 0.3 - 1) < 0.04);  // lognormal's std error is larger than the normal's
}

TEST_CASE("size sampling: uniform, fixed and volume scaling", "[size]") {
  SizeDistribution u;
  u.kind = SizeDistributionKind::uniform;
  u.min = 0.8;
  u.max = 1.2;
  const Stats s = draw(u);
  CHECK(s.lo >= 0.8);
  CHECK(s.hi <= 1.2);
  CHECK(std::abs(s.mean - 1.0) < 4 * 0.4 / std::sqrt(12.0 * N));
  CHECK(std::abs(s.std / (0.4 / std::sqrt(12.0)) - 1) < 0.02);

  SizeDistribution f;
  f.mean = 8.0;
  f.scaling = SizeScaling::volume;
  std::mt19937_64 rng(1);
  CHECK(sample_scale(f, rng) == Approx(2.0).epsilon(1e-15));
  // Volume scaling: the cube of the scale is the (uniform) volume factor.
  u.scaling = SizeScaling::volume;
  std::mt19937_64 r2(5);
  double m3 = 0;
  for (int i = 0; i < N; ++i) m3 += std::pow(sample_scale(u, r2), 3) / N;
  CHECK(std::abs(m3 - 1.0) < 4 * 0.4 / std::sqrt(12.0 * N));
}

TEST_CASE("size sampling: table fractions", "[size]") {
  SizeDistribution t;
  t.kind = SizeDistributionKind::table;
  t.table = {{0.8, 0.2}, {1.0, 0.5}, {1.2, 0.3}, {1.5, 0.0}};
  std::map<double, int> count;
  std::mt19937_64 rng(11);
  for (int i = 0; i < N; ++i) ++count[sample_scale(t, rng)];
  CHECK(count.size() == 3);  // the zero-fraction entry never appears
  for (const auto& e : t.table) {
    if (e.fraction == 0) continue;
    const double sd = std::sqrt(e.fraction * (1 - e.fraction) / N);
    CHECK(std::abs(count[e.scale] / double(N) - e.fraction) < 4 * sd);
  }
  // By mass: number fractions ∝ fraction / scale³.
  t.basis = SizeBasis::mass;
  count.clear();
  for (int i = 0; i < N; ++i) ++count[sample_scale(t, rng)];
  double z = 0;
  for (const auto& e : t.table) z += e.fraction / std::pow(e.scale, 3);
  for (const auto& e : t.table) {
    if (e.fraction == 0) continue;
    const double p = e.fraction / std::pow(e.scale, 3) / z;
    CHECK(std::abs(count[e.scale] / double(N) - p) < 4 * std::sqrt(p * (1 - p) / N));
  }
}

TEST_CASE("size sampling: mass basis, checked by mass-weighting the drawn numbers", "[size]") {
  // Number draws weighted by x³ must reproduce the mass distribution that was asked for.
  auto ln = dist(SizeDistributionKind::lognormal, 1.0, 0.2);
  ln.basis = SizeBasis::mass;
  const Stats a = draw(ln);
  CHECK(std::abs(a.mass_mean - 1.0) < 0.01);
  CHECK(std::abs(a.mass_std / 0.2 - 1) < 0.05);
  CHECK(a.mean < 1.0 - 0.05);  // by number, small particles dominate

  auto nm = dist(SizeDistributionKind::normal, 1.0, 0.1);
  nm.basis = SizeBasis::mass;
  nm.min = 0.8;
  nm.max = 1.2;
  const Stats b = draw(nm);
  CHECK(b.lo >= 0.8);
  CHECK(b.hi <= 1.2);
  CHECK(std::abs(b.mass_mean - 1.0) < 0.005);

  SizeDistribution u;
  u.kind = SizeDistributionKind::uniform;
  u.min = 0.5;
  u.max = 1.5;
  u.basis = SizeBasis::mass;
  const Stats c = draw(u);
  CHECK(std::abs(c.mass_mean - 1.0) < 0.01);
  CHECK(std::abs(c.mass_std / (1.0 / std::sqrt(12.0)) - 1) < 0.05);
}

TEST_CASE("size sampling: same seed, same draws; bad distributions throw", "[size]") {
  const auto d = dist(SizeDistributionKind::lognormal, 1.0, 0.3);
  std::mt19937_64 a(77), b(77);
  for (int i = 0; i < 100; ++i) CHECK(sample_scale(d, a) == sample_scale(d, b));
  std::mt19937_64 rng(1);
  CHECK_THROWS_AS(sample_scale(dist(SizeDistributionKind::normal, 0.0, 0.1), rng), std::invalid_argument);
  CHECK_THROWS_AS(sample_scale(dist(SizeDistributionKind::normal, 1.0, -0.1), rng), std::invalid_argument);
  SizeDistribution u;
  u.kind = SizeDistributionKind::uniform;
  CHECK_THROWS_AS(sample_scale(u, rng), std::invalid_argument);  // max = inf
  SizeDistribution t;
  t.kind = SizeDistributionKind::table;
  CHECK_THROWS_AS(sample_scale(t, rng), std::invalid_argument);  // no entries
  auto nm = dist(SizeDistributionKind::normal, 1.0, 0.5);
  nm.basis = SizeBasis::mass;  // mean - 3 std < 0 and no cap
  CHECK_THROWS_AS(sample_scale(nm, rng), std::invalid_argument);
}
