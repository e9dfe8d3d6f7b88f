// Rolling friction: standard, RVD and type C, the anti-reversal cap, and a rolling sphere.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>

#include "contact/rolling_rvd.hpp"
#include "contact/rolling_standard.hpp"
#include "contact/rolling_type_c.hpp"
#include "contact_test_util.hpp"

using namespace demcal;
using refsolver::ContactTable;

namespace {
refsolver::ContactKinematics pair_kinematics() {
  refsolver::ContactKinematics k;
  k.normal = Eigen::Vector3d::UnitZ();
  k.overlap = 1e-5;
  k.r_i = 5e-3; k.r_j = 3e-3; k.m_i = 5e-4; k.m_j = 1.4e-4; k.dt = 1e-6;
  k.I_i = 0.4 * 5e-4 * 25e-6; k.I_j = 0.4 * 1.4e-4 * 9e-6;
  k.omega_i = Eigen::Vector3d(3, 4, 0);   // |w_i| = 5
  k.omega_j = Eigen::Vector3d(0, -2, 0);  // |w_j| = 2
  return k;
}
double hertz_load(const ContactTable& t, int i, int j, double R, double d) {
  return 4.0 / 3.0 * t.pair(i, j).E_star * std::sqrt(R) * d * std::sqrt(d);
}
}  // namespace

TEST_CASE("standard rolling: each body its own w and radius; a wall gets nothing",
          "[contact][rolling]") {
  const auto deck = test::contact_deck({test::model("hertz-mindlin"),
                                        test::model("rolling-friction", "standard")}, 0.5, 0.5, 0.2);
  const auto pp = ContactTable::build(deck, deck.physics.particle_particle);
  auto k = pair_kinematics();
  std::vector<double> h(pp.history_size(), 0.0);
  const auto res = pp.compute(0, 1, k, h.data());
  const double L = hertz_load(pp, 0, 1, 15e-3 / 8, 1e-5);
  CHECK((res.torque_i - (-0.2 * L * 5e-3 * Eigen::Vector3d(0.6, 0.8, 0))).norm() < 1e-12 * L * 5e-3);
  CHECK((res.torque_j - (-0.2 * L * 3e-3 * Eigen::Vector3d(0, -1, 0))).norm() < 1e-12 * L * 3e-3);

  const auto pg = ContactTable::build(deck, deck.physics.particle_geometry);
  k.r_j = 0; k.m_j = 0; k.I_j = 0;
  k.omega_j = Eigen::Vector3d(0, 0, 1);  // a rotating wall: still no torque on it
  const auto w = pg.compute(0, 2, k, h.data());
  const double Lw = hertz_load(pg, 0, 2, 5e-3, 1e-5);
  CHECK(w.torque_i.norm() == Approx(0.2 * Lw * 5e-3).epsilon(1e-12));
  CHECK(w.torque_j.norm() == 0.0);
}

TEST_CASE("rolling cap: the torque cannot reverse w within one step", "[contact][rolling]") {
  const Eigen::Vector3d w(0, 1e-3, 0);
  const double I = 1e-9, dt = 1e-5;  // uncapped torque 1 N m >> I |w| / dt = 1e-7 N m
  const auto tau = refsolver::contact::rolling_standard_torque(w, 0.5, 1.0, 2.0, I, dt);
  CHECK(tau.norm() == Approx(I * 1e-3 / dt).epsilon(1e-14));
  const Eigen::Vector3d w_next = w + tau * dt / I;
  CHECK(w_next.norm() < 1e-18);  // stopped, not reversed
  // Without inertia information the torque is EDEM's, uncapped.
  CHECK(refsolver::contact::rolling_standard_torque(w, 0.5, 1.0, 2.0, 0.0, dt).norm() ==
        Approx(1.0));
  CHECK(refsolver::contact::rolling_standard_torque(Eigen::Vector3d::Zero(), 0.5, 1.0, 2.0, I, dt)
            .norm() == 0.0);
  // RVD: reduced inertia of the pair stops w_rel exactly.
  const double Ii = 2e-9, Ij = 3e-9, Ired = refsolver::contact::reduced_inertia(Ii, Ij);
  const auto t2 = refsolver::contact::rolling_rvd_torque(w, 0.5, 1.0, 1.0, Ired, dt);
  const Eigen::Vector3d w_rel_next = w + t2 * dt / Ii - (-t2) * dt / Ij;
  CHECK(w_rel_next.norm() < 1e-15);
}

