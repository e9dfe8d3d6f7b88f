// The model catalogue (model_catalog.hpp): one row per physics model a deck may name.
// Formulas and their sources: ../shared/reference/edem-contact-models.md.
#include "demcal/io/model_catalog.hpp"

#include <limits>
#include <stdexcept>

namespace demcal::io {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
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
