// fit_curve and fit_curve_auto: Levenberg-Marquardt (Ceres) from the starts of start_values.cpp,
// then the statistics of the fit (covariance, intervals, R^2, AICc/BIC).
#include <Eigen/SVD>
#include <boost/math/distributions/students_t.hpp>
#include <ceres/ceres.h>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "fit/models.hpp"

namespace demcal::calib {
namespace {

using fit_detail::visit_model;

/// One residual y_i - f(x_i); one block per point so that a robust loss acts on each point.
template <class M>
struct Residual {
  double x, y;
  template <class T>
  bool operator()(const T* p, T* r) const {
    r[0] = T(y) - M::eval(p, T(x));
    return true;
  }
};

void check_data(const std::vector<double>& x, const std::vector<double>& y, CurveModel m) {
  if (x.size() != y.size())
    throw FitError(fmt::format("x has {} values but y has {}", x.size(), y.size()));
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw FitError(fmt::format("point {} is not finite (x = {}, y = {})", i + 1, x[i], y[i]));
  const int need = fit_detail::min_points(m);
  if (static_cast<int>(x.size()) < need)
    throw FitError(fmt::format("a {} fit has {} parameters and needs at least {} points; got {}", to_string(m),
                               parameter_count(m), need, x.size()));
  if (m == CurveModel::power)
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!(x[i] > 0))
        throw FitError(fmt::format("a power fit y = a x^b needs x > 0; point {} has x = {}", i + 1, x[i]));
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  if (!(*hi > *lo)) throw FitError("every x is the same: no curve can be fitted");
  // A polynomial of degree d needs d + 1 distinct abscissae, the other models their p.
  std::vector<double> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  const auto distinct = std::unique(sorted.begin(), sorted.end()) - sorted.begin();
  if (distinct < parameter_count(m))
    throw FitError(fmt::format("a {} fit needs at least {} distinct x values; got {}", to_string(m),
                               parameter_count(m), distinct));
}

std::unique_ptr<ceres::LossFunction> make_loss(FitOptions::Loss loss, double scale) {
  switch (loss) {
    case FitOptions::Loss::huber: return std::make_unique<ceres::HuberLoss>(scale);
    case FitOptions::Loss::cauchy: return std::make_unique<ceres::CauchyLoss>(scale);
    case FitOptions::Loss::none: break;
  }
  return nullptr;
}

struct Refined {
  Eigen::VectorXd p;
  ceres::Solver::Summary summary;
};

template <class M>
Refined refine(const std::vector<double>& x, const std::vector<double>& y, const Eigen::VectorXd& start,
               ceres::LossFunction* loss, int max_iterations) {
  Refined out{start, {}};
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  for (std::size_t i = 0; i < x.size(); ++i)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<Residual<M>, 1, M::kParams>(new Residual<M>{x[i], y[i]}), loss,
        out.p.data());
  // Domain constraints: c > 0 of the exponential, b > 0 of the logistic (fixes its sign symmetry).
  constexpr double tiny = 1e-300;
  if constexpr (M::kModel == CurveModel::exponential) problem.SetParameterLowerBound(out.p.data(), 2, tiny);
  if constexpr (M::kModel == CurveModel::logistic) problem.SetParameterLowerBound(out.p.data(), 1, tiny);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = max_iterations;
  // A trial step may overflow (c^x, x^b with a large exponent): let the trust region shrink instead
  // of giving up after Ceres' default of 5 such steps.
  so.max_num_consecutive_invalid_steps = 100;
  so.function_tolerance = 1e-14;
  so.gradient_tolerance = 1e-16;
  so.parameter_tolerance = 1e-13;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  ceres::Solve(so, &problem, &out.summary);
  return out;
}

double criterion_rss(double rss, const std::vector<double>& y) {
  double ymax = 0;
  for (double v : y) ymax = std::max(ymax, std::abs(v));
  const double floor = static_cast<double>(y.size()) * std::pow(1e-10 * ymax, 2);
  return std::max({rss, floor, std::numeric_limits<double>::min()});
}

double t_quantile(int dof, double confidence) {
  boost::math::students_t dist(dof);
  return boost::math::quantile(boost::math::complement(dist, 0.5 * (1.0 - confidence)));
}

