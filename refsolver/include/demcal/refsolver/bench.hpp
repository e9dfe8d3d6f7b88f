// The benchmark scene: N soft spheres in a square box settling onto the floor, defined exactly so
// that another engine (LIGGGHTS, samples/bench/) can run the very same scene.
//
// Worked example (what `demcal bench` does):
//
//   demcal::refsolver::BenchSpec spec;
//   spec.spheres = 16000;
//   demcal::io::Deck deck = demcal::refsolver::bench_deck(spec);
//   demcal::refsolver::Options options;
//   options.record_trajectory = false;
//   auto r = demcal::refsolver::run(deck, options);
//   std::cout << r.summary.sphere_steps_per_second << "\n";
//
// The scene. Spheres of radius 3 mm, density 1085 kg/m^3, E = 3.45 MPa (stored as the shear modulus
// G = E / (2 (1 + nu))), Poisson 0.45; every pair (sphere-sphere and sphere-wall): restitution
// 0.24, static friction 0.5, rolling friction 0.1 (RVD, the counterpart of LIGGGHTS'
// rolling_friction cdt). The box side is L = n * 7.5 mm with n = ceil(sqrt(N / 10)); sphere k sits
// at layer l = k div n^2, row j = (k mod n^2) div n, column i = k mod n:
//   x = (i + 0.5) 7.5 mm + Jx,  y = (j + 0.5) 7.5 mm + Jy,  z = 4 mm + l 7.5 mm + Jz,
// with jitters J = 0.7 mm (2u - 1), u = (next() >> 11) 2^-53, drawn in the order x, y, z for each
// sphere in turn from one SplitMix64 stream seeded with 12345. So the spheres start 6.1 mm apart at
// least (no overlap) and at least 0.05 mm off every wall. Walls: planes x = 0, x = L, y = 0, y = L
// and the floor z = 0, all facing in; gravity 9.81 m/s^2 down; time step 2e-5 s; no output.
#pragma once

#include <cstdint>
#include <vector>

#include "demcal/io/deck.hpp"

namespace demcal::refsolver {

/// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators",
/// OOPSLA 2014): a 64-bit counter advanced by the golden-ratio increment 0x9e3779b97f4a7c15, each
/// output a bijective mix of the counter. Tiny and fully specified, so a script in any language can
/// reproduce the bench positions bit for bit.
struct SplitMix64 {
  std::uint64_t state = 0;
  /// The next 64-bit output.
  std::uint64_t next();
  /// Uniform in [0, 1): (next() >> 11) * 2^-53.
  double uniform();
};

struct BenchSpec {
  /// Number of spheres N (>= 1).
  long spheres = 4000;
  /// Steps to run; the deck's duration is steps * time_step.
  long steps = 20000;
  /// Time step, s.
  double time_step = 2e-5;
  /// Seed of the position jitter stream.
  std::uint64_t seed = 12345;
};

/// Number of columns (and rows) n = ceil(sqrt(N / 10)) of the bench lattice.
long bench_columns(long spheres);
/// Box side L = n * 7.5 mm, m.
double bench_box_side(long spheres);
/// Initial centres of the N spheres (m), in sphere order, as described above.
std::vector<io::Vec3> bench_positions(long spheres, std::uint64_t seed = 12345);
/// The whole scene as a deck (explicit particles, ids 0 .. N-1 in the order of bench_positions).
/// Throws std::invalid_argument when spheres < 1, steps < 1 or time_step <= 0.
io::Deck bench_deck(const BenchSpec& spec = {});

}  // namespace demcal::refsolver
