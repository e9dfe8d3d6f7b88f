// The benchmark scene builder (bench.hpp): the generator, the lattice and the deck are exactly as
// specified, so another engine fed the same numbers runs the same scene.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "demcal/refsolver/bench.hpp"
#include "demcal/refsolver/solver.hpp"

using namespace demcal;

TEST_CASE("bench: SplitMix64 reproduces the published test vector", "[verify][bench]") {
  // Outputs for seed 1234567 as published with the algorithm (and by Java's SplittableRandom).
  refsolver::SplitMix64 g{1234567};
  CHECK(g.next() == 6457827717110365317ULL);
  CHECK(g.next() == 3203168211198807973ULL);
  CHECK(g.next() == 9817491932198370423ULL);
  refsolver::SplitMix64 h{12345};
  const double u = h.uniform();
  CHECK(u >= 0.0);
  CHECK(u < 1.0);
}

TEST_CASE("bench: lattice, jitter and box follow the definition", "[verify][bench]") {
  CHECK(refsolver::bench_columns(4000) == 20);
  CHECK(refsolver::bench_columns(16000) == 40);
  CHECK(refsolver::bench_columns(100000) == 100);
  CHECK(refsolver::bench_columns(4001) == 21);
  CHECK(refsolver::bench_box_side(4000) == Approx(0.150).epsilon(1e-14));

  const long N = 4000, n = 20;
  const auto x = refsolver::bench_positions(N);
  REQUIRE(x.size() == static_cast<std::size_t>(N));
  // Independent replay of the stream: sphere k uses draws 3k, 3k+1, 3k+2.
  refsolver::SplitMix64 g{12345};
  for (long k = 0; k < N; ++k) {
    const long l = k / (n * n), j = (k % (n * n)) / n, i = k % n;
    const double jx = 0.7e-3 * (2 * g.uniform() - 1), jy = 0.7e-3 * (2 * g.uniform() - 1),
                 jz = 0.7e-3 * (2 * g.uniform() - 1);
    REQUIRE(x[k][0] == (i + 0.5) * 7.5e-3 + jx);
    REQUIRE(x[k][1] == (j + 0.5) * 7.5e-3 + jy);
    REQUIRE(x[k][2] == 4e-3 + l * 7.5e-3 + jz);
  }
  // No sphere touches another or a wall at t = 0 (radius 3 mm).
  double closest = 1.0;
  for (long a = 0; a < N; ++a)
    for (long b = a + 1; b < std::min(N, a + n * n + n + 2); ++b)
      closest = std::min(closest, std::hypot(x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]));
  CHECK(closest > 6e-3);
  for (const auto& p : x) {
    CHECK(p[0] > 3e-3);
    CHECK(p[0] < 0.150 - 3e-3);
    CHECK(p[2] > 3e-3);
  }
}

TEST_CASE("bench: the deck builds into a system of N spheres with the stated step", "[verify][bench]") {
  refsolver::BenchSpec spec;
  spec.spheres = 500;
  spec.steps = 10;
  const io::Deck d = refsolver::bench_deck(spec);
  CHECK(d.particles.size() == 500);
  CHECK(d.geometries.size() == 5);
  CHECK(d.materials[0].youngs_modulus() == Approx(3.45e6).epsilon(1e-12));
  refsolver::Options o;
  o.record_trajectory = false;
  const auto r = refsolver::run(d, o);
  CHECK(r.summary.spheres == 500);
  CHECK(r.summary.steps == 10);
  CHECK(r.summary.time_step == 2e-5);
  CHECK_THROWS_AS(refsolver::bench_deck(refsolver::BenchSpec{0, 10, 2e-5, 1}), std::invalid_argument);
}
