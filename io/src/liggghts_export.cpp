// The LIGGGHTS writer (liggghts_export.hpp): materials and per-pair matrices, the contact chain,
// templates, particles, factories, walls (liggghts_export_geometry.cpp), kinematics as run
// segments, dumps. Why each choice: docs/liggghts.md.
#include "demcal/io/liggghts_export.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "demcal/io/atomic_file.hpp"
#include "demcal/io/mass_properties.hpp"
#include "demcal/io/model_catalog.hpp"
#include "demcal/io/size_sampling.hpp"
#include "liggghts_export_internal.hpp"

namespace demcal::io {

using namespace liggghts_detail;

namespace {

constexpr double kPi = std::numbers::pi;
/// Scales drawn to discretise a size distribution (fixed generator: the same templates each time).
constexpr int kSizeDraws = 4000;
constexpr unsigned long kSizeSeed = 0x51ee5eedULL;
/// LIGGGHTS' limits on Young's modulus in SI units without soft_particles / hard_particles.
constexpr double kSoftLimit = 5e6, kHardLimit = 1e9;

bool is_prime(long n) {
  if (n < 2) return false;
  for (long d = 2; d * d <= n; ++d)
    if (n % d == 0) return false;
  return true;
}

/// LIGGGHTS wants random seeds that are primes above 10000; each fix gets its own.
class Primes {
 public:
  long next() {
    while (!is_prime(++last_)) {}
    return last_;
  }
  long from(unsigned long seed) {  // a prime determined by a deck seed, distinct from others
    long p = 10007 + static_cast<long>(seed % 1000000) * 7;
    while (!is_prime(p) || used_.count(p)) ++p;
    used_.insert(p);
    return p;
  }

 private:
  long last_ = 15485863;
  std::set<long> used_;
};

double effective_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson * a.poisson) / a.youngs_modulus() +
                (1.0 - b.poisson * b.poisson) / b.youngs_modulus());
}

/// Rayleigh time T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766) (as refsolver/time_step.hpp).
double rayleigh(double r, const Material& m) {
  return kPi * r * std::sqrt(m.density / m.shear_modulus) / (0.1631 * m.poisson + 0.8766);
}

/// Scales and number fractions a type's distribution is discretised into.
std::vector<std::pair<double, double>> size_classes(const SizeDistribution& d, int classes) {
  if (d.kind == SizeDistributionKind::fixed) return {{d.mean, 1.0}};
  if (d.kind == SizeDistributionKind::table && d.basis == SizeBasis::number && d.scaling == SizeScaling::radius) {
    std::vector<std::pair<double, double>> out;
    double sum = 0.0;
    for (const auto& e : d.table) sum += e.fraction;
    for (const auto& e : d.table)
      if (e.fraction > 0) out.push_back({e.scale, e.fraction / sum});
    return out;
  }
  std::mt19937_64 rng(kSizeSeed);
  std::vector<double> s(kSizeDraws);
  for (double& x : s) x = sample_scale(d, rng);
  std::sort(s.begin(), s.end());
  std::vector<std::pair<double, double>> out;
  for (int k = 0; k < classes; ++k) {
    const std::size_t lo = s.size() * k / classes, hi = s.size() * (k + 1) / classes;
    out.push_back({s[(lo + hi) / 2], 1.0 / classes});
  }
  return out;
}

struct Chain {
  std::string rolling;   // "" | "cdt" | "epsd2"
  bool cohesion = false;  // jkr -> sjkr
  std::string models() const {
    std::string s = "model hertz tangential history";
    if (cohesion) s += " cohesion sjkr";
    if (!rolling.empty()) s += " rolling_friction " + rolling;
    return s;
  }
  /// Keywords after the models (pair_style: right after them; wall/gran: at the end of the line).
  /// cdt subtracts the spin about the contact normal by default; demcal's RVD and EDEM's standard
  /// torque oppose the whole (relative) spin, so a piece spinning about the vertical on a plate
  /// slows down. Without torsionTorque a Kung Pao peanut kept spinning at 10.75 rad/s for 10 s.
  std::string keywords() const { return rolling == "cdt" ? " torsionTorque on" : ""; }
};

}  // namespace

bool LiggghtsExportOptions::IsValid(std::string* error) const {
  std::string e;
  if (duration < 0 || !std::isfinite(duration)) e = "duration must be >= 0";
  else if (save_interval < 0 || !std::isfinite(save_interval)) e = "save_interval must be >= 0";
  else if (time_step < 0 || !std::isfinite(time_step)) e = "time_step must be >= 0";
  else if (size_classes < 1) e = "size_classes must be >= 1";
  else if (!(placement_box * placement_box * placement_box >= 1e-10)) e = "placement_box must be >= 4.7e-4 m (LIGGGHTS inserts in at least 1e-10 m^3)";
  else if (!(fixed_mass_factor >= 1)) e = "fixed_mass_factor must be >= 1";
  else if (!(domain_margin > 0)) e = "domain_margin must be > 0";
  else if (!(plane_margin > 0)) e = "plane_margin must be > 0";
  else if (main_file.empty()) e = "main_file must not be empty";
  if (error) *error = e;
  return e.empty();
}

double sjkr_energy_density(double gamma, double e_star, double r_star) {
  return std::cbrt(9.0 * e_star * e_star * gamma / (4.0 * kPi * kPi * r_star));
}

