// Scene-building helpers shared by the virtual-test rigs (libcalib/src/rigs/*.cpp).
//
// A rig scene starts from the user's deck minus what the user placed (scene_deck), adds its own
// geometry (make_plane_plate, make_box_plate), its board (a plate, or a cluster board of fixed
// particles for a bulk surface: make_cluster_board) and the particle under test
// (place_on_surface: random uniform orientation, scale drawn from the type's distribution, lowest
// point at a given height above a surface). Measurements find a body's lowest point in a saved
// frame with lowest_point().
//
//   std::mt19937_64 rng(seed);
//   io::Deck d = rig_util::scene_deck(deck, "drop");
//   d.geometries.push_back(rig_util::make_plane_plate("board", "PMMA", {0, 0, 0}, {0, 0, 1}));
//   d.particles.push_back(rig_util::place_on_surface(d, "Chicken", rng, {0, 0, 0}, {0, 0, 1}, 0.3));
//
// Conventions. Positions are centres of mass and orientations template frame -> world, as in
// io::ExplicitParticle. "Lowest point" is along a unit normal n (up): min over the spheres of
// n . (sphere centre) - contact radius. The contact radius is what touches a board, so a body at
// rest on a plate has its lowest point at the plate (it equals the physical radius unless the deck
// gives contact radii).
//
// Random numbers: only raw std::mt19937_64 outputs are used (through io::uniform01 and
// io::sample_scale), so a seed gives the same scene with any standard library. place_on_surface
// draws the orientation first (three outputs), then the scale.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "demcal/calib/virtual_test.hpp"
#include "demcal/io/deck.hpp"
#include "demcal/refsolver/trajectory.hpp"

