// Building a System from a deck: bodies (explicit particles, then factories), walls, contact
// tables, time step, neighbour list and the initial forces.
//
// Bodies. Each particle type's template is taken to its principal frame once: the centre of mass
// and principal axes come from io::effective_mass_properties (the deck's values when given, else
// the union of the spheres), and each sphere's body-frame offset is R_pa^T (p - com) * scale.
// A particle's orientation in the deck is the template frame's; its body orientation is that
// times R_pa (principal -> template).
//
// Factories (place_factory below): random sequential addition. Each candidate draws a scale
// (io::sample_scale), an orientation (Shoemake) and up to kMaxAttempts positions uniform in the
// region such that its bounding sphere lies inside the region, and is accepted when its bounding
// sphere overlaps no earlier body's (a hash grid keeps this O(1)) and no wall. By count: `count`
// particles; by mass: particles are added while the placed mass is below the target (so the
// total exceeds it by less than one particle). A factory that runs out of room stops, with a
// Summary warning saying how many it placed; one that cannot place a single particle is a
// BuildError.
//
// Time step (choose_time_step): the deck's fixed value or fraction of the Rayleigh time, unless
// Options::time_step overrides it. T_R is taken at the smallest radius present: each type's
// smallest sphere physical radius times the smallest scale it occurs at (the distribution's
// smallest_scale() for factory types, the explicit scale otherwise), with the type's material.
// Warnings: dt > 40 % T_R, and dt > T_H / 10 where T_H is the Hertz contact duration at the
// expected impact speed v = (largest initial speed) + sqrt(2 |g| h), h = height of the highest
// body centre above the lowest point of the scene along g (bodies' lowest surfaces, finite
// geometry corners and vertices, and points of planes that face up). T_H is evaluated for the
// smallest body of every particle type against itself (m* = m/2, R* = r/2) and against every
// geometry material (m* = m, R* = r); unlike-type pairs lie between those extremes.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <unordered_map>

#include <fmt/format.h>

#include "demcal/io/mass_properties.hpp"
#include "demcal/io/size_sampling.hpp"
#include "demcal/refsolver/time_step.hpp"
#include "engine/random.hpp"
#include "engine/system_impl.hpp"
#include "integrator/rigid_body.hpp"

