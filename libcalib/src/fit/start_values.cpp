// Starting values for the curve fits.
//
// Every model here is linear in all parameters but at most two (exponential: c; power: b;
// logistic: b and c). For fixed nonlinear parameters the linear ones follow from an ordinary
// least-squares solve, so the residual sum of squares is a function of one or two variables only
// ("variable projection"). We scan that function on a grid wide enough to hold any sensible
// curve over the data, keep its best few points and let Levenberg-Marquardt polish each; the
// fit keeps the lowest cost. This is what makes the nonlinear fits start in the right basin
// without any user-supplied guess.
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fit/models.hpp"

namespace demcal::calib::fit_detail {
namespace {

struct Candidate {
  double rss;
  Eigen::VectorXd p;
};

/// Least squares of y on the columns of B; returns the coefficients and sets *rss.
Eigen::VectorXd solve_linear(const Eigen::MatrixXd& B, const Eigen::VectorXd& y, double* rss) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(B);
  Eigen::VectorXd c = qr.solve(y);
  *rss = (B * c - y).squaredNorm();
  if (qr.rank() < B.cols() || !c.allFinite()) *rss = std::numeric_limits<double>::infinity();
  return c;
}

/// Keep the best `k` candidates by RSS, skipping exact duplicates.
std::vector<Eigen::VectorXd> best(std::vector<Candidate> c, int k) {
  std::sort(c.begin(), c.end(), [](const Candidate& a, const Candidate& b) { return a.rss < b.rss; });
  std::vector<Eigen::VectorXd> out;
  for (const auto& cand : c) {
    if (!std::isfinite(cand.rss)) break;
    bool duplicate = false;
    for (const auto& o : out)
      if ((o - cand.p).norm() <= 1e-6 * (1.0 + o.norm())) duplicate = true;
    if (!duplicate) out.push_back(cand.p);
    if (static_cast<int>(out.size()) >= k) break;
  }
  return out;
}

/// Polynomial of degree d: least squares in t = (x - xc) / xs (well conditioned), then the
/// coefficients expanded back to powers of x with the binomial theorem.
Eigen::VectorXd polynomial(const std::vector<double>& x, const Eigen::VectorXd& y, int degree) {
  const int n = static_cast<int>(x.size());
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  const double xc = 0.5 * (*lo + *hi);
  const double xs = *hi > *lo ? 0.5 * (*hi - *lo) : 1.0;
  Eigen::MatrixXd B(n, degree + 1);
  for (int i = 0; i < n; ++i) {
    const double t = (x[i] - xc) / xs;
    double v = 1.0;
    for (int k = 0; k <= degree; ++k, v *= t) B(i, k) = v;
  }
  double rss = 0;
  const Eigen::VectorXd c = solve_linear(B, y, &rss);
  // sum_k c_k ((x - xc)/xs)^k = sum_k c_k xs^-k sum_j C(k,j) x^j (-xc)^(k-j)
  Eigen::VectorXd p = Eigen::VectorXd::Zero(degree + 1);
  for (int k = 0; k <= degree; ++k) {
    double binom = 1.0;
    for (int j = 0; j <= k; ++j) {
      p[j] += c[k] * std::pow(xs, -k) * binom * std::pow(-xc, k - j);
      binom = binom * (k - j) / (j + 1);
    }
  }
  return p;
}

/// y = a + b exp(k (x - xc)): grid over k * range in +-[0.02, 60], log-spaced.
std::vector<Candidate> exponential_grid(const std::vector<double>& x, const Eigen::VectorXd& y) {
  const int n = static_cast<int>(x.size());
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  const double xc = 0.5 * (*lo + *hi), range = std::max(*hi - *lo, 1e-300);
  std::vector<Candidate> out;
  Eigen::MatrixXd B(n, 2);
  for (int sign : {-1, 1}) {
    for (int g = 0; g <= 60; ++g) {
      const double k = sign * 0.02 * std::pow(3000.0, g / 60.0) / range;
      for (int i = 0; i < n; ++i) {
        B(i, 0) = 1.0;
        B(i, 1) = std::exp(k * (x[i] - xc));
      }
      double rss = 0;
      const Eigen::VectorXd ab = solve_linear(B, y, &rss);
      // b exp(k (x - xc)) = [b exp(-k xc)] (e^k)^x
      Eigen::VectorXd p(3);
      p << ab[0], ab[1] * std::exp(-k * xc), std::exp(k);
      if (p.allFinite() && p[2] > 0) out.push_back({rss, p});
    }
  }
  return out;
}

/// y = a x^b: the log-log regression when y has one sign, plus a grid over b in [-6, 6].
std::vector<Candidate> power_grid(const std::vector<double>& x, const Eigen::VectorXd& y) {
  const int n = static_cast<int>(x.size());
  std::vector<Candidate> out;
  auto with_exponent = [&](double b) {
    double sxy = 0, sxx = 0;
    for (int i = 0; i < n; ++i) {
      const double f = std::pow(x[i], b);
      sxy += f * y[i];
      sxx += f * f;
    }
    if (!(sxx > 0) || !std::isfinite(sxx)) return;
    const double a = sxy / sxx;
    double rss = 0;
    for (int i = 0; i < n; ++i) rss += std::pow(y[i] - a * std::pow(x[i], b), 2);
    Eigen::VectorXd p(2);
    p << a, b;
    out.push_back({rss, p});
  };
  const bool positive = (y.array() > 0).all(), negative = (y.array() < 0).all();
  if (positive || negative) {
    Eigen::MatrixXd B(n, 2);
    Eigen::VectorXd ly(n);
    for (int i = 0; i < n; ++i) {
      B(i, 0) = 1.0;
      B(i, 1) = std::log(x[i]);
      ly[i] = std::log(std::abs(y[i]));
    }
    double rss = 0;
    const Eigen::VectorXd c = solve_linear(B, ly, &rss);
    if (std::isfinite(rss)) with_exponent(c[1]);
  }
  for (int g = -120; g <= 120; ++g) with_exponent(0.05 * g);
  return out;
}

/// y = d + a s(b (x - c)): grid over the mid-point c (data range +- half a range) and the
/// steepness b * range in [0.5, 200], log-spaced; (a, d) by least squares.
std::vector<Candidate> logistic_grid(const std::vector<double>& x, const Eigen::VectorXd& y) {
  const int n = static_cast<int>(x.size());
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  const double range = std::max(*hi - *lo, 1e-300);
  std::vector<Candidate> out;
  Eigen::MatrixXd B(n, 2);
  const double steep[] = {0.5, 1, 2, 3, 5, 8, 12, 20, 35, 60, 100, 200};
  for (int g = 0; g <= 40; ++g) {
    const double c = *lo - 0.5 * range + 2.0 * range * g / 40.0;
    for (double s : steep) {
      const double b = s / range;
      for (int i = 0; i < n; ++i) {
        B(i, 0) = 1.0;
        B(i, 1) = 1.0 / (1.0 + std::exp(-b * (x[i] - c)));
      }
      double rss = 0;
      const Eigen::VectorXd da = solve_linear(B, y, &rss);
      Eigen::VectorXd p(4);
      p << da[1], b, c, da[0];
      if (p.allFinite()) out.push_back({rss, p});
    }
  }
  return out;
}

}  // namespace

std::vector<Eigen::VectorXd> start_values(CurveModel m, const std::vector<double>& x,
                                          const std::vector<double>& y_in, int max_starts) {
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(y_in.data(), static_cast<Eigen::Index>(y_in.size()));
  switch (m) {
    case CurveModel::linear: return {polynomial(x, y, 1)};
    case CurveModel::quadratic: return {polynomial(x, y, 2)};
    case CurveModel::cubic: return {polynomial(x, y, 3)};
    case CurveModel::exponential: return best(exponential_grid(x, y), max_starts);
    case CurveModel::power: return best(power_grid(x, y), max_starts);
    case CurveModel::logistic: break;
  }
  return best(logistic_grid(x, y), max_starts);
}

}  // namespace demcal::calib::fit_detail
