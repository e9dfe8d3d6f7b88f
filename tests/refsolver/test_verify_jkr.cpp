// Verification through the engine: EDEM's JKR law between two spheres.
//
// Two equal spheres approach slowly (0.02 m/s) head-on, elastic (e = 1, so no damping), with JKR
// adhesion. They snap into contact at zero overlap, are compressed, rebound and are pulled apart
// by their own momentum against the adhesion until the contact breaks at the critical overlap d_c.
// The approach energy (1/2 m* v^2 = 5e-8 J) is about ten times the work of adhesion lost on the
// way out (~ 3 pi gamma R* |d_c| = 5e-9 J), so they separate.
//
// The documented law (EDEM's "Hertz-Mindlin with JKR", reference/edem-contact-models.md), with
// contact radius a:
//   F(a) = -4 sqrt(pi gamma E*) a^(3/2) + 4 E* a^3 / (3 R*),   d(a) = a^2/R* - sqrt(4 pi gamma a/E*)
//   a_c = [ (9 pi gamma R*^2 / (2 E*)) (3/4 - 1/sqrt 2) ]^(1/3),   d_c = d(a_c)
// Written out again here, and inverted by bisection on the stable branch (a above the minimum of
// d(a)), independently of the engine's Newton iteration.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "demcal/refsolver/observer.hpp"
#include "demcal/refsolver/solver.hpp"
#include "test_verify_report.hpp"
#include "test_verify_scene.hpp"

using namespace demcal;
using demcal::verify::pi;
using demcal::verify::rel_error;

namespace {

struct Jkr {
  double E, R, gamma;
  double force(double a) const {
    return -4 * std::sqrt(pi * gamma * E) * std::pow(a, 1.5) + 4 * E * a * a * a / (3 * R);
  }
  double overlap(double a) const { return a * a / R - std::sqrt(4 * pi * gamma * a / E); }
  double critical_overlap() const {
    const double ac = std::cbrt(9 * pi * gamma * R * R / (2 * E) * (0.75 - 1 / std::sqrt(2.0)));
    return overlap(ac);
  }
  /// Contact radius for overlap d on the stable branch: d(a) is increasing for a above its
  /// minimum a_min = (pi gamma R^2 / (4 E))^(1/3) (d'(a) = 0 there).
  double radius(double d) const {
    double lo = std::cbrt(pi * gamma * R * R / (4 * E)), hi = lo;
    while (overlap(hi) < d) hi *= 2;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (overlap(mid) < d ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

/// Samples overlap and normal force at every check, i.e. every step (check_interval = dt).
struct CurveObserver : refsolver::Observer {
  double radius = 0;
  std::vector<double> overlap, force;
  std::vector<long> contacts;
  bool on_check(double, const refsolver::System& s, const char**) override {
    const refsolver::Vec3 n = (s.position(0) - s.position(1)).normalized();  // from 1 towards 0
    overlap.push_back(2 * radius - (s.position(0) - s.position(1)).norm());
    force.push_back(s.state().bodies.force[0].dot(n));
    contacts.push_back(s.contact_count());
    return false;
  }
};

}  // namespace

TEST_CASE("verify: JKR contact breaks at d_c and follows the documented force-overlap law",
          "[verify][jkr]") {
  verify::SceneSpec spec;
  spec.shear_modulus = 1e6;  // E 2.5 MPa: a soft, sticky food
  spec.restitution = 1.0;
  spec.surface_energy = 0.05;
  const double dt = 2e-7;
  spec.time_step = dt;
  spec.duration = 0.01;
  spec.save_interval = 0.01;
  io::Deck d = verify::make_deck(spec);
  const double v = 0.02, x = spec.radius * 1.0005;
  verify::add_particle(d, {-x, 0, 0}, {0.5 * v, 0, 0});
  verify::add_particle(d, {x, 0, 0}, {-0.5 * v, 0, 0});

  const Jkr law{verify::like_modulus(spec.shear_modulus, spec.poisson), 0.5 * spec.radius,
                spec.surface_energy};
  const double dc = law.critical_overlap();
  REQUIRE(dc < 0);

  CurveObserver obs;
  obs.radius = spec.radius;
  refsolver::Options o;
  o.check_interval = dt;
  o.record_trajectory = false;
  const auto result = refsolver::run(d, o, {&obs});
  REQUIRE(result.summary.termination == refsolver::Termination::completed);

  // Separation: the first sample without contact after the contact began.
  std::size_t first = 0;
  while (first < obs.contacts.size() && obs.contacts[first] == 0) ++first;
  REQUIRE(first < obs.contacts.size());
  CHECK(obs.overlap[first] >= 0.0);  // no force at a gap before the first touch
  std::size_t end = first;
  while (end < obs.contacts.size() && obs.contacts[end] > 0) ++end;
  REQUIRE(end < obs.contacts.size());  // the spheres did separate
  // The last contact sample lies at or above d_c, the first free one below it; within 1 % of d_c
  // (one step moves the overlap by v dt = 4e-9 m, 0.1 % of |d_c|).
  CHECK(obs.overlap[end - 1] >= dc);
  CHECK(obs.overlap[end] < dc);
  CHECK(rel_error("JKR separation overlap vs d_c", obs.overlap[end], dc) < 0.01);
  CHECK(rel_error("JKR last contact overlap vs d_c", obs.overlap[end - 1], dc) < 0.01);

  // Force-overlap curve: every contact sample against F(a(d)), relative to the pull-out scale
  // 3 pi gamma R* (the law's tensile maximum). The two evaluations differ only by rounding.
  const double scale = 3 * pi * law.gamma * law.R;
  double worst = 0, min_d = 1, max_d = -1, min_f = 1;
  for (std::size_t k = first; k < end; ++k) {
    const double expected = law.force(law.radius(obs.overlap[k]));
    worst = std::max(worst, std::abs(obs.force[k] - expected) / scale);
    min_d = std::min(min_d, obs.overlap[k]);
    max_d = std::max(max_d, obs.overlap[k]);
    min_f = std::min(min_f, obs.force[k]);
  }
  verify::report_value("JKR force-overlap: worst |F - F_law| / (3 pi gamma R*)", worst);
  CHECK(worst < 1e-6);
  // The samples cover the attractive and the repulsive part of the curve.
  CHECK(min_d < 0.9 * dc);
  CHECK(max_d > 0);
  CHECK(min_f < -1.5 * pi * law.gamma * law.R);  // beyond EDEM's stated pull-out force
}
