// The summary behind `demcal check`.
#include "demcal/calib/deck_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "demcal/io/mass_properties.hpp"
#include "demcal/io/model_catalog.hpp"
#include "demcal/io/size_sampling.hpp"
#include "demcal/io/sphere_union_area.hpp"
#include "demcal/io/units.hpp"
#include "demcal/refsolver/time_step.hpp"

namespace demcal::calib {
namespace {

using io::Deck;

std::string distribution_text(const io::SizeDistribution& s) {
  const char* by = s.scaling == io::SizeScaling::radius ? "radius" : "volume";
  auto caps = [&] {
    std::string c;
    if (s.min > 0 || std::isfinite(s.max))
      c = fmt::format(" [{:.4g}, {}]", s.min, std::isfinite(s.max) ? fmt::format("{:.4g}", s.max) : "inf");
    return c;
  };
  switch (s.kind) {
    case io::SizeDistributionKind::fixed: return fmt::format("fixed scale {:.4g}", s.mean);
    case io::SizeDistributionKind::normal:
      return fmt::format("normal mean {:.4g} std {:.4g}{} by {}", s.mean, s.std, caps(), by);
    case io::SizeDistributionKind::lognormal:
      return fmt::format("lognormal mean {:.4g} std {:.4g}{} by {}", s.mean, s.std, caps(), by);
    case io::SizeDistributionKind::uniform: return fmt::format("uniform [{:.4g}, {:.4g}] by {}", s.min, s.max, by);
    case io::SizeDistributionKind::table: return fmt::format("table of {} sizes by {}", s.table.size(), by);
  }
  return "";
}

// Mean of scale^3 (the particle's mass relative to scale 1) over the size distribution, from a
// fixed-seed sample: exact enough for a particle count and the same on every machine.
double mean_cubed_scale(const io::SizeDistribution& s) {
  if (s.kind == io::SizeDistributionKind::fixed) return s.mean * s.mean * s.mean;
  std::mt19937_64 rng(12345);
  double sum = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double k = io::sample_scale(s, rng);
    sum += k * k * k;
  }
  return sum / n;
}

// Size of the template along its principal axes: the spheres' extents in the principal frame.
io::Vec3 principal_extent(const io::ParticleType& t, const io::MassProperties& mp) {
  const auto& q = mp.principal_axes;  // principal -> template; rotate template offsets back
  const double w = q[0], x = -q[1], y = -q[2], z = -q[3];
  io::Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const auto& s : t.spheres) {
    const double p[3] = {s.position[0] - mp.centre_of_mass[0], s.position[1] - mp.centre_of_mass[1],
                         s.position[2] - mp.centre_of_mass[2]};
    // v' = q v q*, expanded.
    const double tx = 2 * (y * p[2] - z * p[1]), ty = 2 * (z * p[0] - x * p[2]), tz = 2 * (x * p[1] - y * p[0]);
    const double r[3] = {p[0] + w * tx + (y * tz - z * ty), p[1] + w * ty + (z * tx - x * tz),
                         p[2] + w * tz + (x * ty - y * tx)};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], r[k] - s.radius);
      hi[k] = std::max(hi[k], r[k] + s.radius);
    }
  }
  return {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
}

std::string chain_model_text(const io::Model& m) {
  std::string s = m.name;
  const auto type = io::model_type(m);
  if (!type.empty()) s += " (" + type + ")";
  if (!m.pairs.empty()) s += fmt::format(", {} pair row(s)", m.pairs.size());
  return s;
}

}  // namespace

