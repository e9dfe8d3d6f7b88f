// The rolling rig against the energy balance of a sphere, through run_virtual_test, plus the scene
// it builds.
//
// Closed form (a sphere of radius R, I = 2/5 m R^2, standard rolling friction mu_r: torque
// mu_r N R opposing the spin, so rolling without slip loses mu_r N per unit length; ample static
// friction so it never slips):
//  - ramp at theta: the sphere reaches the corner, where it touches both planes, when its contact
//    point is R tan(theta/2) from the foot (and its centre R tan(theta/2) past the foot line); it
//    rolled s = d - R tan(theta/2) from release distance d, so 7/10 v^2 = g s (sin theta - mu_r cos theta);
//  - corner: the flat's normal and friction impulses pass through the new contact point, so they
//    keep the angular momentum about it; the rolling torque does not: it is mu_r R F_n, and the
//    impact's normal impulse is (1 + e) m v sin theta, so
//      7/5 m R v_f = m R v cos theta + 2/5 m R v - mu_r R (1 + e) m v sin theta
//    (the hop after the impact neither gains nor loses angular momentum about the contact point);
//  - flat: 7/10 v_f^2 = mu_r g L_flat.
// Distance from the foot line to the resting centre: R tan(theta/2) + L_flat. The corner's terms
// are exact only for a short, gentle impact (small theta, small e: no long hop, whose flight is
// free of rolling loss); the acceptance cases keep them small. At the paper's 60 deg the impact is
// violent, so there the flat phase alone is checked, from the speed the sphere has once it rolls on
// the flat: L_rest - x = 7 v^2 / (10 mu_r g).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "demcal/calib/virtual_test.hpp"
#include "demcal/refsolver/solver.hpp"
#include "rigs/rig_list.hpp"
#include "deck_builders.hpp"
#include "rigs/scene_util.hpp"

namespace {

using namespace demcal;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = 9.81;
constexpr double kR = 5e-3;

using test::interaction;
using test::material;
using test::sphere;

/// A 5 mm sphere of a soft body material on a stiff board ("Plate", equipment), and a second
/// equipment material "PMMA" for the ramp under a cluster board.
io::Deck ball_deck(double mu_r, double restitution = 0.1) {
  io::Deck d;
  d.name = "rolling test";
  d.materials.push_back(material("Body", io::MaterialType::bulk, 0.3, 1e6, 1000.0));
  d.materials.push_back(material("Plate", io::MaterialType::equipment, 0.3, 1e9, 2000.0));
  d.materials.push_back(material("PMMA", io::MaterialType::equipment, 0.35, 1.1e9, 1190.0));
  d.interactions.push_back(interaction("Body", "Plate", restitution, 0.8, mu_r));
  d.interactions.push_back(interaction("Body", "Body", restitution, 0.8, mu_r));
  d.interactions.push_back(interaction("Body", "PMMA", restitution, 0.8, mu_r));
  test::use_hertz_mindlin_standard_rolling(d);
  io::ParticleType ball;
  ball.name = "Ball";
  ball.material = "Body";
  ball.spheres.push_back(sphere({0, 0, 0}, kR));
  d.particle_types.push_back(ball);
  return d;
}

/// The energy balance above, m.
double expected_distance(double theta, double d, double mu_r, double e) {
  const double corner = kR * std::tan(0.5 * theta);
  const double v2 = 10.0 / 7.0 * kG * (d - corner) * (std::sin(theta) - mu_r * std::cos(theta));
  const double vf = std::sqrt(v2) *
                    (5.0 * std::cos(theta) + 2.0 - 5.0 * mu_r * (1.0 + e) * std::sin(theta)) / 7.0;
  return corner + 7.0 * vf * vf / (10.0 * mu_r * kG);
}

calib::TestSpec ball_spec(double theta_deg, double release) {
  calib::TestSpec spec;
  spec.kind = "rolling";
  spec.particle = "Ball";
  spec.surface = "Plate";
  spec.setup["ramp_angle"] = theta_deg * kDeg;
  spec.setup["release_distance"] = release;
  return spec;
}

calib::Measurement roll(const io::Deck& deck, const calib::TestSpec& spec) {
  calib::TestOptions options;
  options.jobs = 1;
  return calib::run_virtual_test(deck, spec, options);
}

}  // namespace

TEST_CASE("rolling: a sphere's distance matches the energy balance", "[rigs][rolling]") {
  struct Case {
    double theta_deg, release, mu_r;
  };
  const double e = 0.1;
  for (const Case c : {Case{10, 0.2, 0.1}, Case{5, 0.2, 0.05}, Case{20, 0.1, 0.05}}) {
    const calib::Measurement m = roll(ball_deck(c.mu_r, e), ball_spec(c.theta_deg, c.release));
    const double theta = c.theta_deg * kDeg;
    const double expected = expected_distance(theta, c.release, c.mu_r, e);
    INFO("ramp " << c.theta_deg << " deg, release " << c.release << " m, mu_r " << c.mu_r
                 << ": expected " << expected * 1e3 << " mm\n" << m.text());
    REQUIRE(m.repeats_ok == 1);
    CHECK(m.value == Approx(expected).epsilon(0.03));
    CHECK(std::abs(m.extras.at("lateral")) < 1e-6);  // a sphere goes straight
    // Speed on the ramp: at the foot line (contact point R tan theta up the slope) rolling gives
    // v^2 = 10/7 g (d - R tan theta) (sin - mu_r cos); the rig reads it at the last frame before
    // the line, at most 0.01 s of ramp acceleration 5/7 g (sin - mu_r cos) earlier.
    const double a = 5.0 / 7.0 * kG * (std::sin(theta) - c.mu_r * std::cos(theta));
    const double v_line = std::sqrt(10.0 / 7.0 * kG * (c.release - kR * std::tan(theta)) *
                                    (std::sin(theta) - c.mu_r * std::cos(theta)));
    CHECK(m.extras.at("foot_speed") <= v_line * 1.001);
    CHECK(m.extras.at("foot_speed") >= v_line - a * 0.0101);
  }
}

