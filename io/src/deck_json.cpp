// Deck -> JSON. nlohmann::ordered_json keeps keys in insertion order, so the output is stable.
#include "demcal/io/deck_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

namespace demcal::io {
namespace {

using json = nlohmann::ordered_json;

json vec(const Vec3& v) { return json::array({v[0], v[1], v[2]}); }

// JSON has no infinity: an open bound is null.
json bound(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

const char* kind_name(SizeDistributionKind k) {
  switch (k) {
    case SizeDistributionKind::fixed: return "fixed";
    case SizeDistributionKind::normal: return "normal";
    case SizeDistributionKind::lognormal: return "lognormal";
    case SizeDistributionKind::uniform: return "uniform";
    case SizeDistributionKind::table: return "table";
  }
  return "fixed";
}

const char* geometry_kind(Geometry::Kind k) {
  switch (k) {
    case Geometry::Kind::plane: return "plane";
    case Geometry::Kind::box: return "box";
    case Geometry::Kind::cylinder: return "cylinder";
    case Geometry::Kind::mesh: return "mesh";
  }
  return "plane";
}

json chain_json(const PhysicsChain& chain) {
  json models = json::array();
  for (const auto& m : chain.models) {
    json jm{{"name", m.name}};
    if (!m.type.empty()) jm["type"] = m.type;
    if (!m.params.empty()) jm["params"] = m.params;
    if (!m.pairs.empty()) {
      json rows = json::array();
      for (const auto& p : m.pairs) rows.push_back({{"a", p.a}, {"b", p.b}, {"values", p.values}});
      jm["pairs"] = rows;
    }
    models.push_back(jm);
  }
  return models;
}

json mass_json(const MassProperties& m) {
  return {{"mass", m.mass},
          {"volume", m.volume},
          {"centre_of_mass", vec(m.centre_of_mass)},
          {"principal_inertia", vec(m.principal_inertia)},
          {"principal_axes", json::array({m.principal_axes[0], m.principal_axes[1],
                                          m.principal_axes[2], m.principal_axes[3]})}};
}

json kinematics_json(const std::vector<Kinematic>& ks) {
  json out = json::array();
  for (const auto& k : ks) {
    json jk;
    if (k.kind == Kinematic::Kind::translation) {
      jk = {{"kind", "translation"}, {"velocity", vec(k.velocity)}};
    } else {
      jk = {{"kind", "rotation"},
            {"axis_point", vec(k.axis_point)},
            {"axis", vec(k.axis)},
            {"angular_velocity", k.angular_velocity}};
    }
    jk["start"] = k.start;
    jk["end"] = bound(k.end);
    out.push_back(jk);
  }
  return out;
}

json geometry_json(const Geometry& g) {
  json j{{"name", g.name}, {"material", g.material}, {"kind", geometry_kind(g.kind)}};
  switch (g.kind) {
    case Geometry::Kind::plane:
      j["point"] = vec(g.point);
      j["normal"] = vec(g.normal);
      break;
    case Geometry::Kind::box:
      j["min"] = vec(g.min);
      j["max"] = vec(g.max);
      break;
    case Geometry::Kind::cylinder:
      j["base"] = vec(g.base);
      j["axis"] = vec(g.axis);
      j["radius"] = g.radius;
      j["height"] = g.height;
      break;
    case Geometry::Kind::mesh:
      j["file"] = g.file;
      j["unit"] = g.unit;
      j["triangles"] = g.mesh.triangles.size();
      break;
  }
  j["kinematics"] = kinematics_json(g.kinematics);
  return j;
}

json region_json(const Region& r) {
  if (r.kind == Region::Kind::box) return {{"kind", "box"}, {"min", vec(r.min)}, {"max", vec(r.max)}};
  return {{"kind", "cylinder"}, {"base", vec(r.base)}, {"axis", vec(r.axis)},
          {"radius", r.radius}, {"height", r.height}};
}

}  // namespace

std::string deck_to_json(const Deck& deck) {
  json j{{"format", "demcal-deck"}, {"version", 1}, {"units", "SI"}, {"name", deck.name}};
  json mats = json::array();
  for (const auto& m : deck.materials)
    mats.push_back({{"name", m.name},
                    {"type", m.type == MaterialType::bulk ? "bulk" : "equipment"},
                    {"poisson", m.poisson},
                    {"shear_modulus", m.shear_modulus},
                    {"youngs_modulus", m.youngs_modulus()},
                    {"density", m.density},
                    {"work_function", m.work_function}});
  j["materials"] = mats;
  json inter = json::array();
  for (const auto& i : deck.interactions)
    inter.push_back({{"a", i.a}, {"b", i.b}, {"restitution", i.restitution},
                     {"static_friction", i.static_friction}, {"rolling_friction", i.rolling_friction}});
  j["interactions"] = inter;
  j["physics"] = {{"particle_particle", chain_json(deck.physics.particle_particle)},
                  {"particle_geometry", chain_json(deck.physics.particle_geometry)}};
  // Only when present, so decks without body forces keep their JSON as it was.
  if (!deck.physics.body_forces.models.empty())
    j["physics"]["body_forces"] = chain_json(deck.physics.body_forces);
  json types = json::array();
  for (const auto& t : deck.particle_types) {
    json spheres = json::array();
    for (const auto& s : t.spheres)
      spheres.push_back({{"position", vec(s.position)}, {"radius", s.radius},
                         {"contact_radius", s.contact_radius}});
    json size{{"type", kind_name(t.size.kind)}, {"mean", t.size.mean}, {"std", t.size.std},
              {"min", t.size.min}, {"max", bound(t.size.max)},
              {"scale", t.size.scaling == SizeScaling::radius ? "radius" : "volume"},
              {"basis", t.size.basis == SizeBasis::number ? "number" : "mass"}};
    if (!t.size.table.empty()) {
      json rows = json::array();
      for (const auto& e : t.size.table) rows.push_back({{"scale", e.scale}, {"fraction", e.fraction}});
      size["table"] = rows;
    }
    json jt{{"name", t.name}, {"material", t.material}, {"spheres", spheres}, {"size_distribution", size}};
    if (t.mass_properties) jt["mass_properties"] = mass_json(*t.mass_properties);
    types.push_back(jt);
  }
  j["particle_types"] = types;
  json geoms = json::array();
  for (const auto& g : deck.geometries) geoms.push_back(geometry_json(g));
  j["geometries"] = geoms;
  json parts = json::array();
  for (const auto& p : deck.particles)
    parts.push_back({{"type", p.type}, {"position", vec(p.position)},
                     {"orientation", json::array({p.orientation[0], p.orientation[1],
                                                  p.orientation[2], p.orientation[3]})},
                     {"velocity", vec(p.velocity)}, {"angular_velocity", vec(p.angular_velocity)},
                     {"scale", p.scale}});
  j["particles"] = parts;
  json facts = json::array();
  for (const auto& f : deck.factories) {
    json jf{{"type", f.type}, {"seed", f.seed}, {"velocity", vec(f.velocity)}, {"region", region_json(f.region)}};
    if (f.count) jf["count"] = *f.count;
    if (f.mass) jf["mass"] = *f.mass;
    facts.push_back(jf);
  }
  j["factories"] = facts;
  const auto& s = deck.simulation;
  j["simulation"] = {
      {"gravity", vec(s.gravity)},
      {"time_step", s.time_step.is_fraction_of_rayleigh
                        ? json{{"fraction_of_rayleigh", s.time_step.value}}
                        : json{{"fixed", s.time_step.value}}},
      {"duration", s.duration},
      {"save_interval", s.save_interval}};
  if (s.gravity_turn.active())
    j["simulation"]["gravity_turn"] = {{"axis", vec(s.gravity_turn.axis)},
                                       {"rate", s.gravity_turn.rate},
                                       {"start", s.gravity_turn.start},
                                       {"end", s.gravity_turn.end}};
  return j.dump(2) + "\n";
}

}  // namespace demcal::io