DeckSummary summarize_deck(const Deck& deck, const std::string& file) {
  DeckSummary out;
  out.name = deck.name;
  out.file = file;
  out.explicit_particles = static_cast<int>(deck.particles.size());
  out.geometries = static_cast<int>(deck.geometries.size());
  for (const auto& m : deck.physics.particle_particle.models) out.particle_particle.push_back(chain_model_text(m));
  for (const auto& m : deck.physics.particle_geometry.models) out.particle_geometry.push_back(chain_model_text(m));

  // Particle types, and the smallest sphere per material for the Rayleigh time.
  std::vector<double> smallest(deck.materials.size(), std::numeric_limits<double>::infinity());
  std::vector<double> mean_mass(deck.particle_types.size(), 0);
  for (std::size_t ti = 0; ti < deck.particle_types.size(); ++ti) {
    const auto& t = deck.particle_types[ti];
    const auto* mat = deck.material(t.material);
    ParticleTypeSummary ts;
    ts.name = t.name;
    ts.material = t.material;
    ts.spheres = static_cast<int>(t.spheres.size());
    ts.mass_properties_given = t.mass_properties.has_value();
    const auto mp = io::effective_mass_properties(t, mat ? mat->density : 0);
    ts.mass = mp.mass;
    ts.volume = mp.volume > 0 ? mp.volume : (mat ? mp.mass / mat->density : 0);
    ts.principal_inertia = mp.principal_inertia;
    ts.centre_of_mass = mp.centre_of_mass;
    ts.extent = principal_extent(t, mp);
    ts.equivalent_diameter = std::cbrt(6 * ts.volume / std::numbers::pi);
    // Sphericity is a property of the template's shape: the union's own volume and area, even when
    // the deck gives a mass (a piece heavier than its spheres, as EDEM users often set).
    const double shape_volume = ts.mass_properties_given ? io::compute_mass_properties(t.spheres, 1.0).volume : ts.volume;
    ts.sphericity = io::sphericity(shape_volume, io::union_surface_area(t.spheres));
    ts.size_distribution = distribution_text(t.size);
    ts.smallest_scale = t.size.smallest_scale();
    ts.largest_scale = t.size.largest_scale();
    mean_mass[ti] = mp.mass * mean_cubed_scale(t.size);
    for (std::size_t mi = 0; mi < deck.materials.size(); ++mi)
      if (deck.materials[mi].name == t.material)
        for (const auto& s : t.spheres) smallest[mi] = std::min(smallest[mi], s.radius * ts.smallest_scale);
    out.particle_types.push_back(ts);
  }

  for (std::size_t mi = 0; mi < deck.materials.size(); ++mi) {
    const auto& m = deck.materials[mi];
    MaterialSummary ms{m.name, m.type == io::MaterialType::bulk ? "bulk" : "equipment",
                       m.poisson, m.shear_modulus, m.youngs_modulus(), m.density, std::nullopt, 0.0};
    if (std::isfinite(smallest[mi])) {
      ms.smallest_radius = smallest[mi];
      ms.rayleigh_time = refsolver::rayleigh_time(smallest[mi], m);
      if (!out.smallest_rayleigh_time || *ms.rayleigh_time < *out.smallest_rayleigh_time)
        out.smallest_rayleigh_time = ms.rayleigh_time;
    }
    out.materials.push_back(ms);
  }
  if (out.smallest_rayleigh_time) out.recommended_time_step = 0.2 * *out.smallest_rayleigh_time;

  const auto& ts = deck.simulation.time_step;
  if (!ts.is_fraction_of_rayleigh) {
    out.time_step_used = ts.value;
    out.time_step = fmt::format("fixed {:.4g} s", ts.value);
    if (out.smallest_rayleigh_time)
      out.time_step += fmt::format(" = {:.1f} % of the smallest Rayleigh time", 100 * ts.value / *out.smallest_rayleigh_time);
  } else if (out.smallest_rayleigh_time) {
    out.time_step_used = ts.value * *out.smallest_rayleigh_time;
    out.time_step = fmt::format("{:.4g} % of the smallest Rayleigh time = {:.4g} s", 100 * ts.value, *out.time_step_used);
  } else {
    out.time_step = fmt::format("{:.4g} % of the Rayleigh time (no particle types: undefined)", 100 * ts.value);
  }

  // Which materials can touch: particle materials with each other and with geometry materials.
  std::vector<bool> particle_mat(deck.materials.size(), false), geometry_mat(deck.materials.size(), false);
  for (std::size_t mi = 0; mi < deck.materials.size(); ++mi) {
    for (const auto& t : deck.particle_types)
      if (t.material == deck.materials[mi].name) particle_mat[mi] = true;
    for (const auto& g : deck.geometries)
      if (g.material == deck.materials[mi].name) geometry_mat[mi] = true;
  }
  for (std::size_t x = 0; x < deck.materials.size(); ++x)
    for (std::size_t y = x; y < deck.materials.size(); ++y) {
      InteractionSummary is;
      is.a = deck.materials[x].name;
      is.b = deck.materials[y].name;
      is.needed = (particle_mat[x] && particle_mat[y]) || (particle_mat[x] && geometry_mat[y]) ||
                  (geometry_mat[x] && particle_mat[y]);
      if (const auto* i = deck.interaction(is.a, is.b)) {
        is.defined = true;
        is.restitution = i->restitution;
        is.static_friction = i->static_friction;
        is.rolling_friction = i->rolling_friction;
      }
      if (is.needed && !is.defined) ++out.missing_interactions;
      out.interactions.push_back(is);
    }

  for (const auto& f : deck.factories) {
    FactorySummary fs;
    fs.type = f.type;
    std::size_t ti = 0;
    while (ti < deck.particle_types.size() && deck.particle_types[ti].name != f.type) ++ti;
    if (f.count) {
      fs.basis = "count";
      fs.target = static_cast<double>(*f.count);
      fs.expected_count = fs.target;
    } else {
      fs.basis = "mass";
      fs.target = f.mass.value_or(0);
      const double m = ti < mean_mass.size() ? mean_mass[ti] : 0;
      fs.expected_count = m > 0 ? std::ceil(fs.target / m) : 0;
    }
    out.factories.push_back(fs);
  }
  return out;
}