TEST_CASE("RVD rolling: -mu_r L R* w_rel/|w_rel|, equal and opposite", "[contact][rolling]") {
  const auto deck = test::contact_deck({test::model("hertz-mindlin"),
                                        test::model("rolling-friction", "rvd")}, 0.5, 0.5, 0.2);
  const auto pp = ContactTable::build(deck, deck.physics.particle_particle);
  const auto k = pair_kinematics();
  std::vector<double> h(pp.history_size(), 0.0);
  const auto res = pp.compute(0, 1, k, h.data());
  const double R = 15e-3 / 8, L = hertz_load(pp, 0, 1, R, 1e-5);
  const Eigen::Vector3d w_rel(3, 6, 0);
  CHECK((res.torque_i + 0.2 * L * R * w_rel.normalized()).norm() < 1e-12 * L * R);
  CHECK((res.torque_i + res.torque_j).norm() == 0.0);
}

TEST_CASE("type C rolling: spring k_r = 2.25 S_n mu_r^2 R^2, capped at mu_r R L, dashpot",
          "[contact][rolling]") {
  auto chain = std::vector<io::Model>{test::model("hertz-mindlin"),
                                      test::model("rolling-friction", "type-c")};
  chain[1].params["damping"] = 0.4;
  const auto deck = test::contact_deck(chain, 0.5, 0.5, 0.2);
  const auto pp = ContactTable::build(deck, deck.physics.particle_particle);
  REQUIRE(pp.history_size() == 6);
  auto k = pair_kinematics();
  k.omega_i = Eigen::Vector3d(0.1, 0, 0.7);  // the normal (twist) part 0.7 is not resisted
  k.omega_j = Eigen::Vector3d::Zero();
  const double R = 15e-3 / 8, d = 1e-5;
  const double Sn = 2 * pp.pair(0, 1).E_star * std::sqrt(R * d);
  const double L = hertz_load(pp, 0, 1, R, d);
  const double kr = 2.25 * Sn * 0.04 * R * R;
  const double Ir = 1.0 / (1.0 / (k.I_i + k.m_i * 25e-6) + 1.0 / (k.I_j + k.m_j * 9e-6));
  const double Cr = 0.4 * 2 * std::sqrt(Ir * kr);
  std::vector<double> h(pp.history_size(), 0.0);
  auto res = pp.compute(0, 1, k, h.data());
  // One step: M_k = -k_r w_r dt, plus the dashpot -C_r w_r.
  CHECK(res.torque_i.x() == Approx(-kr * 0.1 * k.dt - Cr * 0.1).epsilon(1e-12));
  CHECK(res.torque_i.z() == 0.0);
  CHECK((res.torque_i + res.torque_j).norm() == 0.0);
  // Keep rolling: the spring grows linearly to the cap mu_r R L and stays there, dashpot off.
  const double Mmax = 0.2 * R * L;
  const int steps_to_cap = static_cast<int>(std::ceil(Mmax / (kr * 0.1 * k.dt)));
  for (int i = 1; i < steps_to_cap + 5; ++i) res = pp.compute(0, 1, k, h.data());
  CHECK(res.torque_i.norm() == Approx(Mmax).epsilon(1e-12));
  CHECK(res.torque_i.x() < 0.0);
  // Reverse: the spring unloads elastically by k_r w dt per step and the dashpot is back.
  k.omega_i = Eigen::Vector3d(-0.1, 0, 0);
  res = pp.compute(0, 1, k, h.data());
  CHECK(res.torque_i.x() == Approx(-Mmax + kr * 0.1 * k.dt + Cr * 0.1).epsilon(1e-10));
}

