// The deck writer: Deck -> XML text in the spec's canonical order, 2-space indent, SI numbers with
// their unit spelled out in shortest round-trip form. Values at their default or absent (size caps,
// mass properties, contact radius equal to the radius, an open-ended kinematic) are left out, so
// that read(write(deck)) == deck exactly and the text stays as short as a hand-written deck.
#include <filesystem>
#include <stdexcept>

#include "deck_xml_internal.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/model_catalog.hpp"
#include "demcal/io/units.hpp"

namespace demcal::io {

std::string detail::xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\t': out += "&#9;"; break;
      case '\n': out += "&#10;"; break;
      case '\r': out += "&#13;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

/// One element being written: `<name a="..." b="..."` then "/>" or ">" children "</name>".
class Tag {
 public:
  Tag(std::string& out, int depth, const char* name) : out_(out), name_(name) {
    out_ += std::string(static_cast<std::size_t>(2 * depth), ' ') + "<" + name;
    depth_ = depth;
  }
  Tag& attr(const char* name, const std::string& value) {
    out_ += std::string(" ") + name + "=\"" + detail::xml_escape(value) + "\"";
    return *this;
  }
  Tag& scalar(const char* name, double v, Dimension d) { return attr(name, format_scalar(v, d)); }
  Tag& vector(const char* name, const Vec3& v, Dimension d) { return attr(name, format_vector(v, d)); }
  void close() { out_ += "/>\n"; }
  void open() { out_ += ">\n"; }
  void end() { out_ += std::string(static_cast<std::size_t>(2 * depth_), ' ') + "</" + name_ + ">\n"; }

