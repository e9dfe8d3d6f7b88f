// Scene-building helpers of the rigs; see scene_util.hpp.
#include "scene_util.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "demcal/io/lab.hpp"
#include "demcal/io/mass_properties.hpp"
#include "demcal/io/size_sampling.hpp"

namespace demcal::calib::rig_util {

io::Vec3 add(const io::Vec3& a, const io::Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
io::Vec3 sub(const io::Vec3& a, const io::Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
io::Vec3 mul(const io::Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const io::Vec3& a, const io::Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
io::Vec3 cross(const io::Vec3& a, const io::Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const io::Vec3& a) { return std::sqrt(dot(a, a)); }

double gravity_magnitude(const io::Deck& deck, const char* test) {
  const double g = norm(deck.simulation.gravity);
  if (!(g > 0) || !std::isfinite(g))
    throw std::invalid_argument(fmt::format("the {} test needs gravity; the deck's is zero", test));
  return g;
}

io::Vec3 normalized(const io::Vec3& a) {
  const double n = norm(a);
  if (!(n > 0) || !std::isfinite(n))
    throw std::invalid_argument(fmt::format("cannot normalise the vector ({}, {}, {})", a[0], a[1], a[2]));
  return mul(a, 1.0 / n);
}

io::Quat quat_multiply(const io::Quat& a, const io::Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

io::Vec3 rotate(const io::Quat& q, const io::Vec3& v) {
  // v' = v + 2 w (u x v) + 2 u x (u x v), u = vector part: no trigonometry, exact for unit q.
  const io::Vec3 u{q[1], q[2], q[3]};
  const io::Vec3 t = mul(cross(u, v), 2.0);
  return add(add(v, mul(t, q[0])), cross(u, t));
}

io::Quat axis_angle(const io::Vec3& axis, double angle) {
  const io::Vec3 a = normalized(axis);
  const double s = std::sin(0.5 * angle);
  return {std::cos(0.5 * angle), a[0] * s, a[1] * s, a[2] * s};
}

io::Quat random_orientation(std::mt19937_64& rng) {
  const double u1 = io::uniform01(rng), u2 = io::uniform01(rng), u3 = io::uniform01(rng);
  const double two_pi = 2.0 * std::numbers::pi;
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return {b * std::cos(two_pi * u3), a * std::sin(two_pi * u2), a * std::cos(two_pi * u2),
          b * std::sin(two_pi * u3)};
}

io::Quat rotation_between(const io::Vec3& a, const io::Vec3& b) {
  const double c = dot(a, b);
  if (c < -1.0 + 1e-12) {
    const io::Vec3 helper = std::abs(a[0]) < 0.9 ? io::Vec3{1, 0, 0} : io::Vec3{0, 1, 0};
    return axis_angle(cross(a, helper), std::numbers::pi);
  }
  const io::Vec3 v = cross(a, b);
  const double w = 1.0 + c;
  const double len = std::sqrt(w * w + dot(v, v));
  return {w / len, v[0] / len, v[1] / len, v[2] / len};
}

io::Deck scene_deck(const io::Deck& user, const std::string& name) {
  io::Deck d = user;
  d.name = name;
  d.geometries.clear();
  d.particles.clear();
  d.factories.clear();
  return d;
}

namespace {
template <class T>
std::string names_of(const std::vector<T>& items) {
  std::string s;
  for (const auto& x : items) s += (s.empty() ? "" : ", ") + x.name;
  return s.empty() ? "none" : s;
}
}  // namespace

const io::Material& require_material(const io::Deck& deck, const std::string& name) {
  if (const io::Material* m = deck.material(name)) return *m;
  throw std::invalid_argument(
      fmt::format("unknown material '{}' (the deck has: {})", name, names_of(deck.materials)));
}

const io::ParticleType& require_particle_type(const io::Deck& deck, const std::string& name) {
  if (const io::ParticleType* t = deck.particle_type(name)) return *t;
  throw std::invalid_argument(fmt::format("unknown particle type '{}' (the deck has: {})", name,
                                          names_of(deck.particle_types)));
}

const io::Interaction& require_interaction(const io::Deck& deck, const std::string& a,
                                           const std::string& b) {
  require_material(deck, a);
  require_material(deck, b);
  if (const io::Interaction* i = deck.interaction(a, b)) return *i;
  throw std::invalid_argument(fmt::format("the deck has no interaction between '{}' and '{}'", a, b));
}

double equivalent_diameter(const io::Deck& deck, const io::ParticleType& type) {
  const io::Material& m = require_material(deck, type.material);
  const io::MassProperties mp = io::effective_mass_properties(type, m.density);
  const double v = mp.volume > 0 ? mp.volume : mp.mass / m.density;
  return std::cbrt(6.0 * v / std::numbers::pi);
}

bool is_equipment(const io::Deck& deck, const std::string& material) {
  return require_material(deck, material).type == io::MaterialType::equipment;
}

io::Geometry make_plane_plate(const std::string& name, const std::string& material,
                              const io::Vec3& point, const io::Vec3& normal) {
  io::Geometry g;
  g.name = name;
  g.material = material;
  g.kind = io::Geometry::Kind::plane;
  g.point = point;
  g.normal = normalized(normal);
  return g;
}

io::Geometry make_box_plate(const std::string& name, const std::string& material,
                            const io::Vec3& top_centre, double half_x, double half_y,
                            double thickness) {
  if (!(half_x > 0) || !(half_y > 0) || !(thickness > 0))
    throw std::invalid_argument(fmt::format(
        "box plate '{}': half sizes and thickness must be > 0, got {} {} {} m", name, half_x, half_y,
        thickness));
  io::Geometry g;
  g.name = name;
  g.material = material;
  g.kind = io::Geometry::Kind::box;
  g.min = {top_centre[0] - half_x, top_centre[1] - half_y, top_centre[2] - thickness};
  g.max = {top_centre[0] + half_x, top_centre[1] + half_y, top_centre[2]};
  return g;
}

std::vector<refsolver::ShapeSphere> template_shape(const io::Deck& deck, const io::ParticleType& type,
                                                   double scale) {
  const io::Material& m = require_material(deck, type.material);
  const io::MassProperties mp = io::effective_mass_properties(type, m.density);
  std::vector<refsolver::ShapeSphere> shape;
  for (const auto& s : type.spheres) {
    refsolver::ShapeSphere k;
    k.offset = mul(sub(s.position, mp.centre_of_mass), scale);
    k.radius = s.radius * scale;
    k.contact_radius = (s.contact_radius > 0 ? s.contact_radius : s.radius) * scale;
    shape.push_back(k);
  }
  return shape;
}

double lowest_point(const std::vector<refsolver::ShapeSphere>& shape, const io::Vec3& x,
                    const io::Quat& q, const io::Vec3& up) {
  double low = std::numeric_limits<double>::infinity();
  for (const auto& s : shape)
    low = std::min(low, dot(up, add(x, rotate(q, s.offset))) - s.contact_radius);
  return low;
}

io::ExplicitParticle place_on_surface(const io::Deck& deck, const std::string& type,
                                      std::mt19937_64& rng, const io::Vec3& surface_point,
                                      const io::Vec3& normal, double height) {
  const io::ParticleType& pt = require_particle_type(deck, type);
  const io::Vec3 n = normalized(normal);
  io::ExplicitParticle p;
  p.type = type;
  p.orientation = random_orientation(rng);
  p.scale = io::sample_scale(pt.size, rng);
  const auto shape = template_shape(deck, pt, p.scale);
  // With the centre of mass at the origin the lowest point sits at `low` along n; shift by n so it
  // sits at height above the plane through surface_point.
  const double low = lowest_point(shape, {0, 0, 0}, p.orientation, n);
  p.position = add(surface_point, mul(n, height - low));
  return p;
}

io::Vec3 thinnest_axis(const io::Deck& deck, const io::ParticleType& type) {
  const io::MassProperties mp = io::effective_mass_properties(type, require_material(deck, type.material).density);
  const auto shape = template_shape(deck, type, 1.0);
  io::Vec3 thinnest{0, 0, 1};
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    io::Vec3 e{0, 0, 0};
    e[k] = 1.0;
    const io::Vec3 a = rotate(mp.principal_axes, e);
    double hi = -std::numeric_limits<double>::infinity(), lo = -hi;
    for (const auto& s : shape) {
      hi = std::max(hi, dot(s.offset, a) + s.contact_radius);
      lo = std::min(lo, dot(s.offset, a) - s.contact_radius);
    }
    if (hi - lo < best - 1e-12 * std::abs(best)) {
      best = hi - lo;
      thinnest = a;
    }
  }
  return thinnest;
}

io::Quat flat_orientation(const io::Vec3& thinnest, std::mt19937_64& rng, const io::Vec3& normal) {
  const io::Vec3 n = normalized(normal);
  const bool flip = io::uniform01(rng) < 0.5;
  const double turn = 2.0 * std::numbers::pi * io::uniform01(rng);
  return quat_multiply(axis_angle(n, turn), rotation_between(thinnest, flip ? mul(n, -1.0) : n));
}

const refsolver::BodySample* find_body(const refsolver::Frame& frame, long id) {
  if (id >= 0 && static_cast<std::size_t>(id) < frame.bodies.size() && frame.bodies[id].id == id)
    return &frame.bodies[id];
  for (const auto& b : frame.bodies)
    if (b.id == id) return &b;
  return nullptr;
}

double lowest_point(const refsolver::Trajectory& trajectory, const refsolver::Frame& frame, long id,
                    const io::Vec3& up) {
  const refsolver::BodyShape* shape = nullptr;
  for (const auto& s : trajectory.shapes)
    if (s.id == id) { shape = &s; break; }
  const refsolver::BodySample* body = find_body(frame, id);
  if (!shape || !body)
    throw std::runtime_error(fmt::format("body {} is not in the trajectory at t = {} s", id, frame.t));
  return lowest_point(shape->spheres, body->position, body->orientation, up);
}

const io::ParticleType& cluster_particle_type(const io::Deck& deck,
                                              const std::string& surface_material) {
  const io::Material& m = require_material(deck, surface_material);
  if (m.type != io::MaterialType::bulk)
    throw std::invalid_argument(fmt::format(
        "a cluster board needs a bulk material; '{}' is equipment (use a plate)", surface_material));
  for (const auto& t : deck.particle_types)
    if (t.material == surface_material) return t;
  throw std::invalid_argument(fmt::format(
      "no particle type of material '{}' to build a cluster board from", surface_material));
}

ClusterBoard make_cluster_board(const io::Deck& deck, const std::string& surface_material,
                                const ClusterBoardOptions& options, std::mt19937_64& rng) {
  const io::ParticleType& pt = cluster_particle_type(deck, surface_material);
  if (!(options.half_size > 0) || !std::isfinite(options.half_size))
    throw std::invalid_argument(fmt::format("cluster board: half_size must be > 0, got {} m",
                                            options.half_size));
  if (!(options.spacing_factor > 0) || !std::isfinite(options.spacing_factor))
    throw std::invalid_argument(fmt::format("cluster board: spacing_factor must be > 0, got {}",
                                            options.spacing_factor));
  if (!(options.random_share >= 0.0 && options.random_share <= 1.0))
    throw std::invalid_argument(fmt::format("cluster board: random_share must be in 0..1, got {}",
                                            options.random_share));
  const io::Vec3 n = normalized(options.normal);
  const io::Vec3 u = normalized(sub(options.row_direction, mul(n, dot(options.row_direction, n))));
  const io::Vec3 v = cross(n, u);

  const auto shape = template_shape(deck, pt, 1.0);
  double bounding = 0.0;
  for (const auto& s : shape) bounding = std::max(bounding, norm(s.offset) + s.contact_radius);

  ClusterBoard board;
  board.type = pt.name;
  if (!(options.spacing >= 0) || !std::isfinite(options.spacing))
    throw std::invalid_argument(fmt::format("cluster board: spacing must be >= 0, got {} m", options.spacing));
  board.spacing = options.spacing > 0 ? options.spacing : 2.0 * bounding * options.spacing_factor;
  const bool hex = options.packing == ClusterBoardOptions::Packing::hexagonal;
  // The thinnest axis needs the type's principal axes (a numerical integration): once per board.
  const bool flat = options.pose == ClusterBoardOptions::Pose::flat;
  const io::Vec3 thinnest = flat ? thinnest_axis(deck, pt) : io::Vec3{0, 0, 1};
  const double row_pitch = hex ? board.spacing * std::sqrt(3.0) / 2.0 : board.spacing;
  // Sites symmetric about the centre: rows j = -J..J, and along a row i = -I..I (shifted by half a
  // pitch on odd rows of the hexagonal lattice), kept when inside the square.
  const double h = options.half_size;
  const int rows = static_cast<int>(std::floor(h / row_pitch + 1e-9));
  const int cols = static_cast<int>(std::floor(h / board.spacing + 1e-9)) + 1;
  double top_sum = 0.0;
  for (int j = -rows; j <= rows; ++j) {
    const double shift = (hex && (j % 2 != 0)) ? 0.5 * board.spacing : 0.0;
    for (int i = -cols; i <= cols; ++i) {
      const double a = i * board.spacing + shift, b = j * row_pitch;
      if (std::abs(a) > h + 1e-12 || std::abs(b) > h + 1e-12) continue;
      io::ExplicitParticle p;
      p.type = pt.name;
      p.fixed = true;
      p.follow = options.follow;
      p.scale = 1.0;
      const bool lie_flat =
          flat && !(options.random_share > 0.0 &&
                    std::uniform_real_distribution<double>(0.0, 1.0)(rng) < options.random_share);
      p.orientation = lie_flat ? flat_orientation(thinnest, rng, n) : random_orientation(rng);
      const double low = lowest_point(shape, {0, 0, 0}, p.orientation, n);
      const double high = -lowest_point(shape, {0, 0, 0}, p.orientation, mul(n, -1.0));
      p.position = add(add(options.centre, add(mul(u, a), mul(v, b))), mul(n, -low));
      board.top_height = std::max(board.top_height, high - low);
      top_sum += high - low;
      board.particles.push_back(p);
    }
  }
  if (board.particles.empty())
    throw std::invalid_argument(fmt::format(
        "cluster board of '{}': a patch of half size {} m holds no particle of pitch {} m", pt.name,
        h, board.spacing));
  board.mean_top_height = top_sum / static_cast<double>(board.particles.size());
  return board;
}

ClusterBoardOptions lab_board_options(const io::Deck& deck, const std::string& surface_material) {
  ClusterBoardOptions o;
  o.packing = ClusterBoardOptions::Packing::hexagonal;
  o.pose = ClusterBoardOptions::Pose::flat;
  o.spacing = equivalent_diameter(deck, cluster_particle_type(deck, surface_material));
  return o;
}

std::vector<RigSetupParam> with_board_setup(std::vector<RigSetupParam> own) {
  own.push_back({"board_pitch", io::Dimension::dimensionless, 1.0,
                 "cluster board: lattice pitch over the pieces' volume-equivalent diameter (paper: not "
                 "given; 1 closes the gaps between flat pieces)"});
  own.push_back({"board_random_share", io::Dimension::fraction, 0.0,
                 "cluster board: share of pieces at a random orientation instead of lying flat (0 .. "
                 "100 %; paper: not given)"});
  return own;
}

ClusterBoardOptions lab_board_options(const io::Deck& deck, const Rig& rig, const TestSpec& spec) {
  ClusterBoardOptions o = lab_board_options(deck, spec.surface);
  const double pitch = setup_value(rig, spec, "board_pitch");
  const double share = setup_value(rig, spec, "board_random_share");
  // The lab file's range: a tiny pitch would multiply the board's pieces.
  if (!(pitch >= io::kBoardPitchMin && pitch <= io::kBoardPitchMax))
    throw std::invalid_argument(fmt::format("{}: board_pitch must be in {:g} .. {:g} (times the pieces' equivalent "
                                            "diameter), got {}",
                                            spec.kind, io::kBoardPitchMin, io::kBoardPitchMax, pitch));
  if (!(share >= 0.0 && share <= 1.0))
    throw std::invalid_argument(
        fmt::format("{}: board_random_share must be in 0 .. 100 %, got {:g} %", spec.kind, 100.0 * share));
  o.spacing *= pitch;
  o.random_share = share;
  return o;
}

}  // namespace demcal::calib::rig_util
