// The near-wall filter with moving walls (engine/step.cpp, refresh_near_wall): a sphere at rest
// never triggers a neighbour-list rebuild, so only the walls' own motion can expire its filter.
// A wall that sweeps into it from many skins away must touch it at the step the geometry says.
#include <catch2/catch.hpp>

#include <cmath>

#include "demcal/refsolver/solver.hpp"
#include "refsolver/engine_decks.hpp"

namespace {

using namespace demcal;

constexpr double kR = 0.005;  // sphere radius, m (skin 2.5 mm at the default 0.5)

/// One free sphere of radius kR at x, no gravity, and the plane `g` (material Steel) moving.
io::Deck sweep_deck(io::Vec3 x, io::Geometry g) {
  io::Deck d = test::engine_deck(1e7, 0.3, 1000.0, 0.5, 0.5, 0.0);
  test::add_sphere_type(d, "Ball", kR);
  test::add_particle(d, "Ball", x);
  g.name = "sweeper";
  g.material = "Steel";
  d.geometries.push_back(g);
  d.simulation.duration = 10.0;
  return d;
}

/// Time of the first step after which the sphere moves, s (-1 if it never does before t_max).
double first_motion(const io::Deck& d, double t_max, double* dt) {
  refsolver::System s(d);
  *dt = s.time_step();
  while (s.time() < t_max) {
    s.step();
    if (s.velocity(0).norm() > 0.0) return s.time();
  }
  return -1.0;
}

}  // namespace

TEST_CASE("moving-wall filter: a translating plane reaches a resting sphere on time",
          "[engine][walls]") {
  // The plane z = 0 rises at v; the sphere's lowest point is `gap` above it: the first contact is
  // the first step after t = gap / v, twelve skins of approach with no sphere motion at all.
  const double gap = 0.03, v = 0.1;
  io::Geometry g;
  g.kind = io::Geometry::Kind::plane;
  g.point = {0, 0, 0};
  g.normal = {0, 0, 1};
  io::Kinematic lift;
  lift.kind = io::Kinematic::Kind::translation;
  lift.velocity = {0, 0, v};
  g.kinematics.push_back(lift);
  double dt = 0.0;
  const double t = first_motion(sweep_deck({0, 0, kR + gap}, g), 1.0, &dt);
  INFO("dt " << dt);
  CHECK(t > gap / v);
  CHECK(t <= gap / v + dt * (1 + 1e-9));
}

TEST_CASE("moving-wall filter: a rotating plane reaches a resting sphere on time",
          "[engine][walls]") {
  // The plane through the origin turns about the y axis at w: its normal is (sin a, 0, cos a) at
  // angle a = w t. A sphere centred at (-L, 0, h) is at distance h cos a - L sin a from it, which
  // reaches kR at a* = acos(kR / sqrt(h^2 + L^2)) - atan2(L, h). The rotation moves the plane by
  // L da at the sphere: the filter's bound is the lever arm times the turn.
  const double L = 0.1, h = kR + 0.02, w = 0.5;
  io::Geometry g;
  g.kind = io::Geometry::Kind::plane;
  g.point = {0, 0, 0};
  g.normal = {0, 0, 1};
  io::Kinematic turn;
  turn.kind = io::Kinematic::Kind::rotation;
  turn.axis_point = {0, 0, 0};
  turn.axis = {0, 1, 0};
  turn.angular_velocity = w;
  g.kinematics.push_back(turn);
  const double a_star = std::acos(kR / std::hypot(h, L)) - std::atan2(L, h);
  double dt = 0.0;
  const double t = first_motion(sweep_deck({-L, 0, h}, g), 1.0, &dt);
  INFO("dt " << dt << " a* " << a_star);
  CHECK(t > a_star / w);
  CHECK(t <= a_star / w + dt * (1 + 1e-9));
}

TEST_CASE("energy check: a body a slow wall lifted may fall back without being called unstable",
          "[engine][walls][energy]") {
  // A frictionless sphere on a small block that rises 0.1 m at 20 mm/s (as a funnel lifts a grain
  // stuck in it), then slides out from under it at 20 mm/s: the sphere falls 0.1 m onto the floor.
  // Its impact energy m g 0.1 is far above the walls' push bound 2 M v_w^2 and gravity's net work
  // (zero: it ends where it started), but it is energy the block gave it against gravity.
  io::Deck d = test::engine_deck(1e7, 0.3, 1000.0, 0.5, 0.0);  // mu = 0: the block cannot carry it sideways
  test::add_sphere_type(d, "Ball", kR);
  test::add_plane(d, "floor", {0, 0, 0}, {0, 0, 1});
  io::Geometry block;
  block.name = "block";
  block.material = "Steel";
  block.kind = io::Geometry::Kind::box;
  block.min = {-0.01, -0.01, 0.0};
  block.max = {0.01, 0.01, 0.002};
  io::Kinematic up, aside;
  up.velocity = {0, 0, 0.02};
  up.end = 5.0;
  aside.velocity = {0.02, 0, 0};
  aside.start = 5.0;
  block.kinematics = {up, aside};
  d.geometries.push_back(block);
  test::add_particle(d, "Ball", {0, 0, 0.002 + kR});
  d.simulation.duration = 7.0;
  refsolver::Options o;
  o.threads = 1;
  const refsolver::RunResult r = refsolver::run(d, o);
  INFO(r.summary.message);
  REQUIRE(r.summary.termination != refsolver::Termination::unstable);
  // It did fall: resting on the floor at the end, not on the block 0.1 m up.
  refsolver::System s(d);
  while (s.time() < 6.9) s.step();
  CHECK(s.position(0)[2] == Approx(kR).margin(5e-4));
}
