// The drop rig (seed paper 3.4): a particle released at rest with its lowest point drop_height
// above a board of the surface material; measured: the highest point its lowest point reaches after
// the first impact (h), with e = sqrt(h / H). See docs/virtual-tests.md, "drop".
//
// Scene. Gravity is the deck's magnitude, along -z. The board is the plane z = 0 of the surface
// material; for a bulk surface it carries a cluster board (scene_util.hpp) at a pitch of the
// pieces' volume-equivalent diameter, whose surface is the mean height of the pieces' tops. The cluster board is the same
// for every seed (a fixed generator stream, as a lab's glued board is one board); the seed moves
// the landing point uniformly over one lattice cell instead, so the repeats sample where on the
// pieces the particle lands. The dropped particle is body 0 (placed first).
//
// Duration: fall time t_f = sqrt(2 H / g), rebound to its apex in at most t_f again (e <= 1):
// 2 t_f plus 10 % and 50 ms for the contact. A sphere's first rebound is its highest; a
// multi-sphere piece landing on a corner may hop a little, tip onto another corner and rebound
// higher, so "the maximum after the first impact" is not always the first apex. The stop observer
// therefore ends the run at the first apex (free of contacts, rising, then turning down) at which
// no later bounce can beat the best height so far: the centre of mass can rise at most by the
// whole kinetic energy (translation and spin) over m g, and the lowest point lies at least
// max_k (r_k - |offset_k|) below the centre (with a slack of 0.1 % of the height). For a sphere that is the first apex (1 ms of checks
// after it). Without the observer (another engine) the duration bounds the run the same way.
// Measurement. Frames are saved every 2 ms; h is the maximum of the lowest point over the frames
// from the first one with vz > 0 (the first impact has reversed the fall), refined by the vertex
// of the parabola through the maximum frame and its two neighbours (exact for a body in free
// flight that does not spin; a spinning multi-sphere body's lowest point is no parabola, and the
// refinement is then kept only when it moves the maximum by less than the frame spacing's
// free-fall drop g dt^2 / 8 = 5 um). Sampling error without refinement: at most g dt^2 / 8, 0.05 %
// of h = 10 mm. impact_speed: the vertical speed of the centre of mass at the last frame before
// the first rebounding frame whose lowest point is above the board, extrapolated ballistically to
// the moment the lowest point reaches the board surface: sqrt(vz^2 + 2 g (z_low - z_board)).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "demcal/io/size_sampling.hpp"
#include "demcal/refsolver/solver.hpp"
#include "rig_list.hpp"
#include "scene_util.hpp"

namespace demcal::calib {

namespace {

constexpr double kSaveInterval = 2e-3;  // s, see the measurement notes above
constexpr unsigned long kBoardSeed = 0x5eedb0a4dULL;

/// Stops the run once the highest rebound after the first impact is decided (notes at the top).
class DropStop : public refsolver::Observer {
 public:
  DropStop(double board_z, double g) : board_z_(board_z), g_(g) {}

  void on_start(const refsolver::System& system) override {
    const refsolver::BodyShape shape = system.shapes().front();
    spheres_ = shape.spheres;
    mass_ = shape.mass;
    // A lower bound of the distance from the centre of mass to the lowest point in any
    // orientation: each sphere alone keeps the surface at least r - |offset| from the centre.
    support_min_ = 0.0;
    for (const auto& s : spheres_)
      support_min_ = std::max(support_min_, s.contact_radius - rig_util::norm(s.offset));
  }

  bool on_check(double /*t*/, const refsolver::System& system, const char** reason) override {
    // A whole impact can fall between two checks (a Hertz contact may last well under a check
    // interval), so the impact is seen as the reversal of the fall, or as a contact in progress.
    const double vz = system.velocity(0)[2];
    const bool touching = system.contact_count() > 0;
    if (vz < 0 && !impacted_) fell_ = true;
    if (touching || (fell_ && vz > 0)) impacted_ = true;
    if (!impacted_) return false;
    const refsolver::Vec3 x = system.position(0);
    const refsolver::Quat q = system.orientation(0);
    const double low = rig_util::lowest_point(spheres_, {x.x(), x.y(), x.z()}, {q.w(), q.x(), q.y(), q.z()});
    // While free, the ballistic apex of this point (exact without spin) rather than the point
    // itself: checks 1 ms apart straddle the apex.
    best_ = std::max(best_, touching ? low : low + std::max(vz, 0.0) * std::max(vz, 0.0) / (2.0 * g_));
    if (touching) {
      free_rising_ = false;
      return false;
    }
    if (vz > 0) {
      free_rising_ = true;
      return false;
    }
    if (!free_rising_) return false;
    // Past an apex, free. A later bounce can lift the centre of mass by at most all the kinetic
    // energy (translation and spin) over m g, and its lowest point sits at least support_min_
    // below the centre: once that bound is below the best height so far, nothing can beat it.
    const double reach = x.z() + system.kinetic_energy() / (mass_ * g_) - support_min_;
    // Slack: 0.1 % of the height (a later bounce that could only beat it by less is ignored).
    if (reach <= best_ + 1e-3 * std::abs(best_ - board_z_) + 1e-7) {
      *reason = "drop: the highest rebound is decided";
      return true;
    }
    return false;
  }

