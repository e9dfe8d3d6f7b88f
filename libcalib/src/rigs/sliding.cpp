// The sliding rig: a particle at rest on a board that tilts slowly about a hinge until it slides
// (the seed paper's inclined-plane test, 3.2; lab mu = tan theta).
//
// Scene (the board's frame; the hinge line is the y axis through the origin):
//  - board: at start_angle theta0, its uphill direction is u = (cos theta0, 0, sin theta0) and its
//    normal n = (-sin theta0, 0, cos theta0). An equipment surface is an infinite plane of that
//    material through the hinge (the particle is stopped long before it could reach a real board's
//    edge, so the edge changes nothing and a plane is the cheapest wall); a bulk surface is a
//    cluster board: the same plane, of the surface material itself, covered with fixed particles
//    of the surface material (rig_util::make_cluster_board).
//  - particle: over the hinge line, lying on a flat face (place_flat):
//    its principal axis of smallest extent along the board normal, a random choice of the two
//    faces across that axis and a random turn about the normal, as a diced piece lies in the lab.
//  - timeline: the particle settles for settle_time; then gravity turns about +y at tilt_rate (the
//    deck's gravity_turn) until the tilt reaches kMaxAngle. The board never moves: tilting a board
//    slowly by a about -y is, seen from the board, turning gravity by a about +y, and the terms of
//    that turning frame are below 1e-4 g at these rates. A board that turned would make every piece
//    on it turn with it, which EDEM's standard rolling law (and the engine's) resists, since it
//    opposes a body's own spin: with the rolling friction of 2 that the calibration's sliding
//    stages set, a diced piece kept its orientation in the world, crept 5-10 mm up a cluster board
//    and wedged against its bumps (chicken on chicken at mu 0.497: 52.8 deg, SD 7.4, against 28.0,
//    SD 2.8, now). The board's particles are then static too: 2.8 times cheaper (peanut on peanut,
//    0.032 against 0.091 s of wall time per simulated second).
//
// Measurement: the centre of mass's progress down the slope, from the most uphill position it has
// had since tilting started. The sliding angle is the tilt (start_angle + the turn of gravity) at
// which that progress first exceeds slide_threshold (default 1 mm, about what a video shows as
// "began to slide"), interpolated between saved frames. A stop observer ends the run shortly
// after. "From the most uphill position": a piece that settles into the board's bumps may shift
// up the slope a little first; that is not sliding (extra "uphill_creep" reports it; on a board
// that turned, the standard rolling law made it 0.8 mm for a peanut by 12 deg).
// With equal static and kinetic friction the body accelerates as g (t - t_c) rate / cos(theta_c)
// past the critical angle, so the threshold is reached (6 s cos theta_c / (g rate))^(1/3) later:
// 0.3 deg at 1 deg/s and 1 mm, falling as rate^(2/3); halving the rate moves the angle by ~0.1 deg.
//
// A body that rolls (a peanut on its side) also "moves by 1 mm": the rig reports the onset angle
// either way and says which it was (extras "rolling_ratio" and "rolling", see measure_sliding).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "demcal/io/mass_properties.hpp"
#include "demcal/io/size_sampling.hpp"
#include "demcal/refsolver/solver.hpp"
#include "rig_list.hpp"
#include "scene_util.hpp"

