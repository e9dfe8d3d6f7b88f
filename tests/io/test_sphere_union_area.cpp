// Surface area of a union of spheres against exact cap formulas.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "demcal/io/sphere_union_area.hpp"

using demcal::io::Sphere;
using demcal::io::union_surface_area;
constexpr double pi = std::numbers::pi;

// Exposed area of two overlapping spheres at distance D: each loses a cap of height h_i where
// h_1 = R1 - (R1^2 + D^2 - R2^2) / (2 D), cap area 2 pi R h.
static double two_sphere_area(double r1, double r2, double d) {
  const double x1 = (r1 * r1 + d * d - r2 * r2) / (2 * d);
  const double x2 = d - x1;
  return 4 * pi * (r1 * r1 + r2 * r2) - 2 * pi * r1 * (r1 - x1) - 2 * pi * r2 * (r2 - x2);
}

TEST_CASE("one sphere: 4 pi R^2", "[area]") {
  CHECK(union_surface_area({{{0, 0, 0}, 2.0, 2.0}}) == Approx(4 * pi * 4).epsilon(1e-6));
}

TEST_CASE("two overlapping spheres: exact caps, any orientation", "[area]") {
  for (double d : {0.3, 1.0, 1.7}) {
    const double exact = two_sphere_area(1.0, 0.8, d);
    // Along z (rings align with the caps) and along a skew direction (caps cut rings obliquely).
    CHECK(union_surface_area({{{0, 0, 0}, 1.0, 1.0}, {{0, 0, d}, 0.8, 0.8}}) == Approx(exact).epsilon(1e-4));
    const double s = d / std::sqrt(3.0);
    CHECK(union_surface_area({{{0, 0, 0}, 1.0, 1.0}, {{s, s, s}, 0.8, 0.8}}) == Approx(exact).epsilon(1e-4));
  }
}

TEST_CASE("disjoint, nested and identical spheres", "[area]") {
  CHECK(union_surface_area({{{0, 0, 0}, 1.0, 1.0}, {{5, 0, 0}, 1.0, 1.0}}) == Approx(8 * pi).epsilon(1e-6));
  CHECK(union_surface_area({{{0, 0, 0}, 1.0, 1.0}, {{0.1, 0, 0}, 0.5, 0.5}}) == Approx(4 * pi).epsilon(1e-6));
  CHECK(union_surface_area({{{0, 0, 0}, 1.0, 1.0}, {{0, 0, 0}, 1.0, 1.0}}) == Approx(4 * pi).epsilon(1e-6));
}

TEST_CASE("three spheres in a row: the middle one loses two caps", "[area]") {
  // Equal radii 1 at spacing 1: each neighbour cuts a cap of height 1/2 off the middle sphere.
  const double exact = 3 * 4 * pi - 4 * (2 * pi * 0.5);
  CHECK(union_surface_area({{{-1, 0, 0}, 1, 1}, {{0, 0, 0}, 1, 1}, {{1, 0, 0}, 1, 1}}) == Approx(exact).epsilon(1e-4));
}

TEST_CASE("sphericity of a sphere is 1", "[area]") {
  const double r = 0.003;
  CHECK(demcal::io::sphericity(4.0 / 3.0 * pi * r * r * r, 4 * pi * r * r) == Approx(1.0).epsilon(1e-12));
}