double sjkr_pull_off(double k, double e_star, double r_star) {
  return 2.0 * k * k * k * kPi * kPi * kPi * r_star * r_star / (3.0 * e_star * e_star);
}

LiggghtsExport export_liggghts(const Deck& deck, const LiggghtsExportOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument("LIGGGHTS export: " + error);
  if (deck.materials.empty()) throw std::invalid_argument("LIGGGHTS export: the deck has no materials");
  LiggghtsExport ex;
  ex.main_file = options.main_file;
  const std::size_t nm = deck.materials.size();
  for (const auto& m : deck.materials) ex.atom_types.push_back(m.name);
  auto type_of = [&](const std::string& material) {
    for (std::size_t i = 0; i < nm; ++i)
      if (deck.materials[i].name == material) return static_cast<int>(i) + 1;
    throw std::invalid_argument(fmt::format("LIGGGHTS export: unknown material '{}'", material));
  };
  auto warn = [&](std::string w) { ex.warnings.push_back(std::move(w)); };

  // Representative contact radius per material (largest sphere of its types at scale 1): the R*
  // of the JKR -> SJKR conversion.
  std::vector<double> rep_radius(nm, 0.0);
  for (const auto& pt : deck.particle_types)
    for (const auto& s : pt.spheres) {
      const std::size_t m = static_cast<std::size_t>(type_of(pt.material) - 1);
      rep_radius[m] = std::max(rep_radius[m], s.contact_radius);
    }

  // ---- contact chains
  Chain pp, pg;
  std::vector<double> cohesion(nm * nm, 0.0);
  std::vector<double> rolling_damping(nm * nm, 0.0);
  auto read_chain = [&](const PhysicsChain& chain, bool geometry, Chain& out) {
    const std::string where = geometry ? "particle-geometry" : "particle-particle";
    if (!chain.find("hertz-mindlin"))
      warn(fmt::format("{}: no hertz-mindlin model; LIGGGHTS always uses hertz (its twin)", where));
    for (const Model& m : chain.models) {
      if (m.name == "hertz-mindlin") continue;
      if (m.name == "rolling-friction") {
        const std::string t = model_type(m);
        if (t == "rvd") {
          out.rolling = "cdt";
        } else if (t == "type-c") {
          out.rolling = "epsd2";
          const double eta = model_param(m, "damping");
          std::fill(rolling_damping.begin(), rolling_damping.end(), eta);
        } else {
          out.rolling = "cdt";
          warn(fmt::format(
              "{}: EDEM standard rolling friction has no LIGGGHTS twin; written as cdt (torque mu_r F_n R* "
              "against the relative spin instead of mu_r F_n R_i against each body's own): the same against "
              "a fixed wall, half the torque between two equal spheres (R* = R/2)", where));
        }
        continue;
      }
      if (m.name == "jkr") {
        out.cohesion = true;
        warn(fmt::format(
            "{}: JKR has no LIGGGHTS twin; written as SJKR with cohesionEnergyDensity k = (9 E*^2 gamma / "
            "(4 pi^2 R*))^(1/3), R* from each material's largest sphere, so that the largest tensile force "
            "equals EDEM's pull-off 3/2 pi gamma R*; SJKR acts only in contact (no neck beyond it)", where));
        for (const ModelPair& row : m.pairs) {
          const auto it = row.values.find("surface_energy");
          if (it == row.values.end() || it->second <= 0) continue;
          const int a = type_of(row.a) - 1, b = type_of(row.b) - 1;
          const double e_star = effective_modulus(deck.materials[a], deck.materials[b]);
          const double ra = rep_radius[a], rb = rep_radius[b];
          const double r_star = geometry ? std::max(ra, rb) : (ra > 0 && rb > 0 ? ra * rb / (ra + rb) : std::max(ra, rb));
          if (!(r_star > 0)) continue;
          const double k = sjkr_energy_density(it->second, e_star, r_star);
          cohesion[a * nm + b] = cohesion[b * nm + a] = k;
        }
        continue;
      }
      bool active = !m.pairs.empty();
      for (const auto& [name, v] : m.params) active = active || v != 0.0;
      warn(fmt::format("{}: model '{}' has no LIGGGHTS twin and is left out{}", where, m.name,
                       active ? " (the deck sets its parameters: results will differ)" : ""));
    }
  };
  read_chain(deck.physics.particle_particle, false, pp);
  read_chain(deck.physics.particle_geometry, true, pg);
  for (const Model& m : deck.physics.body_forces.models) {
    bool active = false;
    for (const auto& [name, v] : m.params) active = active || (name == "fluid_density" && v > 0);
    warn(fmt::format("body-forces: '{}' is not exported (LIGGGHTS-PUBLIC's drag needs a CFD coupling){}", m.name,
                     active ? "; the deck sets a fluid density: results will differ" : ""));
  }

  // ---- time
  const double duration = options.duration > 0 ? options.duration : deck.simulation.duration;
  const double save = options.save_interval > 0 ? options.save_interval : deck.simulation.save_interval;
  if (!(duration > 0) || !(save > 0))
    throw std::invalid_argument("LIGGGHTS export: duration and save interval must be > 0");
  double dt = options.time_step;
  if (!(dt > 0)) {
    if (!deck.simulation.time_step.is_fraction_of_rayleigh) {
      dt = deck.simulation.time_step.value;
    } else {
      double tr = std::numeric_limits<double>::infinity();
      auto consider = [&](const ParticleType& pt, double scale) {
        const Material* m = deck.material(pt.material);
        for (const auto& s : pt.spheres) tr = std::min(tr, rayleigh(s.radius * scale, *m));
      };
      for (const auto& p : deck.particles)
        if (const ParticleType* pt = deck.particle_type(p.type)) consider(*pt, p.scale);
      for (const auto& f : deck.factories)
        if (const ParticleType* pt = deck.particle_type(f.type)) consider(*pt, pt->size.smallest_scale());
      if (!std::isfinite(tr)) throw std::invalid_argument("LIGGGHTS export: no particles to set a Rayleigh time step by");
      dt = deck.simulation.time_step.value * tr;
    }
  }
  ex.time_step = dt;
  ex.duration = duration;
  ex.steps = std::max(1L, std::lround(duration / dt));
  ex.dump_every = std::max(1L, std::lround(save / dt));

  // ---- templates
  auto find_type = [&](const std::string& name) {
    for (std::size_t i = 0; i < deck.particle_types.size(); ++i)
      if (deck.particle_types[i].name == name) return static_cast<int>(i);
    throw std::invalid_argument(fmt::format("LIGGGHTS export: unknown particle type '{}'", name));
  };
  auto template_of = [&](int type, double scale) {
    for (std::size_t i = 0; i < ex.templates.size(); ++i)
      if (ex.templates[i].particle_type == type && ex.templates[i].scale == scale) return static_cast<int>(i);
    const ParticleType& pt = deck.particle_types[static_cast<std::size_t>(type)];
    const Material* mat = deck.material(pt.material);
    const MassProperties mp = scaled(effective_mass_properties(pt, mat->density), scale);
    LiggghtsTemplate t;
    t.particle_type = type;
    t.scale = scale;
    t.multisphere = pt.spheres.size() > 1;
    t.atom_type = type_of(pt.material);
    t.mass = mp.mass;
    t.principal_axes = mp.principal_axes;
    for (const auto& s : pt.spheres) {
      const Vec3 o = sub(mul(s.position, scale), mp.centre_of_mass);
      t.spheres.push_back({o[0], o[1], o[2], s.radius * scale, s.contact_radius * scale});
    }
    t.radius = t.spheres.front()[4];
    ex.templates.push_back(t);
    return static_cast<int>(ex.templates.size()) - 1;
  };

  // ---- the scene's extent (particles, factory regions, solid geometry)
  Box box;
  std::vector<int> explicit_template(deck.particles.size());
  for (std::size_t i = 0; i < deck.particles.size(); ++i) {
    const ExplicitParticle& p = deck.particles[i];
    explicit_template[i] = template_of(find_type(p.type), p.scale);
    double reach = 0.0;
    for (const auto& s : ex.templates[explicit_template[i]].spheres)
      reach = std::max(reach, std::hypot(s[0], s[1], s[2]) + s[4]);
    box.include(p.position, reach + options.placement_box);
  }
  for (const auto& f : deck.factories) {
    if (f.region.kind == Region::Kind::box) {
      box.include(f.region.min);
      box.include(f.region.max);
    } else {
      box.include(f.region.base, f.region.radius);
      box.include(add(f.region.base, mul(normalized(f.region.axis), f.region.height)), f.region.radius);
    }
  }
  for (const auto& g : deck.geometries) {
    if (g.kind == Geometry::Kind::box) { box.include(g.min); box.include(g.max); }
    if (g.kind == Geometry::Kind::cylinder) {
      box.include(g.base, g.radius);
      box.include(add(g.base, mul(normalized(g.axis), g.height)), g.radius);
    }
    if (g.kind == Geometry::Kind::mesh)
      for (const auto& v : g.mesh.vertices) box.include(v);
    if (g.kind == Geometry::Kind::plane) box.include(g.point);
  }
  if (box.empty()) box.include({0, 0, 0});
  const Vec3 centre = mul(add(box.lo, box.hi), 0.5);
  double half = 0.0;
  for (int k = 0; k < 3; ++k) half = std::max(half, 0.5 * (box.hi[k] - box.lo[k]));
  Box domain;
  domain.include(centre, half + options.domain_margin);
  // Plane meshes: the scene plus plane_margin. LIGGGHTS bins every triangle at the neighbour
  // bin size, so a mesh as large as the box would cost far more than the bodies on it.
  GeometryPart geo = export_geometry(deck, ex.atom_types, centre, half + options.plane_margin, duration, domain);
  for (auto& w : geo.warnings) warn(w);
  for (auto& [name, content] : geo.files) ex.files[name] = content;

  // ---- the script
  std::string s;
  auto line = [&](const std::string& l) { s += l + "\n"; };
  line(fmt::format("# LIGGGHTS 3.8 input written by demcal from deck '{}'", deck.name));
  line("# Run: liggghts -in " + ex.main_file + "   (or: mpirun -np N liggghts -in " + ex.main_file + ")");
  line("# Atom types (materials, deck order):");
  for (std::size_t i = 0; i < nm; ++i) line(fmt::format("#   {} = {}", i + 1, deck.materials[i].name));
  const std::size_t warnings_at = s.size();
  line("atom_style granular");
  line("atom_modify map array");
  line("boundary f f f");
  line("newton off");
  // Ghost atoms out to a whole body's diameter, so that a multi-sphere body straddling two
  // ranks' subdomains keeps all its spheres visible (else LIGGGHTS may drop it under MPI).
  double body_reach = 0.0;
  for (const auto& t : ex.templates)
    for (const auto& sp : t.spheres) body_reach = std::max(body_reach, std::hypot(sp[0], sp[1], sp[2]) + sp[4]);
  for (const auto& f : deck.factories) {
    const ParticleType& pt = deck.particle_types[static_cast<std::size_t>(find_type(f.type))];
    const double big = std::isfinite(pt.size.largest_scale()) ? pt.size.largest_scale() : 1.0;
    for (const auto& sp : pt.spheres) body_reach = std::max(body_reach, (norm(sp.position) + sp.contact_radius) * big);
  }
  line(fmt::format("communicate single vel yes cutoff {}", num(2.0 * body_reach + 1e-3)));
  line("units si");
  line(fmt::format("region domain block {} {} {} {} {} {} units box", num(domain.lo[0]), num(domain.hi[0]),
                   num(domain.lo[1]), num(domain.hi[1]), num(domain.lo[2]), num(domain.hi[2])));
  line(fmt::format("create_box {} domain", nm));
  double rmin = std::numeric_limits<double>::infinity();
  for (const auto& t : ex.templates)
    for (const auto& sp : t.spheres) rmin = std::min(rmin, sp[4]);
  for (const auto& f : deck.factories) {
    const ParticleType& pt = deck.particle_types[static_cast<std::size_t>(find_type(f.type))];
    for (const auto& sp : pt.spheres) rmin = std::min(rmin, sp.contact_radius * pt.size.smallest_scale());
  }
  if (!std::isfinite(rmin)) rmin = 1e-3;
  double rmax = rmin;
  for (const auto& t : ex.templates)
    for (const auto& sp : t.spheres) rmax = std::max(rmax, sp[4]);
  for (const auto& f : deck.factories) {
    const ParticleType& pt = deck.particle_types[static_cast<std::size_t>(find_type(f.type))];
    const double big = std::isfinite(pt.size.largest_scale()) ? pt.size.largest_scale() : 1.0;
    for (const auto& sp : pt.spheres) rmax = std::max(rmax, sp.contact_radius * big);
  }
  // Skin: half the smallest contact radius, as the bundled engine's default.
  line(fmt::format("neighbor {} bin", num(0.5 * rmin)));
  // Bins: LIGGGHTS clears every bin of the box at each neighbour rebuild, so a box wide enough
  // for travelling bodies would cost more than the bodies with bins at the default size (half
  // the neighbour cutoff): at most 64 bins per edge, never smaller than the default.
  double extent = 0.0;
  for (int k = 0; k < 3; ++k) extent = std::max(extent, domain.hi[k] - domain.lo[k]);
  line(fmt::format("neigh_modify delay 0 binsize {}", num(std::max(extent / 64.0, 0.5 * (2.0 * rmax + 0.5 * rmin)))));
  double emin = std::numeric_limits<double>::infinity(), emax = 0.0;
  for (const auto& m : deck.materials) {
    emin = std::min(emin, m.youngs_modulus());
    emax = std::max(emax, m.youngs_modulus());
  }
  if (emin < kSoftLimit) line("soft_particles yes  # a Young's modulus is below 5 MPa (LIGGGHTS' SI check)");
  if (emax > kHardLimit) line("hard_particles yes  # a Young's modulus is above 1 GPa (LIGGGHTS' SI check)");

  line("# Materials: E = 2 (1 + nu) G from EDEM's shear modulus");
  std::string e_list, nu_list;
  for (const auto& m : deck.materials) {
    e_list += " " + num(m.youngs_modulus());
    nu_list += " " + num(m.poisson);
  }
  line("fix m_E all property/global youngsModulus peratomtype" + e_list);
  line("fix m_nu all property/global poissonsRatio peratomtype" + nu_list);
  std::vector<std::string> missing;
  auto matrix = [&](const std::string& name, auto value) {
    std::string l = fmt::format("fix m_{} all property/global {} peratomtypepair {}", name, name, nm);
    for (std::size_t a = 0; a < nm; ++a)
      for (std::size_t b = 0; b < nm; ++b) {
        l += ' ';
        l += num(value(a, b));
      }
    line(l);
  };
  auto inter = [&](std::size_t a, std::size_t b) {
    const Interaction* in = deck.interaction(deck.materials[a].name, deck.materials[b].name);
    static const Interaction defaults;
    if (!in) {
      const std::string pair = deck.materials[a].name + "-" + deck.materials[b].name;
      if (a <= b && std::find(missing.begin(), missing.end(), pair) == missing.end()) missing.push_back(pair);
      return defaults;
    }
    return *in;
  };
  matrix("coefficientRestitution", [&](std::size_t a, std::size_t b) { return inter(a, b).restitution; });
  matrix("coefficientFriction", [&](std::size_t a, std::size_t b) { return inter(a, b).static_friction; });
  if (!pp.rolling.empty() || !pg.rolling.empty())
    matrix("coefficientRollingFriction", [&](std::size_t a, std::size_t b) { return inter(a, b).rolling_friction; });
  if (pp.rolling == "epsd2" || pg.rolling == "epsd2")
    matrix("coefficientRollingViscousDamping", [&](std::size_t a, std::size_t b) { return rolling_damping[a * nm + b]; });
  if (pp.cohesion || pg.cohesion)
    matrix("cohesionEnergyDensity", [&](std::size_t a, std::size_t b) { return cohesion[a * nm + b]; });
  if (!missing.empty()) {
    std::string list;
    for (const auto& p : missing) list += (list.empty() ? "" : ", ") + p;
    warn("no interaction for " + list + ": EDEM's defaults written (restitution 0.5, friction 0.5, rolling 0)");
  }
  line("pair_style gran " + pp.models() + pp.keywords());
  line("pair_coeff * *");
  line("timestep " + num(dt));
  const double g = norm(deck.simulation.gravity);
  if (g > 0 && deck.simulation.gravity_turn.active()) {
    // g(t) = c + a cos(phi) + b sin(phi) (Rodrigues; io::GravityTurn), phi = rate (clamp(t) - start)
    // written with comparisons: LIGGGHTS 3.8's formulas have no min() or max().
    const io::GravityTurn& turn = deck.simulation.gravity_turn;
    const Vec3 k = normalized(turn.axis);
    const Vec3& g0 = deck.simulation.gravity;
    const Vec3 c = mul(k, dot(k, g0));
    const Vec3 a = sub(g0, c);
    const Vec3 b = cross(k, g0);
    line("variable demcal_t equal step*dt");
    line(fmt::format("variable demcal_phi equal \"{}*((v_demcal_t-{})*(v_demcal_t>{})*(v_demcal_t<={})+{}*(v_demcal_t>{}))\"",
                     num(turn.rate), num(turn.start), num(turn.start), num(turn.end), num(turn.end - turn.start),
                     num(turn.end)));
    const char* axis_name[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
      line(fmt::format("variable demcal_g{} equal \"{}+({})*cos(v_demcal_phi)+({})*sin(v_demcal_phi)\"", axis_name[i],
                       num(c[i]), num(a[i]), num(b[i])));
    line(fmt::format("fix gravity all gravity {} vector v_demcal_gx v_demcal_gy v_demcal_gz", num(g)));
  } else if (g > 0) {
    const Vec3 u = mul(deck.simulation.gravity, 1.0 / g);
    line(fmt::format("fix gravity all gravity {} vector {} {} {}", num(g), num(u[0]), num(u[1]), num(u[2])));
  }

  // Geometry.
  for (std::size_t i = 0; i < geo.primitive_walls.size(); ++i)
    line(fmt::format("fix wall{} all wall/gran {} primitive {}{}", i + 1, pg.models(), geo.primitive_walls[i], pg.keywords()));
  for (const auto& c : geo.mesh_commands) line(c);
  if (!geo.mesh_ids.empty()) {
    std::string ids;
    for (const auto& id : geo.mesh_ids) ids += " " + id;
    line(fmt::format("fix meshwalls all wall/gran {} mesh n_meshes {} meshes{}{}", pg.models(), geo.mesh_ids.size(), ids,
                     pg.keywords()));
  }

  // Explicit single spheres, then fixed particles' spheres (plain atoms, placed exactly).
  Primes primes;
  long atom_id = 0;
  line("region nowhere block 0 0 0 0 0 0 units box");
  line("group singles region nowhere");
  line("group fixed region nowhere");
  bool any_multisphere = false;
  for (std::size_t i = 0; i < deck.particles.size(); ++i) {
    const ExplicitParticle& p = deck.particles[i];
    const LiggghtsTemplate& t = ex.templates[explicit_template[i]];
    if (p.fixed || t.multisphere) continue;
    const Vec3 x = add(p.position, rotate(p.orientation, {t.spheres[0][0], t.spheres[0][1], t.spheres[0][2]}));
    const double rho = t.mass / (4.0 / 3.0 * kPi * t.radius * t.radius * t.radius);
    line(fmt::format("create_atoms {} single {} {} {} units box", t.atom_type, num(x[0]), num(x[1]), num(x[2])));
    ++atom_id;
    line(fmt::format("set atom {} diameter {} density {} vx {} vy {} vz {} omegax {} omegay {} omegaz {}", atom_id,
                     num(2 * t.radius), num(rho), num(p.velocity[0]), num(p.velocity[1]), num(p.velocity[2]),
                     num(p.angular_velocity[0]), num(p.angular_velocity[1]), num(p.angular_velocity[2])));
    ex.explicit_atoms.push_back({static_cast<long>(i), explicit_template[i]});
  }
  if (atom_id > 0) line(fmt::format("group singles id <> 1 {}", atom_id));
  // Fixed particles by the geometry they follow, so that each group moves with one fix move.
  std::map<std::string, std::array<long, 2>> follow_groups;
  std::vector<std::string> follow_order;
  for (std::size_t pass = 0; pass < deck.particles.size(); ++pass) {
    const ExplicitParticle& p = deck.particles[pass];
    if (!p.fixed || follow_groups.count(p.follow)) continue;
    follow_groups[p.follow] = {atom_id + 1, atom_id};
    follow_order.push_back(p.follow);
    for (std::size_t i = 0; i < deck.particles.size(); ++i) {
      const ExplicitParticle& q = deck.particles[i];
      if (!q.fixed || q.follow != p.follow) continue;
      const LiggghtsTemplate& t = ex.templates[explicit_template[i]];
      const Material* mat = deck.material(deck.particle_types[t.particle_type].material);
      for (const auto& sp : t.spheres) {
        const Vec3 x = add(q.position, rotate(q.orientation, {sp[0], sp[1], sp[2]}));
        line(fmt::format("create_atoms {} single {} {} {} units box", t.atom_type, num(x[0]), num(x[1]), num(x[2])));
        ++atom_id;
        line(fmt::format("set atom {} diameter {} density {}", atom_id, num(2 * sp[4]),
                         num(mat->density * options.fixed_mass_factor)));
      }
    }
    follow_groups[p.follow][1] = atom_id;
  }
  if (!follow_order.empty()) {
    ex.fixed_atoms = {follow_groups[follow_order.front()][0], atom_id};
    line(fmt::format("group fixed id <> {} {}  # fixed particles: not integrated", ex.fixed_atoms[0], atom_id));
    for (std::size_t k = 0; k < follow_order.size(); ++k)
      if (!follow_order[k].empty())
        line(fmt::format("group follow{} id <> {} {}  # fixed particles following '{}'", k + 1,
                         follow_groups[follow_order[k]][0], follow_groups[follow_order[k]][1], follow_order[k]));
  }

  // Templates.
  int clump_types = 0;
  auto template_fix = [&](int k) -> std::string {
    const LiggghtsTemplate& t = ex.templates[static_cast<std::size_t>(k)];
    const ParticleType& pt = deck.particle_types[static_cast<std::size_t>(t.particle_type)];
    const Material* mat = deck.material(pt.material);
    const std::string id = fmt::format("pt{}", k + 1);
    if (!t.multisphere) {
      const double rho = t.mass / (4.0 / 3.0 * kPi * t.radius * t.radius * t.radius);
      line(fmt::format("fix {} all particletemplate/sphere {} atom_type {} density constant {} radius constant {}  # {} x {}",
                       id, primes.next(), t.atom_type, num(rho), num(t.radius), pt.name, num(t.scale)));
      return id;
    }
    any_multisphere = true;
    // LIGGGHTS wants the multi-sphere `type`s numbered 1, 2, ... in the order the fixes appear.
    ex.templates[static_cast<std::size_t>(k)].clump_type = ++clump_types;
    // Spheres in the principal frame about the centre of mass, where LIGGGHTS wants them with
    // a diagonal inertia tensor.
    const MassProperties mp = scaled(effective_mass_properties(pt, mat->density), t.scale);
    std::string spheres;
    for (const auto& sp : t.spheres) {
      const Vec3 b = rotate(conj(t.principal_axes), {sp[0], sp[1], sp[2]});
      spheres += fmt::format(" {} {} {} {}", num(b[0]), num(b[1]), num(b[2]), num(sp[4]));
    }
    line(fmt::format("fix {} all particletemplate/multisphere {} atom_type {} volume_limit 1e-30 density constant {} "
                     "nspheres {} ntry 1000000 spheres{} type {} mass {} inertia_tensor {} 0 0 {} 0 {} use_volume  # {} x {}",
                     id, primes.next(), t.atom_type, num(mat->density), t.spheres.size(), spheres, clump_types,
                     num(mp.mass), num(mp.principal_inertia[0]), num(mp.principal_inertia[1]),
                     num(mp.principal_inertia[2]), pt.name, num(t.scale)));
    return id;
  };
  std::vector<std::string> template_ids;
  auto ensure_template = [&](int k) {
    if (template_ids.size() < ex.templates.size()) template_ids.resize(ex.templates.size());
    if (template_ids[static_cast<std::size_t>(k)].empty()) template_ids[static_cast<std::size_t>(k)] = template_fix(k);
    return template_ids[static_cast<std::size_t>(k)];
  };

  // Explicit multi-sphere particles: one insertion each, in a small cube (header notes).
  const Vec3 up = g > 0 ? mul(deck.simulation.gravity, -1.0 / g) : Vec3{0, 0, 0};
  bool placed_warning = false;
  for (std::size_t i = 0; i < deck.particles.size(); ++i) {
    const ExplicitParticle& p = deck.particles[i];
    const LiggghtsTemplate& t = ex.templates[explicit_template[i]];
    if (p.fixed || !t.multisphere) continue;
    const std::string tid = ensure_template(explicit_template[i]);
    const long n = static_cast<long>(ex.explicit_bodies.size()) + 1;
    line(fmt::format("fix pd_p{} all particledistribution/discrete/numberbased {} 1 {} 1.0", n, primes.next(), tid));
    const double b = options.placement_box;
    const Vec3 c = add(p.position, mul(up, 0.5 * b));
    line(fmt::format("region r_p{} block {} {} {} {} {} {} units box", n, num(c[0] - b / 2), num(c[0] + b / 2),
                     num(c[1] - b / 2), num(c[1] + b / 2), num(c[2] - b / 2), num(c[2] + b / 2)));
    const Quat q = unit(quat_mul(p.orientation, t.principal_axes));
    line(fmt::format("fix ins_p{} all insert/pack seed {} distributiontemplate pd_p{} insert_every once overlapcheck no "
                     "orientation constant {} {} {} {} vel constant {} {} {} omega constant {} {} {} particles_in_region 1 region r_p{}",
                     n, primes.next(), n, num(q[0]), num(q[1]), num(q[2]), num(q[3]), num(p.velocity[0]),
                     num(p.velocity[1]), num(p.velocity[2]), num(p.angular_velocity[0]), num(p.angular_velocity[1]),
                     num(p.angular_velocity[2]), n));
    ex.explicit_bodies.push_back({static_cast<long>(i), explicit_template[i]});
    if (!placed_warning)
      warn(fmt::format("multi-sphere particles are inserted (LIGGGHTS cannot create one at a point): each centre "
                       "of mass lands in a {:.3g} mm cube above its deck position", b * 1e3));
    placed_warning = true;
  }
  ex.first_factory_id = static_cast<long>(deck.particles.size());

  // Factories.
  for (std::size_t fi = 0; fi < deck.factories.size(); ++fi) {
    const Factory& f = deck.factories[fi];
    const int type = find_type(f.type);
    const ParticleType& pt = deck.particle_types[static_cast<std::size_t>(type)];
    std::string dist;
    int n_templates = 0;
    bool multi = pt.spheres.size() > 1;
    for (const auto& [scale, fraction] : size_classes(pt.size, options.size_classes)) {
      dist += fmt::format(" {} {}", ensure_template(template_of(type, scale)), num(fraction));
      ++n_templates;
    }
    const long n = static_cast<long>(fi) + 1;
    line(fmt::format("fix pd_f{} all particledistribution/discrete/numberbased {} {}{}", n, primes.from(f.seed), n_templates, dist));
    const Region& r = f.region;
    if (r.kind == Region::Kind::box) {
      line(fmt::format("region r_f{} block {} {} {} {} {} {} units box", n, num(r.min[0]), num(r.max[0]), num(r.min[1]),
                       num(r.max[1]), num(r.min[2]), num(r.max[2])));
    } else {
      const std::string ax = [&] {
        const Vec3 a = normalized(r.axis);
        for (int k = 0; k < 3; ++k)
          if (std::abs(std::abs(a[k]) - 1.0) < 1e-12) return std::string(1, "xyz"[k]);
        return std::string();
      }();
      if (ax.empty()) throw std::invalid_argument("LIGGGHTS export: a factory cylinder must be along x, y or z");
      const int k = ax[0] - 'x';
      const Vec3 top = add(r.base, mul(normalized(r.axis), r.height));
      const int c1 = k == 0 ? 1 : 0, c2 = k == 2 ? 1 : 2;
      line(fmt::format("region r_f{} cylinder {} {} {} {} {} {} units box", n, ax, num(r.base[c1]), num(r.base[c2]),
                       num(r.radius), num(std::min(r.base[k], top[k])), num(std::max(r.base[k], top[k]))));
    }
    const std::string amount = f.count ? fmt::format("particles_in_region {}", *f.count)
                                       : fmt::format("mass_in_region {}", num(f.mass.value_or(0.0)));
    line(fmt::format("fix ins_f{} {} insert/pack seed {} distributiontemplate pd_f{} insert_every once overlapcheck yes "
                     "all_in yes vel constant {} {} {} {} region r_f{}",
                     n, multi ? "all" : "singles", primes.from(f.seed + 1), n, num(f.velocity[0]), num(f.velocity[1]),
                     num(f.velocity[2]), amount, n));
  }

  // LIGGGHTS stops at the first run ("Atom types must start from 1 for granular simulations")
  // unless the smallest atom type among atoms, walls, meshes and insertion distributions is 1;
  // our types are the deck's materials, so a scene without anything of the first material (a
  // peanut drop on the Kung Pao deck: types 2 and 4) gets a distribution of one type-1 template
  // that no insertion uses.
  bool type1_used = false;
  const std::string& first = deck.materials.front().name;
  for (const auto& geom : deck.geometries) type1_used = type1_used || geom.material == first;
  for (const auto& p : deck.particles) type1_used = type1_used || deck.particle_type(p.type)->material == first;
  for (const auto& f : deck.factories) type1_used = type1_used || deck.particle_type(f.type)->material == first;
  if (!type1_used) {
    line(fmt::format("fix pt_type1 all particletemplate/sphere {} atom_type 1 density constant {} radius constant {}  "
                     "# never inserted: makes type 1 the smallest type in use, as LIGGGHTS requires",
                     primes.next(), num(deck.materials.front().density), num(rmin)));
    line(fmt::format("fix pd_type1 all particledistribution/discrete/numberbased {} 1 pt_type1 1.0", primes.next()));
  }

  // Integration.
  if (any_multisphere) line("fix ms all multisphere");
  line("fix integrate singles nve/sphere");

  // Output.
  line("thermo " + std::to_string(ex.dump_every));
  line("thermo_modify lost ignore norm no");
  line(fmt::format("dump dump_particles singles custom {} {} id type x y z vx vy vz omegax omegay omegaz radius mass",
                   ex.dump_every, ex.atom_dump));
  line("dump_modify dump_particles sort id");
  if (any_multisphere) {
    for (const auto& [name, prop] : std::vector<std::pair<std::string, std::string>>{
             {"b_id", "id_multisphere"}, {"b_type", "clumptype"}, {"b_x", "xcm"}, {"b_v", "vcm"}, {"b_q", "quat"}, {"b_w", "omega"}})
      line(fmt::format("compute {} all multisphere property {}", name, prop));
    line(fmt::format("dump dump_bodies all local {} {} c_b_id c_b_type c_b_x[1] c_b_x[2] c_b_x[3] c_b_v[1] c_b_v[2] "
                     "c_b_v[3] c_b_q[1] c_b_q[2] c_b_q[3] c_b_q[4] c_b_w[1] c_b_w[2] c_b_w[3]",
                     ex.dump_every, ex.body_dump));
  } else {
    ex.body_dump.clear();
  }

  // Kinematics as run segments: a move fix lives from its start to its end.
  std::set<double> events{0.0, duration};
  for (const auto& geom : deck.geometries)
    for (const auto& k : geom.kinematics) {
      if (k.start > 0 && k.start < duration) events.insert(k.start);
      if (k.end > 0 && k.end < duration) events.insert(k.end);
    }
  auto group_following = [&](const std::string& geometry) -> std::string {
    for (std::size_t k = 0; k < follow_order.size(); ++k)
      if (follow_order[k] == geometry && !geometry.empty()) return fmt::format("follow{}", k + 1);
    return "";
  };
  std::vector<std::string> live;
  long step = 0;
  const std::vector<double> times(events.begin(), events.end());
  for (std::size_t e = 0; e + 1 < times.size(); ++e) {
    const double t0 = times[e], t1 = times[e + 1];
    for (const auto& id : live) line("unfix " + id);
    live.clear();
    for (std::size_t gi = 0; gi < deck.geometries.size(); ++gi) {
      const Geometry& geom = deck.geometries[gi];
      std::string mesh;
      for (std::size_t m = 0; m < geo.mesh_ids.size(); ++m)
        if (geo.mesh_geometry[m] == static_cast<int>(gi)) mesh = geo.mesh_ids[m];
      const std::string followers = group_following(geom.name);
      Vec3 shift{0, 0, 0};  // translations done before t0 carry later rotation axes along
      for (std::size_t ki = 0; ki < geom.kinematics.size(); ++ki) {
        const Kinematic& k = geom.kinematics[ki];
        if (!(k.start <= t0 && t0 < k.end)) {
          if (k.kind == Kinematic::Kind::translation)
            shift = add(shift, mul(k.velocity, std::max(0.0, std::min(k.end, t0) - k.start)));
          continue;
        }
        std::string motion;
        if (k.kind == Kinematic::Kind::translation) {
          motion = fmt::format("linear {} {} {}", num(k.velocity[0]), num(k.velocity[1]), num(k.velocity[2]));
        } else {
          const double w = k.angular_velocity;
          if (w == 0) continue;
          const Vec3 axis = mul(normalized(k.axis), w > 0 ? 1.0 : -1.0);
          const Vec3 p = add(k.axis_point, shift);
          motion = fmt::format("rotate origin {} {} {} axis {} {} {} period {}", num(p[0]), num(p[1]), num(p[2]),
                               num(axis[0]), num(axis[1]), num(axis[2]), num(2 * kPi / std::abs(w)));
          if (!followers.empty())
            line(fmt::format("fix mvf{}_{} {} move rotate {} {} {} {} {} {} {}", gi + 1, ki + 1, followers, num(p[0]),
                             num(p[1]), num(p[2]), num(axis[0]), num(axis[1]), num(axis[2]), num(2 * kPi / std::abs(w))));
        }
        if (k.kind == Kinematic::Kind::translation && !followers.empty())
          line(fmt::format("fix mvf{}_{} {} move {}", gi + 1, ki + 1, followers, motion));
        if (!followers.empty()) live.push_back(fmt::format("mvf{}_{}", gi + 1, ki + 1));
        if (!mesh.empty()) {
          line(fmt::format("fix mv{}_{} all move/mesh mesh {} {}", gi + 1, ki + 1, mesh, motion));
          live.push_back(fmt::format("mv{}_{}", gi + 1, ki + 1));
        }
        if (k.kind == Kinematic::Kind::translation && ki > 0) {
          for (std::size_t kj = 0; kj < ki; ++kj)
            if (geom.kinematics[kj].kind == Kinematic::Kind::rotation && geom.kinematics[kj].start <= t0 &&
                t0 < geom.kinematics[kj].end)
              warn(fmt::format("geometry '{}': a translation and a rotation at once are superposed by LIGGGHTS "
                               "about a fixed axis; demcal moves the axis along", geom.name));
        }
      }
    }
    const long target = std::lround(t1 / dt);
    line(fmt::format("run {}  # t = {} .. {} s", std::max(0L, target - step), num(t0), num(t1)));
    step = std::max(step, target);
  }
  ex.steps = step;

  std::string header;
  for (const auto& w : ex.warnings) header += "# WARNING: " + w + "\n";
  s.insert(warnings_at, header);
  ex.files[ex.main_file] = s;
  return ex;
}

void write_liggghts(const LiggghtsExport& ex, const std::string& directory) {
  std::filesystem::create_directories(directory);
  for (const auto& [name, content] : ex.files)
    write_file_atomic((std::filesystem::path(directory) / name).string(), content);
}

}  // namespace demcal::io
