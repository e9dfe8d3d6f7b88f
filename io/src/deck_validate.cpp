// Whole-deck checks (deck_xml.hpp: validate_deck): names, references, interaction pairs and the
// model catalogue. Run by the reader after every element was read, and usable on decks built or
// changed in code. Lines come from the items' SourceLine (0 for a deck built in code).
#include <cmath>
#include <map>
#include <set>

#include "deck_xml_internal.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/model_catalog.hpp"
#include "demcal/io/units.hpp"

namespace demcal::io {

namespace {

std::string q(const std::string& s) { return "'" + s + "'"; }

class Validator {
 public:
  Validator(const Deck& deck, std::string file, const detail::SectionLines& lines)
      : deck_(deck), file_(std::move(file)), lines_(lines) {}

  Diagnostics run() {
    names();
    references();
    interactions();
    chain(deck_.physics.particle_particle, "particle-particle");
    chain(deck_.physics.particle_geometry, "particle-geometry");
    chain(deck_.physics.body_forces, "body-forces", ModelChain::body_force);
    missing_pairs();
    return diag_;
  }

 private:
  void error(int line, const char* element, const char* attribute, std::string found, std::string expected) {
    diag_.error(file_, line, element, attribute, std::move(found), std::move(expected));
  }

  bool said_no_materials_ = false;

  /// Duplicate names within one kind of item; the second and later ones are reported.
  template <class Items>
  void unique(const Items& items, const char* element, const char* what) {
    std::map<std::string, int> first;
    for (const auto& it : items) {
      if (it.name.empty()) {
        error(it.source.line, element, "name", "an empty name", std::string("a ") + what + " name");
        continue;
      }
      const auto [pos, inserted] = first.emplace(it.name, it.source.line);
      if (!inserted)
        error(it.source.line, element, "name",
              "a second " + std::string(what) + " named " + q(it.name) +
                  (pos->second > 0 ? " (first at line " + std::to_string(pos->second) + ")" : ""),
              std::string("unique ") + what + " names");
    }
  }

  void names() {
    unique(deck_.materials, "material", "material");
    unique(deck_.particle_types, "particle-type", "particle type");
    // Geometries of every kind share one namespace: rigs and reports refer to them by name.
    std::map<std::string, int> first;
    for (const auto& g : deck_.geometries) {
      const char* el = element(g);
      if (g.name.empty()) {
        error(g.source.line, el, "name", "an empty name", "a geometry name");
        continue;
      }
      const auto [pos, inserted] = first.emplace(g.name, g.source.line);
      if (!inserted)
        error(g.source.line, el, "name",
              "a second geometry named " + q(g.name) +
                  (pos->second > 0 ? " (first at line " + std::to_string(pos->second) + ")" : ""),
              "unique geometry names");
    }
  }

  static const char* element(const Geometry& g) {
    switch (g.kind) {
      case Geometry::Kind::plane: return "plane";
      case Geometry::Kind::box: return "box";
      case Geometry::Kind::cylinder: return "cylinder";
      case Geometry::Kind::mesh: return "mesh";
    }
    return "geometry";
  }

  std::string material_list() const {
    std::string s;
    for (const auto& m : deck_.materials) s += (s.empty() ? "" : ", ") + m.name;
    return s.empty() ? "a material defined in <materials> (none is)" : "one of the materials: " + s;
  }

  void material_ref(int line, const char* element, const char* attribute, const std::string& name) {
    if (deck_.material(name) != nullptr) return;
    // No material at all: <materials> is missing or misspelt, one cause; said once, not at each of
    // the deck's dozens of references.
    if (deck_.materials.empty()) {
      if (!said_no_materials_)
        error(line, element, attribute, "undefined material " + q(name),
              "a material defined in <materials>, but the deck defines none: is <materials> missing or misspelt? "
              "(the other references to a material are not listed)");
      said_no_materials_ = true;
      return;
    }
    error(line, element, attribute, "undefined material " + q(name), material_list());
  }

  void type_ref(int line, const char* element, const std::string& name) {
    if (deck_.particle_type(name) != nullptr) return;
    std::string s;
    for (const auto& t : deck_.particle_types) s += (s.empty() ? "" : ", ") + t.name;
    error(line, element, "type", "undefined particle type " + q(name),
          s.empty() ? "a particle type defined in <particle-types> (none is)" : "one of the particle types: " + s);
  }