namespace demcal::refsolver {

namespace {

constexpr int kMaxAttempts = 2000;

Vec3 v3(const io::Vec3& a) { return Vec3(a[0], a[1], a[2]); }
Quat q4(const io::Quat& a) { return Quat(a[0], a[1], a[2], a[3]).normalized(); }

/// One particle type at scale 1, in its principal frame.
struct Template {
  int material = -1;
  io::MassProperties mass;  // scale 1
  Quat principal_axes = Quat::Identity();
  std::vector<Vec3> offset;  // body frame, scale 1
  std::vector<double> radius, contact_radius;
  double bounding_radius = 0.0;  // scale 1
  double min_radius = 0.0;       // smallest physical radius, scale 1
  double min_contact_radius = 0.0;
  // The body axis whose moment differs from the two equal others (a symmetric top: the peanut,
  // the scallion), else -1. Decided on the template, as the store's keys decide it (calib
  // repeat_cache.cpp).
  int top_axis = -1;
};

int material_index(const io::Deck& deck, const std::string& name) {
  for (std::size_t i = 0; i < deck.materials.size(); ++i)
    if (deck.materials[i].name == name) return static_cast<int>(i);
  return -1;
}

Template make_template(const io::Deck& deck, const io::ParticleType& type) {
  Template t;
  if (type.spheres.empty())
    throw BuildError(fmt::format("particle type '{}' has no spheres", type.name));
  t.material = material_index(deck, type.material);
  if (t.material < 0)
    throw BuildError(fmt::format("particle type '{}': unknown material '{}'", type.name,
                                 type.material));
  t.mass = io::effective_mass_properties(type, deck.materials[t.material].density);
  const auto& I = t.mass.principal_inertia;
  if (!(t.mass.mass > 0) || !(I[0] > 0) || !(I[1] > 0) || !(I[2] > 0))
    throw BuildError(fmt::format(
        "particle type '{}': mass properties must be positive (mass {} kg, inertia {} {} {} kg m2)",
        type.name, t.mass.mass, I[0], I[1], I[2]));
  t.principal_axes = q4(t.mass.principal_axes);
  t.top_axis = io::symmetric_top_axis(I);
  const Quat to_body = t.principal_axes.conjugate();
  const Vec3 com = v3(t.mass.centre_of_mass);
  t.min_radius = t.min_contact_radius = std::numeric_limits<double>::infinity();
  for (const auto& s : type.spheres) {
    const double cr = s.contact_radius > 0 ? s.contact_radius : s.radius;
    t.offset.push_back(to_body * (v3(s.position) - com));
    t.radius.push_back(s.radius);
    t.contact_radius.push_back(cr);
    t.bounding_radius = std::max(t.bounding_radius, t.offset.back().norm() + cr);
    t.min_radius = std::min(t.min_radius, s.radius);
    t.min_contact_radius = std::min(t.min_contact_radius, cr);
  }
  return t;
}

/// A hash grid of bounding spheres for the factories' overlap rejection.
class PlacementGrid {
 public:
  explicit PlacementGrid(double cell) : inv_(1.0 / cell) {}
  void insert(const Vec3& c, double r) {
    const int id = static_cast<int>(centre_.size());
    centre_.push_back(c);
    radius_.push_back(r);
    for_cells(c, r, [&](std::uint64_t k) { cells_[k].push_back(id); });
  }
  bool overlaps(const Vec3& c, double r) const {
    bool hit = false;
    for_cells(c, r, [&](std::uint64_t k) {
      if (hit) return;
      const auto it = cells_.find(k);
      if (it == cells_.end()) return;
      for (int id : it->second)
        if ((centre_[id] - c).squaredNorm() < (radius_[id] + r) * (radius_[id] + r)) {
          hit = true;
          return;
        }
    });
    return hit;
  }

 private:
  template <class F>
  void for_cells(const Vec3& c, double r, F&& f) const {
    long lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = static_cast<long>(std::floor((c[a] - r) * inv_));
      hi[a] = static_cast<long>(std::floor((c[a] + r) * inv_));
    }
    for (long x = lo[0]; x <= hi[0]; ++x)
      for (long y = lo[1]; y <= hi[1]; ++y)
        for (long z = lo[2]; z <= hi[2]; ++z)
          f((static_cast<std::uint64_t>(x & 0x1FFFFF) << 42) |
            (static_cast<std::uint64_t>(y & 0x1FFFFF) << 21) |
            static_cast<std::uint64_t>(z & 0x1FFFFF));
  }
  double inv_;
  std::vector<Vec3> centre_;
  std::vector<double> radius_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

/// Two unit vectors completing `axis` to a right-handed orthonormal basis.
void basis(const Vec3& axis, Vec3& u, Vec3& w) {
  const Vec3 a = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  u = axis.cross(a).normalized();
  w = axis.cross(u);
}

/// A uniform point of the region whose bounding sphere (radius rb) lies inside; false when the
/// region cannot hold such a sphere at all.
bool sample_in_region(const io::Region& region, double rb, std::mt19937_64& g, Vec3& out) {
  if (region.kind == io::Region::Kind::box) {
    for (int a = 0; a < 3; ++a)
      if (region.max[a] - region.min[a] < 2 * rb) return false;
    for (int a = 0; a < 3; ++a) {
      const double lo = region.min[a] + rb, hi = region.max[a] - rb;
      out[a] = lo + (hi - lo) * uniform01(g);
    }
    return true;
  }
  const double R = region.radius - rb, h = region.height - 2 * rb;
  if (R < 0 || h < 0) return false;
  const Vec3 axis = v3(region.axis).normalized();
  Vec3 u, w;
  basis(axis, u, w);
  const double rr = R * std::sqrt(uniform01(g));
  const double phi = 2.0 * std::numbers::pi * uniform01(g);
  const double z = rb + h * uniform01(g);
  out = v3(region.base) + z * axis + rr * (std::cos(phi) * u + std::sin(phi) * w);
  return true;
}

}  // namespace

namespace {
struct Builder {
  System::Impl& s;
  std::vector<std::optional<Template>> templates;
  std::vector<double> smallest_scale_seen;  // per type: smallest scale a particle can have

