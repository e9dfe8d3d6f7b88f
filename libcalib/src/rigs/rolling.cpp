// The rolling rig: a particle released from rest on a ramp rolls onto a flat board of the surface
// material; the measurement is the distance it travels on the flat until rest (the seed paper's
// rolling-distance test, 3.3: ramp 60 deg, release 200 mm up the ramp).
//
// Scene (world frame; the foot of the ramp is the y axis through the origin, travel along +x):
//  - ramp: an infinite plane through the foot line, rising towards -x at ramp_angle theta, normal
//    (sin theta, 0, cos theta). Two infinite one-sided planes meeting at the foot are exactly the
//    concave corner of a ramp standing on a board: a sphere in the corner touches both, a body on
//    the flat is on the ramp plane's outer side and free of it (and the reverse).
//  - flat, equipment surface: the plane z = 0 of the surface material; the ramp is of the surface
//    material too (one board material, as when a lab lays one sheet over both).
//  - flat, bulk surface: a cluster board (rig_util::make_cluster_board, fixed particles of the surface
//    material) of kBoardLength x 2 kBoardHalfWidth starting at the foot, on a plate lowered by the
//    board's mean top height, so the mean top of the pieces is level with the foot. Ramp and plate
//    are of ramp_material(): the deck's "PMMA" if it has one (the paper's ramp), else its first
//    equipment material.
//  - particle: uniformly random orientation and drawn scale (rig_util::place_on_surface), touching the
//    ramp, with its centre of mass over the point release_distance up the slope from the foot
//    (release_distance is measured along the ramp surface, to the foot of the perpendicular from
//    the centre of mass onto the ramp: for a sphere, its contact point). Released at t = 0.
//
// Measurement: the final centre of mass's x, i.e. its distance from the foot line along the travel
// direction, projected on the flat (sideways drift is reported as "lateral"). The run stops once
// the particle has been at rest (|v| < kRestSpeed and |omega| times its bounding radius <
// kRestSpeed) for kRestHold; a particle at rest on the ramp (x < 0) or still moving after
// kMaxDuration is a failed repeat.
//
// Energy balance (why the paper's 3.3 formula G l sin theta = G (l cos theta + L) (delta + mu) is
// wrong, docs/virtual-tests.md): a sphere rolling without slip loses mu_r N per unit length to the
// standard rolling torque mu_r N R and nothing to sliding friction; the sharp corner at the foot
// loses the velocity component normal to the flat and the spin mismatch; the formula instead
// charges sliding friction mu and rolling friction delta along the whole path and ignores the foot.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "demcal/refsolver/solver.hpp"
#include "rig_list.hpp"
#include "scene_util.hpp"

namespace demcal::calib {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
/// Rest: speed and spin (|omega| times the bounding radius) below this, m/s ...
constexpr double kRestSpeed = 1e-3;
/// ... for this long, s.
constexpr double kRestHold = 0.1;
/// A repeat still moving at this time fails, s.
constexpr double kMaxDuration = 10.0;
/// Size of a cluster board on the flat, m (the paper's lab distances are 88 to 135 mm).
constexpr double kBoardLength = 0.3;
constexpr double kBoardHalfWidth = 0.04;

/// The material of the ramp (and of the plate under a cluster board) for a bulk surface.
const std::string& ramp_material(const io::Deck& deck) {
  if (const io::Material* m = deck.material("PMMA"); m && m->type == io::MaterialType::equipment)
    return m->name;
  for (const auto& m : deck.materials)
    if (m.type == io::MaterialType::equipment) return m.name;
  throw std::invalid_argument(
      "rolling on a cluster board needs an equipment material for the ramp (the deck has none)");
}

/// Stops the run once the particle has been at rest for kRestHold.
class RestStop : public refsolver::Observer {
 public:
  RestStop(std::size_t body, double radius) : body_(body), radius_(radius) {}
  void on_start(const refsolver::System&) override { rest_since_ = -1.0; }
  bool on_check(double t, const refsolver::System& system, const char** reason) override {
    const auto v = system.velocity(body_);
    const auto w = system.angular_velocity(body_);
    const bool rest = std::hypot(v[0], v[1], v[2]) < kRestSpeed &&
                      std::hypot(w[0], w[1], w[2]) * radius_ < kRestSpeed;
    // A body released from rest counts as moving until it has had time to pick up speed.
    if (!rest || t < 2.0 * kRestHold) {
      rest_since_ = -1.0;
      return false;
    }
    if (rest_since_ < 0.0) rest_since_ = t;
    if (t - rest_since_ < kRestHold) return false;
    *reason = "the particle came to rest";
    return true;
  }

