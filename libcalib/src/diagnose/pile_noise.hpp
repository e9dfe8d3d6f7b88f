// A pile recording's second noise: the pile itself. A recording is one pile; the simulation of the
// same funnel test gives another pile with every seed, as the lab's next pile would, and no
// parameter makes two piles alike grain by grain. So the recorded profile differs from the mean of
// R simulated piles by the tracking noise AND by one pile's scatter about the mean (plus the mean's
// own scatter, 1/R of it): sigma^2 = noise^2 + (1 + 1/R) s^2, s^2 pooled over the pile and over
// every simulated profile (each pile seen from the rig's views: photographs of one pile are not
// independent, so the mean's share stays 1/R of the piles, not of the photographs).
//
// And a profile's points are not independent: one grain lifts the silhouette over several bins.
// The piles' deviations from their mean give the decorrelation length L (the first lag, in points,
// where their autocorrelation falls below 1/e): the profile has n / L independent points, which the
// diagnosis' tests use instead of n (docs/diagnosis.md, "Piles").
#pragma once

#include "diagnose/observations.hpp"

namespace demcal::calib::diagnose_detail {

struct PileNoise {
  double scatter = 0;        ///< s, m: one pile's standard deviation about the mean, pooled
  double correlation = 0;    ///< lag-1 correlation of a pile's deviations
  double decorrelation_points = 1;  ///< L, points
  int pile_points = 0;       ///< points inside the recorded pile (what s and rho are pooled over)
  double effective_points = 0;
};

/// The scatter of the profiles of `p` (p.trials) about their mean, over the recorded pile: the
/// points where the recording stands above 3 noise sigmas, widened by a tenth of its width.
/// Throws std::invalid_argument with fewer than 2 trials.
PileNoise pile_noise(const Observations& obs, const Prediction& p);

/// Put the pile's scatter into the observations' sigma and their independent points and weight.
void apply_pile_noise(Observations& obs, const PileNoise& noise);

}  // namespace demcal::calib::diagnose_detail
