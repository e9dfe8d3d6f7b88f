// Neighbour search: the cell grid finds exactly the pairs a brute-force check finds.
#include <catch2/catch.hpp>

#include <random>

#include "neighbours/neighbours.hpp"

using namespace demcal::refsolver;

namespace {
struct Cloud {
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  std::vector<int> group;
};

/// n spheres in a cube of side L, radii in [rmin, rmax], grouped in bodies of 1..3 spheres.
Cloud random_cloud(int n, double L, double rmin, double rmax, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Cloud c;
  int body = 0, left = 0;
  for (int i = 0; i < n; ++i) {
    if (left == 0) {
      ++body;
      left = 1 + static_cast<int>(g() % 3);
    }
    --left;
    c.x.emplace_back(L * u(g), L * u(g), L * u(g));
    c.r.push_back(rmin + (rmax - rmin) * u(g));
    c.group.push_back(body);
  }
  return c;
}
}  // namespace

TEST_CASE("cell grid finds the same pairs as brute force", "[neighbours]") {
  CellGrid grid;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    // Dense (many pairs) to sparse, with a range of margins.
    const double L = 0.02 * seed;
    const Cloud c = random_cloud(800, L, 0.4e-3, 1.0e-3, seed);
    for (double margin : {0.0, 0.2e-3, 1.5e-3}) {
      std::vector<SpherePair> a, b;
      grid.find_pairs(c.x, c.r, c.group, margin, a);
      brute_force_pairs(c.x, c.r, c.group, margin, b);
      INFO("seed " << seed << " margin " << margin);
      REQUIRE(a.size() == b.size());
      CHECK(a == b);  // same pairs, same (i, j) order
      if (seed == 1) CHECK(a.size() > 300);  // the dense case really tests something
    }
  }
}

TEST_CASE("cell grid handles an exploded cloud and never pairs a body with itself",
          "[neighbours]") {
  Cloud c = random_cloud(300, 0.01, 0.5e-3, 0.5e-3, 42);
  c.x[17] = Eigen::Vector3d(1e3, -2e3, 5e2);  // one sphere far away: the grid must coarsen
  c.x[18] = c.x[17] + Eigen::Vector3d(0.5e-3, 0, 0);
  c.group[18] = c.group[17] + 100000;          // a partner for it, another body
  CellGrid grid;
  std::vector<SpherePair> a, b;
  grid.find_pairs(c.x, c.r, c.group, 0.1e-3, a);
  brute_force_pairs(c.x, c.r, c.group, 0.1e-3, b);
  CHECK(a == b);
  CHECK(std::find(a.begin(), a.end(), SpherePair{17, 18}) != a.end());
  for (const auto& p : a) CHECK(c.group[p.i] != c.group[p.j]);
  CHECK(grid.cell_size() > 1.0);  // coarsened: at most 8 cells per sphere over a 2 km box
}

TEST_CASE("cell grid with fixed spheres (group -1): the same pairs as brute force, in order", "[neighbours]") {
  // A board of fixed spheres (group -1, never paired with each other) under a few moving bodies,
  // interleaved in index order so that a fixed sphere is sometimes i and sometimes j of a pair.
  CellGrid grid;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    Cloud c = random_cloud(900, 0.02, 0.4e-3, 1.0e-3, seed);
    std::mt19937_64 g(seed);
    int fixed = 0;
    for (std::size_t i = 0; i < c.group.size(); ++i)
      if (g() % 10 < (seed == 4 ? 10u : 8u)) {  // 80 % fixed; seed 4: all of them
        c.group[i] = -1;
        ++fixed;
      }
    for (double margin : {0.0, 0.5e-3}) {
      std::vector<SpherePair> a, b;
      grid.find_pairs(c.x, c.r, c.group, margin, a);
      brute_force_pairs(c.x, c.r, c.group, margin, b);
      INFO("seed " << seed << " margin " << margin << " fixed " << fixed);
      REQUIRE(a.size() == b.size());
      CHECK(a == b);
      if (seed == 4) CHECK(a.empty());  // fixed spheres never pair with each other
      if (seed == 1) {
        CHECK(a.size() > 100);
        // Some pairs have the fixed sphere first, some second: both orders are exercised.
        int fixed_first = 0, fixed_second = 0;
        for (const auto& p : a) {
          fixed_first += c.group[p.i] == -1;
          fixed_second += c.group[p.j] == -1;
        }
        CHECK(fixed_first > 10);
        CHECK(fixed_second > 10);
      }
    }
  }
}