namespace demcal::calib {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
/// The board stops turning here: beyond it a lab particle falls off rather than slides.
constexpr double kMaxAngle = 85.0 * kDeg;
/// Distance of the particle's placement point from the hinge along the board, m. A lab board is
/// hinged at its edge and lifts the piece by d sin theta; quasi-statically that changes nothing.
constexpr double kHingeDistance = 0.0;
/// The stop observer ends the run once the displacement exceeds this factor times the threshold,
/// so that the last saved frame is surely past the threshold the measurement interpolates.
constexpr double kStopFactor = 1.25;
/// Duration after settling when the board does not tilt (tilt_rate = 0), s.
constexpr double kFixedBoardTime = 2.0;

/// Board axes at angle theta (rad): uphill u and normal n; the hinge is the y axis.
io::Vec3 uphill(double theta) { return {std::cos(theta), 0.0, std::sin(theta)}; }
io::Vec3 board_normal(double theta) { return {-std::sin(theta), 0.0, std::cos(theta)}; }

/// The board angle at time t (rad) for the scene's context.
double board_angle(const std::map<std::string, double>& c, double t) {
  const double tilt = std::max(0.0, t - c.at("settle_time"));
  return std::min(kMaxAngle, c.at("start_angle") + c.at("tilt_rate") * tilt);
}

/// Position of a world point in board coordinates (along u, along y, along n) at angle theta.
io::Vec3 to_board(const io::Vec3& p, double theta) {
  return {rig_util::dot(p, uphill(theta)), p[1], rig_util::dot(p, board_normal(theta))};
}

/// In-plane displacement (m) between two board-coordinate positions.
double in_plane(const io::Vec3& a, const io::Vec3& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

/// A particle of `type` lying on a flat face on the plane (surface_point, unit normal): its
/// orientation from rig_util::flat_orientation (two generator outputs), then its scale drawn
/// (io::sample_scale); centre of mass over surface_point, lowest point `height` (m) above the plane.
io::ExplicitParticle place_flat(const io::Deck& deck, const std::string& type, std::mt19937_64& rng,
                                const io::Vec3& surface_point, const io::Vec3& normal,
                                double height) {
  using namespace rig_util;
  const io::ParticleType& pt = require_particle_type(deck, type);
  const io::Vec3 n = normalized(normal);
  io::ExplicitParticle p;
  p.type = type;
  p.orientation = flat_orientation(thinnest_axis(deck, pt), rng, n);
  p.scale = io::sample_scale(pt.size, rng);
  const auto shape = template_shape(deck, pt, p.scale);
  p.position = add(surface_point, mul(n, height - lowest_point(shape, {0, 0, 0}, p.orientation, n)));
  return p;
}

/// Ends the run once the particle has progressed kStopFactor * threshold down the board from its
/// most uphill position since tilting began (first check at or after settle_time).
class SlideStop : public refsolver::Observer {
 public:
  explicit SlideStop(std::map<std::string, double> context) : c_(std::move(context)) {}
  void on_start(const refsolver::System&) override { have_ref_ = false; }
  // Checked every Options::check_interval (1 ms): the uphill extreme is tracked at that rate.
  bool on_check(double t, const refsolver::System& system, const char** reason) override {
    if (t < c_.at("settle_time")) return false;
    const auto x = system.position(static_cast<std::size_t>(c_.at("particle_id")));
    const io::Vec3 b = to_board({x[0], x[1], x[2]}, c_.at("start_angle"));
    if (!have_ref_ || b[0] > uphill_) uphill_ = b[0];
    have_ref_ = true;
    if (uphill_ - b[0] <= kStopFactor * c_.at("slide_threshold")) return false;
    *reason = "the particle slid (displacement on the board past the threshold)";
    return true;
  }

 private:
  std::map<std::string, double> c_;
  bool have_ref_ = false;
  double uphill_ = 0.0;  // most uphill board coordinate along u so far, m
};

RigScene build_sliding(const io::Deck& deck, const TestSpec& spec, unsigned long seed) {
  const Rig& rig = sliding_rig();
  const double start = setup_value(rig, spec, "start_angle");
  const double rate = setup_value(rig, spec, "tilt_rate");
  const double settle = setup_value(rig, spec, "settle_time");
  const double threshold = setup_value(rig, spec, "slide_threshold");
  if (!(start >= 0.0 && start < kMaxAngle))
    throw std::invalid_argument(fmt::format("sliding: start_angle must be in [0, 85) deg, got {} deg",
                                            start / kDeg));
  if (!(rate >= 0.0) || !std::isfinite(rate))
    throw std::invalid_argument(fmt::format("sliding: tilt_rate must be >= 0, got {} deg/s", rate / kDeg));
  if (!(settle >= 0.0) || !std::isfinite(settle))
    throw std::invalid_argument(fmt::format("sliding: settle_time must be >= 0, got {} s", settle));
  if (!(threshold > 0.0) || !std::isfinite(threshold))
    throw std::invalid_argument(fmt::format("sliding: slide_threshold must be > 0, got {} m", threshold));
  const io::ParticleType& type = rig_util::require_particle_type(deck, spec.particle);
  rig_util::require_interaction(deck, type.material, spec.surface);
  const bool plate = rig_util::is_equipment(deck, spec.surface);

  RigScene scene;
  scene.deck = rig_util::scene_deck(deck, fmt::format("sliding {} on {}", spec.particle, spec.surface));
  const io::Vec3 n = board_normal(start);
  const io::Vec3 site = rig_util::mul(uphill(start), kHingeDistance);
  // The plane's point sits under the particle so that a drawing of it is centred there; the
  // hinge (the rotation's axis) is the y axis through the origin.
  io::Geometry board = rig_util::make_plane_plate("board", spec.surface, site, n);
  scene.deck.geometries.push_back(board);
  // The board stays at start_angle; gravity turns instead, the other way about the hinge line:
  // a turn of the board by +a about -y (lifting its uphill end, +x) is, seen from the board, a
  // turn of gravity by +a about +y (io::GravityTurn). A piece at rest on the board then has no
  // spin to turn with it, which a rolling law opposing a body's own spin would resist.
  scene.deck.simulation.gravity = {0, 0, -rig_util::gravity_magnitude(deck, "sliding")};
  if (rate > 0.0)
    scene.deck.simulation.gravity_turn = {{0, 1, 0}, rate, settle, settle + (kMaxAngle - start) / rate};

  std::mt19937_64 rng(seed);
  double lift = 0.0;  // lowest point of the particle above the board's plate, m
  rig_util::ClusterBoard cluster;
  if (!plate) {
    // The board's orientations come from their own generator (seeded from the same seed), so the
    // particle's pose for a seed is the same on every surface: common random numbers across boards.
    const io::ParticleType& ct = rig_util::cluster_particle_type(deck, spec.surface);
    double reach = 0.0;
    for (const auto* t : {&ct, &type}) {
      const double largest = std::max(1.0, t->size.largest_scale());
      for (const auto& s : rig_util::template_shape(deck, *t, largest))
        reach = std::max(reach, rig_util::norm(s.offset) + s.contact_radius);
    }
    rig_util::ClusterBoardOptions opt = rig_util::lab_board_options(deck, sliding_rig(), spec);
    opt.centre = site;
    opt.normal = n;
    opt.row_direction = uphill(start);
    // One piece radius of board past the piece's farthest sphere each way: all a piece that is
    // stopped 1.25 mm after it starts to move can touch. Three radii, as before, cost 2.7 times
    // as much (the board's particles follow its turn every step) for the same angles (peanut on
    // peanut at mu 0.3953, seeds 1-100: 43.78 +- 0.58 deg against 43.36 +- 0.63).
    opt.half_size = 2.0 * reach;
    std::mt19937_64 board_rng(seed ^ 0x9E3779B97F4A7C15ull);
    cluster = rig_util::make_cluster_board(deck, spec.surface, opt, board_rng);
    lift = cluster.top_height;
  }
  scene.deck.particles.push_back(place_flat(scene.deck, spec.particle, rng, site, n, lift));
  for (auto& p : cluster.particles) scene.deck.particles.push_back(std::move(p));

  const double tilt_time = rate > 0.0 ? (kMaxAngle - start) / rate : kFixedBoardTime;
  scene.options.duration = settle + tilt_time;
  // A frame per 0.02 deg of tilt (interpolated between), within [1 ms, 20 ms].
  scene.options.save_interval = rate > 0.0 ? std::clamp(0.02 * kDeg / rate, 1e-3, 0.02) : 0.01;
  scene.options.threads = 1;
  scene.context = {{"particle_id", 0.0},     {"start_angle", start},
                   {"tilt_rate", rate},      {"settle_time", settle},
                   {"slide_threshold", threshold}, {"cluster_board", plate ? 0.0 : 1.0},
                   {"board_particles", static_cast<double>(scene.deck.particles.size() - 1)}};
  scene.stop = std::make_shared<SlideStop>(scene.context);
  return scene;
}

/// Rotation angle (rad) of a body between two frames (the board does not turn: relative to it).
double turn_between(const io::Quat& a, const io::Quat& b) {
  const io::Quat a_inv{a[0], -a[1], -a[2], -a[3]};
  const io::Quat d = rig_util::quat_multiply(b, a_inv);
  return 2.0 * std::acos(std::min(1.0, std::abs(d[0])));
}

/// The sliding angle (SI: rad) and extras:
///  - onset_time: s from the start of tilting to the threshold crossing;
///  - rolling_ratio: body rotation relative to the board times the centre of mass's height above
///    its lowest point, over the displacement, from the most uphill frame to the crossing (1 for pure rolling of a sphere,
///    about 0 for sliding); rolling: 1 when rolling_ratio > 0.5, else 0;
///  - downhill: displacement down the slope at the crossing from the start of tilting, m;
///  - uphill_creep: how far up the slope relative to the board it had crept before, m (see top).
RepeatValue measure_sliding(const RigScene& scene, const refsolver::Trajectory& trajectory) {
  const auto& c = scene.context;
  const long id = static_cast<long>(c.at("particle_id"));
  const double settle = c.at("settle_time"), threshold = c.at("slide_threshold");
  const refsolver::Frame* ref = trajectory.nearest(settle);
  if (!ref) throw std::runtime_error("sliding: the trajectory has no frames");
  const refsolver::BodySample* b0 = rig_util::find_body(*ref, id);
  if (!b0) throw std::runtime_error("sliding: the particle is not in the trajectory");
  // The board stays at start_angle (gravity turns): board coordinates are taken at that angle.
  const double theta0 = c.at("start_angle");
  const io::Vec3 x0 = to_board(b0->position, theta0);
  // A board started steeper than the piece's sliding angle: it slides while settling, before any
  // tilt, and whatever follows would read the start angle, which is only an upper bound.
  if (theta0 > 0 && !trajectory.frames.empty())
    if (const refsolver::BodySample* b = rig_util::find_body(trajectory.frames.front(), id)) {
      const double slid = to_board(b->position, theta0)[0] - x0[0];
      if (slid > threshold)
        throw std::runtime_error(fmt::format(
            "sliding: the particle slid {:.3g} mm while settling at start_angle {:.4g} deg, before any tilt: its "
            "sliding angle is below the start angle (start lower)",
            slid * 1e3, theta0 / kDeg));
    }
  double height = 0.0;
  for (const auto& s : trajectory.shapes)
    if (s.id == id) height = rig_util::dot(b0->position, board_normal(theta0)) -
                             rig_util::lowest_point(s.spheres, b0->position, b0->orientation,
                                                board_normal(theta0));

  // The most uphill frame so far (position and orientation), and the progress from it.
  io::Vec3 x_up = x0;
  io::Quat q_up = b0->orientation;
  double t_prev = ref->t, d_prev = 0.0;
  for (const auto& f : trajectory.frames) {
    if (f.t <= ref->t) continue;
    const refsolver::BodySample* b = rig_util::find_body(f, id);
    if (!b) continue;
    const io::Vec3 x = to_board(b->position, theta0);
    if (x[0] > x_up[0]) {
      x_up = x;
      q_up = b->orientation;
    }
    const double d = x_up[0] - x[0];
    if (d > threshold) {
      const double t = t_prev + (f.t - t_prev) * (threshold - d_prev) / (d - d_prev);
      RepeatValue r;
      r.value = board_angle(c, t);
      const double turn = turn_between(q_up, b->orientation);
      r.extras["onset_time"] = std::max(0.0, t - settle);
      r.extras["rolling_ratio"] = turn * height / in_plane(x, x_up);
      r.extras["rolling"] = r.extras["rolling_ratio"] > 0.5 ? 1.0 : 0.0;
      r.extras["downhill"] = x0[0] - x[0];
      r.extras["uphill_creep"] = x_up[0] - x0[0];
      return r;
    }
    t_prev = f.t;
    d_prev = std::max(0.0, d);
  }
  throw std::runtime_error(fmt::format(
      "sliding: the particle did not move {:.3g} mm on the board up to {:.4g} deg", threshold * 1e3,
      board_angle(c, trajectory.frames.empty() ? 0.0 : trajectory.frames.back().t) / kDeg));
}

}  // namespace

const Rig& sliding_rig() {
  static const Rig rig{
      "sliding",
      "sliding angle",
      io::Dimension::angle,
      "deg",
      "A particle lying on a flat face on a board that tilts about a hinge from start_angle at "
      "tilt_rate after settling; the sliding angle is the board angle at which the particle has "
      "moved slide_threshold on the board (it says whether it slid or rolled). Equipment surface: "
      "a plate; bulk surface: a cluster board of that material.",
      rig_util::with_board_setup({
          {"start_angle", io::Dimension::angle, 0.0, "board angle while the particle settles (paper: 0 deg, level)"},
          {"tilt_rate", io::Dimension::angular_velocity, 1.0 * kDeg,
           "tilting speed of the board (paper: 'slowly' by hand; 1 deg/s is quasi-static; 0 = fixed board)"},
          {"settle_time", io::Dimension::time, 0.3, "time the particle settles on the board before tilting (0: tilting starts at release, as a recording's t = 0)"},
          {"slide_threshold", io::Dimension::length, 1e-3,
           "displacement on the board that counts as sliding (a video shows about 1 mm)"},
      }),
      &build_sliding,
      &measure_sliding,
  };
  return rig;
}

}  // namespace demcal::calib
