// Drawing particle scale factors from a particle type's size distribution, portably.
//
// Only raw std::mt19937_64 outputs are used (its sequence is fixed by the standard); the uniform and
// normal transforms are our own, so a seed gives the same particles with any standard library
// (std::normal_distribution and friends are implementation-defined).
//
//   std::mt19937_64 rng(seed);
//   const double s = demcal::io::sample_scale(type.size, rng);   // multiply radii and offsets by s
#pragma once

#include <random>

#include "demcal/io/deck.hpp"

namespace demcal::io {

/// A uniform double in [0, 1) from one generator output: the top 53 bits times 2^-53.
double uniform01(std::mt19937_64& rng);

/// A standard normal deviate by Box-Muller from two generator outputs (the second deviate of the
/// pair is discarded, so every call consumes exactly two outputs).
double standard_normal(std::mt19937_64& rng);

/// One scale factor (> 0) drawn per `d`:
///  - fixed: d.mean.
///  - normal: mean + std N(0,1), redrawn until inside [min, max] and > 0; after 1000 failed draws
///    the last draw is clamped into [min, max] (and to d.mean if that is still <= 0).
///  - lognormal: parameterised by the mean and std of the value itself: sigma² = ln(1 + std²/mean²),
///    mu = ln(mean) - sigma²/2; caps as for normal.
///  - uniform: uniform in [min, max] (max must be finite).
///  - table: entry i with probability fraction_i / sum of fractions (fractions need not sum to 1).
/// scaling == volume: the value drawn above is a volume factor and the scale is its cube root.
/// basis == mass: the distribution describes the mass (not the number) of particles per size; the
/// number distribution is the mass distribution weighted by x^-k (k = 3 when the drawn value x is a
/// length scale, k = 1 when it is a volume factor) and renormalised. Exact for table (weights),
/// uniform (inverse CDF of x^-k) and lognormal (mu shifted by -k sigma², then caps); for normal by
/// rejection with acceptance (L/x)^k, L = min if > 0, else mean - 3 std (the smallest size EDEM's
/// Rayleigh time step allows for), which must be > 0.
/// Throws std::invalid_argument when d is unusable: mean <= 0 (fixed, normal, lognormal), std < 0,
/// min > max, uniform with min < 0 or max infinite, a table with no positive fraction or a scale
/// <= 0, and for basis mass a uniform with min = 0 or a normal without a positive lower bound.
double sample_scale(const SizeDistribution& d, std::mt19937_64& rng);

}  // namespace demcal::io