  const Template& tmpl(int type) {
    if (!templates[type]) templates[type] = make_template(s.deck, s.deck.particle_types[type]);
    return *templates[type];
  }

  void add_body(int type, double scale, const Vec3& x, const Quat& q_template, const Vec3& v,
                const Vec3& w) {
    const Template& t = tmpl(type);
    const io::MassProperties m = io::scaled(t.mass, scale);
    auto& bc = s.st.body_constants;
    auto& b = s.st.bodies;
    auto& sc = s.st.sphere_constants;
    const long id = static_cast<long>(bc.mass.size());
    Vec3 inertia = v3(m.principal_inertia);
    // A symmetric top's two moments, equal but for the integration's round-off, made equal so
    // that its rotation is the exact symmetric top's (integrator::rotate_symmetric_tops).
    const int top = t.top_axis;
    if (top >= 0) {
      const int a = (top + 1) % 3, b = (top + 2) % 3;
      inertia[a] = inertia[b] = 0.5 * (inertia[a] + inertia[b]);
    }
    s.top_axis.push_back(static_cast<signed char>(top));
    const Quat q = (q_template * t.principal_axes).normalized();
    bc.id.push_back(id);
    bc.type.push_back(type);
    bc.scale.push_back(scale);
    bc.mass.push_back(m.mass);
    bc.inv_mass.push_back(1.0 / m.mass);
    bc.inertia.push_back(inertia);
    bc.inv_inertia.push_back(inertia.cwiseInverse());
    bc.bounding_radius.push_back(t.bounding_radius * scale);
    bc.first_sphere.push_back(static_cast<int>(sc.body.size()));
    bc.sphere_count.push_back(static_cast<int>(t.offset.size()));
    bc.principal_axes.push_back(t.principal_axes);
    bc.fixed.push_back(0);
    bc.follow.push_back(-1);
    b.position.push_back(x);
    b.velocity.push_back(v);
    b.orientation.push_back(q);
    b.angular_momentum.push_back(inertia.cwiseProduct(q.conjugate() * w));
    b.angular_velocity.push_back(w);
    b.force.push_back(Vec3::Zero());
    b.torque.push_back(Vec3::Zero());
    for (std::size_t k = 0; k < t.offset.size(); ++k) {
      sc.body.push_back(static_cast<int>(id));
      sc.offset.push_back(t.offset[k] * scale);
      sc.radius.push_back(t.radius[k] * scale);
      sc.contact_radius.push_back(t.contact_radius[k] * scale);
      sc.material.push_back(t.material);
      s.st.spheres.position.push_back(x + q * (t.offset[k] * scale));
    }
    smallest_scale_seen[type] = std::min(smallest_scale_seen[type], scale);
  }

  /// Turn the body just added for explicit particle i into a fixed one: no velocity of its own;
  /// a follower keeps its pose in its geometry's frame (converted at t = 0, the walls' pose then)
  /// and takes the geometry's velocity.
  void make_fixed(const io::ExplicitParticle& p, std::size_t i) {
    auto& bc = s.st.body_constants;
    auto& b = s.st.bodies;
    const std::size_t id = bc.mass.size() - 1;
    bc.fixed[id] = 1;
    b.velocity[id].setZero();
    b.angular_velocity[id].setZero();
    b.angular_momentum[id].setZero();
    if (p.follow.empty()) return;
    int w = -1;
    for (std::size_t g = 0; g < s.deck.geometries.size(); ++g)
      if (s.deck.geometries[g].name == p.follow) w = static_cast<int>(g);
    if (w < 0)
      throw BuildError(fmt::format("particle {}: follow names unknown geometry '{}'", i, p.follow));
    bc.follow[id] = w;
    s.walls.set_time(0.0);
    const Eigen::Matrix3d R = s.walls.rotation(w);
    FixedFollower f;
    f.body = static_cast<int>(id);
    f.wall = w;
    f.own_position = R.transpose() * (b.position[id] - s.walls.translation(w));
    f.own_orientation = (Quat(R).conjugate() * b.orientation[id]).normalized();
    s.followers.push_back(f);
    b.velocity[id] = s.walls.velocity_at(w, b.position[id]);
    b.angular_velocity[id] = s.walls.angular_velocity(w);
  }