 private:
  std::string& out_;
  std::string name_;
  int depth_ = 0;
};

std::string quaternion_text(const Quat& q) {
  return format_number(q[0]) + " " + format_number(q[1]) + " " + format_number(q[2]) + " " +
         format_number(q[3]);
}

std::string mesh_path(const Deck& deck, const Geometry& g, const DeckWriteOptions& options) {
  namespace fs = std::filesystem;
  if (options.relative_to.empty()) return g.file;
  fs::path p(g.file);
  if (!p.is_absolute()) p = fs::path(deck.origin.directory.empty() ? "." : deck.origin.directory) / p;
  const fs::path abs = fs::absolute(p).lexically_normal();
  const fs::path base = fs::absolute(options.relative_to).lexically_normal();
  const fs::path rel = abs.lexically_relative(base);
  return rel.empty() ? abs.string() : rel.string();
}

void write_model(std::string& out, const Model& m) {
  Tag t(out, 3, "model");
  t.attr("name", m.name);
  if (!m.type.empty()) t.attr("type", m.type);
  const ModelSpec* spec = find_model_spec(m.name);
  auto dimension_of = [](const std::vector<ModelParamSpec>* specs, const std::string& n) {
    if (specs)
      for (const auto& p : *specs)
        if (p.name == n) return p.dimension;
    return Dimension::dimensionless;
  };
  for (const auto& [name, v] : m.params) t.scalar(name.c_str(), v, dimension_of(spec ? &spec->params : nullptr, name));
  if (m.pairs.empty()) {
    t.close();
    return;
  }
  t.open();
  for (const auto& p : m.pairs) {
    Tag r(out, 4, "pair");
    r.attr("a", p.a).attr("b", p.b);
    for (const auto& [name, v] : p.values)
      r.scalar(name.c_str(), v, dimension_of(spec ? &spec->pair_params : nullptr, name));
    r.close();
  }
  t.end();
}

void write_size(std::string& out, const SizeDistribution& s) {
  const SizeDistribution d;  // defaults: left out
  if (s == d) return;
  static const char* kinds[] = {"fixed", "normal", "lognormal", "uniform", "table"};
  Tag t(out, 3, "size-distribution");
  t.attr("type", kinds[static_cast<int>(s.kind)]);
  if (s.mean != d.mean) t.attr("mean", format_number(s.mean));
  if (s.std != d.std) t.attr("std", format_number(s.std));
  if (s.min != d.min) t.attr("min", format_number(s.min));
  if (s.max != d.max) t.attr("max", format_number(s.max));
  if (s.scaling != d.scaling) t.attr("scale", s.scaling == SizeScaling::radius ? "radius" : "volume");
  if (s.basis != d.basis) t.attr("basis", s.basis == SizeBasis::number ? "number" : "mass");
  if (s.table.empty()) {
    t.close();
    return;
  }
  t.open();
  for (const auto& e : s.table) {
    Tag r(out, 4, "entry");
    r.attr("scale", format_number(e.scale)).attr("percent", format_percent(e.fraction));
    r.close();
  }
  t.end();
}

void write_kinematic(std::string& out, const Kinematic& k) {
  const bool tr = k.kind == Kinematic::Kind::translation;
  Tag t(out, 3, tr ? "translation" : "rotation");
  if (tr) {
    t.vector("velocity", k.velocity, Dimension::velocity);
  } else {
    t.vector("axis_point", k.axis_point, Dimension::length);
    t.vector("axis", k.axis, Dimension::dimensionless);
    t.scalar("angular_velocity", k.angular_velocity, Dimension::angular_velocity);
  }
  t.scalar("start", k.start, Dimension::time);
  if (k.end != std::numeric_limits<double>::infinity()) t.scalar("end", k.end, Dimension::time);
  t.close();
}

void write_geometry(std::string& out, const Deck& deck, const Geometry& g, const DeckWriteOptions& options) {
  static const char* kinds[] = {"plane", "box", "cylinder", "mesh"};
  Tag t(out, 2, kinds[static_cast<int>(g.kind)]);
  t.attr("name", g.name).attr("material", g.material);
  switch (g.kind) {
    case Geometry::Kind::plane:
      t.vector("point", g.point, Dimension::length).vector("normal", g.normal, Dimension::dimensionless);
      break;
    case Geometry::Kind::box:
      t.vector("min", g.min, Dimension::length).vector("max", g.max, Dimension::length);
      break;
    case Geometry::Kind::cylinder:
      t.vector("base", g.base, Dimension::length).vector("axis", g.axis, Dimension::dimensionless);
      t.scalar("radius", g.radius, Dimension::length).scalar("height", g.height, Dimension::length);
      break;
    case Geometry::Kind::mesh:
      t.attr("file", mesh_path(deck, g, options)).attr("unit", g.unit);
      break;
  }
  if (g.kinematics.empty()) {
    t.close();
    return;
  }
  t.open();
  for (const auto& k : g.kinematics) write_kinematic(out, k);
  t.end();
}

void write_particle_type(std::string& out, const ParticleType& p) {
  Tag t(out, 2, "particle-type");
  t.attr("name", p.name).attr("material", p.material);
  t.open();
  for (const auto& s : p.spheres) {
    Tag r(out, 3, "sphere");
    r.vector("position", s.position, Dimension::length).scalar("radius", s.radius, Dimension::length);
    if (s.contact_radius != s.radius) r.scalar("contact_radius", s.contact_radius, Dimension::length);
    r.close();
  }
  if (p.mass_properties) {
    const MassProperties& m = *p.mass_properties;
    Tag r(out, 3, "mass-properties");
    r.scalar("mass", m.mass, Dimension::mass).vector("inertia", m.principal_inertia, Dimension::inertia);
    if (m.centre_of_mass != Vec3{0, 0, 0}) r.vector("centre_of_mass", m.centre_of_mass, Dimension::length);
    if (m.volume != 0.0) r.attr("volume", format_number(m.volume));
    if (m.principal_axes != Quat{1, 0, 0, 0}) r.attr("principal_axes", quaternion_text(m.principal_axes));
    r.close();
  }
  write_size(out, p.size);
  t.end();
}

void write_particles(std::string& out, const Deck& deck) {
  if (deck.particles.empty() && deck.factories.empty()) return;
  out += "\n  <particles>\n";
  for (const auto& p : deck.particles) {
    Tag t(out, 2, "particle");
    t.attr("type", p.type).vector("position", p.position, Dimension::length);
    t.attr("orientation", quaternion_text(p.orientation));
    t.vector("velocity", p.velocity, Dimension::velocity);
    t.vector("angular_velocity", p.angular_velocity, Dimension::angular_velocity);
    t.attr("scale", format_number(p.scale));
    if (p.fixed) t.attr("fixed", "true");  // demcal extension: written only when set
    if (!p.follow.empty()) t.attr("follow", p.follow);
    t.close();
  }
  for (const auto& f : deck.factories) {
    Tag t(out, 2, "factory");
    t.attr("type", f.type);
    if (f.count) t.attr("count", std::to_string(*f.count));
    if (f.mass) t.scalar("mass", *f.mass, Dimension::mass);
    t.attr("seed", std::to_string(f.seed)).vector("velocity", f.velocity, Dimension::velocity);
    t.open();
    const Region& r = f.region;
    if (r.kind == Region::Kind::box) {
      Tag b(out, 3, "region-box");
      b.vector("min", r.min, Dimension::length).vector("max", r.max, Dimension::length).close();
    } else {
      Tag c(out, 3, "region-cylinder");
      c.vector("base", r.base, Dimension::length).vector("axis", r.axis, Dimension::dimensionless);
      c.scalar("radius", r.radius, Dimension::length).scalar("height", r.height, Dimension::length).close();
    }
    t.end();
  }
  out += "  </particles>\n";
}

}  // namespace