/// Residuals, goodness of fit and the covariance s^2 (J^T W J)^-1 at the solution. J is
/// column-scaled before its SVD so that polynomials in raw powers of x (columns of very
/// different size) keep their digits; W holds the robust loss's weights rho'(r^2) (1 without).
template <class M>
void fill_statistics(FitResult& r, const ceres::LossFunction* loss, double confidence) {
  constexpr int p = M::kParams;
  const int n = static_cast<int>(r.x.size());
  r.n = n;
  r.dof = n - p;
  r.confidence = confidence;
  Eigen::MatrixXd J(n, p);
  r.residuals.assign(n, 0.0);
  double mean = 0;
  for (double v : r.y) mean += v / n;
  r.rss = r.tss = 0;
  double weighted = 0;
  for (int i = 0; i < n; ++i) {
    double g[p];
    const double f = fit_detail::value_and_gradients<M>(r.parameters.data(), r.x[i], g, nullptr);
    const double res = r.y[i] - f;
    r.residuals[i] = res;
    r.rss += res * res;
    r.tss += (r.y[i] - mean) * (r.y[i] - mean);
    double w = 1.0;
    if (loss) {
      double rho[3];
      loss->Evaluate(res * res, rho);
      w = rho[1];
    }
    weighted += w * res * res;
    for (int j = 0; j < p; ++j) J(i, j) = std::sqrt(w) * g[j];
  }
  r.r_squared = r.tss > 0 ? 1.0 - r.rss / r.tss : NAN;
  r.adjusted_r_squared = r.tss > 0 ? 1.0 - (r.rss / r.dof) / (r.tss / (n - 1)) : NAN;
  r.rmse = std::sqrt(r.rss / n);
  r.residual_std = std::sqrt(r.rss / r.dof);
  const int k = p + 1;
  const double lr = n * std::log(criterion_rss(r.rss, r.y) / n);
  r.aicc = n - k - 1 > 0 ? lr + 2.0 * k + 2.0 * k * (k + 1) / (n - k - 1) : std::numeric_limits<double>::infinity();
  r.bic = lr + k * std::log(static_cast<double>(n));

  const double s2 = weighted / r.dof;
  Eigen::VectorXd scale = J.colwise().norm().transpose();
  r.covariance = Eigen::MatrixXd::Constant(p, p, NAN);
  r.std_errors = Eigen::VectorXd::Constant(p, NAN);
  r.confidence_intervals.assign(p, {NAN, NAN});
  if ((scale.array() > 0).all() && J.allFinite()) {
    const Eigen::MatrixXd Js = J * scale.cwiseInverse().asDiagonal();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Js, Eigen::ComputeThinV);
    const Eigen::VectorXd sv = svd.singularValues();
    if (sv[p - 1] > 1e-12 * sv[0]) {
      const Eigen::MatrixXd V = svd.matrixV();
      const Eigen::MatrixXd inner = V * sv.cwiseInverse().cwiseAbs2().asDiagonal() * V.transpose();
      r.covariance = s2 * scale.cwiseInverse().asDiagonal() * inner * scale.cwiseInverse().asDiagonal();
      const double t = t_quantile(r.dof, confidence);
      for (int j = 0; j < p; ++j) {
        r.std_errors[j] = std::sqrt(std::max(0.0, r.covariance(j, j)));
        r.confidence_intervals[j] = {r.parameters[j] - t * r.std_errors[j], r.parameters[j] + t * r.std_errors[j]};
      }
    } else {
      r.message += "; the Jacobian is rank deficient at the solution (parameters not identifiable from these "
                   "data): no covariance";
    }
  }
}

template <class M>
FitResult fit_model(const std::vector<double>& x, const std::vector<double>& y, const FitOptions& o) {
  FitResult r;
  r.model = M::kModel;
  r.parameter_names = parameter_names(M::kModel);
  r.x = x;
  r.y = y;
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  r.x_min = *lo;
  r.x_max = *hi;

  // Plain least squares from every start; keep the lowest cost.
  const int max_starts = M::kParams == 4 ? 5 : 3;
  std::optional<Refined> best;
  for (const auto& start : fit_detail::start_values(M::kModel, x, y, max_starts)) {
    Refined cand = refine<M>(x, y, start, nullptr, o.max_iterations);
    if (!cand.summary.IsSolutionUsable() || !cand.p.allFinite()) continue;
    if (!best || cand.summary.final_cost < best->summary.final_cost) best = std::move(cand);
  }
  if (!best) {
    r.message = "no start gave a usable solution";
    return r;
  }

  std::unique_ptr<ceres::LossFunction> loss;
  if (o.loss != FitOptions::Loss::none) {
    double scale = o.loss_scale;
    if (scale <= 0) {
      // Robust noise estimate from the plain fit: 1.4826 * median |r| (= sigma for Gaussian noise).
      std::vector<double> a(x.size());
      for (std::size_t i = 0; i < x.size(); ++i) a[i] = std::abs(y[i] - M::eval(best->p.data(), x[i]));
      std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
      double ymax = 0;
      for (double v : y) ymax = std::max(ymax, std::abs(v));
      const double sigma = std::max(1.4826 * a[a.size() / 2], 1e-12 * std::max(ymax, 1e-300));
      scale = (o.loss == FitOptions::Loss::huber ? 1.345 : 2.385) * sigma;
    }
    loss = make_loss(o.loss, scale);
    r.loss = fmt::format("{} (scale {:.4g})", o.loss == FitOptions::Loss::huber ? "huber" : "cauchy", scale);
    Refined robust = refine<M>(x, y, best->p, loss.get(), o.max_iterations);
    if (robust.summary.IsSolutionUsable() && robust.p.allFinite()) best = std::move(robust);
  }

  r.parameters = best->p;
  r.converged = best->summary.termination_type == ceres::CONVERGENCE;
  r.iterations = static_cast<int>(best->summary.iterations.size()) - 1;
  // Ceres' own words ("Function tolerance reached. |cost_change|/cost: ...") only where they help:
  // why a fit did not converge.
  r.message = r.converged ? "converged" : "not converged: " + best->summary.message;
  fill_statistics<M>(r, loss.get(), o.confidence);
  return r;
}