 private:
  double board_z_, g_;
  std::vector<refsolver::ShapeSphere> spheres_;
  double mass_ = 1.0, support_min_ = 0.0;
  double best_ = -std::numeric_limits<double>::infinity();
  bool fell_ = false;
  bool impacted_ = false;
  bool free_rising_ = false;
};


RigScene build(const io::Deck& deck, const TestSpec& spec, unsigned long seed) {
  const Rig& rig = drop_rig();
  if (spec.particle.empty() || !spec.blend.empty())
    throw std::invalid_argument("the drop test takes one particle type (--particle), not a blend");
  const double H = setup_value(rig, spec, "drop_height");
  if (!(H > 0) || !std::isfinite(H))
    throw std::invalid_argument(fmt::format("drop_height must be > 0, got {} m", H));
  const io::ParticleType& pt = rig_util::require_particle_type(deck, spec.particle);
  rig_util::require_interaction(deck, pt.material, spec.surface);
  const double g = rig_util::gravity_magnitude(deck, "drop");

  RigScene scene;
  scene.deck = rig_util::scene_deck(deck, fmt::format("drop test: {} on {}", spec.particle, spec.surface));
  scene.deck.simulation.gravity = {0, 0, -g};
  scene.deck.geometries.push_back(rig_util::make_plane_plate("board", spec.surface, {0, 0, 0}, {0, 0, 1}));

  std::mt19937_64 rng(seed);
  double board_z = 0.0;
  io::Vec3 landing{0, 0, 0};
  std::vector<io::ExplicitParticle> board;
  if (!rig_util::is_equipment(deck, spec.surface)) {
    // Patch: 1.5 bounding diameters of the particle at its largest scale on each side of the
    // landing point: the first rebound drifts sideways by far less, and a bigger patch costs
    // steps (the board's pieces set the neighbour work).
    double bounding = 0.0;
    for (const auto& s : rig_util::template_shape(deck, pt, 1.0))
      bounding = std::max(bounding, rig_util::norm(s.offset) + s.contact_radius);
    const double big = std::isfinite(pt.size.largest_scale()) ? pt.size.largest_scale() : 1.0;
    // The pitch is the board pieces' volume-equivalent diameter (lab_board_options): the
    // bounding-sphere pitch would leave gaps a piece of the same kind falls into.
    rig_util::ClusterBoardOptions bo = rig_util::lab_board_options(deck, rig, spec);
    bo.half_size = 1.5 * 2.0 * bounding * std::max(big, 1.0);
    // A flat board is the same for every repeat (its pieces differ only by their turn about the
    // normal). A board with a share of askew pieces is laid afresh for each repeat (seeded from
    // it, so still common to every value of a sweep): with one board, whether the few pieces under
    // the landing point are askew would be decided once for every drop.
    std::mt19937_64 board_rng(bo.random_share > 0.0 ? seed ^ kBoardSeed : kBoardSeed);
    rig_util::ClusterBoard cb = rig_util::make_cluster_board(deck, spec.surface, bo, board_rng);
    // The board surface is the mean height of the pieces' tops (a lab measures from the board's
    // apparent surface); the release must clear the highest top.
    board_z = cb.mean_top_height;
    if (board_z + H <= cb.top_height)
      throw std::invalid_argument(fmt::format(
          "drop_height {} m is too small for the cluster board (its pieces' tops span {} m)", H,
          cb.top_height - cb.mean_top_height));
    board = std::move(cb.particles);
    scene.context["board_particles"] = static_cast<double>(board.size());
    scene.context["board_spacing"] = cb.spacing;
    // Draw the particle first (orientation, scale), then the landing point, so that equipment and
    // bulk boards see the same particle for a seed.
    io::ExplicitParticle p = rig_util::place_on_surface(scene.deck, spec.particle, rng, {0, 0, board_z},
                                                    {0, 0, 1}, H);
    landing = {(io::uniform01(rng) - 0.5) * cb.spacing, (io::uniform01(rng) - 0.5) * cb.spacing, 0};
    p.position = rig_util::add(p.position, landing);
    scene.deck.particles.push_back(p);
  } else {
    scene.deck.particles.push_back(
        rig_util::place_on_surface(scene.deck, spec.particle, rng, {0, 0, 0}, {0, 0, 1}, H));
  }
  for (auto& b : board) scene.deck.particles.push_back(std::move(b));

  const double t_fall = std::sqrt(2.0 * H / g);
  scene.options.duration = 1.1 * 2.0 * t_fall + 0.05;
  scene.options.save_interval = kSaveInterval;
  scene.options.check_interval = 1e-3;
  scene.context["body"] = 0;
  scene.context["drop_height"] = H;
  scene.context["board_z"] = board_z;
  scene.context["gravity"] = g;
  scene.context["scale"] = scene.deck.particles.front().scale;
  scene.stop = std::make_shared<DropStop>(board_z, g);
  return scene;
}

RepeatValue measure(const RigScene& scene, const refsolver::Trajectory& trajectory) {
  const long id = static_cast<long>(scene.context.at("body"));
  const double H = scene.context.at("drop_height");
  const double z_board = scene.context.at("board_z");
  const double g = scene.context.at("gravity");
  const auto& frames = trajectory.frames;
  const auto vz = [&](std::size_t i) {
    const refsolver::BodySample* b = rig_util::find_body(frames[i], id);
    if (!b) throw std::runtime_error(fmt::format("drop: body {} missing at t = {} s", id, frames[i].t));
    return b->velocity[2];
  };
  std::vector<double> low(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) low[i] = rig_util::lowest_point(trajectory, frames[i], id);

  // First rebounding frame: the fall (vz < 0) has been reversed.
  std::size_t first_up = frames.size();
  bool fell = false;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double v = vz(i);
    if (v < 0) fell = true;
    if (fell && v > 0) { first_up = i; break; }
  }
  const double t_end = frames.empty() ? 0.0 : frames.back().t;
  if (first_up == frames.size())
    throw std::runtime_error(fmt::format("drop: no rebound before the end of the run (t = {} s)", t_end));