  bool hits_wall(const Vec3& c, double rb) {
    s.hits.clear();
    s.walls.query(c, rb, 0.0, s.hits);
    for (const auto& h : s.hits)
      if (h.distance < rb) return true;
    return false;
  }

  void place_factory(std::size_t fi, PlacementGrid& grid) {
    const io::Factory& f = s.deck.factories[fi];
    const io::ParticleType* pt = s.deck.particle_type(f.type);
    if (!pt) throw BuildError(fmt::format("factory {}: unknown particle type '{}'", fi + 1, f.type));
    const int type = static_cast<int>(pt - s.deck.particle_types.data());
    const Template& t = tmpl(type);
    if (!f.count && !f.mass)
      throw BuildError(fmt::format("factory {} ({}): neither a count nor a mass", fi + 1, f.type));
    const double smallest = pt->size.smallest_scale();
    if (smallest > 0) smallest_scale_seen[type] = std::min(smallest_scale_seen[type], smallest);
    // Seeds mix the deck's seed, the run's seed and the factory's position, so two factories with
    // the same seed still draw different streams.
    std::mt19937_64 g(f.seed + 0x9E3779B97F4A7C15ULL * s.options.seed + 0xD1B54A32D192ED03ULL * fi);
    long placed = 0;
    double placed_mass = 0.0;
    const long target_count = f.count ? *f.count : std::numeric_limits<long>::max();
    const double target_mass = f.mass ? *f.mass : std::numeric_limits<double>::infinity();
    bool full = false;
    while (placed < target_count && placed_mass < target_mass) {
      const double scale = io::sample_scale(pt->size, g);
      const Quat q = random_orientation(g);
      const double rb = t.bounding_radius * scale;
      bool ok = false;
      Vec3 x;
      for (int attempt = 0; attempt < kMaxAttempts && !ok; ++attempt) {
        if (!sample_in_region(f.region, rb, g, x)) {
          if (placed == 0)
            throw BuildError(fmt::format(
                "factory {} ({}): the region cannot hold one particle of bounding radius {} m",
                fi + 1, f.type, rb));
          break;
        }
        ok = !grid.overlaps(x, rb) && !hits_wall(x, rb);
      }
      if (!ok) {
        full = true;
        break;
      }
      grid.insert(x, rb);
      add_body(type, scale, x, q, v3(f.velocity), Vec3::Zero());
      ++placed;
      placed_mass += t.mass.mass * scale * scale * scale;
    }
    if (full && placed == 0)
      throw BuildError(fmt::format(
          "factory {} ({}): could not place a single particle without overlap in {} attempts",
          fi + 1, f.type, kMaxAttempts));
    if (full)
      s.summary.warnings.push_back(
          f.count ? fmt::format("factory {} ({}): region full, placed {} of {} particles", fi + 1,
                                f.type, placed, *f.count)
                  : fmt::format("factory {} ({}): region full, placed {} particles, {:.6g} of {:.6g} kg",
                                fi + 1, f.type, placed, placed_mass, *f.mass));
  }

