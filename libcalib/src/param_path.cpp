// Parameters by path (see param_path.hpp for the syntax).
#include "demcal/calib/param_path.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

#include <fmt/core.h>

#include "demcal/io/model_catalog.hpp"

namespace demcal::calib {
namespace {

using io::Deck;
using io::Dimension;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts;
}

/// Edit distance, letters compared without case (PMMA and Pmma are one slip, not four).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      const std::size_t next = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = row[j];
      row[j] = next;
    }
  }
  return row[b.size()];
}

/// The deck's paths nearest `path`, closest first (ties in the deck's order), at most `n`.
std::vector<std::string> nearest_parameters(const Deck& deck, const std::string& path, std::size_t n) {
  std::vector<std::pair<std::size_t, std::string>> ranked;
  for (const auto& p : list_parameters(deck)) ranked.emplace_back(edit_distance(path, p), p);
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (std::size_t i = 0; i < ranked.size() && i < n; ++i) out.push_back(ranked[i].second);
  return out;
}

/// The deck has some 200 parameters: the few nearest the typo, and where to find the rest.
[[noreturn]] void unknown(const Deck& deck, const std::string& path, const std::string& why) {
  std::ostringstream msg;
  msg << "unknown parameter '" << path << "': " << why << "; the nearest of this deck's "
      << list_parameters(deck).size() << " parameters (every one: demcal check DECK --parameters):";
  for (const auto& p : nearest_parameters(deck, path, 5)) msg << "\n  " << p;
  throw ParameterPathError(msg.str());
}

bool is_equipment(const Deck& deck, const std::string& name) {
  const auto* m = deck.material(name);
  return m && m->type == io::MaterialType::equipment;
}

// The chain a per-pair model parameter lives in: particle-geometry when a board or funnel material
// takes part, particle-particle otherwise (EDEM keeps the two chains apart the same way).
const io::PhysicsChain& chain_for_pair(const Deck& deck, const std::string& a, const std::string& b) {
  return is_equipment(deck, a) || is_equipment(deck, b) ? deck.physics.particle_geometry
                                                         : deck.physics.particle_particle;
}
io::PhysicsChain& chain_for_pair(Deck& deck, const std::string& a, const std::string& b) {
  return is_equipment(deck, a) || is_equipment(deck, b) ? deck.physics.particle_geometry
                                                         : deck.physics.particle_particle;
}

const io::PhysicsChain* chain_by_name(const Deck& deck, const std::string& name) {
  if (name == "particle-particle") return &deck.physics.particle_particle;
  if (name == "particle-geometry") return &deck.physics.particle_geometry;
  if (name == "body-forces") return &deck.physics.body_forces;
  return nullptr;
}
io::PhysicsChain* chain_by_name(Deck& deck, const std::string& name) {
  return const_cast<io::PhysicsChain*>(chain_by_name(static_cast<const Deck&>(deck), name));
}

// Models a path may add to a chain that lacks them: every catalogue model that belongs in the
// chain, except the base models a deck chooses itself (their mere presence changes the physics:
// hertz-mindlin is the normal force, rolling-friction switches on the interactions' rolling
// friction). The others are the base model while their parameters are 0 (the diagnosis' laws,
// jkr), so adding one by path switches an effect on only through the value set.
bool addable(const io::ModelSpec& spec, bool body_forces_chain) {
  if (spec.chain != (body_forces_chain ? io::ModelChain::body_force : io::ModelChain::contact)) return false;
  return spec.name != "hertz-mindlin" && spec.name != "rolling-friction";
}

// The chain's model `name`, appended (with the catalogue's name, no type, no values) when absent.
io::Model& find_or_add(io::PhysicsChain& chain, const std::string& name) {
  if (io::Model* m = chain.find(name)) return *m;
  chain.models.push_back(io::Model{std::string(io::find_model_spec(name)->name), "", {}, {}, {}});
  return chain.models.back();
}

// What a pair parameter reads as when the pair's row (or the whole model) does not give it: an
// optional one takes the model-wide parameter of its name (the deck's, else its default), a
// required one is 0 (= no row = the base model).
double pair_fallback(const io::Model* model, const io::ModelSpec& spec, const io::ModelParamSpec& ps) {
  if (!ps.optional) return 0.0;
  for (const auto& wide : spec.params)
    if (wide.name == ps.name) {
      if (model)
        if (const auto it = model->params.find(std::string(ps.name)); it != model->params.end())
          return it->second;
      return wide.default_value;
    }
  return 0.0;
}

