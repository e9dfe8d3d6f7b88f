// Optimisation on fitted response surfaces: Derringer-Suich desirability, multiple starts, several
// distinct solutions ranked (the paper's Table 9), returned in actual units for the caller to
// confirm by simulation.
//
//   ResponseGoal g;
//   g.model = fit;                                  // an RsmFit of the relative error
//   g.goal = ResponseGoal::Goal::minimize;          // or target with g.target = 29.96 on the angle
//   SurfaceOptimum best = optimize_surface({g});
//   for (const auto& s : best.solutions) run_confirmation(s.actual);
//
// Each response y_i gets a desirability d_i in [0, 1] (Derringer and Suich 1980), with L = lower,
// U = upper, T = target and the shape exponents s = weight_lower, t = weight_upper:
//   minimize: 1 for y <= L, ((U - y) / (U - L))^t between, 0 for y >= U;
//   maximize: 0 for y <= L, ((y - L) / (U - L))^s between, 1 for y >= U;
//   target:   ((y - L) / (T - L))^s for L <= y <= T, ((U - y) / (U - T))^t for T <= y <= U, 0 outside;
//   in_range: 1 for L <= y <= U, 0 outside.
// The overall desirability is the importance-weighted geometric mean D = (prod d_i^r_i)^(1/sum r_i).
// D is maximised over the box of coded bounds by Nelder-Mead from many starts (the design's corner
// and centre points plus random points); where D = 0 the search minimises the distance to the
// acceptable ranges instead, so starts in a dead zone still find their way.
//
// Warnings:
// - All goals must be fitted on the same factors (names and ranges); DesignError otherwise.
// - Solutions are predictions of the surface: confirm them by simulation before trusting them.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "demcal/calib/rsm.hpp"

namespace demcal::calib {

/// A response and what to do with it.
struct ResponseGoal {
  RsmFit model;
  enum class Goal { minimize, maximize, target, in_range };
  Goal goal = Goal::minimize;
  /// Limits of the desirability ramp in response units. NaN = the observed min / max of the
  /// response in the model's data (Design-Expert's default).
  double lower = NAN;
  double upper = NAN;
  /// Goal::target only: the value aimed at, between lower and upper.
  double target = NAN;
  /// Shape exponents s (below the target / for maximize) and t (above / for minimize): 1 is a
  /// straight ramp, > 1 demands closeness, < 1 is lenient.
  double weight_lower = 1.0;
  double weight_upper = 1.0;
  /// Relative importance r_i (Design-Expert's 1 to 5 "+" scale) in the geometric mean.
  double importance = 3.0;
};

/// "minimize", "maximize", "target", "in-range".
std::string to_string(ResponseGoal::Goal goal);

/// The desirability d in [0, 1] of a response value under a goal with resolved (finite) limits.
double desirability(const ResponseGoal& goal, double y);

struct SurfaceOptimizeOptions {
  /// Random starts in addition to the centre and the 2^k corners (corners only for k <= 6).
  int starts = 60;
  /// Distinct solutions returned at most, best first.
  int solutions = 5;
  /// Two solutions are the same when they are closer than this in coded units (Euclidean).
  double min_distance = 0.1;
  /// Search box in coded units per factor; empty = [-1, +1] for every factor (the studied ranges).
  Eigen::VectorXd lower_bounds, upper_bounds;
  /// Nelder-Mead evaluation limit per start and the simplex size (coded units) below which it stops.
  int max_evaluations = 4000;
  double tolerance = 1e-9;
  /// Seed of the random starts (std::mt19937_64).
  std::uint64_t seed = 1;

  /// True when every field is usable; otherwise false with the reason in *error (may be null).
  bool IsValid(std::string* error) const;
};

/// One candidate setting.
struct SurfaceSolution {
  Eigen::VectorXd coded, actual;       ///< factor settings
  std::vector<double> responses;       ///< predicted value of each goal's response
  std::vector<double> desirabilities;  ///< d_i of each goal
  double desirability = 0.0;           ///< overall D
};

struct SurfaceOptimum {
  std::vector<Factor> factors;
  std::vector<std::string> responses;     ///< response names, in goal order
  std::vector<std::string> goals;         ///< "minimize [L, U]", "target 29.96 [L, U]", ...
  std::vector<SurfaceSolution> solutions; ///< ranked: D descending, ties by closeness to each goal
  int starts = 0;                         ///< local searches run

  /// The ranked table (Table 9 without the confirmation columns).
  std::string text() const;
  std::string json() const;
};

/// Maximise the overall desirability of `goals` over the coded box. Throws DesignError when goals is
/// empty, the goals' factors differ, options are invalid, or a target lies outside its limits.
SurfaceOptimum optimize_surface(const std::vector<ResponseGoal>& goals, const SurfaceOptimizeOptions& options = {});

}  // namespace demcal::calib
