// The model catalogue (model_catalog.hpp): one row per physics model a deck may name.
// Formulas and their sources: docs/contact-laws.md.
#include "demcal/io/model_catalog.hpp"

#include <limits>
#include <stdexcept>

namespace demcal::io {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// The largest double below 1: the inclusive bound of a range [0, 1) (kinetic-friction reduction).
constexpr double kBelowOne = 1.0 - 0x1p-53;
}  // namespace

const std::vector<ModelSpec>& model_catalog() {
  static const std::vector<ModelSpec> catalog = {
      {"hertz-mindlin", {}, "", {}, {},
       "Hertz normal force with Mindlin-Deresiewicz tangential force and EDEM's damping"},
      {"jkr", {}, "", {},
       {{"surface_energy", Dimension::surface_energy, 0.0, 0.0, kInf, "",
         "JKR surface energy of the pair (J/m^2)"}},
       "Johnson-Kendall-Roberts cohesion (EDEM's Hertz-Mindlin with JKR)"},
      {"rolling-friction", {"standard", "rvd", "type-c"}, "standard",
       {{"damping", Dimension::dimensionless, 0.3, 0.0, 1.0, "type-c",
         "viscous damping ratio of the elastic-plastic spring-dashpot (type C) rolling model"}},
       {},
       "Rolling resistance: constant directional torque (standard), relative-velocity dependent "
       "(rvd) or elastic-plastic spring-dashpot (type-c)"},
      // viscoelastic-damping, kinetic-friction, viscous-rolling: docs/contact-laws.md. A pair's
      // value is its row's, else the model-wide attribute, else 0 (= the base model); so the
      // per-pair values are optional (a row without one takes the model-wide value too).
      {"viscoelastic-damping", {"kuwabara-kono"}, "kuwabara-kono",
       {{"time", Dimension::time, 0.0, 0.0, kInf, "",
         "dissipative time A of pairs without a row (s; 0 = EDEM's damping alone)"}},
       {{"time", Dimension::time, 0.0, 0.0, kInf, "",
         "Kuwabara-Kono dissipative time A of the pair (s; 0 = EDEM's damping alone)", true}},
       "Velocity-dependent restitution: F_d = -2 A E* sqrt(R* d) v_n added to EDEM's damping "
       "(Kuwabara-Kono 1987, Brilliantov et al. 1996)"},
      {"kinetic-friction", {}, "",
       {{"reduction", Dimension::dimensionless, 0.0, 0.0, kBelowOne, "",
         "friction reduction r of pairs without a row (mu_k = (1 - r) mu_s; 0 = none)"}},
       {{"reduction", Dimension::dimensionless, 0.0, 0.0, kBelowOne, "",
         "the pair's friction reduction r while sliding, mu_k = (1 - r) mu_s, 0 <= r < 1", true}},
       "Kinetic friction: the Coulomb limit is (1 - r) mu_s while a contact slides, mu_s when it "
       "sticks"},
      {"viscous-rolling", {}, "",
       {{"time", Dimension::time, 0.0, 0.0, kInf, "",
         "viscous rolling time t_v of pairs without a row (s; 0 = none)"}},
       {{"time", Dimension::time, 0.0, 0.0, kInf, "",
         "the pair's viscous rolling time t_v (s; 0 = none)", true}},
       "Viscous rolling resistance M = -F_n t_v R* w_rel (tangential part), added to the rolling "
       "friction model"},
      // squeeze-film and air-drag: docs/contact-laws.md. A pair's viscosity / film_thickness is
      // its row's, else the model-wide attribute, else the default (viscosity 0 = no film).
      {"squeeze-film", {}, "",
       {{"viscosity", Dimension::viscosity, 0.0, 0.0, kInf, "",
         "film viscosity of pairs without a row (Pa s; 0 = no film)"},
        {"film_thickness", Dimension::length, 2e-4, 1e-9, kInf, "",
         "surface gap below which the film acts, for pairs without their own (m)"},
        {"min_gap", Dimension::length, 1e-6, 1e-9, kInf, "",
         "smallest gap in the lubrication force; the gap used while the surfaces overlap (m)"},
        {"surface_tension", Dimension::surface_energy, 0.0, 0.0, kInf, "",
         "surface tension of the liquid of pairs without a row: capillary pull 2 pi gamma R* (N/m = J/m2)"}},
       {{"viscosity", Dimension::viscosity, 0.0, 0.0, kInf, "",
         "viscosity of the pair's liquid film (Pa s; 0 = no film)", true},
        {"film_thickness", Dimension::length, 0.0, 1e-9, kInf, "",
         "surface gap below which the pair's film acts (m)", true},
        {"surface_tension", Dimension::surface_energy, 0.0, 0.0, kInf, "",
         "surface tension of the pair's liquid: capillary pull 2 pi gamma R* (N/m = J/m2)", true}},
       "Squeeze-film lubrication of a liquid layer: F = -6 pi mu R*^2 v_n / max(h, min_gap) "
       "while the gap h < film_thickness (Reynolds)"},
      {"air-drag", {}, "",
       {{"fluid_density", Dimension::density, 0.0, 0.0, kInf, "",
         "density of the surrounding fluid (kg/m^3; 0 = no drag, no buoyancy)"},
        {"viscosity", Dimension::viscosity, 1.81e-5, 0.0, kInf, "",
         "dynamic viscosity of the fluid (Pa s; air at 20 C)"},
        {"buoyancy", Dimension::dimensionless, 0.0, 0.0, 1.0, "",
         "1 = add the buoyancy -rho_f V g, 0 = drag only"},
        {"drag_scale", Dimension::dimensionless, 1.0, 0.0, kInf, "",
         "factor on the drag coefficient (shape correction)"}},
       {},
       "Fluid drag F = -1/2 rho_f Cd(Re) A |v| v (Schiller-Naumann) on the volume-equivalent "
       "sphere, optional buoyancy",
       ModelChain::body_force},
  };
  return catalog;
}

const ModelSpec* find_model_spec(std::string_view name) {
  for (const auto& m : model_catalog())
    if (m.name == name) return &m;
  return nullptr;
}

std::string known_model_names() {
  std::string s;
  for (const auto& m : model_catalog()) {
    if (!s.empty()) s += ", ";
    s += m.name;
  }
  return s;
}

double model_param(const Model& model, std::string_view param) {
  const ModelSpec* spec = find_model_spec(model.name);
  if (spec == nullptr) throw std::out_of_range("unknown physics model '" + model.name + "'");
  for (const auto& p : spec->params) {
    if (p.name != param) continue;
    const auto it = model.params.find(std::string(param));
    return it != model.params.end() ? it->second : p.default_value;
  }
  throw std::out_of_range("model '" + model.name + "' has no parameter '" + std::string(param) + "'");
}

std::string model_type(const Model& model) {
  if (!model.type.empty()) return model.type;
  const ModelSpec* spec = find_model_spec(model.name);
  return spec ? std::string(spec->default_type) : std::string();
}

}  // namespace demcal::io