const io::ModelParamSpec* find_param(const std::vector<io::ModelParamSpec>& specs, const std::string& name) {
  for (const auto& s : specs)
    if (s.name == name) return &s;
  return nullptr;
}

struct FieldSpec {
  const char* name;
  Dimension dimension;
  double min, max;
  bool min_open;         // value must be > min rather than >=
  bool max_open = false;  // value must be < max rather than <= (Poisson < 0.5, as the deck reader says)
};

constexpr double inf = std::numeric_limits<double>::infinity();

const FieldSpec material_fields[] = {
    {"poisson", Dimension::dimensionless, 0.0, 0.5, false, true},
    {"shear_modulus", Dimension::pressure, 0.0, inf, true},
    {"youngs_modulus", Dimension::pressure, 0.0, inf, true},
    {"density", Dimension::density, 0.0, inf, true},
    {"work_function", Dimension::energy, 0.0, inf, false},
};
const FieldSpec interaction_fields[] = {
    {"restitution", Dimension::dimensionless, 0.0, 1.0, true},
    {"static_friction", Dimension::dimensionless, 0.0, inf, false},
    {"rolling_friction", Dimension::dimensionless, 0.0, inf, false},
};
const FieldSpec type_fields[] = {
    {"size_mean", Dimension::dimensionless, 0.0, inf, true},
    {"size_std", Dimension::dimensionless, 0.0, inf, false},
    {"size_min", Dimension::dimensionless, 0.0, inf, false},
    {"size_max", Dimension::dimensionless, 0.0, inf, true},
};
const FieldSpec simulation_fields[] = {
    {"duration", Dimension::time, 0.0, inf, true},
    {"save_interval", Dimension::time, 0.0, inf, true},
    {"time_step", Dimension::time, 0.0, inf, true},
    {"time_step_fraction", Dimension::fraction, 0.0, 1.0, true},
};

template <std::size_t N>
const FieldSpec* find_field(const FieldSpec (&fields)[N], const std::string& name) {
  for (const auto& f : fields)
    if (name == f.name) return &f;
  return nullptr;
}

template <std::size_t N>
std::string field_names(const FieldSpec (&fields)[N]) {
  std::string s;
  for (const auto& f : fields) s += (s.empty() ? "" : " | ") + std::string(f.name);
  return s;
}

void check_range(const std::string& path, double v, double min, double max, bool min_open, bool max_open = false) {
  const bool ok = std::isfinite(v) && (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  if (!ok)
    throw std::invalid_argument(fmt::format("{} = {}: expected a finite value {} {}{}", path, v,
                                            min_open ? ">" : ">=", min,
                                            std::isfinite(max) ? fmt::format(" and {} {}", max_open ? "<" : "<=", max) : ""));
}

// Everything get/set need to know about a path, resolved against a deck.
struct Resolved {
  ParameterPath path;
  const FieldSpec* field = nullptr;              // material / interaction / type / simulation
  const io::ModelParamSpec* model_spec = nullptr;  // model_pair / model_param
};

Resolved resolve(const Deck& deck, const std::string& text) {
  Resolved r{parse_parameter_path(text)};
  const auto& p = r.path;
  switch (p.kind) {
    case ParameterPath::Kind::material:
      if (!deck.material(p.a)) unknown(deck, text, fmt::format("no material '{}'", p.a));
      r.field = find_field(material_fields, p.field);
      if (!r.field) unknown(deck, text, "a material's field is " + field_names(material_fields));
      break;
    case ParameterPath::Kind::interaction:
      if (!deck.interaction(p.a, p.b))
        unknown(deck, text, fmt::format("no interaction between '{}' and '{}'", p.a, p.b));
      r.field = find_field(interaction_fields, p.field);
      if (!r.field) unknown(deck, text, "an interaction's field is " + field_names(interaction_fields));
      break;
    case ParameterPath::Kind::model_pair: {
      if (!deck.material(p.a)) unknown(deck, text, fmt::format("no material '{}'", p.a));
      if (!deck.material(p.b)) unknown(deck, text, fmt::format("no material '{}'", p.b));
      if (is_equipment(deck, p.a) && is_equipment(deck, p.b))
        unknown(deck, text, "two equipment materials never touch in a simulation");
      const auto* spec = io::find_model_spec(p.model);
      if (!spec) unknown(deck, text, "no model '" + p.model + "' (known: " + io::known_model_names() + ")");
      const auto& chain = chain_for_pair(deck, p.a, p.b);
      if (!chain.find(p.model) && !addable(*spec, false))  // an absent addable model reads as base
        unknown(deck, text, fmt::format("the {} chain has no model '{}'",
                                        &chain == &deck.physics.particle_particle ? "particle-particle"
                                                                                  : "particle-geometry",
                                        p.model));
      r.model_spec = find_param(spec->pair_params, p.field);
      if (!r.model_spec) unknown(deck, text, fmt::format("model '{}' has no per-pair parameter '{}'", p.model, p.field));
      break;
    }
    case ParameterPath::Kind::model_param: {
      const auto* chain = chain_by_name(deck, p.chain);
      if (!chain) unknown(deck, text, "chain is particle-particle, particle-geometry or body-forces");
      const auto* spec = io::find_model_spec(p.model);
      if (!chain->find(p.model) && !(spec && addable(*spec, p.chain == "body-forces")))
        unknown(deck, text, fmt::format("the {} chain has no model '{}'", p.chain, p.model));
      r.model_spec = spec ? find_param(spec->params, p.field) : nullptr;
      if (!r.model_spec) unknown(deck, text, fmt::format("model '{}' has no parameter '{}'", p.model, p.field));
      break;
    }
    case ParameterPath::Kind::particle_type:
      if (!deck.particle_type(p.a)) unknown(deck, text, fmt::format("no particle type '{}'", p.a));
      r.field = find_field(type_fields, p.field);
      if (!r.field) unknown(deck, text, "a particle type's field is " + field_names(type_fields));
      break;
    case ParameterPath::Kind::simulation:
      r.field = find_field(simulation_fields, p.field);
      if (!r.field) unknown(deck, text, "a simulation field is " + field_names(simulation_fields));
      break;
  }
  return r;
}

}  // namespace

