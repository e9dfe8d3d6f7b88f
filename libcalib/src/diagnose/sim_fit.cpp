// Ceres over simulations. The cost function evaluates the residual at the point and, when Ceres
// asks for the Jacobian, one forward-difference column per parameter, all in one batch of
// simulations run side by side; predictions are cached by parameter vector because Ceres
// re-evaluates an accepted point with its Jacobian.
#include "diagnose/sim_fit.hpp"

#include <cmath>
#include <map>
#include <mutex>

#include <Eigen/Dense>
#include <ceres/ceres.h>

#include "demcal/calib/jobs.hpp"
#include "demcal/calib/param_path.hpp"

namespace demcal::calib::diagnose_detail {
namespace {

/// Forward-difference step in internal coordinates.
double step_of(const FreeParameter& p, double u) {
  if (p.log_scale) return 0.02;  // 2 % of the value
  return 0.01 * std::max(std::abs(u), 0.05 * (p.upper - p.lower));
}

class Evaluator {
 public:
  explicit Evaluator(const SimFitProblem& p) : p_(p) {}

  /// Predictions at several internal points; nullptr for a failed simulation.
  std::vector<const Prediction*> at(const std::vector<std::vector<double>>& us) {
    std::vector<std::vector<double>> missing;
    for (const auto& u : us)
      if (!cache_.count(u) && std::find(missing.begin(), missing.end(), u) == missing.end()) missing.push_back(u);
    if (!missing.empty()) {
      std::vector<std::vector<double>> values;
      for (const auto& u : missing) {
        std::vector<double> v;
        for (std::size_t j = 0; j < u.size(); ++j) v.push_back(to_value(p_.parameters[j], u[j]));
        values.push_back(v);
      }
      std::vector<std::string> failures;
      std::vector<Prediction> preds = simulate_batch(p_, values, &failures);
      for (std::size_t k = 0; k < missing.size(); ++k) {
        cache_[missing[k]] = std::move(preds[k]);
        if (!failures[k].empty()) last_failure_ = failures[k];
      }
    }
    std::vector<const Prediction*> out;
    for (const auto& u : us) {
      const Prediction& pr = cache_.at(u);
      out.push_back(pr.y.empty() ? nullptr : &pr);
    }
    return out;
  }
  const std::string& last_failure() const { return last_failure_; }