  /// demcal extension: follow must name a geometry and needs fixed="true".
  void follow_ref(const ExplicitParticle& p) {
    if (p.follow.empty()) return;
    if (!p.fixed)
      error(p.source.line, "particle", "follow", "follow=" + q(p.follow) + " on a particle that is not fixed",
            "fixed=\"true\" together with follow (only fixed particles follow a geometry)");
    for (const auto& g : deck_.geometries)
      if (g.name == p.follow) return;
    std::string s;
    for (const auto& g : deck_.geometries) s += (s.empty() ? "" : ", ") + g.name;
    error(p.source.line, "particle", "follow", "undefined geometry " + q(p.follow),
          s.empty() ? "a geometry defined in <geometries> (none is)" : "one of the geometries: " + s);
  }

  void references() {
    for (const auto& t : deck_.particle_types) material_ref(t.source.line, "particle-type", "material", t.material);
    for (const auto& g : deck_.geometries) material_ref(g.source.line, element(g), "material", g.material);
    for (const auto& p : deck_.particles) type_ref(p.source.line, "particle", p.type);
    for (const auto& p : deck_.particles) follow_ref(p);
    for (const auto& f : deck_.factories) type_ref(f.source.line, "factory", f.type);
  }

  void interactions() {
    for (std::size_t i = 0; i < deck_.interactions.size(); ++i) {
      const Interaction& x = deck_.interactions[i];
      material_ref(x.source.line, "interaction", "a", x.a);
      if (x.b != x.a) material_ref(x.source.line, "interaction", "b", x.b);
      for (std::size_t j = 0; j < i; ++j) {
        const Interaction& y = deck_.interactions[j];
        if (!y.same_pair(x.a, x.b)) continue;
        error(x.source.line, "interaction", "", "a second interaction for " + q(x.a) + " and " + q(x.b) +
              (y.source.line > 0 ? " (first at line " + std::to_string(y.source.line) + ")" : ""),
              "one <interaction> per unordered material pair");
        break;
      }
    }
  }

  void chain(const PhysicsChain& c, const char* chain_name, ModelChain kind = ModelChain::contact) {
    std::map<std::string, int> seen;
    for (const Model& m : c.models) {
      const int line = m.source.line;
      const ModelSpec* spec = find_model_spec(m.name);
      if (spec == nullptr) {
        error(line, "model", "name", "unknown physics model " + q(m.name) + " in <" + chain_name + ">",
              "one of the known models: " + known_model_names());
        continue;
      }
      if (spec->chain != kind) {  // a body force among contact laws, or the other way round
        error(line, "model", "name", q(m.name) + " in <" + chain_name + ">",
              spec->chain == ModelChain::body_force
                  ? "a contact model here (body forces go in <body-forces>)"
                  : "a body force here (contact models go in <particle-particle> or <particle-geometry>)");
        continue;
      }
      if (!seen.emplace(m.name, line).second)
        error(line, "model", "name", "a second " + q(m.name) + " in <" + chain_name + ">",
              "each model at most once per chain");
      if (!m.type.empty()) {
        bool ok = false;
        std::string list;
        for (auto t : spec->types) {
          ok = ok || t == m.type;
          list += (list.empty() ? "" : " | ") + std::string(t);
        }
        if (!ok)
          error(line, "model", "type", q(m.type) + " for model " + q(m.name),
                list.empty() ? "no type (this model has none)" : "one of " + list);
      }
      const std::string type = model_type(m);
      for (const auto& [name, value] : m.params) {
        const ModelParamSpec* p = nullptr;
        for (const auto& ps : spec->params)
          if (ps.name == name) p = &ps;
        if (p == nullptr) {
          error(line, "model", name.c_str(), "a parameter model " + q(m.name) + " does not have",
                "only the catalogue's parameters");
          continue;
        }
        check_range(line, "model", *p, value);
        // A switch stored as a number: the range [0, 1] alone would let 0.5 through.
        if (m.name == "air-drag" && name == "buoyancy" && value != 0.0 && value != 1.0)
          error(line, "model", "buoyancy", format_number(value), "1 (buoyancy on) or 0 (off)");
        if (!p->used_by.empty() && p->used_by != type)
          diag_.warning(file_, line, "model", name, "a parameter used only by type " + q(std::string(p->used_by)) +
                        " with type " + q(type), "no " + name + " (it is ignored)");
      }
      pairs(m, *spec);
    }
  }