std::string DeckSummary::text() const {
  std::string s;
  auto line = [&](const std::string& l) { s += l + "\n"; };
  line(fmt::format("deck '{}'{}", name, file.empty() ? "" : " (" + file + ")"));
  line("");
  line("materials");
  line(fmt::format("  {:<14} {:<9} {:>7} {:>11} {:>11} {:>9} {:>12}", "name", "type", "poisson", "G [MPa]", "E [MPa]",
                   "rho", "Rayleigh [s]"));
  for (const auto& m : materials)
    line(fmt::format("  {:<14} {:<9} {:>7.4g} {:>11.5g} {:>11.5g} {:>9.5g} {:>12}", m.name, m.type, m.poisson,
                     m.shear_modulus / 1e6, m.youngs_modulus / 1e6, m.density,
                     m.rayleigh_time ? fmt::format("{:.4g}", *m.rayleigh_time) : "-"));
  line("");
  line("interactions (every unordered pair; '!' marks a needed pair the deck does not define)");
  line(fmt::format("  {:<14} {:<14} {:>11} {:>8} {:>8}", "a", "b", "restitution", "mu_s", "mu_r"));
  for (const auto& i : interactions) {
    if (i.defined)
      line(fmt::format("  {:<14} {:<14} {:>11.4g} {:>8.4g} {:>8.4g}{}", i.a, i.b, i.restitution, i.static_friction,
                       i.rolling_friction, i.needed ? "" : "   (not needed)"));
    else
      line(fmt::format("{} {:<14} {:<14} {:>11} {:>8} {:>8}   {}", i.needed ? "!" : " ", i.a, i.b, "-", "-", "-",
                       i.needed ? "MISSING" : "(not needed)"));
  }
  line("");
  line("physics");
  auto join = [](const std::vector<std::string>& v) {
    std::string r;
    for (const auto& x : v) r += (r.empty() ? "" : "; ") + x;
    return r.empty() ? std::string("(none)") : r;
  };
  line("  particle-particle: " + join(particle_particle));
  line("  particle-geometry: " + join(particle_geometry));
  line("");
  line("particle types (scale 1)");
  for (const auto& t : particle_types) {
    line(fmt::format("  {} ({}, {} sphere{}, mass properties {})", t.name, t.material, t.spheres,
                     t.spheres == 1 ? "" : "s", t.mass_properties_given ? "given" : "computed from the union"));
    line(fmt::format("    mass {:.5g} g, volume {:.5g} mm3, equivalent diameter {:.4g} mm, sphericity {:.3f}",
                     t.mass * 1e3, t.volume * 1e9, t.equivalent_diameter * 1e3, t.sphericity));
    line(fmt::format("    principal inertia {:.4g} {:.4g} {:.4g} kg m2", t.principal_inertia[0], t.principal_inertia[1],
                     t.principal_inertia[2]));
    line(fmt::format("    extent along principal axes {:.4g} x {:.4g} x {:.4g} mm", t.extent[0] * 1e3, t.extent[1] * 1e3,
                     t.extent[2] * 1e3));
    line(fmt::format("    size: {} (scales {:.4g} to {:.4g})", t.size_distribution, t.smallest_scale,
                     t.largest_scale));
  }
  line("");
  line("time step");
  if (smallest_rayleigh_time)
    line(fmt::format("  smallest Rayleigh time {:.4g} s; recommended step (20 %) {:.4g} s", *smallest_rayleigh_time,
                     *recommended_time_step));
  line("  deck: " + time_step);
  if (!factories.empty() || explicit_particles > 0) {
    line("");
    line(fmt::format("particles: {} explicit", explicit_particles));
    for (const auto& f : factories)
      line(fmt::format("  factory of {}: {} -> {} particles", f.type,
                       f.basis == "count" ? fmt::format("{:.0f} particles", f.target)
                                          : fmt::format("{:.4g} g", f.target * 1e3),
                       f.expected_count));
  }
  line(fmt::format("geometries: {}", geometries));
  line("");
  line(missing_interactions == 0 ? "ok: every needed interaction is defined"
                                 : fmt::format("{} needed interaction(s) missing", missing_interactions));
  if (diagnostics.warning_count() > 0) line(fmt::format("{} warning(s) (see stderr)", diagnostics.warning_count()));
  return s;
}

