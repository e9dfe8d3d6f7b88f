// Least squares over simulations: Ceres (Levenberg-Marquardt, bounds) with residuals
// (simulated - recorded) / sigma and forward-difference Jacobians, each column one simulation,
// the columns of a step run side by side. Every simulation uses the same seed (common random
// numbers), so the residual is a smooth function of the parameters and the Jacobian is not noise.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "diagnose/catalogue.hpp"
#include "diagnose/observations.hpp"

namespace demcal::calib::diagnose_detail {

/// What to fit: the experiment, its observations, the deck the parameters are set on.
struct SimFitProblem {
  const io::Experiment* experiment = nullptr;
  const Observations* observations = nullptr;
  io::Deck deck;                         ///< start deck (fixed parameters as they are here)
  std::vector<FreeParameter> parameters; ///< the free ones
  std::vector<char> use;                 ///< per observation: 1 = in the fit; empty = all
  unsigned long seed = 1;
  int jobs = 1;
  int max_iterations = 30;
  std::atomic<int>* simulations = nullptr;      ///< counts every simulation run (may be null)
  std::function<void()> after_batch;            ///< called after each batch (may be empty)
};

struct SimFit {
  bool ok = false;
  std::string failure;
  std::vector<double> values, std_errors;  ///< SI, one per parameter
  double chi2 = 0;     ///< over the points in the fit
  int points = 0;      ///< in the fit
  Prediction prediction;  ///< at the fitted values, every observation
  io::Deck deck;          ///< the start deck with the fitted values set
  /// fit_on_grid: every point simulated (values, SI) with its prediction, to refit on a subset of
  /// the observations without simulating again.
  std::vector<std::pair<std::vector<double>, Prediction>> evaluated;
};

/// The fit's coordinate of a parameter value: log(value) for log-scale parameters, else the value.
double to_internal(const FreeParameter& p, double value);
double to_value(const FreeParameter& p, double internal);
/// Whether observation i is in the fit (an empty mask: all are).
bool in_use(const std::vector<char>& use, std::size_t i);

/// The deck with `values` (SI) set at the problem's parameter paths.
io::Deck deck_with(const SimFitProblem& problem, const std::vector<double>& values);

/// Simulate several parameter vectors (SI) side by side; a failed one comes back with an empty y
/// and its reason in `failures` (same index).
std::vector<Prediction> simulate_batch(const SimFitProblem& problem,
                                       const std::vector<std::vector<double>>& values,
                                       std::vector<std::string>* failures);

/// Sum of squared standardised residuals of a prediction over the points in use.
double chi_square(const Observations& obs, const Prediction& p, const std::vector<char>& use);

/// Fit from `start` (SI, one per parameter, inside the bounds).
SimFit fit_simulation(const SimFitProblem& problem, const std::vector<double>& start);

}  // namespace demcal::calib::diagnose_detail
