// The benchmark scene (see bench.hpp for its exact definition).
#include <cmath>
#include <stdexcept>
#include <utility>

#include "demcal/refsolver/bench.hpp"

namespace demcal::refsolver {

namespace {
constexpr double kPitch = 7.5e-3;   // m, lattice spacing
constexpr double kRadius = 3e-3;    // m
constexpr double kFloorGap = 4e-3;  // m, height of the first layer's centres
constexpr double kJitter = 0.7e-3;  // m, half-width of the position jitter
}  // namespace

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double SplitMix64::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

long bench_columns(long spheres) {
  return static_cast<long>(std::ceil(std::sqrt(static_cast<double>(spheres) / 10.0)));
}

double bench_box_side(long spheres) { return static_cast<double>(bench_columns(spheres)) * kPitch; }

std::vector<io::Vec3> bench_positions(long spheres, std::uint64_t seed) {
  const long n = bench_columns(spheres), per_layer = n * n;
  SplitMix64 rng{seed};
  std::vector<io::Vec3> out;
  out.reserve(static_cast<std::size_t>(std::max(0L, spheres)));
  for (long k = 0; k < spheres; ++k) {
    const long l = k / per_layer, j = (k % per_layer) / n, i = k % n;
    const double jx = kJitter * (2.0 * rng.uniform() - 1.0);
    const double jy = kJitter * (2.0 * rng.uniform() - 1.0);
    const double jz = kJitter * (2.0 * rng.uniform() - 1.0);
    out.push_back({(static_cast<double>(i) + 0.5) * kPitch + jx,
                   (static_cast<double>(j) + 0.5) * kPitch + jy,
                   kFloorGap + static_cast<double>(l) * kPitch + jz});
  }
  return out;
}

io::Deck bench_deck(const BenchSpec& spec) {
  if (spec.spheres < 1) throw std::invalid_argument("bench: the number of spheres must be >= 1");
  if (spec.steps < 1) throw std::invalid_argument("bench: the number of steps must be >= 1");
  if (!(spec.time_step > 0)) throw std::invalid_argument("bench: the time step must be > 0 s");
  io::Deck d;
  d.name = "demcal bench";
  const double E = 3.45e6, nu = 0.45;
  for (auto [name, type] : {std::pair{"Sphere", io::MaterialType::bulk},
                            std::pair{"Wall", io::MaterialType::equipment}}) {
    io::Material m;
    m.name = name;
    m.type = type;
    m.poisson = nu;
    m.shear_modulus = E / (2.0 * (1.0 + nu));
    m.density = 1085.0;
    d.materials.push_back(m);
  }
  for (auto [a, b] : {std::pair{"Sphere", "Sphere"}, std::pair{"Sphere", "Wall"},
                      std::pair{"Wall", "Wall"}}) {
    io::Interaction in;
    in.a = a;
    in.b = b;
    in.restitution = 0.24;
    in.static_friction = 0.5;
    in.rolling_friction = 0.1;
    d.interactions.push_back(in);
  }
  for (auto* chain : {&d.physics.particle_particle, &d.physics.particle_geometry}) {
    chain->models.push_back(io::Model{"hertz-mindlin", "", {}, {}, {}});
    chain->models.push_back(io::Model{"rolling-friction", "rvd", {}, {}, {}});
  }
  io::ParticleType t;
  t.name = "sphere";
  t.material = "Sphere";
  t.spheres.push_back(io::Sphere{{0, 0, 0}, kRadius, kRadius});
  d.particle_types.push_back(t);

  const double L = bench_box_side(spec.spheres);
  struct PlaneSpec {
    const char* name;
    io::Vec3 point, normal;
  };
  for (const PlaneSpec& p : {PlaneSpec{"floor", {0, 0, 0}, {0, 0, 1}},
                             PlaneSpec{"x0", {0, 0, 0}, {1, 0, 0}},
                             PlaneSpec{"xL", {L, 0, 0}, {-1, 0, 0}},
                             PlaneSpec{"y0", {0, 0, 0}, {0, 1, 0}},
                             PlaneSpec{"yL", {0, L, 0}, {0, -1, 0}}}) {
    io::Geometry g;
    g.name = p.name;
    g.material = "Wall";
    g.kind = io::Geometry::Kind::plane;
    g.point = p.point;
    g.normal = p.normal;
    d.geometries.push_back(g);
  }
  for (const io::Vec3& x : bench_positions(spec.spheres, spec.seed)) {
    io::ExplicitParticle p;
    p.type = "sphere";
    p.position = x;
    d.particles.push_back(p);
  }
  d.simulation.gravity = {0, 0, -9.81};
  d.simulation.time_step = io::TimeStep{false, spec.time_step};
  d.simulation.duration = static_cast<double>(spec.steps) * spec.time_step;
  d.simulation.save_interval = d.simulation.duration;  // no output beyond the first and last state
  return d;
}

}  // namespace demcal::refsolver