  std::size_t imax = first_up;
  for (std::size_t i = first_up; i < frames.size(); ++i)
    if (low[i] > low[imax]) imax = i;
  double top = low[imax];
  if (imax + 1 >= frames.size() && vz(imax) > 0) {
    // Still rising at the end: a failure when it could still gain more than 0.5 % of H (a piece
    // creeping on a board with a few mm/s is as high as it gets: add its ballistic rise).
    const double rise = vz(imax) * vz(imax) / (2.0 * g);
    if (rise > 0.005 * H)
      throw std::runtime_error(fmt::format(
          "drop: the rebound was still rising at the end of the run (t = {} s)", t_end));
    top += rise;
  }
  if (imax > first_up && imax + 1 < frames.size()) {
    // Vertex of the parabola through three equally spaced samples (frames are at save times).
    const double a = low[imax - 1], b = low[imax], c = low[imax + 1];
    const double dt = 0.5 * (frames[imax + 1].t - frames[imax - 1].t);
    const double den = a - 2.0 * b + c;
    if (den < 0) {
      const double vertex = b - (c - a) * (c - a) / (8.0 * den);
      if (vertex - b < g * dt * dt / 8.0 + 1e-12) top = vertex;
    }
  }
  const double h = top - z_board;

  // Impact speed: the last frame before first_up whose lowest point is above the board.
  double impact = std::sqrt(2.0 * g * H);
  for (std::size_t i = first_up; i-- > 0;) {
    if (low[i] > z_board) {
      const double v = vz(i);
      impact = std::sqrt(v * v + 2.0 * g * (low[i] - z_board));
      break;
    }
  }
  RepeatValue r;
  r.value = h;
  r.extras["restitution"] = std::sqrt(std::max(h, 0.0) / H);
  r.extras["impact_speed"] = impact;
  r.extras["apex_time"] = frames[imax].t;
  r.extras["scale"] = scene.context.count("scale") ? scene.context.at("scale") : 1.0;
  return r;
}

}  // namespace

const Rig& drop_rig() {
  static const Rig rig{
      "drop",
      "rebound height",
      io::Dimension::length,
      "mm",
      "A particle (random orientation, scale drawn from its type) is released at rest with its lowest "
      "point drop_height above a board of the surface material (a plane; for a bulk surface, a "
      "cluster board of its particles). Measured: the highest point its lowest point reaches after the "
      "first impact, h; extras restitution = sqrt(h / drop_height) and impact_speed (m/s). The run "
      "stops once the first rebound's apex is passed.",
      rig_util::with_board_setup({{"drop_height", io::Dimension::length, 0.3,
        "height of the particle's lowest point above the board surface at release (paper: 300 mm)"}}),
      &build,
      &measure,
  };
  return rig;
}

}  // namespace demcal::calib
