// Helpers of the curve-fitting tests: a deterministic Gaussian generator (mt19937_64 + Box-Muller,
// so the sequence is the same with every standard library) and synthetic data.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace demcal::test {

class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : rng_(seed) {}
  /// Uniform in (0, 1) from the top 53 bits.
  double uniform() {
    double u;
    do u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    while (u <= 0.0);
    return u;
  }
  /// Standard normal (Box-Muller, both values of a pair used).
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double r = std::sqrt(-2.0 * std::log(uniform())), phi = 2.0 * M_PI * uniform();
    spare_ = r * std::sin(phi);
    has_spare_ = true;
    return r * std::cos(phi);
  }

 private:
  std::mt19937_64 rng_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

/// n points evenly spaced over [lo, hi].
inline std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = lo + (hi - lo) * i / (n - 1);
  return x;
}

}  // namespace demcal::test
