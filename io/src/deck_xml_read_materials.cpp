// The deck reader's <materials>, <interactions> and <physics> sections (each chain's models and
// their per-pair values).
#include "deck_xml_reader.hpp"
#include "demcal/io/model_catalog.hpp"

namespace demcal::io::detail {

constexpr Range kRestitution{0.0, 1.0, true, false, "0 < restitution <= 1"};

void DeckReader::read_materials(const XMLElement* section) {
  check_attributes(section, {});
  for (const XMLElement* e = section->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) != "material") {
      unknown_element(e, "materials", "<material>");
      continue;
    }
    check_attributes(e, {"name", "type", "poisson", "shear_modulus", "youngs_modulus", "density",
                         "work_function"});
    Material m;
    m.source.line = e->GetLineNum();
    const auto name = text(e, "name", true);
    if (const auto t = choice(e, "type", {"bulk", "equipment"}, false))
      m.type = *t == "bulk" ? MaterialType::bulk : MaterialType::equipment;
    const auto nu = scalar(e, "poisson", Dimension::dimensionless, kPoisson, true);
    if (nu) m.poisson = *nu;
    const bool has_g = e->FindAttribute("shear_modulus") != nullptr;
    const bool has_e = e->FindAttribute("youngs_modulus") != nullptr;
    if (has_g && has_e) {
      error(e->FindAttribute("youngs_modulus")->GetLineNum(), "material", "youngs_modulus",
            "both shear_modulus and youngs_modulus", "one of them (E = 2 (1 + nu) G)");
    } else if (has_e) {
      const auto E = scalar(e, "youngs_modulus", Dimension::pressure, kPositive, true);
      if (E && nu) m.shear_modulus = *E / (2.0 * (1.0 + *nu));
      if (E) warn_implausible_bare(e, "youngs_modulus", Dimension::pressure, *E, 1e3, 1e13, "MPa");
    } else {
      const auto G = scalar(e, "shear_modulus", Dimension::pressure, kPositive, false);
      if (G) m.shear_modulus = *G;
      if (G) warn_implausible_bare(e, "shear_modulus", Dimension::pressure, *G, 1e3, 1e13, "MPa");  // kPa .. diamond
      if (!has_g) missing(e, "shear_modulus", "a required attribute (pressure), or youngs_modulus");
    }
    if (const auto rho = scalar(e, "density", Dimension::density, kPositive, true)) {
      m.density = *rho;
      warn_implausible_bare(e, "density", Dimension::density, *rho, 10.0, 3e4, "g/cm3");  // "1.085" for 1085 kg/m3
    }
    if (const auto w = scalar(e, "work_function", Dimension::energy, kNonNegative, false))
      m.work_function = *w;
    // A material without a name cannot be referred to; its other problems are reported above.
    if (name) {
      m.name = *name;
      deck_.materials.push_back(std::move(m));
    }
  }
}

void DeckReader::read_interactions(const XMLElement* section) {
  lines_.interactions = section->GetLineNum();
  check_attributes(section, {});
  for (const XMLElement* e = section->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) != "interaction") {
      unknown_element(e, "interactions", "<interaction>");
      continue;
    }
    check_attributes(e, {"a", "b", "restitution", "static_friction", "rolling_friction"});
    Interaction i;
    i.source.line = e->GetLineNum();
    const auto a = text(e, "a", true);
    const auto b = text(e, "b", true);
    if (const auto v = scalar(e, "restitution", Dimension::dimensionless, kRestitution, true))
      i.restitution = *v;
    if (const auto v = scalar(e, "static_friction", Dimension::dimensionless, kNonNegative, true))
      i.static_friction = *v;
    if (const auto v = scalar(e, "rolling_friction", Dimension::dimensionless, kNonNegative, false))
      i.rolling_friction = *v;
    if (a && b) {
      i.a = *a;
      i.b = *b;
      deck_.interactions.push_back(std::move(i));
    }
  }
}

void DeckReader::read_physics(const XMLElement* section) {
  lines_.physics = section->GetLineNum();
  check_attributes(section, {});
  std::set<std::string> seen;
  for (const XMLElement* e = section->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string_view n = e->Name();
    if (n != "particle-particle" && n != "particle-geometry" && n != "body-forces") {
      unknown_element(e, "physics", "<particle-particle>, <particle-geometry> or <body-forces>");
      continue;
    }
    if (!seen.insert(std::string(n)).second)
      error(e->GetLineNum(), n, "", "a second <" + std::string(n) + ">",
            "one per <physics> (its models are read as well)");
    read_chain(e, n == "particle-particle"   ? deck_.physics.particle_particle
                  : n == "particle-geometry" ? deck_.physics.particle_geometry
                                             : deck_.physics.body_forces);
  }
}

void DeckReader::read_chain(const XMLElement* chain_el, PhysicsChain& chain) {
  check_attributes(chain_el, {});
  for (const XMLElement* e = chain_el->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) != "model") {
      unknown_element(e, chain_el->Name(), "<model>");
      continue;
    }
    Model m;
    m.source.line = e->GetLineNum();
    const auto name = text(e, "name", true);
    if (!name) continue;
    m.name = *name;
    read_model(e, m);
    chain.models.push_back(std::move(m));
  }
}

void DeckReader::read_model(const XMLElement* e, Model& m) {
  const ModelSpec* spec = find_model_spec(m.name);
  // An unknown model is validate_deck's error (with the list of known names); its parameters
  // cannot be parsed without knowing their dimensions, so they are not looked at.
  if (spec == nullptr) return;
  std::vector<std::string_view> names;
  for (const auto& p : spec->params) names.push_back(p.name);
  check_attributes(e, {"name", "type"}, names);
  m.type = text(e, "type", false).value_or("");
  for (const auto& p : spec->params) {
    const std::string pname(p.name);
    if (const auto v = scalar(e, pname.c_str(), p.dimension, kAny, false)) m.params[pname] = *v;
  }
  std::vector<std::string_view> pair_names;
  for (const auto& p : spec->pair_params) pair_names.push_back(p.name);
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string_view(c->Name()) != "pair") {
      unknown_element(c, "model", "<pair>");
      continue;
    }
    check_attributes(c, {"a", "b"}, pair_names);
    ModelPair pair;
    pair.source.line = c->GetLineNum();
    const auto a = text(c, "a", true);
    const auto b = text(c, "b", true);
    for (const auto& p : spec->pair_params) {
      const std::string pname(p.name);
      // Required-ness and ranges are the catalogue's, checked by validate_deck.
      if (const auto v = scalar(c, pname.c_str(), p.dimension, kAny, false)) pair.values[pname] = *v;
    }
    if (a && b) {
      pair.a = *a;
      pair.b = *b;
      m.pairs.push_back(std::move(pair));
    }
  }
}

}  // namespace demcal::io::detail
