// Viscous rolling resistance (model "viscous-rolling", per pair "time" t_v):
// tau_i = -L t_v R* w_r (w_r = tangential part of w_i - w_j), tau_j = -tau_i, capped at I_red / dt.
//
// Closed form, a sphere (m, R, I = 2/5 m R^2) rolling without slip on a flat with only this law
// (load L = m g, R* = R): with the friction force F at the contact, m dv/dt = F and
// I dw/dt = -F R - c w, c = m g t_v R, and v = w R, so (I + m R^2) dw/dt = -c w:
//   v(t) = v0 exp(-t / tau),  w(t) = w0 exp(-t / tau),  tau = (I + m R^2) / c = 7 R / (5 g t_v).
// With standard rolling friction mu_r as well (constant torque mu_r m g R), the deceleration adds
// a = 5/7 mu_r g:  v(t) = (v0 + a tau) exp(-t / tau) - a tau.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <string>

#include "contact/rolling_rvd.hpp"
#include "contact/viscous_rolling.hpp"
#include "contact_test_util.hpp"
#include "law_paths.hpp"
#include "demcal/refsolver/solver.hpp"
#include "test_verify_report.hpp"
#include "test_verify_scene.hpp"

using namespace demcal;
using demcal::verify::rel_error;

namespace {

constexpr double g = 9.81;

/// A sphere (radius 5 mm) rolling without slip along +x at v0 on the plane z = 0 (or a mesh
/// floor), at its static overlap. t_v < 0: no viscous-rolling model; mu_r > 0 adds standard
/// rolling friction.
io::Deck rolling_deck(double t_v, double v0, double mu_r = 0.0, bool mesh = false) {
  verify::SceneSpec s;
  s.restitution = 0.5;
  s.friction = 0.5;
  s.rolling_friction = mu_r;
  s.rolling = mu_r > 0;
  s.gravity = {0, 0, -g};
  s.time_step = 2e-5;
  io::Deck d = verify::make_deck(s);
  if (t_v >= 0) {
    io::Model m{"viscous-rolling", "", {{"time", t_v}}, {}, {}};
    m.pairs.push_back(io::ModelPair{"Ball", "Wall", {{"time", t_v}}, {}});
    d.physics.particle_particle.models.push_back(m);
    d.physics.particle_geometry.models.push_back(m);
  }
  if (mesh) {
    io::Geometry f;
    f.name = "mesh floor";
    f.material = "Wall";
    f.kind = io::Geometry::Kind::mesh;
    const double h = 0.5;
    f.mesh.vertices = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
    f.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    d.geometries.push_back(f);
  } else {
    verify::add_plane(d, {0, 0, 0}, {0, 0, 1});
  }
  const double m = verify::sphere_mass(s.radius, s.density);
  const double E = verify::like_modulus(s.shear_modulus, s.poisson);
  const double d0 = verify::hertz_overlap_for(s.radius, E, m * g);
  verify::add_particle(d, {0, 0, s.radius - d0}, {v0, 0, 0}, {0, v0 / s.radius, 0});
  return d;
}

void step_to(refsolver::System& s, double t) {
  while (s.time() < t - 0.5 * s.time_step()) s.step();
}

}  // namespace

TEST_CASE("viscous rolling: -L t_v R* times the rolling part of w_rel, equal and opposite",
          "[law][viscous-rolling]") {
  io::Model vr{"viscous-rolling", "", {{"time", 2e-3}}, {}, {}};
  const auto deck = test::contact_deck({test::model("hertz-mindlin"), vr}, 0.5, 0.5, 0.0);
  const auto pp = refsolver::ContactTable::build(deck, deck.physics.particle_particle);
  refsolver::ContactKinematics k;
  k.normal = Eigen::Vector3d::UnitZ();
  k.overlap = 1e-5;
  k.r_i = 5e-3; k.r_j = 3e-3; k.m_i = 5e-4; k.m_j = 1.4e-4; k.dt = 1e-6;
  k.I_i = 0.4 * 5e-4 * 25e-6; k.I_j = 0.4 * 1.4e-4 * 9e-6;
  k.omega_i = Eigen::Vector3d(3, 4, 7);  // the z (twist) part is not resisted
  k.omega_j = Eigen::Vector3d(0, -2, 1);
  std::vector<double> h(pp.history_size(), 0.0);
  const auto res = pp.compute(0, 1, k, h.data());
  const double R = 15e-3 / 8;
  const double L = 4.0 / 3.0 * pp.pair(0, 1).E_star * std::sqrt(R) * std::pow(k.overlap, 1.5);
  const Eigen::Vector3d expected = -L * 2e-3 * R * Eigen::Vector3d(3, 6, 0);
  CHECK((res.torque_i - expected).norm() < 1e-12 * expected.norm());
  CHECK((res.torque_i + res.torque_j).norm() == 0.0);

  // The cap: a dissipation faster than one step stops w_rel exactly (I_red |w| / dt), no reversal.
  const Eigen::Vector3d w(0, 2, 0);
  const double I_red = refsolver::contact::reduced_inertia(1e-9, 3e-9), dt = 1e-4;
  const auto tau = refsolver::contact::viscous_rolling_torque(Eigen::Vector3d::UnitZ(), w, 10.0,
                                                              1.0, 1e-2, I_red, dt);
  CHECK((tau + I_red / dt * w).norm() < 1e-15 * (I_red / dt * w).norm());
}