  void check_range(int line, const char* element, const ModelParamSpec& p, double v) {
    if (std::isfinite(v) && v >= p.min && v <= p.max) return;
    std::string range = std::isinf(p.max) ? "a value >= " + format_scalar(p.min, p.dimension)
                                          : "a value in [" + format_number(p.min) + ", " + format_number(p.max) + "]";
    error(line, element, std::string(p.name).c_str(), format_scalar(v, p.dimension), range);
  }

  void pairs(const Model& m, const ModelSpec& spec) {
    for (std::size_t i = 0; i < m.pairs.size(); ++i) {
      const ModelPair& pr = m.pairs[i];
      const int line = pr.source.line;
      if (spec.pair_params.empty()) {
        error(line, "pair", "", "a <pair> in model " + q(m.name), "no <pair> rows (the model has no per-pair parameters)");
        continue;
      }
      material_ref(line, "pair", "a", pr.a);
      if (pr.b != pr.a) material_ref(line, "pair", "b", pr.b);
      for (std::size_t j = 0; j < i; ++j)
        if (m.pairs[j].same_pair(pr.a, pr.b)) {
          error(line, "pair", "", "a second pair " + q(pr.a) + ", " + q(pr.b) + " in model " + q(m.name) +
                (m.pairs[j].source.line > 0 ? " (first at line " + std::to_string(m.pairs[j].source.line) + ")" : ""),
                "one <pair> per unordered material pair");
          break;
        }
      for (const auto& p : spec.pair_params) {
        const auto it = pr.values.find(std::string(p.name));
        if (it == pr.values.end()) {
          if (!p.optional)
            error(line, "pair", std::string(p.name).c_str(), "",
                  "a required attribute (" + std::string(dimension_name(p.dimension)) + ")");
        } else {
          check_range(line, "pair", p, it->second);
        }
      }
      for (const auto& [name, value] : pr.values) {
        bool known = false;
        for (const auto& p : spec.pair_params) known = known || p.name == name;
        if (!known)
          error(line, "pair", name.c_str(), "a parameter model " + q(m.name) + " does not have",
                "only the catalogue's per-pair parameters");
      }
    }
  }

  /// Every two materials that can touch need an <interaction>: particle with particle (a
  /// material with itself too), and particle with geometry. EDEM refuses to run without them, and
  /// silently using defaults would hide a forgotten calibration value.
  void missing_pairs() {
    std::vector<std::string> particle_materials, geometry_materials;
    auto add = [](std::vector<std::string>& v, const std::string& m) {
      for (const auto& x : v)
        if (x == m) return;
      v.push_back(m);
    };
    for (const auto& t : deck_.particle_types)
      if (deck_.material(t.material)) add(particle_materials, t.material);
    for (const auto& g : deck_.geometries)
      if (deck_.material(g.material)) add(geometry_materials, g.material);
    const int line = lines_.interactions > 0 ? lines_.interactions : lines_.deck;
    std::set<std::pair<std::string, std::string>> reported;
    auto need = [&](const std::string& a, const std::string& b) {
      if (deck_.interaction(a, b) != nullptr) return;
      if (!reported.insert(a < b ? std::make_pair(a, b) : std::make_pair(b, a)).second) return;
      error(line, "interactions", "", "no <interaction> for " + q(a) + " and " + q(b),
            "<interaction a=\"" + a + "\" b=\"" + b + "\" ...> (these materials can touch)");
    };
    for (std::size_t i = 0; i < particle_materials.size(); ++i)
      for (std::size_t j = i; j < particle_materials.size(); ++j) need(particle_materials[i], particle_materials[j]);
    for (const auto& p : particle_materials)
      for (const auto& g : geometry_materials) need(p, g);
  }

  const Deck& deck_;
  std::string file_;
  detail::SectionLines lines_;
  Diagnostics diag_;
};

}  // namespace

Diagnostics detail::validate_deck(const Deck& deck, const std::string& file_name, const SectionLines& lines) {
  return Validator(deck, file_name, lines).run();
}

Diagnostics validate_deck(const Deck& deck, const std::string& file_name) {
  return detail::validate_deck(deck, file_name, {});
}

}  // namespace demcal::io