 private:
  std::size_t body_;
  double radius_;
  double rest_since_ = -1.0;
};

RigScene build_rolling(const io::Deck& deck, const TestSpec& spec, unsigned long seed) {
  const Rig& rig = rolling_rig();
  const double theta = setup_value(rig, spec, "ramp_angle");
  const double release = setup_value(rig, spec, "release_distance");
  if (!(theta > 0.0 && theta < 90.0 * kDeg))
    throw std::invalid_argument(
        fmt::format("rolling: ramp_angle must be in (0, 90) deg, got {} deg", theta / kDeg));
  if (!(release > 0.0) || !std::isfinite(release))
    throw std::invalid_argument(
        fmt::format("rolling: release_distance must be > 0, got {} m", release));
  const io::ParticleType& type = rig_util::require_particle_type(deck, spec.particle);
  rig_util::require_interaction(deck, type.material, spec.surface);
  const bool plate = rig_util::is_equipment(deck, spec.surface);
  const std::string ramp = plate ? spec.surface : ramp_material(deck);
  if (!plate) rig_util::require_interaction(deck, type.material, ramp);

  RigScene scene;
  scene.deck = rig_util::scene_deck(deck, fmt::format("rolling {} on {}", spec.particle, spec.surface));
  const io::Vec3 n_ramp{std::sin(theta), 0.0, std::cos(theta)};
  scene.deck.geometries.push_back(rig_util::make_plane_plate("ramp", ramp, {0, 0, 0}, n_ramp));

  std::mt19937_64 rng(seed);
  const io::Vec3 site{-release * std::cos(theta), 0.0, release * std::sin(theta)};
  io::ExplicitParticle p = rig_util::place_on_surface(scene.deck, spec.particle, rng, site, n_ramp, 0.0);
  double radius = 0.0;
  for (const auto& s : rig_util::template_shape(scene.deck, type, p.scale))
    radius = std::max(radius, rig_util::norm(s.offset) + s.contact_radius);
  scene.deck.particles.push_back(p);

  if (plate) {
    scene.deck.geometries.push_back(rig_util::make_plane_plate("flat", spec.surface, {0, 0, 0}, {0, 0, 1}));
  } else {
    // Lay the board with the plate at z = 0, then lower everything by the mean top height. Its
    // orientations come from their own generator, so the particle's pose for a seed is the same
    // on every surface.
    rig_util::ClusterBoardOptions opt = rig_util::lab_board_options(scene.deck, rig, spec);
    opt.centre = {0.5 * kBoardLength, 0, 0};
    opt.half_size = 0.5 * kBoardLength;
    std::mt19937_64 board_rng(seed ^ 0x9E3779B97F4A7C15ull);
    rig_util::ClusterBoard board = rig_util::make_cluster_board(scene.deck, spec.surface, opt, board_rng);
    const double drop = board.mean_top_height;
    scene.deck.geometries.push_back(rig_util::make_plane_plate("flat", ramp, {0, 0, -drop}, {0, 0, 1}));
    long kept = 0;
    for (auto& b : board.particles) {
      if (std::abs(b.position[1]) > kBoardHalfWidth) continue;
      b.position[2] -= drop;
      scene.deck.particles.push_back(std::move(b));
      ++kept;
    }
    scene.context["board_particles"] = static_cast<double>(kept);
  }

  scene.options.duration = kMaxDuration;
  scene.options.save_interval = 0.01;
  scene.options.threads = 1;
  scene.context["particle_id"] = 0.0;
  scene.context["ramp_angle"] = theta;
  scene.context["release_distance"] = release;
  scene.context["bounding_radius"] = radius;
  scene.context["cluster_board"] = plate ? 0.0 : 1.0;
  scene.stop = std::make_shared<RestStop>(0, radius);
  return scene;
}

/// The distance on the flat (m) and extras:
///  - lateral: final sideways offset of the centre of mass (y), m;
///  - foot_speed: speed of the centre of mass at the last saved frame before it crosses the foot
///    line x = 0 (up to one save interval, 0.01 s, before), m/s: what the ramp delivers;
///  - rest_time: s from release to the first saved frame at rest (by the rig's rest test).
RepeatValue measure_rolling(const RigScene& scene, const refsolver::Trajectory& trajectory) {
  const long id = static_cast<long>(scene.context.at("particle_id"));
  const double radius = scene.context.at("bounding_radius");
  if (trajectory.frames.empty()) throw std::runtime_error("rolling: the trajectory has no frames");
  auto at_rest = [&](const refsolver::BodySample& b) {
    return std::hypot(b.velocity[0], b.velocity[1], b.velocity[2]) < kRestSpeed &&
           std::hypot(b.angular_velocity[0], b.angular_velocity[1], b.angular_velocity[2]) * radius <
               kRestSpeed;
  };
  const refsolver::BodySample* last = rig_util::find_body(trajectory.frames.back(), id);
  if (!last) throw std::runtime_error("rolling: the particle is not in the trajectory");
  if (!at_rest(*last))
    throw std::runtime_error(fmt::format("rolling: the particle still moves at {:.3g} m/s after {:.3g} s",
                                         std::hypot(last->velocity[0], last->velocity[1], last->velocity[2]),
                                         trajectory.frames.back().t));
  if (last->position[0] < 0.0)
    throw std::runtime_error(fmt::format(
        "rolling: the particle came to rest on the ramp, {:.1f} mm before its foot",
        -last->position[0] * 1e3));

  RepeatValue r;
  r.value = last->position[0];
  r.extras["lateral"] = last->position[1];
  // The last frame before the centre crosses the foot line: still on the ramp (the corner is
  // passed up to one save interval later, so interpolating across it would mix in its loss).
  const refsolver::BodySample* before = nullptr;
  for (const auto& f : trajectory.frames) {
    const refsolver::BodySample* b = rig_util::find_body(f, id);
    if (!b) continue;
    if (b->position[0] >= 0.0) break;
    before = b;
  }
  if (before)
    r.extras["foot_speed"] = std::hypot(before->velocity[0], before->velocity[1], before->velocity[2]);
  double rest_time = trajectory.frames.back().t;
  // The first frame of the final stretch at rest.
  for (auto it = trajectory.frames.rbegin(); it != trajectory.frames.rend(); ++it) {
    const refsolver::BodySample* b = rig_util::find_body(*it, id);
    if (!b || !at_rest(*b)) break;
    rest_time = it->t;
  }
  r.extras["rest_time"] = rest_time;
  return r;
}

}  // namespace

const Rig& rolling_rig() {
  static const Rig rig{
      "rolling",
      "rolling distance",
      io::Dimension::length,
      "mm",
      "A particle released from rest on a ramp rolls onto a flat board; the rolling distance is "
      "from the foot of the ramp to where its centre of mass comes to rest, along the travel "
      "direction. Equipment surface: ramp and flat of that material; bulk surface: a cluster board "
      "on the flat, ramp of PMMA (or the deck's first equipment material).",
      rig_util::with_board_setup({
          {"ramp_angle", io::Dimension::angle, 60.0 * kDeg, "inclination of the ramp (paper: 60 deg)"},
          {"release_distance", io::Dimension::length, 0.2,
           "from the foot of the ramp, along it, to the point under the centre of mass (paper: 200 mm)"},
      }),
      &build_rolling,
      &measure_rolling,
  };
  return rig;
}

}  // namespace demcal::calib