TEST_CASE("viscous rolling: a sphere rolling on a flat decays with tau = 7 R / (5 g t_v)",
          "[law][viscous-rolling]") {
  // tau = 0.2 s. v and w measured at 0.05 s and 0.35 s (1.5 tau): the decay rate
  // ln(v1 / v2) / (t2 - t1) against 1 / tau within 2 %, on a plane and on a mesh floor; the
  // sphere keeps rolling without slip (v = w R within 0.5 %).
  const double R = 5e-3, tau = 0.2, t_v = 7 * R / (5 * g * tau), v0 = 0.5;
  for (const bool mesh : {false, true}) {
    refsolver::System s(rolling_deck(t_v, v0, 0.0, mesh));
    step_to(s, 0.05);
    const double v1 = s.velocity(0).x(), w1 = s.angular_velocity(0).y(), t1 = s.time();
    step_to(s, 0.35);
    const double v2 = s.velocity(0).x(), w2 = s.angular_velocity(0).y(), t2 = s.time();
    const std::string where = mesh ? "mesh" : "plane";
    CHECK(rel_error("viscous rolling: v decay rate, " + where, std::log(v1 / v2) / (t2 - t1),
                    1 / tau) < 0.02);
    CHECK(rel_error("viscous rolling: w decay rate, " + where, std::log(w1 / w2) / (t2 - t1),
                    1 / tau) < 0.02);
    CHECK(std::abs(v2 - w2 * R) < 5e-3 * v2);
  }
}

TEST_CASE("viscous rolling adds to standard rolling friction", "[law][viscous-rolling]") {
  // v(t) = (v0 + a tau) exp(-t / tau) - a tau with a = 5/7 mu_r g (see the top): at t = 0.15 s,
  // within 2 % of v0 - v(t) (the part the two laws took away together).
  const double R = 5e-3, tau = 0.2, t_v = 7 * R / (5 * g * tau), v0 = 0.5, mu_r = 0.05;
  const double a = 5.0 / 7.0 * mu_r * g, t = 0.15;
  refsolver::System s(rolling_deck(t_v, v0, mu_r));
  step_to(s, t);
  const double v_expected = (v0 + a * tau) * std::exp(-s.time() / tau) - a * tau;
  CHECK(rel_error("viscous + standard rolling: velocity lost by 0.15 s", v0 - s.velocity(0).x(),
                  v0 - v_expected) < 0.02);
  // Either law alone takes away less.
  refsolver::System only_standard(rolling_deck(-1.0, v0, mu_r));
  step_to(only_standard, t);
  CHECK(only_standard.velocity(0).x() > s.velocity(0).x() + 0.1 * (v0 - v_expected));
}

TEST_CASE("viscous rolling with time 0 gives the base model's trajectory bit for bit",
          "[law][viscous-rolling]") {
  // A sphere rolling with standard rolling friction, plus two spheres falling onto each other:
  // the deck with the model at t_v = 0 and the deck without it, same positions and velocities.
  auto run = [](double t_v) {
    io::Deck d = rolling_deck(t_v, 0.3, 0.05);
    verify::add_particle(d, {0.1, 0, 0.012}, {0, 0, -0.5}, {1, 2, 3});
    verify::add_particle(d, {0.1, 0.002, 0.03}, {0, 0, -1.5}, {-3, 0, 1});
    return test::state_after(d, 0.05);
  };
  const auto base = run(-1.0), zero = run(0.0);
  REQUIRE(base.size() == zero.size());
  CHECK(std::memcmp(base.data(), zero.data(), base.size() * sizeof(double)) == 0);
}

TEST_CASE("viscous rolling: the engine's inline kernel agrees with ContactTable::compute",
          "[law][viscous-rolling]") {
  // law_paths.hpp: the two paths differ by rounding only; the law itself moves the spheres by
  // much more (eight to ten orders of magnitude here).
  // Measured: kernel vs compute 2.0e-14 m, law on vs off 2.3e-4 m.
  const io::Model law{"viscous-rolling", "", {{"time", 2e-3}}, {}, {}};
  const auto fast = test::pour_positions(law, false), general = test::pour_positions(law, true);
  const auto off = test::pour_positions(io::Model{}, false);
  const double paths = verify::report_value("viscous rolling: kernel vs compute, m",
                                            test::max_distance(fast, general));
  const double effect =
      verify::report_value("viscous rolling: law on vs off, m", test::max_distance(fast, off));
  CHECK(paths < 1e-6 * effect);
}