bool same_parameter(const std::string& x, const std::string& y) {
  if (x == y) return true;
  try {
    const ParameterPath p = parse_parameter_path(x), q = parse_parameter_path(y);
    const bool pair = p.kind == ParameterPath::Kind::interaction || p.kind == ParameterPath::Kind::model_pair;
    return pair && p.kind == q.kind && p.model == q.model && p.field == q.field && p.a == q.b && p.b == q.a;
  } catch (const ParameterPathError&) {
    return false;
  }
}

ParameterPath parse_parameter_path(const std::string& text) {
  const auto parts = split(text, ':');
  for (const auto& part : parts)
    if (part.empty())
      throw ParameterPathError("malformed parameter path '" + text +
                               "': empty name between ':' (e.g. interaction:Chicken:PMMA:static_friction)");
  ParameterPath p;
  p.text = text;
  const auto& head = parts[0];
  const auto n = parts.size();
  if (head == "material" && n == 3) {
    p.kind = ParameterPath::Kind::material;
    p.a = parts[1];
    p.field = parts[2];
  } else if (head == "interaction" && n == 4) {
    p.kind = ParameterPath::Kind::interaction;
    p.a = parts[1];
    p.b = parts[2];
    p.field = parts[3];
  } else if (head == "physics" && n == 4) {
    p.kind = ParameterPath::Kind::model_param;
    p.chain = parts[1];
    p.model = parts[2];
    p.field = parts[3];
  } else if (head == "particle-type" && n == 3) {
    p.kind = ParameterPath::Kind::particle_type;
    p.a = parts[1];
    p.field = parts[2];
  } else if (head == "simulation" && n == 2) {
    p.kind = ParameterPath::Kind::simulation;
    p.field = parts[1];
  } else if (n == 4 && head != "material" && head != "interaction" && head != "particle-type" &&
             head != "simulation") {
    p.kind = ParameterPath::Kind::model_pair;
    p.model = head;
    p.a = parts[1];
    p.b = parts[2];
    p.field = parts[3];
  } else {
    throw ParameterPathError(
        "malformed parameter path '" + text +
        "': expected material:NAME:FIELD, interaction:A:B:FIELD, MODEL:A:B:PARAM, "
        "physics:CHAIN:MODEL:PARAM, particle-type:NAME:FIELD or simulation:FIELD");
  }
  return p;
}

Dimension parameter_dimension(const Deck& deck, const std::string& path) {
  const auto r = resolve(deck, path);
  return r.field ? r.field->dimension : r.model_spec->dimension;
}

