// Fitting where the residual is no smooth function of the parameters: a pile. Every change of a
// parameter gives another pile, so finite differences (sim_fit.hpp's Ceres) measure the pile's
// chaos, not the slope. Instead every point of a grid is simulated (each the mean of
// Observations::repeats piles), the best by chi-square kept, and the grid refined around it by
// halving; the standard errors come from the curvature of the (weighted) chi-square there.
#pragma once

#include <vector>

#include "diagnose/sim_fit.hpp"

namespace demcal::calib::diagnose_detail {

/// Simulate every grid point (SI; duplicates once) and take the best by chi-square (over
/// problem.use), with standard errors as refine_grid_fit gives them. `first` (may be null) is the
/// first point's prediction, already simulated. The result keeps every point in
/// SimFit::evaluated. Fails (ok = false) when every point failed.
SimFit fit_on_grid(const SimFitProblem& problem, const std::vector<std::vector<double>>& points,
                   const Prediction* first = nullptr);

/// One refinement round of a grid fit, all in one batch: along each parameter, the points halfway
/// between the best and its neighbours on the grid; along a parameter the grid holds at one value
/// only, its two nearest probe values (FreeParameter::probes) on either side. Then the best again,
/// with standard errors from the parabola through it and its neighbours along each parameter
/// (sqrt(2 / curvature of chi2_weight x chi-square)), or the distance to the nearest neighbour
/// where it lies on the grid's edge or the parabola opens downwards.
SimFit refine_grid_fit(const SimFitProblem& problem, SimFit fit);

/// The best of a grid fit's simulated points on the observations in `use` (no new simulation).
SimFit refit_on_subset(const SimFitProblem& problem, const SimFit& grid_fit, const std::vector<char>& use);

}  // namespace demcal::calib::diagnose_detail
