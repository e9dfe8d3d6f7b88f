// The catalogue rows. Probe values are plausible magnitudes for food pieces of a few millimetres
// (docs/diagnosis.md says where each comes from); bounds keep the fit physical.
#include "diagnose/catalogue.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "demcal/io/mass_properties.hpp"

namespace demcal::calib::diagnose_detail {
namespace {

/// Material of the experiment's particle (the first blend component for a blend).
std::string particle_material(const io::Experiment& e) {
  const std::string type = !e.particle.empty()         ? e.particle
                           : !e.blend_components.empty() ? e.blend_components.front().type
                                                         : std::string{};
  const io::ParticleType* t = e.deck.particle_type(type);
  if (!t) throw std::invalid_argument(fmt::format("{}: particle type '{}' is not in the deck", e.file.string(), type));
  return t->material;
}

/// The contact pair the test is about: particle on board, or particle on particle for a pile.
std::string pair_of(const io::Experiment& e) {
  const std::string m = particle_material(e);
  return e.kind == "repose" ? m + ":" + m : m + ":" + e.surface;
}

/// The JKR surface energy whose pull-off force 3/2 pi gamma R* between two of the experiment's
/// pieces equals one piece's weight, J/m2 (R* half the piece's largest sphere's contact radius).
double weight_energy(const io::Experiment& e) {
  const std::string type = !e.particle.empty() ? e.particle : e.blend_components.front().type;
  const io::ParticleType& t = *e.deck.particle_type(type);
  const double mass = io::effective_mass_properties(t, e.deck.material(t.material)->density).mass;
  double r = 0;
  for (const auto& s : t.spheres) r = std::max(r, s.contact_radius > 0 ? s.contact_radius : s.radius);
  const double g = std::sqrt(e.deck.simulation.gravity[0] * e.deck.simulation.gravity[0] +
                             e.deck.simulation.gravity[1] * e.deck.simulation.gravity[1] +
                             e.deck.simulation.gravity[2] * e.deck.simulation.gravity[2]);
  return mass * (g > 0 ? g : 9.81) / (1.5 * std::numbers::pi * 0.5 * r);
}

bool deck_has_jkr_row(const io::Experiment& e, const std::string& a, const std::string& b) {
  for (const auto* chain : {&e.deck.physics.particle_particle, &e.deck.physics.particle_geometry})
    if (const io::Model* m = chain->find("jkr"))
      if (m->pair(a, b)) return true;
  return false;
}

struct Row {
  const char* name;
  std::set<std::string> kinds;
  std::vector<FreeParameter> (*parameters)(const std::string& pair);
};

const Row kCatalogue[] = {
    {"air-drag",
     {"drop", "drop-series", "rolling"},
     [](const std::string&) {
       return std::vector<FreeParameter>{
           {"physics:body-forces:air-drag:fluid_density", "kg/m3", 0.01, 100.0, true, {0.3, 1.2, 5.0}, {}}};
     }},
    {"liquid-bridge",
     {"drop", "drop-series", "sliding", "rolling"},
     [](const std::string& pair) {
       // Inside contact the film force is 6 pi mu R^2 v / min_gap: the viscosity and the smallest gap
       // the sauce keeps are both free (their ratio sets the loss in contact, the viscosity alone the
       // drag while the gap opens up to the film thickness, where the bridge breaks). The law's
       // capillary pull is left at 0: with it, the bridge would contain a dry adhesion of constant
       // pull, and every sticky piece would be called sauced.
       const std::string chain = "physics:particle-geometry:squeeze-film:";
       return std::vector<FreeParameter>{
           {"squeeze-film:" + pair + ":viscosity", "Pa s", 1e-4, 1e3, true, {0.003, 0.03, 0.3, 3.0}, {}},
           {chain + "min_gap", "m", 1e-6, 2e-3, true, {3e-5, 1e-4, 3e-4, 1e-3}, {}},
           {"squeeze-film:" + pair + ":film_thickness", "m", 2e-5, 1e-2, true, {3e-4, 2e-3}, {}}};
     }},
    {"velocity-dependent-restitution",
     {"drop", "drop-series"},
     [](const std::string& pair) {
       return std::vector<FreeParameter>{
           {"viscoelastic-damping:" + pair + ":time", "s", 1e-8, 1e-2, true, {1e-7, 1e-6, 1e-5, 1e-4, 1e-3}, {}}};
     }},
    {"adhesion",
     {"drop", "drop-series", "sliding", "rolling", "repose"},
     [](const std::string& pair) {
       return std::vector<FreeParameter>{
           {"jkr:" + pair + ":surface_energy", "J/m2", 1e-3, 50.0, true, {0.02, 0.1, 0.5, 2.0}, {}}};
     }},
    {"viscous-rolling-resistance",
     {"rolling", "repose"},
     [](const std::string& pair) {
       return std::vector<FreeParameter>{
           {"viscous-rolling:" + pair + ":time", "s", 1e-6, 1.0, true, {1e-5, 1e-4, 1e-3, 1e-2}, {}}};
     }},
    {"kinetic-friction",
     {"sliding", "repose"},
     [](const std::string& pair) {
       return std::vector<FreeParameter>{
           {"kinetic-friction:" + pair + ":reduction", "", 0.0, 0.95, false, {0.1, 0.3, 0.6}, {}}};
     }},
};

}  // namespace

std::vector<std::string> effect_names() {
  std::vector<std::string> out;
  for (const auto& r : kCatalogue) out.push_back(r.name);
  return out;
}

std::vector<FreeParameter> base_parameters(const io::Experiment& e) {
  const std::string pair = pair_of(e);
  if (e.kind == "drop" || e.kind == "drop-series")
    return {{"interaction:" + pair + ":restitution", "", 0.02, 1.0, false, {}, {}}};
  if (e.kind == "sliding") return {{"interaction:" + pair + ":static_friction", "", 0.01, 3.0, false, {}, {}}};
  if (e.kind == "rolling") return {{"interaction:" + pair + ":rolling_friction", "", 0.0, 1.0, false, {}, {}}};
  // A pile is fitted on a grid (sim_fit.hpp): these are its values, spanning what food piles take.
  const std::string m = particle_material(e);
  if (deck_has_jkr_row(e, m, m))
    return {{"jkr:" + pair + ":surface_energy", "J/m2", 0.0, 20.0, false, {0.05, 0.2, 0.5, 1.0, 2.0, 5.0}, {}}};
  return {{"interaction:" + pair + ":rolling_friction", "", 0.0, 1.0, false, {0.02, 0.05, 0.1, 0.2, 0.4, 0.8}, {}}};
}

std::vector<Effect> applicable_effects(const io::Experiment& e, const std::vector<std::string>& only) {
  for (const auto& name : only)
    if (std::none_of(std::begin(kCatalogue), std::end(kCatalogue), [&](const Row& r) { return name == r.name; }))
      throw std::invalid_argument(fmt::format("unknown effect '{}'; the catalogue has: {}", name,
                                              fmt::join(effect_names(), ", ")));
  const std::string pair = pair_of(e);
  const std::vector<FreeParameter> base = base_parameters(e);
  std::vector<Effect> out;
  for (const auto& r : kCatalogue) {
    if (!r.kinds.count(e.kind)) continue;
    if (!only.empty() && std::find(only.begin(), only.end(), r.name) == only.end()) continue;
    Effect eff{r.name, r.parameters(pair), {}};
    // Real air lifts what it drags: buoyancy comes with the drag (it is the same fluid density).
    if (eff.name == std::string("air-drag")) eff.settings.push_back({"physics:body-forces:air-drag:buoyancy", 1.0});
    // Sticky pieces in a pile stick to each other and to the plate they stand on, alike; and what
    // matters in a pile is the pull-off force against the piece's weight (a cohesive Bond number),
    // so the probes are the energies that pull off a tenth, half and twice the weight.
    if (eff.name == std::string("adhesion") && e.kind == "repose") {
      eff.parameters.front().tied.push_back("jkr:" + particle_material(e) + ":" + e.surface + ":surface_energy");
      eff.parameters.front().probes.clear();
      for (double bond : {0.1, 0.5, 2.0}) eff.parameters.front().probes.push_back(bond * weight_energy(e));
    }
    // A pile fitted by its surface energy already has adhesion among its base parameters.
    if (std::any_of(base.begin(), base.end(), [&](const FreeParameter& b) { return b.path == eff.parameters.front().path; }))
      continue;
    out.push_back(std::move(eff));
  }
  return out;
}

}  // namespace demcal::calib::diagnose_detail