double get_parameter(const Deck& deck, const std::string& text) {
  const auto r = resolve(deck, text);
  const auto& p = r.path;
  const std::string f = p.field;
  switch (p.kind) {
    case ParameterPath::Kind::material: {
      const auto& m = *deck.material(p.a);
      if (f == "poisson") return m.poisson;
      if (f == "shear_modulus") return m.shear_modulus;
      if (f == "youngs_modulus") return m.youngs_modulus();
      if (f == "density") return m.density;
      return m.work_function;
    }
    case ParameterPath::Kind::interaction: {
      const auto& i = *deck.interaction(p.a, p.b);
      if (f == "restitution") return i.restitution;
      if (f == "static_friction") return i.static_friction;
      return i.rolling_friction;
    }
    case ParameterPath::Kind::model_pair: {
      const io::Model* model = chain_for_pair(deck, p.a, p.b).find(p.model);  // null: absent
      const io::ModelPair* row = model ? model->pair(p.a, p.b) : nullptr;
      if (row)
        if (const auto it = row->values.find(f); it != row->values.end()) return it->second;
      return pair_fallback(model, *io::find_model_spec(p.model), *r.model_spec);
    }
    case ParameterPath::Kind::model_param: {
      const io::Model* model = chain_by_name(deck, p.chain)->find(p.model);
      // An absent model reads as the catalogue's default (what adding it would start from).
      return io::model_param(model ? *model : io::Model{p.model, "", {}, {}, {}}, f);
    }
    case ParameterPath::Kind::particle_type: {
      const auto& s = deck.particle_type(p.a)->size;
      if (f == "size_mean") return s.mean;
      if (f == "size_std") return s.std;
      if (f == "size_min") return s.min;
      return s.max;
    }
    case ParameterPath::Kind::simulation: {
      const auto& s = deck.simulation;
      if (f == "duration") return s.duration;
      if (f == "save_interval") return s.save_interval;
      if (f == "time_step")
        return s.time_step.is_fraction_of_rayleigh ? std::numeric_limits<double>::quiet_NaN() : s.time_step.value;
      return s.time_step.is_fraction_of_rayleigh ? s.time_step.value : std::numeric_limits<double>::quiet_NaN();
    }
  }
  return 0.0;
}