bool applicable(CurveModel m, const std::vector<double>& x, FitOptions::Criterion c, std::string* why) {
  const int n = static_cast<int>(x.size()), p = parameter_count(m);
  const int need = c == FitOptions::Criterion::aicc ? p + 3 : p + 1;
  if (n < need) {
    *why = fmt::format("needs at least {} points for {}; got {}", need,
                       c == FitOptions::Criterion::aicc ? "AICc" : "BIC", n);
    return false;
  }
  if (m == CurveModel::power && std::any_of(x.begin(), x.end(), [](double v) { return !(v > 0); })) {
    *why = "needs x > 0";
    return false;
  }
  return true;
}

}  // namespace

bool FitOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string msg) {
    if (error) *error = std::move(msg);
    return false;
  };
  if (!(confidence > 0 && confidence < 1)) return fail(fmt::format("confidence must be in (0, 1); got {}", confidence));
  if (!(loss_scale >= 0) || !std::isfinite(loss_scale))
    return fail(fmt::format("loss_scale must be >= 0 (0 = automatic); got {}", loss_scale));
  if (loss == Loss::none && loss_scale > 0) return fail("loss_scale is set but loss is none");
  if (max_iterations < 1) return fail(fmt::format("max_iterations must be >= 1; got {}", max_iterations));
  for (std::size_t i = 0; i < candidates.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (candidates[i] == candidates[j]) return fail("candidates lists " + to_string(candidates[i]) + " twice");
  return true;
}

FitResult fit_curve(const std::vector<double>& x, const std::vector<double>& y, CurveModel model,
                    const FitOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw FitError("invalid FitOptions: " + error);
  check_data(x, y, model);
  return visit_model(model, [&](auto m) { return fit_model<decltype(m)>(x, y, options); });
}

FitResult fit_curve_auto(const std::vector<double>& x, const std::vector<double>& y, const FitOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw FitError("invalid FitOptions: " + error);
  const auto& models = options.candidates.empty() ? all_curve_models() : options.candidates;
  const bool aicc = options.criterion == FitOptions::Criterion::aicc;
  std::vector<CandidateScore> scores;
  std::vector<FitResult> fits;
  for (CurveModel m : models) {
    CandidateScore s;
    s.model = m;
    if (!applicable(m, x, options.criterion, &s.message)) {
      scores.push_back(s);
      continue;
    }
    try {
      FitResult f = fit_curve(x, y, m, options);
      s.fitted = f.parameters.size() > 0;
      s.converged = f.converged;
      s.rss = f.rss;
      s.aicc = f.aicc;
      s.bic = f.bic;
      s.message = f.message;
      if (s.fitted) fits.push_back(std::move(f));
    } catch (const FitError& e) {
      s.message = e.what();
    }
    scores.push_back(s);
  }
  // Lowest criterion; converged fits first.
  const FitResult* chosen = nullptr;
  for (const auto& f : fits) {
    if (!chosen) {
      chosen = &f;
      continue;
    }
    const double a = aicc ? f.aicc : f.bic, b = aicc ? chosen->aicc : chosen->bic;
    if ((f.converged && !chosen->converged) || (f.converged == chosen->converged && a < b)) chosen = &f;
  }
  if (!chosen) {
    std::string why;
    for (const auto& s : scores) why += fmt::format("\n  {}: {}", to_string(s.model), s.message);
    throw FitError("no candidate model could be fitted:" + why);
  }
  FitResult out = *chosen;
  for (auto& s : scores) s.chosen = s.model == out.model;
  out.candidates = std::move(scores);
  out.message += fmt::format("; chosen by {} among {} candidate(s)", aicc ? "AICc" : "BIC", fits.size());
  return out;
}

}  // namespace demcal::calib