namespace demcal::calib::rig_util {

// ---- small vector algebra on io::Vec3 / io::Quat (w x y z) ----

io::Vec3 add(const io::Vec3& a, const io::Vec3& b);
io::Vec3 sub(const io::Vec3& a, const io::Vec3& b);
io::Vec3 mul(const io::Vec3& a, double s);
double dot(const io::Vec3& a, const io::Vec3& b);
io::Vec3 cross(const io::Vec3& a, const io::Vec3& b);
double norm(const io::Vec3& a);
/// |deck gravity| (m/s^2); std::invalid_argument naming `test` when it is zero or not finite (a
/// rig lays its scene out along gravity).
double gravity_magnitude(const io::Deck& deck, const char* test);
/// a / |a|; throws std::invalid_argument for a zero or non-finite vector.
io::Vec3 normalized(const io::Vec3& a);
/// Hamilton product a * b (apply b, then a).
io::Quat quat_multiply(const io::Quat& a, const io::Quat& b);
/// Rotation of v by the unit quaternion q.
io::Vec3 rotate(const io::Quat& q, const io::Vec3& v);
/// Rotation by `angle` (rad, right-handed) about the unit `axis`.
io::Quat axis_angle(const io::Vec3& axis, double angle);

/// A rotation uniform over SO(3) (Shoemake 1992, "Uniform random rotations"): three uniforms
/// u1, u2, u3 from io::uniform01 (three generator outputs, in that order) give
/// q = (sqrt(u1) cos 2 pi u3, sqrt(1 - u1) sin 2 pi u2, sqrt(1 - u1) cos 2 pi u2, sqrt(u1) sin 2 pi u3)
/// (w x y z), a unit quaternion whose distribution is the Haar measure.
io::Quat random_orientation(std::mt19937_64& rng);

/// The rotation taking unit vector a onto unit vector b (half-way quaternion; a turn of pi about
/// any axis perpendicular to a when they are opposite).
io::Quat rotation_between(const io::Vec3& a, const io::Vec3& b);

// ---- decks ----

/// The user's deck with its geometries, explicit particles and factories removed (a rig places its
/// own), materials, interactions, physics, particle types and simulation settings kept, renamed to
/// `name`. origin is kept so relative mesh files a rig might add still resolve.
io::Deck scene_deck(const io::Deck& user, const std::string& name);

/// Look-ups that throw std::invalid_argument naming what is missing and what exists.
const io::Material& require_material(const io::Deck& deck, const std::string& name);
const io::ParticleType& require_particle_type(const io::Deck& deck, const std::string& name);
/// The interaction of two materials (both must exist).
const io::Interaction& require_interaction(const io::Deck& deck, const std::string& a,
                                           const std::string& b);

// ---- plates ----

/// An infinite plane of `material` through `point` (m) with unit upward `normal`: the cheapest board.
io::Geometry make_plane_plate(const std::string& name, const std::string& material,
                              const io::Vec3& point, const io::Vec3& normal);

/// An axis-aligned block of `material` whose top face is centred at `top_centre` (m), half-sizes
/// half_x, half_y (m) and thickness (m, > 0) below the top face: a finite board with edges (tilt
/// it with a rotation kinematic).
io::Geometry make_box_plate(const std::string& name, const std::string& material,
                            const io::Vec3& top_centre, double half_x, double half_y,
                            double thickness);

// ---- particles ----

/// Sphere centres relative to the centre of mass, in the template frame, at scale `scale`, with
/// their contact radii: what a body of this type looks like (offset = scale * (p - com), com from
/// io::effective_mass_properties with the type's material density).
std::vector<refsolver::ShapeSphere> template_shape(const io::Deck& deck, const io::ParticleType& type,
                                                   double scale);

/// Lowest point along unit `up` of a body with `shape` at centre of mass x and orientation q:
/// min_k up . (x + R(q) offset_k) - contact_radius_k (m, measured from the origin along up).
double lowest_point(const std::vector<refsolver::ShapeSphere>& shape, const io::Vec3& x,
                    const io::Quat& q, const io::Vec3& up = {0, 0, 1});

/// A particle of `type` with a random uniform orientation (random_orientation, drawn first) and a
/// scale drawn from its size distribution (io::sample_scale, drawn second), at rest, whose centre
/// of mass projects onto the surface plane (through surface_point, unit normal `normal`) at
/// surface_point, and whose lowest point along `normal` lies `height` (m, >= 0) above that plane.
/// Throws std::invalid_argument for an unknown type or material.
io::ExplicitParticle place_on_surface(const io::Deck& deck, const std::string& type,
                                      std::mt19937_64& rng, const io::Vec3& surface_point,
                                      const io::Vec3& normal, double height);

/// The principal axis of smallest extent (over its spheres' contact radii) of `type` at scale 1,
/// in the template frame: the axis a piece lying on a flat face has along the normal. Principal
/// axes from io::effective_mass_properties (a numerical integration: compute once per type); ties
/// between equal extents take the first axis.
io::Vec3 thinnest_axis(const io::Deck& deck, const io::ParticleType& type);

/// The orientation of a piece lying on a flat face on a plane of unit normal `normal`, as a diced
/// piece lies in the lab: its `thinnest` axis (thinnest_axis) along +-normal, chosen by one
/// generator output (< 0.5: +normal), turned about the normal by 2 pi times a second output.
io::Quat flat_orientation(const io::Vec3& thinnest, std::mt19937_64& rng, const io::Vec3& normal);

/// The lowest point along unit `up` (m) of body `id` in a saved frame, from the trajectory's shapes
/// (offsets already scaled). Throws std::runtime_error when the id is in neither the shapes nor
/// the frame.
double lowest_point(const refsolver::Trajectory& trajectory, const refsolver::Frame& frame, long id,
                    const io::Vec3& up = {0, 0, 1});

/// The sample of body `id` in a frame (bodies are in id order, so this is usually bodies[id]);
/// nullptr when absent.
const refsolver::BodySample* find_body(const refsolver::Frame& frame, long id);

// ---- cluster boards ----

/// How the fixed particles of a cluster board are laid out.
struct ClusterBoardOptions {
  /// Centre of the patch on the plate's surface, m.
  io::Vec3 centre{0, 0, 0};
  /// Unit normal of the plate (up), and the in-plane direction of the lattice rows (projected onto
  /// the plate; must not be parallel to normal).
  io::Vec3 normal{0, 0, 1};
  io::Vec3 row_direction{1, 0, 0};
  /// Half the side of the square patch, m: lattice sites with both in-plane coordinates within
  /// [-half_size, half_size] are filled.
  double half_size = 0.05;
  enum class Packing { hexagonal, square };
  /// hexagonal: rows `spacing` apart along row_direction, successive rows offset by spacing / 2 and
  /// sqrt(3)/2 spacing apart (the densest single layer); square: a square grid of pitch `spacing`.
  Packing packing = Packing::hexagonal;
  /// Lattice pitch as a multiple of the bounding-sphere diameter of the type at scale 1 (> 0).
  /// 1 (default) never lets two board particles overlap whatever their orientations; smaller
  /// values close the gaps between non-round pieces at the price of overlaps between fixed
  /// particles (harmless: fixed particles do not act on each other).
  double spacing_factor = 1.0;
  /// Lattice pitch in m; when > 0 it replaces spacing_factor (e.g. equivalent_diameter(): a denser
  /// board whose gaps are smaller than the pieces, at the price of overlapping board pieces).
  double spacing = 0.0;
  enum class Pose { random, flat };
  /// random: each piece at a uniform random orientation (random_orientation); flat: each lying on a
  /// flat face, turned at random about the normal (flat_orientation), as diced pieces glued to a
  /// lab board lie.
  Pose pose = Pose::random;
  /// With Pose::flat, the share of sites (0..1) whose piece takes a uniformly random orientation
  /// instead of lying flat: a rougher board. One extra draw per site when > 0; 0 lays exactly the
  /// flat board (the same draws).
  double random_share = 0.0;
  /// Name of a geometry whose kinematics the particles follow (ExplicitParticle::follow), e.g. a
  /// tilting board; empty = static. Particles are laid on the plate as it is at t = 0.
  std::string follow;
};

/// A cluster board: fixed particles and where its surface is.
struct ClusterBoard {
  std::string type;  ///< particle type used
  std::vector<io::ExplicitParticle> particles;
  /// Highest point of any board particle above the plate along the normal, m (the drop rig's
  /// board surface: a body released there cannot start inside the board).
  double top_height = 0.0;
  /// Mean over board particles of their highest point above the plate, m.
  double mean_top_height = 0.0;
  double spacing = 0.0;  ///< lattice pitch used, m
};

/// The particle type a cluster board of `surface_material` is made of: the first particle type in
/// deck order whose material is surface_material. Throws std::invalid_argument when there is none
/// or when the material is not bulk.
const io::ParticleType& cluster_particle_type(const io::Deck& deck,
                                              const std::string& surface_material);

/// A single layer of fixed particles of cluster_particle_type(deck, surface_material) on the plate
/// described by options: each in the options' pose (one draw per site in lattice order: rows, then
/// along the row), at scale 1 (the type's template as written, so that
/// the lattice pitch bounds every piece; the test particle carries the size variation), resting
/// with its lowest point on the plate. Throws std::invalid_argument for bad options.
ClusterBoard make_cluster_board(const io::Deck& deck, const std::string& surface_material,
                                const ClusterBoardOptions& options, std::mt19937_64& rng);

/// The board every bulk-surface rig lays (sliding, rolling, drop), so that one material's board is
/// the same surface in each test: pieces lying flat (Pose::flat) on a hexagonal lattice whose
/// pitch is their volume-equivalent diameter (gaps smaller than a piece; board pieces may overlap,
/// they do not act on each other). The rig sets centre, normal, row direction, size and follow.
ClusterBoardOptions lab_board_options(const io::Deck& deck, const std::string& surface_material);

/// A board rig's set-up list (sliding, rolling, drop): its own values, then the two that change
/// lab_board_options' layout to match a lab's board: board_pitch (the lattice pitch over the
/// pieces' volume-equivalent diameter, default 1) and board_random_share (the share of pieces at
/// a random orientation instead of lying flat, default 0). They do nothing on a plate.
std::vector<RigSetupParam> with_board_setup(std::vector<RigSetupParam> own);
/// lab_board_options with the spec's board_pitch and board_random_share (rig's defaults when not
/// given). Throws std::invalid_argument for a pitch <= 0 or a share outside 0..1.
ClusterBoardOptions lab_board_options(const io::Deck& deck, const Rig& rig, const TestSpec& spec);

/// Diameter of the sphere of the same volume as the type at scale 1 (m): the volume of the deck's
/// mass properties (or mass / density when only the mass is given), else of the sphere union.
double equivalent_diameter(const io::Deck& deck, const io::ParticleType& type);

/// True when the material is of equipment type (boards of it are plates); false for bulk
/// (boards of it are cluster boards). Throws as require_material.
bool is_equipment(const io::Deck& deck, const std::string& material);

}  // namespace demcal::calib::rig_util