  void choose_time_step();
};

void Builder::choose_time_step() {
  const io::Deck& d = s.deck;
  const auto& bc = s.st.body_constants;
  // Rayleigh time at the smallest radius present, over the particle types in use.
  double tr = std::numeric_limits<double>::infinity();
  for (std::size_t ty = 0; ty < d.particle_types.size(); ++ty) {
    if (!templates[ty] || !std::isfinite(smallest_scale_seen[ty])) continue;
    const Template& t = *templates[ty];
    tr = std::min(tr, rayleigh_time(t.min_radius * smallest_scale_seen[ty],
                                    d.materials[t.material]));
  }
  s.summary.rayleigh_time = std::isfinite(tr) ? tr : -1.0;
  const io::TimeStep& ts = d.simulation.time_step;
  s.summary.time_step_given = ts.value;
  if (s.options.time_step > 0) {
    s.dt = s.options.time_step;
    s.summary.time_step_source = TimeStepSource::options;
    s.summary.time_step_given = s.options.time_step;
  } else if (!ts.is_fraction_of_rayleigh) {
    s.dt = ts.value;
    s.summary.time_step_source = TimeStepSource::deck_fixed;
  } else {
    s.summary.time_step_source = TimeStepSource::deck_rayleigh_fraction;
    if (std::isfinite(tr)) {
      s.dt = ts.value * tr;
    } else {
      s.dt = std::min(s.duration, s.save_interval > 0 ? s.save_interval : s.duration);
      s.summary.warnings.push_back(
          "no particles: the Rayleigh time is undefined, time step set to the save interval");
    }
  }
  if (!(s.dt > 0) || !std::isfinite(s.dt))
    throw BuildError(fmt::format("time step must be positive and finite, got {} s", s.dt));
  if (std::isfinite(tr) && s.dt > 0.4 * tr)
    s.summary.warnings.push_back(fmt::format(
        "time step {:.4g} s is {:.0f} % of the Rayleigh time {:.4g} s (EDEM advises at most 40 %)",
        s.dt, 100.0 * s.dt / tr, tr));
  // A state can only be saved at a step: a shorter interval saves every step, which on a long run
  // is millions of states (and files).
  if (s.save_interval > 0 && s.save_interval < s.dt)
    s.summary.warnings.push_back(fmt::format(
        "save interval {:.4g} s is shorter than the time step {:.4g} s: a state is saved at every step (about {:.0f} states)",
        s.save_interval, s.dt, std::round(s.duration / s.dt) + 1));

  // Expected impact speed: largest initial speed plus the free-fall speed over the scene height.
  const std::size_t nb = s.st.body_count();
  if (nb == 0) return;
  const Vec3 g = v3(d.simulation.gravity);
  const double gn = g.norm();
  const Vec3 down = gn > 0 ? Vec3(g / gn) : Vec3::Zero();
  double vmax = 0.0, top = -std::numeric_limits<double>::infinity();
  double low = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < nb; ++b) {
    vmax = std::max(vmax, s.st.bodies.velocity[b].norm());
    const double h = -down.dot(s.st.bodies.position[b]);
    top = std::max(top, h);
    low = std::min(low, h - bc.bounding_radius[b]);
  }
  for (const auto& geo : d.geometries) {
    auto see = [&](const io::Vec3& p) { low = std::min(low, -down.dot(v3(p))); };
    switch (geo.kind) {
      case io::Geometry::Kind::plane:
        if (v3(geo.normal).normalized().dot(-down) > 0.5) see(geo.point);
        break;
      case io::Geometry::Kind::box:
        for (int c = 0; c < 8; ++c)
          see({c & 1 ? geo.max[0] : geo.min[0], c & 2 ? geo.max[1] : geo.min[1],
               c & 4 ? geo.max[2] : geo.min[2]});
        break;
      case io::Geometry::Kind::cylinder: {
        const Vec3 a = v3(geo.axis).normalized();
        Vec3 u, w;
        basis(a, u, w);
        for (int c = 0; c < 8; ++c) {
          const double phi = c * std::numbers::pi / 4;
          for (double z : {0.0, geo.height}) {
            const Vec3 p = v3(geo.base) + z * a + geo.radius * (std::cos(phi) * u + std::sin(phi) * w);
            see({p.x(), p.y(), p.z()});
          }
        }
        break;
      }
      case io::Geometry::Kind::mesh:
        for (const auto& v : geo.mesh.vertices) see(v);
        break;
    }
  }
  const double drop = gn > 0 ? std::max(0.0, top - low) : 0.0;
  const double v_impact = vmax + std::sqrt(2.0 * gn * drop);
  s.summary.expected_impact_speed = v_impact;
  double th = std::numeric_limits<double>::infinity();
  for (std::size_t ty = 0; ty < d.particle_types.size(); ++ty) {
    if (!templates[ty] || !std::isfinite(smallest_scale_seen[ty])) continue;
    const Template& t = *templates[ty];
    const double sc = smallest_scale_seen[ty];
    const double m = t.mass.mass * sc * sc * sc, r = t.min_contact_radius * sc;
    const io::Material& mat = d.materials[t.material];
    th = std::min(th, hertz_contact_duration(m / 2, r / 2, effective_modulus(mat, mat), v_impact));
    for (const auto& geo : d.geometries) {
      const int wm = material_index(d, geo.material);
      if (wm >= 0)
        th = std::min(th, hertz_contact_duration(m, r, effective_modulus(mat, d.materials[wm]),
                                                 v_impact));
    }
  }
  s.summary.hertz_time = std::isfinite(th) ? th : -1.0;
  if (std::isfinite(th) && s.dt > th / 10)
    s.summary.warnings.push_back(fmt::format(
        "time step {:.4g} s is more than 1/10 of the Hertz contact duration {:.4g} s at the "
        "expected impact speed {:.3g} m/s",
        s.dt, th, v_impact));