 private:
  const SimFitProblem& p_;
  std::map<std::vector<double>, Prediction> cache_;
  std::string last_failure_;
};

class SimulatedResiduals : public ceres::CostFunction {
 public:
  SimulatedResiduals(const SimFitProblem& p, Evaluator& ev) : p_(p), ev_(ev) {
    for (std::size_t i = 0; i < p.observations->y.size(); ++i)
      if (in_use(p.use, i)) rows_.push_back(i);
    set_num_residuals(static_cast<int>(rows_.size()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(p.parameters.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const std::size_t n = p_.parameters.size();
    const std::vector<double> u(parameters[0], parameters[0] + n);
    std::vector<std::vector<double>> batch{u};
    std::vector<double> h(n);
    if (jacobians && jacobians[0]) {
      for (std::size_t j = 0; j < n; ++j) {
        const FreeParameter& fp = p_.parameters[j];
        h[j] = step_of(fp, u[j]);
        const double hi = to_internal(fp, fp.upper);
        if (u[j] + h[j] > hi) h[j] = -h[j];  // at the upper bound: step back
        std::vector<double> v = u;
        v[j] += h[j];
        batch.push_back(v);
      }
    }
    const std::vector<const Prediction*> pr = ev_.at(batch);
    if (!pr[0]) return false;
    const Observations& o = *p_.observations;
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      const std::size_t i = rows_[r];
      residuals[r] = (pr[0]->y[i] - o.y[i]) / o.sigma[i];
    }
    if (jacobians && jacobians[0]) {
      for (std::size_t j = 0; j < n; ++j) {
        if (!pr[j + 1]) return false;
        for (std::size_t r = 0; r < rows_.size(); ++r) {
          const std::size_t i = rows_[r];
          jacobians[0][r * n + j] = (pr[j + 1]->y[i] - pr[0]->y[i]) / o.sigma[i] / h[j];
        }
      }
    }
    return true;
  }

 private:
  const SimFitProblem& p_;
  Evaluator& ev_;
  std::vector<std::size_t> rows_;
};

}  // namespace

double to_internal(const FreeParameter& p, double v) { return p.log_scale ? std::log(v) : v; }
double to_value(const FreeParameter& p, double u) { return p.log_scale ? std::exp(u) : u; }
bool in_use(const std::vector<char>& use, std::size_t i) { return use.empty() || use[i]; }

io::Deck deck_with(const SimFitProblem& problem, const std::vector<double>& values) {
  io::Deck d = problem.deck;
  for (std::size_t j = 0; j < values.size(); ++j) {
    set_parameter(d, problem.parameters[j].path, values[j]);
    for (const auto& path : problem.parameters[j].tied) set_parameter(d, path, values[j]);
  }
  return d;
}

std::vector<Prediction> simulate_batch(const SimFitProblem& problem,
                                       const std::vector<std::vector<double>>& values,
                                       std::vector<std::string>* failures) {
  std::vector<Prediction> out(values.size());
  std::vector<std::string> fail(values.size());
  const auto status = run_jobs(static_cast<int>(values.size()), problem.jobs, [&](int k) {
    const io::Deck d = deck_with(problem, values[k]);
    out[k] = predict(*problem.experiment, *problem.observations, d, problem.seed);
    for (double y : out[k].y)
      if (!std::isfinite(y)) throw std::runtime_error("the simulated series is not finite");
  });
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!status[k].ok) {
      fail[k] = status[k].failure;
      out[k].y.clear();
    }
  if (problem.simulations) *problem.simulations += static_cast<int>(values.size());
  if (problem.after_batch) problem.after_batch();
  if (failures) *failures = std::move(fail);
  return out;
}

double chi_square(const Observations& obs, const Prediction& p, const std::vector<char>& use) {
  double c = 0;
  for (std::size_t i = 0; i < obs.y.size(); ++i)
    if (in_use(use, i)) {
      const double z = (p.y[i] - obs.y[i]) / obs.sigma[i];
      c += z * z;
    }
  return c;
}

SimFit fit_simulation(const SimFitProblem& problem, const std::vector<double>& start) {
  SimFit out;
  const std::size_t n = problem.parameters.size();
  Evaluator ev(problem);
  std::vector<double> u(n);
  for (std::size_t j = 0; j < n; ++j) u[j] = to_internal(problem.parameters[j], start[j]);

  auto* cost = new SimulatedResiduals(problem, ev);
  ceres::Problem cp;
  cp.AddResidualBlock(cost, nullptr, u.data());
  for (std::size_t j = 0; j < n; ++j) {
    const FreeParameter& fp = problem.parameters[j];
    cp.SetParameterLowerBound(u.data(), static_cast<int>(j), to_internal(fp, fp.lower));
    cp.SetParameterUpperBound(u.data(), static_cast<int>(j), to_internal(fp, fp.upper));
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = problem.max_iterations;
  so.function_tolerance = 1e-7;
  so.parameter_tolerance = 1e-6;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &cp, &summary);
  if (!summary.IsSolutionUsable()) {
    out.failure = ev.last_failure().empty() ? summary.message : ev.last_failure();
    return out;
  }

  // Residuals and Jacobian at the solution for the standard errors: cov(u) = (J^T J)^-1 times the
  // reduced chi-square when that exceeds 1 (the noise was understated or the model is short).
  const int m = cost->num_residuals();
  std::vector<double> r(m), jac(static_cast<std::size_t>(m) * n);
  const double* params[] = {u.data()};
  double* jacs[] = {jac.data()};
  if (!cost->Evaluate(params, r.data(), jacs)) {
    out.failure = "the simulation failed next to the fitted values: " + ev.last_failure();
    return out;
  }
  Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(jac.data(), m, n);
  double chi2 = 0;
  for (double x : r) chi2 += x * x;
  const int dof = std::max(1, m - static_cast<int>(n));
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  const Eigen::MatrixXd cov = JtJ.completeOrthogonalDecomposition().pseudoInverse() * std::max(1.0, chi2 / dof);
  out.values.resize(n);
  out.std_errors.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const FreeParameter& fp = problem.parameters[j];
    out.values[j] = to_value(fp, u[j]);
    const double se_u = std::sqrt(std::max(0.0, cov(j, j)));
    out.std_errors[j] = fp.log_scale ? out.values[j] * se_u : se_u;
  }
  out.chi2 = chi2;
  out.points = m;
  out.prediction = *ev.at({u}).front();
  out.deck = deck_with(problem, out.values);
  out.ok = true;
  return out;
}

}  // namespace demcal::calib::diagnose_detail