TEST_CASE("a rolling sphere decelerates at 5/7 mu_r g and then rests without chatter",
          "[contact][rolling]") {
  // Solid sphere rolling without slip on a floor, standard rolling friction torque mu_r m g R:
  // (I + m R^2) dw/dt = -mu_r m g R  ->  a = -(5/7) mu_r g, stop at t_s = v0 / a. Then it must stay
  // at rest: with the cap |w| dies out; without it (EDEM) w flips every step with amplitude
  // about tau dt / I.
  const double mu_r = 0.05, g = 9.81, r = 5e-3, v0 = 0.05;
  const auto deck = test::contact_deck({test::model("hertz-mindlin"),
                                        test::model("rolling-friction", "standard")}, 0.5, 0.5, mu_r);
  const auto pg = ContactTable::build(deck, deck.physics.particle_geometry);
  const double m = 1000 * 4.0 / 3.0 * M_PI * r * r * r, I = 0.4 * m * r * r;
  const double E = pg.pair(0, 2).E_star;
  const double d0 = std::pow(3 * m * g / (4 * E * std::sqrt(r)), 2.0 / 3.0);  // static overlap
  const double dt = 2 * M_PI * std::sqrt(m / (2 * E * std::sqrt(r * d0))) / 60;
  const double t_stop = v0 / (5.0 / 7.0 * mu_r * g);
  const double chatter = mu_r * m * g * r * dt / I;  // |dw| per step of an uncapped torque

  struct Run { double v_half = 0, v_end = 0, w_after = 0; };
  auto run = [&](double inertia_in_kinematics) {
    Eigen::Vector3d x(0, 0, r - d0), v(v0, 0, 0), w(0, v0 / r, 0);
    std::vector<double> h(pg.history_size(), 0.0);
    refsolver::ContactKinematics k;
    k.normal = Eigen::Vector3d::UnitZ();
    k.r_i = r; k.m_i = m; k.I_i = inertia_in_kinematics; k.dt = dt;
    Run out;
    for (double t = 0; t < 1.5 * t_stop;) {
      k.overlap = r - x.z();
      const Eigen::Vector3d arm = -(r - 0.5 * k.overlap) * k.normal;  // centre to contact point
      k.v_rel = v + w.cross(arm);
      k.omega_i = w;
      const auto res = pg.compute(0, 2, k, h.data());
      const Eigen::Vector3d F = res.force + Eigen::Vector3d(0, 0, -m * g);
      const Eigen::Vector3d T = arm.cross(res.force) + res.torque_i;
      v += F / m * dt; w += T / I * dt; x += v * dt; t += dt;
      if (std::abs(t - 0.5 * t_stop) < 0.5 * dt) out.v_half = v.x();
      if (t > 1.2 * t_stop) out.w_after = std::max(out.w_after, w.norm());
    }
    out.v_end = v.x();
    return out;
  };
  const Run capped = run(I);
  CAPTURE(t_stop, dt, chatter, capped.v_half, capped.v_end, capped.w_after);
  CHECK(capped.v_half == Approx(0.5 * v0).epsilon(0.01));  // v(t_s / 2) = v0 / 2 within 1 %
  CHECK(std::abs(capped.v_end) < 1e-6 * v0);
  CHECK(capped.w_after < 1e-3 * chatter);
  const Run uncapped = run(0.0);  // EDEM's torque: the same deceleration, then chatter
  CAPTURE(uncapped.v_half, uncapped.w_after);
  CHECK(uncapped.v_half == Approx(0.5 * v0).epsilon(0.01));
  CHECK(uncapped.w_after > 0.3 * chatter);
}