TEST_CASE("rolling: at the paper's 60 deg the flat phase matches the energy balance",
          "[rigs][rolling]") {
  for (double mu_r : {0.1, 0.2}) {
    const io::Deck deck = ball_deck(mu_r);
    calib::TestSpec spec;
    spec.kind = "rolling";
    spec.particle = "Ball";
    spec.surface = "Plate";  // defaults: 60 deg, 200 mm
    const calib::Rig& rig = calib::rolling_rig();
    const calib::RigScene scene = rig.build(deck, spec, 1);
    const refsolver::RunResult run = refsolver::run(scene.deck, scene.options, {scene.stop.get()});
    const calib::RepeatValue r = rig.measure(scene, run.trajectory);
    // The first saved frame rolling on the flat: in contact (centre one radius up, to the
    // overlap), no vertical speed, spin matching speed.
    const refsolver::BodySample* rolling = nullptr;
    for (const auto& f : run.trajectory.frames) {
      const auto& b = f.bodies[0];
      if (b.position[0] > kR && std::abs(b.position[2] - kR) < 1e-4 &&
          std::abs(b.velocity[2]) < 1e-3 &&
          std::abs(b.velocity[0] - b.angular_velocity[1] * kR) < 0.01 * b.velocity[0]) {
        rolling = &b;
        break;
      }
    }
    REQUIRE(rolling != nullptr);
    const double v = rolling->velocity[0];
    const double expected = rolling->position[0] + 7.0 * v * v / (10.0 * mu_r * kG);
    INFO("mu_r " << mu_r << ": rolling on the flat at x = " << rolling->position[0] * 1e3
                 << " mm with " << v << " m/s; distance " << r.value * 1e3 << " mm, expected "
                 << expected * 1e3 << " mm");
    CHECK(r.value == Approx(expected).epsilon(0.01));
  }
}

TEST_CASE("rolling: a sphere held by rolling friction fails on the ramp", "[rigs][rolling]") {
  // tan 10 deg = 0.18 < mu_r = 0.5: the rolling torque holds it (the engine caps the torque so the
  // sphere rests instead of chattering).
  const calib::Measurement m = roll(ball_deck(0.5), ball_spec(10, 0.2));
  REQUIRE(m.repeats_failed == 1);
  CHECK(m.repeats[0].failure.find("ramp") != std::string::npos);
}

TEST_CASE("rolling: the scene is a ramp meeting a flat board at its foot", "[rigs][rolling]") {
  const io::Deck deck = ball_deck(0.1);
  const calib::Rig& rig = calib::rolling_rig();
  calib::TestSpec spec;
  spec.kind = "rolling";
  spec.particle = "Ball";
  spec.surface = "Plate";
  const calib::RigScene scene = rig.build(deck, spec, 5);  // defaults: 60 deg, 200 mm
  REQUIRE(scene.deck.geometries.size() == 2);
  const io::Geometry& ramp = scene.deck.geometries[0];
  const io::Geometry& flat = scene.deck.geometries[1];
  CHECK(ramp.material == "Plate");
  CHECK(flat.material == "Plate");
  CHECK(ramp.normal[0] == Approx(std::sin(60 * kDeg)));
  CHECK(ramp.normal[2] == Approx(std::cos(60 * kDeg)));
  CHECK(flat.normal[2] == Approx(1.0));
  REQUIRE(scene.deck.particles.size() == 1);
  const io::ExplicitParticle& p = scene.deck.particles[0];
  // The centre sits one radius off the ramp, over the point 200 mm up the slope.
  const io::Vec3 site{-0.2 * std::cos(60 * kDeg), 0, 0.2 * std::sin(60 * kDeg)};
  const io::Vec3 off = calib::rig_util::sub(p.position, site);
  CHECK(calib::rig_util::dot(off, ramp.normal) == Approx(kR));
  CHECK(calib::rig_util::norm(calib::rig_util::sub(off, calib::rig_util::mul(ramp.normal, kR))) < 1e-12);
  CHECK(p.velocity == io::Vec3{0, 0, 0});

  // A bulk surface: a cluster board on a PMMA plate, the pieces' mean top level with the foot.
  spec.surface = "Body";
  const calib::RigScene board = rig.build(deck, spec, 5);
  REQUIRE(board.deck.geometries.size() == 2);
  CHECK(board.deck.geometries[0].material == "PMMA");
  CHECK(board.deck.geometries[1].material == "PMMA");
  REQUIRE(board.deck.particles.size() > 10);
  double top_sum = 0.0, x_min = 1.0;
  for (std::size_t i = 1; i < board.deck.particles.size(); ++i) {
    const auto& b = board.deck.particles[i];
    CHECK(b.fixed);
    CHECK(std::abs(b.position[1]) <= 0.04);
    top_sum += b.position[2] + kR;
    x_min = std::min(x_min, b.position[0]);
  }
  CHECK(top_sum / (board.deck.particles.size() - 1) == Approx(0.0).margin(1e-12));
  CHECK(x_min >= -1e-12);  // the board starts at the foot
  CHECK(board.deck.geometries[1].point[2] == Approx(-2 * kR));

  spec.setup["ramp_angle"] = 95 * kDeg;
  CHECK_THROWS_AS(rig.build(deck, spec, 1), std::invalid_argument);
}