std::string DeckSummary::json() const {
  using nlohmann::ordered_json;
  auto opt = [](const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(nullptr); };
  auto vec = [](const io::Vec3& v) { return ordered_json::array({v[0], v[1], v[2]}); };
  ordered_json j{{"name", name}, {"file", file}};
  ordered_json mats = ordered_json::array();
  for (const auto& m : materials)
    mats.push_back({{"name", m.name}, {"type", m.type}, {"poisson", m.poisson}, {"shear_modulus", m.shear_modulus},
                    {"youngs_modulus", m.youngs_modulus}, {"density", m.density},
                    {"rayleigh_time", opt(m.rayleigh_time)}, {"smallest_radius", m.smallest_radius}});
  j["materials"] = mats;
  ordered_json inter = ordered_json::array();
  for (const auto& i : interactions) {
    ordered_json ji{{"a", i.a}, {"b", i.b}, {"defined", i.defined}, {"needed", i.needed}};
    if (i.defined) {
      ji["restitution"] = i.restitution;
      ji["static_friction"] = i.static_friction;
      ji["rolling_friction"] = i.rolling_friction;
    }
    inter.push_back(ji);
  }
  j["interactions"] = inter;
  j["missing_interactions"] = missing_interactions;
  j["physics"] = {{"particle_particle", particle_particle}, {"particle_geometry", particle_geometry}};
  ordered_json types = ordered_json::array();
  for (const auto& t : particle_types)
    types.push_back({{"name", t.name}, {"material", t.material}, {"spheres", t.spheres},
                     {"mass_properties_given", t.mass_properties_given}, {"mass", t.mass}, {"volume", t.volume},
                     {"principal_inertia", vec(t.principal_inertia)}, {"centre_of_mass", vec(t.centre_of_mass)},
                     {"extent", vec(t.extent)}, {"equivalent_diameter", t.equivalent_diameter},
                     {"sphericity", t.sphericity}, {"size_distribution", t.size_distribution},
                     {"smallest_scale", t.smallest_scale}, {"largest_scale", t.largest_scale}});
  j["particle_types"] = types;
  j["time_step"] = {{"smallest_rayleigh_time", opt(smallest_rayleigh_time)},
                    {"recommended", opt(recommended_time_step)},
                    {"deck", time_step},
                    {"used", opt(time_step_used)}};
  ordered_json facts = ordered_json::array();
  for (const auto& f : factories)
    facts.push_back({{"type", f.type}, {"basis", f.basis}, {"target", f.target}, {"expected_count", f.expected_count}});
  j["explicit_particles"] = explicit_particles;
  j["factories"] = facts;
  j["geometries"] = geometries;
  ordered_json warns = ordered_json::array();
  for (const auto& d : diagnostics.items) warns.push_back(d.format());
  j["warnings"] = warns;
  return j.dump(2) + "\n";
}

}  // namespace demcal::calib