std::string write_deck_string(const Deck& deck, const DeckWriteOptions& options) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<deck format=\"demcal-deck\" version=\"1\" name=\"" + detail::xml_escape(deck.name) + "\">\n";

  if (!deck.materials.empty()) {
    out += "  <materials>\n";
    for (const auto& m : deck.materials) {
      Tag t(out, 2, "material");
      t.attr("name", m.name).attr("type", m.type == MaterialType::bulk ? "bulk" : "equipment");
      t.attr("poisson", format_number(m.poisson));
      t.scalar("shear_modulus", m.shear_modulus, Dimension::pressure);
      t.scalar("density", m.density, Dimension::density);
      if (m.work_function != 0.0) t.scalar("work_function", m.work_function, Dimension::energy);
      t.close();
    }
    out += "  </materials>\n";
  }
  if (!deck.interactions.empty()) {
    out += "\n  <interactions>\n";
    for (const auto& i : deck.interactions) {
      Tag t(out, 2, "interaction");
      t.attr("a", i.a).attr("b", i.b).attr("restitution", format_number(i.restitution));
      t.attr("static_friction", format_number(i.static_friction));
      t.attr("rolling_friction", format_number(i.rolling_friction));
      t.close();
    }
    out += "  </interactions>\n";
  }
  const PhysicsChain* chains[] = {&deck.physics.particle_particle, &deck.physics.particle_geometry,
                                 &deck.physics.body_forces};
  if (!chains[0]->models.empty() || !chains[1]->models.empty() || !chains[2]->models.empty()) {
    out += "\n  <physics>\n";
    const char* names[] = {"particle-particle", "particle-geometry", "body-forces"};
    for (int c = 0; c < 3; ++c) {
      if (chains[c]->models.empty()) continue;
      out += std::string("    <") + names[c] + ">\n";
      for (const auto& m : chains[c]->models) write_model(out, m);
      out += std::string("    </") + names[c] + ">\n";
    }
    out += "  </physics>\n";
  }
  if (!deck.particle_types.empty()) {
    out += "\n  <particle-types>\n";
    for (const auto& p : deck.particle_types) write_particle_type(out, p);
    out += "  </particle-types>\n";
  }
  if (!deck.geometries.empty()) {
    out += "\n  <geometries>\n";
    for (const auto& g : deck.geometries) write_geometry(out, deck, g, options);
    out += "  </geometries>\n";
  }
  write_particles(out, deck);

  const Simulation& s = deck.simulation;
  out += "\n";
  Tag t(out, 1, "simulation");
  t.vector("gravity", s.gravity, Dimension::acceleration);
  t.scalar("time_step", s.time_step.value,
           s.time_step.is_fraction_of_rayleigh ? Dimension::fraction : Dimension::time);
  t.scalar("duration", s.duration, Dimension::time).scalar("save_interval", s.save_interval, Dimension::time);
  if (s.gravity_turn.active())
    t.vector("gravity_turn_axis", s.gravity_turn.axis, Dimension::dimensionless)
        .scalar("gravity_turn_rate", s.gravity_turn.rate, Dimension::angular_velocity)
        .scalar("gravity_turn_start", s.gravity_turn.start, Dimension::time)
        .scalar("gravity_turn_end", s.gravity_turn.end, Dimension::time);
  t.close();
  out += "</deck>\n";
  return out;
}

void write_deck(const Deck& deck, const std::string& path, bool overwrite_input) {
  namespace fs = std::filesystem;
  if (!overwrite_input && !deck.origin.file.empty()) {
    std::error_code ec;
    const bool same = fs::exists(path, ec) && fs::equivalent(path, deck.origin.file, ec);
    if (same)
      throw std::runtime_error("refusing to overwrite the deck's own source '" + path +
                               "' (write elsewhere, or ask to overwrite the input)");
  }
  const fs::path p(path);
  DeckWriteOptions options;
  options.relative_to = p.has_parent_path() ? p.parent_path().string() : ".";
  write_file_atomic(path, write_deck_string(deck, options));
}

}  // namespace demcal::io
