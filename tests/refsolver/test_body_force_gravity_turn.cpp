// A turning gravity (deck.simulation.gravity_turn): a free sphere's velocity against the integral
// of g(t) in closed form. g0 = (0, 0, -g) turned about +y at rate w from t0 to t1, then held:
//   v_x(T) = -g [ (1 - cos(w (t1 - t0))) / w + (T - t1) sin(w (t1 - t0)) ]
//   v_z(T) = -g [ t0 + sin(w (t1 - t0)) / w + (T - t1) cos(w (t1 - t0)) ]
// (R_y(phi) (0, 0, -g) = (-g sin phi, 0, -g cos phi)); the runaway check holds, since the budget
// counts the work the turning field does.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "demcal/refsolver/solver.hpp"
#include "refsolver/engine_decks.hpp"

using namespace demcal;
using namespace demcal::refsolver;

TEST_CASE("turning gravity: a free sphere's velocity is the integral of the turned g", "[bodyforce][gravity]") {
  const double g = 9.81, w = 30 * std::numbers::pi / 180, t0 = 0.1, t1 = 0.4, T = 0.5;
  io::Deck d = test::engine_deck(1e7, 0.3, 1000.0, 0.5, 0.5, -g);
  d.simulation.gravity_turn = {{0, 1, 0}, w, t0, t1};
  test::add_sphere_type(d, "Ball", 1e-3);
  test::add_particle(d, "Ball", {0, 0, 0});
  Options o;
  o.time_step = 1e-5;
  System s(d, o);
  while (s.time() < T - 1e-12) s.step();
  const double phi = w * (t1 - t0);
  const double vx = -g * ((1.0 - std::cos(phi)) / w + (T - t1) * std::sin(phi));
  const double vz = -g * (t0 + std::sin(phi) / w + (T - t1) * std::cos(phi));
  INFO("v = " << s.velocity(0).transpose() << ", expected " << vx << " 0 " << vz);
  CHECK(s.time() == Approx(T).margin(1e-9));
  // Velocity Verlet samples g(t) once a step: first order in the step at the turn's two kinks.
  CHECK(s.velocity(0).x() == Approx(vx).epsilon(1e-4));
  CHECK(s.velocity(0).y() == 0.0);
  CHECK(s.velocity(0).z() == Approx(vz).epsilon(1e-5));

  // No turn: the deck's gravity, constant.
  io::Deck still = d;
  still.simulation.gravity_turn = {};
  System a(still, o);
  while (a.time() < T - 1e-12) a.step();
  CHECK(a.velocity(0).x() == 0.0);
  CHECK(a.velocity(0).z() == Approx(-g * a.time()).epsilon(1e-12));
}
