// What the diagnosis compares: the recording's points (x, y, sigma) and the simulation of the same
// test at those points, with the simulation's own phases (free fall, rebounds, sliding, ...).
#pragma once

#include <string>
#include <vector>

#include "demcal/io/deck.hpp"
#include "demcal/io/experiment.hpp"

namespace demcal::calib::diagnose_detail {

/// The recording as the fit sees it: one value per point, SI, with its standard deviation.
struct Observations {
  std::string kind;
  std::vector<double> x;      ///< time (s), drop height (m) or pile radius (m), in file order
  std::vector<double> y;      ///< recorded value, SI
  std::vector<double> sigma;  ///< one standard deviation of y, SI (> 0)
  bool relative_noise = false;
  std::string x_name, x_unit, y_name, y_unit;  ///< display names and units ("t", "s", "z", "mm")
  double x_factor = 1, y_factor = 1;           ///< display = SI * factor
  /// Simulations averaged per evaluation, each with its own seed (repose: a pile is chaotic, a
  /// recording is one pile, and one simulated pile is no prediction of another; 1 elsewhere).
  int repeats = 1;
  /// Independent points the chi-square stands for, and the weight that turns it into a chi-square
  /// of that many points: a pile profile's neighbouring points move together (a grain is wider than
  /// a bin), so its n points carry fewer independent deviations. 0 and 1 for uncorrelated noise.
  double effective_points = 0;
  double chi2_weight = 1;
  /// Points over which the residual decorrelates (1: independent); the located windows' tests
  /// take every decorrelation-th point.
  int decorrelation = 1;
};

/// The number of independent points (effective_points, else every point).
double independent_points(const Observations& obs);

/// Build the observations of an experiment (noise absolute or relative; a relative noise gets a
/// floor of 1e-3 of the largest |y| so that a zero value keeps a finite weight).
Observations make_observations(const io::Experiment& experiment);

/// A phase of the simulated test, as an interval of the recording's x (SI).
struct Phase {
  std::string what;  ///< "free fall", "rebound 2", "sliding", "flat", "drop from 300 mm", ...
  double from = 0, to = 0;
  bool closed = false;  ///< includes `to` (conditions); else [from, to), the last phase closed
};

/// The simulation at the recording's points.
struct Prediction {
  std::vector<double> y;  ///< SI, one per observation
  std::vector<Phase> phases;
  long steps = 0;
  /// With repeats > 1 (a pile): every simulated profile at the observations' x, each view of each
  /// pile (y is their mean).
  std::vector<std::vector<double>> trials;
};

/// Simulate the experiment's test on `deck` with the rig's scene for `seed` and sample it at the
/// observations' x (time series: the trajectory interpolated at the recording's times; drop-series:
/// one drop per distinct height; repose: the pile profile interpolated at the recorded radii).
/// Throws std::runtime_error when the simulation is unstable or the test shows nothing to measure,
/// std::invalid_argument when the rig cannot build the scene.
Prediction predict(const io::Experiment& experiment, const Observations& obs, const io::Deck& deck,
                   unsigned long seed);

}  // namespace demcal::calib::diagnose_detail