  // Energy budget for the runaway check (check_energy): initial kinetic energy and a floor so a
  // system at rest does not trip on round-off; the work done by gravity since t = 0 is added at
  // each check (it needs no lowest point, so an infinite incline is covered).
  s.total_mass = 0.0;
  s.gravity = g;
  s.gravity_moment0 = 0.0;
  for (std::size_t b = 0; b < nb; ++b) {
    if (s.is_fixed(b)) continue;
    s.total_mass += bc.mass[b];
    s.gravity_moment0 += bc.mass[b] * g.dot(s.st.bodies.position[b]);
  }
  s.energy_budget_base = s.kinetic_energy() + 0.5 * s.total_mass * 1e-4;
}
}  // namespace

void System::Impl::build(const io::Deck& d, const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string err;
  if (!o.IsValid(&err)) throw std::invalid_argument("invalid solver options: " + err);
  deck = d;
  options = o;
  duration = o.duration > 0 ? o.duration : deck.simulation.duration;
  save_interval = o.save_interval > 0 ? o.save_interval : deck.simulation.save_interval;
  if (!(duration >= 0) || !std::isfinite(duration))
    throw BuildError(fmt::format("duration must be finite and >= 0, got {} s", duration));
  for (const auto& pt : deck.particle_types) type_names.push_back(pt.name);

  walls = Walls::build(deck);
  for (const auto& g : deck.geometries)
    if (!g.kinematics.empty()) walls_static = false;

  Builder b{*this, std::vector<std::optional<Template>>(deck.particle_types.size()),
            std::vector<double>(deck.particle_types.size(),
                                std::numeric_limits<double>::infinity())};
  for (std::size_t i = 0; i < deck.particles.size(); ++i) {
    const auto& p = deck.particles[i];
    const io::ParticleType* pt = deck.particle_type(p.type);
    if (!pt) throw BuildError(fmt::format("particle {}: unknown particle type '{}'", i, p.type));
    b.add_body(static_cast<int>(pt - deck.particle_types.data()), p.scale, v3(p.position),
               q4(p.orientation), v3(p.velocity), v3(p.angular_velocity));
    if (!p.fixed && !p.follow.empty())
      throw BuildError(fmt::format("particle {}: follow='{}' needs fixed=\"true\"", i, p.follow));
    if (p.fixed) b.make_fixed(p, i);
  }
  if (!deck.factories.empty()) {
    double cell = 0.0;
    for (std::size_t ty = 0; ty < deck.particle_types.size(); ++ty)
      for (const auto& f : deck.factories)
        if (f.type == deck.particle_types[ty].name) {
          const double big = deck.particle_types[ty].size.largest_scale();
          cell = std::max(cell, 2.0 * b.tmpl(static_cast<int>(ty)).bounding_radius *
                                    (std::isfinite(big) && big > 0 ? big : 1.0));
        }
    PlacementGrid grid(cell > 0 ? cell : 1.0);
    for (std::size_t bi = 0; bi < st.body_count(); ++bi)
      grid.insert(st.bodies.position[bi], st.body_constants.bounding_radius[bi]);
    for (std::size_t fi = 0; fi < deck.factories.size(); ++fi) b.place_factory(fi, grid);
  }

  const std::size_t nb = st.body_count(), ns = st.sphere_count();
  any_fixed = std::find(st.body_constants.fixed.begin(), st.body_constants.fixed.end(), 1) !=
              st.body_constants.fixed.end();
  if (nb >= 1 && !deck.geometries.empty())
    pg = ContactTable::build(deck, deck.physics.particle_geometry,
                             ContactTable::ChainKind::particle_geometry);
  if (nb >= 2) pp = ContactTable::build(deck, deck.physics.particle_particle,
                                        ContactTable::ChainKind::particle_particle);
  for (const ContactTable* table : {&pp, &pg})
    for (int a = 0; a < table->material_count(); ++a)
      for (int c = 0; c < table->material_count(); ++c) {
        const RollingKind k = table->pair(a, c).rolling;
        if (k == RollingKind::standard || k == RollingKind::rvd) deferred_rolling = true;
      }
  H = pp.history_size();
  HW = pg.history_size();
  body_forces = build_body_forces(deck);
  b.choose_time_step();
  check_every = std::max(1L, std::lround(o.check_interval / dt));

  // Neighbour margins: skin from the smallest contact radius, plus the laws' largest range.
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0.0;
  for (std::size_t i = 0; i < ns; ++i) {
    r_min = std::min(r_min, st.sphere_constants.contact_radius[i]);
    r_max = std::max(r_max, st.sphere_constants.contact_radius[i]);
  }
  skin = ns ? o.skin * r_min : 0.0;
  double range = 0.0;
  if (pp.material_count() > 0)
    for (int a = 0; a < pp.material_count(); ++a)
      for (int c = 0; c < pp.material_count(); ++c)
        range = std::max(range, pp.interaction_range(a, c, r_max, r_max));
  pair_margin = skin + range;
  sphere_wall_range.assign(ns, 0.0);
  if (pg.material_count() > 0)
    for (std::size_t i = 0; i < ns; ++i)
      for (std::size_t w = 0; w < walls.size(); ++w)
        sphere_wall_range[i] = std::max(
            sphere_wall_range[i],
            pg.interaction_range(st.sphere_constants.material[i], walls.material(static_cast<int>(w)),
                                 st.sphere_constants.contact_radius[i], 0.0));
  body_mean_inertia.resize(nb);
  isotropic.resize(nb);
  L_world.resize(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    const Vec3& inv = st.body_constants.inv_inertia[i];
    body_mean_inertia[i] = st.body_constants.inertia[i].mean();
    isotropic[i] = inv[0] == inv[1] && inv[1] == inv[2];
    L_world[i] = st.bodies.orientation[i] * st.bodies.angular_momentum[i];
  }

  pool = std::make_unique<ThreadPool>(o.threads);
  summary.bodies = static_cast<long>(nb);
  summary.spheres = static_cast<long>(ns);
  summary.time_step = dt;
  walls.set_time(0.0);
  move_followers();
  update_sphere_positions();
  rebuild();
  compute_forces();
  check_finite();
  summary.build_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace demcal::refsolver