std::optional<std::string> parameter_value_problem(const std::string& text, double v) {
  ParameterPath p;
  try {
    p = parse_parameter_path(text);
  } catch (const ParameterPathError&) {
    return std::nullopt;  // not a path: a plain factor name
  }
  const FieldSpec* field = nullptr;
  const io::ModelParamSpec* model = nullptr;
  switch (p.kind) {
    case ParameterPath::Kind::material: field = find_field(material_fields, p.field); break;
    case ParameterPath::Kind::interaction: field = find_field(interaction_fields, p.field); break;
    case ParameterPath::Kind::particle_type: field = find_field(type_fields, p.field); break;
    case ParameterPath::Kind::simulation: field = find_field(simulation_fields, p.field); break;
    case ParameterPath::Kind::model_pair:
    case ParameterPath::Kind::model_param:
      if (const auto* spec = io::find_model_spec(p.model))
        model = find_param(p.kind == ParameterPath::Kind::model_pair ? spec->pair_params : spec->params, p.field);
      break;
  }
  try {
    if (field) check_range(text, v, field->min, field->max, field->min_open, field->max_open);
    else if (model) check_range(text, v, model->min, model->max, false);
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

void set_parameter(Deck& deck, const std::string& text, double v) {
  const auto r = resolve(deck, text);
  const auto& p = r.path;
  const std::string f = p.field;
  if (r.field) {
    check_range(text, v, r.field->min, r.field->max, r.field->min_open, r.field->max_open);
  } else {
    check_range(text, v, r.model_spec->min, r.model_spec->max, false);
  }
  switch (p.kind) {
    case ParameterPath::Kind::material: {
      auto& m = const_cast<io::Material&>(*deck.material(p.a));
      if (f == "poisson") m.poisson = v;
      else if (f == "shear_modulus") m.shear_modulus = v;
      else if (f == "youngs_modulus") m.shear_modulus = v / (2.0 * (1.0 + m.poisson));
      else if (f == "density") m.density = v;
      else m.work_function = v;
      return;
    }
    case ParameterPath::Kind::interaction: {
      auto& i = *deck.interaction(p.a, p.b);
      if (f == "restitution") i.restitution = v;
      else if (f == "static_friction") i.static_friction = v;
      else i.rolling_friction = v;
      return;
    }
    case ParameterPath::Kind::model_pair: {
      auto& model = find_or_add(chain_for_pair(deck, p.a, p.b), p.model);
      for (auto& row : model.pairs)
        if (row.same_pair(p.a, p.b)) {
          row.values[f] = v;
          return;
        }
      io::ModelPair row;
      row.a = p.a;
      row.b = p.b;
      // A new row needs every required per-pair parameter of the model; the others start at their
      // minimum. Optional ones are left out (the model-wide value applies).
      for (const auto& spec : io::find_model_spec(p.model)->pair_params)
        if (!spec.optional) row.values[std::string(spec.name)] = spec.min;
      row.values[f] = v;
      model.pairs.push_back(row);
      return;
    }
    case ParameterPath::Kind::model_param:
      find_or_add(*chain_by_name(deck, p.chain), p.model).params[f] = v;
      return;
    case ParameterPath::Kind::particle_type: {
      auto& s = const_cast<io::ParticleType&>(*deck.particle_type(p.a)).size;
      if (f == "size_mean") s.mean = v;
      else if (f == "size_std") s.std = v;
      else if (f == "size_min") s.min = v;
      else s.max = v;
      return;
    }
    case ParameterPath::Kind::simulation: {
      auto& s = deck.simulation;
      if (f == "duration") s.duration = v;
      else if (f == "save_interval") s.save_interval = v;
      else if (f == "time_step") s.time_step = {false, v};
      else s.time_step = {true, v};
      return;
    }
  }
}

void set_parameter_text(Deck& deck, const std::string& path, const std::string& value_text) {
  const auto dim = parameter_dimension(deck, path);
  const auto parsed = io::parse_scalar(value_text, dim);
  if (!parsed.value) throw std::invalid_argument(fmt::format("{} = '{}': {}", path, value_text, parsed.error));
  set_parameter(deck, path, *parsed.value);
}

void apply_assignment(Deck& deck, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size())
    throw ParameterPathError("expected PATH=VALUE, e.g. interaction:Chicken:PMMA:static_friction=0.3; found '" +
                             assignment + "'");
  set_parameter_text(deck, assignment.substr(0, eq), assignment.substr(eq + 1));
}

std::vector<std::string> list_parameters(const Deck& deck) {
  std::vector<std::string> out;
  for (const auto& m : deck.materials)
    for (const auto& f : material_fields) out.push_back(fmt::format("material:{}:{}", m.name, f.name));
  for (const auto& i : deck.interactions)
    for (const auto& f : interaction_fields) out.push_back(fmt::format("interaction:{}:{}:{}", i.a, i.b, f.name));
  for (const auto* chain : {&deck.physics.particle_particle, &deck.physics.particle_geometry,
                            &deck.physics.body_forces}) {
    const bool body = chain == &deck.physics.body_forces;
    const std::string chain_name = chain == &deck.physics.particle_particle ? "particle-particle"
                                   : body                                    ? "body-forces"
                                                                             : "particle-geometry";
    // The chain's models, then the catalogue's models a path may add to it (same paths).
    std::vector<const io::ModelSpec*> specs;
    for (const auto& model : chain->models)
      if (const auto* spec = io::find_model_spec(model.name)) specs.push_back(spec);
    for (const auto& spec : io::model_catalog())
      if (!chain->find(std::string(spec.name)) && addable(spec, body)) specs.push_back(&spec);
    for (const io::ModelSpec* spec : specs) {
      for (const auto& ps : spec->params) out.push_back(fmt::format("physics:{}:{}:{}", chain_name, spec->name, ps.name));
      if (spec->pair_params.empty()) continue;
      // Every pair of materials this chain can see: rows that exist and those set_parameter would add.
      for (std::size_t x = 0; x < deck.materials.size(); ++x)
        for (std::size_t y = x; y < deck.materials.size(); ++y) {
          const auto& a = deck.materials[x].name;
          const auto& b = deck.materials[y].name;
          if (&chain_for_pair(deck, a, b) != chain) continue;
          if (is_equipment(deck, a) && is_equipment(deck, b)) continue;
          for (const auto& ps : spec->pair_params) out.push_back(fmt::format("{}:{}:{}:{}", spec->name, a, b, ps.name));
        }
    }
  }
  for (const auto& t : deck.particle_types)
    for (const auto& f : type_fields) out.push_back(fmt::format("particle-type:{}:{}", t.name, f.name));
  for (const auto& f : simulation_fields) out.push_back(fmt::format("simulation:{}", f.name));
  return out;
}

}  // namespace demcal::calib
