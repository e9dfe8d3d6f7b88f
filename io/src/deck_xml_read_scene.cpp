// The deck reader's <particle-types>, <geometries> (with meshes and kinematics), <particles> (with
// factories) and <simulation> sections.
#include <cmath>
#include <filesystem>

#include "deck_xml_reader.hpp"
#include "demcal/io/stl.hpp"

namespace demcal::io::detail {

constexpr Range kFraction{0.0, 1.0, true, false, "a fraction in (0, 1] (e.g. 20 %)"};
constexpr Range kPercent{0.0, 1.0, false, false, "a percentage in [0, 100]"};

void DeckReader::read_particle_types(const XMLElement* section) {
  check_attributes(section, {});
  for (const XMLElement* e = section->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) != "particle-type") {
      unknown_element(e, "particle-types", "<particle-type>");
      continue;
    }
    check_attributes(e, {"name", "material"});
    ParticleType t;
    t.source.line = e->GetLineNum();
    const auto name = text(e, "name", true);
    t.material = text(e, "material", true).value_or("");
    bool have_size = false;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view n = c->Name();
      if (n == "sphere") {
        check_attributes(c, {"position", "radius", "contact_radius"});
        Sphere s;
        s.position = vector(c, "position", Dimension::length, true).value_or(Vec3{0, 0, 0});
        s.radius = scalar(c, "radius", Dimension::length, kPositive, true).value_or(1.0);
        s.contact_radius =
            scalar(c, "contact_radius", Dimension::length, kPositive, false).value_or(s.radius);
        t.spheres.push_back(s);
      } else if (n == "mass-properties") {
        if (t.mass_properties)
          error(c->GetLineNum(), n, "", "a second <mass-properties>", "at most one per particle type");
        read_mass_properties(c, t);
      } else if (n == "size-distribution") {
        if (have_size)
          error(c->GetLineNum(), n, "", "a second <size-distribution>", "at most one per particle type");
        have_size = true;
        read_size_distribution(c, t.size);
      } else {
        unknown_element(c, "particle-type", "<sphere>, <mass-properties> or <size-distribution>");
      }
    }
    if (t.spheres.empty())
      error(e->GetLineNum(), "particle-type", "", "no <sphere>", "at least one <sphere position radius>");
    if (name) {
      t.name = *name;
      deck_.particle_types.push_back(std::move(t));
    }
  }
}

void DeckReader::read_mass_properties(const XMLElement* e, ParticleType& t) {
  check_attributes(e, {"mass", "inertia", "centre_of_mass", "volume", "principal_axes"});
  MassProperties mp;
  mp.mass = scalar(e, "mass", Dimension::mass, kPositive, true).value_or(1.0);
  if (const auto I = vector(e, "inertia", Dimension::inertia, true)) {
    if (!((*I)[0] > 0 && (*I)[1] > 0 && (*I)[2] > 0))
      attr_error(e, e->FindAttribute("inertia"), quote(e->Attribute("inertia")),
                 "three principal moments of inertia > 0");
    else
      mp.principal_inertia = *I;
  }
  mp.centre_of_mass = vector(e, "centre_of_mass", Dimension::length, false).value_or(Vec3{0, 0, 0});
  // m^3, a bare SI number (no volume unit is in the table; EDEM users rarely give it).
  mp.volume = scalar(e, "volume", Dimension::dimensionless, kNonNegative, false).value_or(0.0);
  mp.principal_axes = quaternion(e, "principal_axes").value_or(Quat{1, 0, 0, 0});
  t.mass_properties = mp;
}

void DeckReader::read_size_distribution(const XMLElement* e, SizeDistribution& s) {
  check_attributes(e, {"type", "mean", "std", "min", "max", "scale", "basis"});
  const int line = e->GetLineNum();
  if (const auto k = choice(e, "type", {"fixed", "normal", "lognormal", "uniform", "table"}, false)) {
    s.kind = *k == "fixed" ? SizeDistributionKind::fixed
             : *k == "normal" ? SizeDistributionKind::normal
             : *k == "lognormal" ? SizeDistributionKind::lognormal
             : *k == "uniform" ? SizeDistributionKind::uniform : SizeDistributionKind::table;
  }
  const bool uniform = s.kind == SizeDistributionKind::uniform;
  s.mean = scalar(e, "mean", Dimension::dimensionless, kPositive, false).value_or(1.0);
  s.std = scalar(e, "std", Dimension::dimensionless, kNonNegative, false).value_or(0.0);
  const auto lo = scalar(e, "min", Dimension::dimensionless, uniform ? kPositive : kNonNegative, uniform);
  const auto hi = scalar(e, "max", Dimension::dimensionless, kPositive, uniform);
  if (lo) s.min = *lo;
  if (hi) s.max = *hi;
  if (lo && hi && !(*lo < *hi))
    attr_error(e, e->FindAttribute("max"), quote(e->Attribute("max")),
               "max > min (" + format_number(*lo) + ")");
  if (const auto v = choice(e, "scale", {"radius", "volume"}, false))
    s.scaling = *v == "radius" ? SizeScaling::radius : SizeScaling::volume;
  if (const auto v = choice(e, "basis", {"number", "mass"}, false))
    s.basis = *v == "number" ? SizeBasis::number : SizeBasis::mass;
  if (s.kind == SizeDistributionKind::normal && s.min <= 0 && s.mean - 3 * s.std <= 0)
    error(line, "size-distribution", "min", "a normal distribution reaching scales <= 0 (mean - 3 std = " +
          format_number(s.mean - 3 * s.std) + ")", "a cap min > 0, or a smaller std");

  double total = 0;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string_view(c->Name()) != "entry") {
      unknown_element(c, "size-distribution", "<entry scale percent>");
      continue;
    }
    check_attributes(c, {"scale", "percent"});
    SizeTableEntry entry;
    entry.scale = scalar(c, "scale", Dimension::dimensionless, kPositive, true).value_or(1.0);
    if (const XMLAttribute* a = c->FindAttribute("percent")) {
      const ParsedValue p = parse_percent(a->Value());
      if (!p.value) attr_error(c, a, quote(a->Value()) + " (" + p.problem + ")", p.expected);
      else if (!kPercent.contains(*p.value)) attr_error(c, a, quote(a->Value()), kPercent.text);
      else entry.fraction = *p.value;
    } else {
      missing(c, "percent", "a required attribute (a percentage)");
    }
    total += entry.fraction;
    s.table.push_back(entry);
  }
  if (s.kind == SizeDistributionKind::table) {
    if (s.table.empty())
      error(line, "size-distribution", "", "no <entry> rows", "at least one <entry scale percent> for type table");
    else if (std::abs(total - 1.0) > 0.005)
      error(line, "size-distribution", "", "percentages summing to " + format_percent(total) + " %",
            "a sum of 100 % (+- 0.5)");
  } else if (!s.table.empty()) {
    warning(line, "size-distribution", "", "<entry> rows with type " + quote(e->Attribute("type") ? e->Attribute("type") : "fixed"),
            "entries only with type table (kept, unused)");
  }
}

void DeckReader::read_geometries(const XMLElement* section) {
  check_attributes(section, {});
  for (const XMLElement* e = section->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string_view n = e->Name();
    Geometry g;
    if (n == "plane") g.kind = Geometry::Kind::plane;
    else if (n == "box") g.kind = Geometry::Kind::box;
    else if (n == "cylinder") g.kind = Geometry::Kind::cylinder;
    else if (n == "mesh") g.kind = Geometry::Kind::mesh;
    else {
      unknown_element(e, "geometries", "<plane>, <box>, <cylinder> or <mesh>");
      continue;
    }
    g.source.line = e->GetLineNum();
    const auto name = text(e, "name", true);
    g.material = text(e, "material", true).value_or("");
    read_geometry(e, g);
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view cn = c->Name();
      if (cn == "translation" || cn == "rotation") read_kinematic(c, g);
      else unknown_element(c, n, "<translation> or <rotation>");
    }
    if (name) {
      g.name = *name;
      deck_.geometries.push_back(std::move(g));
    }
  }
}

void DeckReader::read_geometry(const XMLElement* e, Geometry& g) {
  switch (g.kind) {
    case Geometry::Kind::plane:
      check_attributes(e, {"name", "material", "point", "normal"});
      g.point = vector(e, "point", Dimension::length, true).value_or(g.point);
      g.normal = direction(e, "normal", true).value_or(g.normal);
      break;
    case Geometry::Kind::box: {
      check_attributes(e, {"name", "material", "min", "max"});
      const auto lo = vector(e, "min", Dimension::length, true);
      const auto hi = vector(e, "max", Dimension::length, true);
      if (lo) g.min = *lo;
      if (hi) g.max = *hi;
      if (lo && hi && !((*lo)[0] < (*hi)[0] && (*lo)[1] < (*hi)[1] && (*lo)[2] < (*hi)[2]))
        attr_error(e, e->FindAttribute("max"), quote(e->Attribute("max")),
                   "max > min in x, y and z (min " + format_vector(*lo, Dimension::length) + ")");
      break;
    }
    case Geometry::Kind::cylinder:
      check_attributes(e, {"name", "material", "base", "axis", "radius", "height"});
      g.base = vector(e, "base", Dimension::length, true).value_or(g.base);
      g.axis = direction(e, "axis", true).value_or(g.axis);
      g.radius = scalar(e, "radius", Dimension::length, kPositive, true).value_or(1.0);
      g.height = scalar(e, "height", Dimension::length, kPositive, true).value_or(1.0);
      break;
    case Geometry::Kind::mesh: {
      check_attributes(e, {"name", "material", "file", "unit"});
      const auto file = text(e, "file", true);
      if (const auto u = text(e, "unit", false)) {
        if (unit_factor(*u, Dimension::length)) g.unit = *u;
        else attr_error(e, e->FindAttribute("unit"), quote(*u),
                        "a length unit (" + accepted_units(Dimension::length) + ")");
      }
      if (file) {
        g.file = *file;
        load_mesh(e, g);
      }
      break;
    }
  }
}

void DeckReader::load_mesh(const XMLElement* e, Geometry& g) {
  namespace fs = std::filesystem;
  const fs::path p = fs::path(g.file).is_absolute() ? fs::path(g.file) : fs::path(directory_) / g.file;
  // Only regular files: a device (/dev/zero) or a folder would make the STL reader hang or fail oddly.
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    error(e->GetLineNum(), "mesh", "file", quote(g.file) + (fs::exists(p, ec) ? " (not a regular file)"
                                                                         : " (no such file: " + p.string() + ")"),
          "an STL file, relative to the deck's folder");
    return;
  }
  const StlReadResult r = read_stl(p.string(), *unit_factor(g.unit, Dimension::length));
  // The STL's own problems are reported at the deck's <mesh> line, naming the STL file and its line.
  for (const Diagnostic& d : r.diagnostics.items) {
    std::string found = "in " + quote(g.file);
    if (d.line > 0) found += " line " + std::to_string(d.line);
    found += ": " + d.element + (d.attribute.empty() ? "" : "@" + d.attribute) + " " +
             (d.found.empty() ? std::string("nothing") : d.found);
    if (d.severity == Severity::error)
      diag_.error(file_, e->GetLineNum(), "mesh", "file", found, d.expected);
    else
      diag_.warning(file_, e->GetLineNum(), "mesh", "file", found, d.expected);
  }
  if (r.mesh) g.mesh = *r.mesh;
}

void DeckReader::read_kinematic(const XMLElement* e, Geometry& g) {
  Kinematic k;
  k.source.line = e->GetLineNum();
  if (std::string_view(e->Name()) == "translation") {
    check_attributes(e, {"velocity", "start", "end"});
    k.kind = Kinematic::Kind::translation;
    k.velocity = vector(e, "velocity", Dimension::velocity, true).value_or(k.velocity);
  } else {
    check_attributes(e, {"axis_point", "axis", "angular_velocity", "start", "end"});
    k.kind = Kinematic::Kind::rotation;
    k.axis_point = vector(e, "axis_point", Dimension::length, false).value_or(k.axis_point);
    k.axis = direction(e, "axis", true).value_or(k.axis);
    k.angular_velocity = scalar(e, "angular_velocity", Dimension::angular_velocity, kAny, true).value_or(0.0);
  }
  const auto start = scalar(e, "start", Dimension::time, kNonNegative, false);
  const auto end = scalar(e, "end", Dimension::time, kAny, false);
  if (start) k.start = *start;
  if (end) {
    if (!(*end > k.start))
      attr_error(e, e->FindAttribute("end"), quote(e->Attribute("end")),
                 "end > start (" + format_scalar(k.start, Dimension::time) + ")");
    else
      k.end = *end;
  }
  g.kinematics.push_back(k);
}

void DeckReader::read_particles(const XMLElement* section) {
  check_attributes(section, {});
  for (const XMLElement* e = section->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string_view n = e->Name();
    if (n == "factory") {
      read_factory(e);
      continue;
    }
    if (n != "particle") {
      unknown_element(e, "particles", "<particle> or <factory>");
      continue;
    }
    check_attributes(e, {"type", "position", "orientation", "velocity", "angular_velocity", "scale",
                         "fixed", "follow"});
    ExplicitParticle p;
    p.source.line = e->GetLineNum();
    const auto type = text(e, "type", true);
    p.position = vector(e, "position", Dimension::length, true).value_or(p.position);
    p.orientation = quaternion(e, "orientation").value_or(p.orientation);
    p.velocity = vector(e, "velocity", Dimension::velocity, false).value_or(p.velocity);
    p.angular_velocity =
        vector(e, "angular_velocity", Dimension::angular_velocity, false).value_or(p.angular_velocity);
    p.scale = scalar(e, "scale", Dimension::dimensionless, kPositive, false).value_or(1.0);
    // demcal extension: fixed="true|false" and follow="GEOMETRY" (checked by the validator).
    if (const auto fixed = choice(e, "fixed", {"true", "false"}, false)) p.fixed = *fixed == "true";
    p.follow = text(e, "follow", false).value_or("");
    if (type) {
      p.type = *type;
      deck_.particles.push_back(p);
    }
  }
}

void DeckReader::read_factory(const XMLElement* e) {
  check_attributes(e, {"type", "count", "number", "mass", "seed", "velocity"});
  Factory f;
  f.source.line = e->GetLineNum();
  const auto type = text(e, "type", true);
  const bool has_count = e->FindAttribute("count") != nullptr;
  const bool has_number = e->FindAttribute("number") != nullptr;
  const bool has_mass = e->FindAttribute("mass") != nullptr;
  if (int(has_count) + int(has_number) + int(has_mass) != 1) {
    error(e->GetLineNum(), "factory", has_mass ? "mass" : "count",
          int(has_count) + int(has_number) + int(has_mass) == 0 ? std::string("neither count nor mass")
                                                                : std::string("more than one of count, number, mass"),
          "exactly one of count (or number) and mass");
  } else if (has_mass) {
    f.mass = scalar(e, "mass", Dimension::mass, kPositive, true);
  } else {
    f.count = integer<long>(e, has_count ? "count" : "number", 1L, true);
  }
  f.seed = integer<unsigned long>(e, "seed", 0UL, false).value_or(1UL);
  f.velocity = vector(e, "velocity", Dimension::velocity, false).value_or(f.velocity);
  int regions = 0;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string_view n = c->Name();
    if (n != "region-box" && n != "region-cylinder") {
      unknown_element(c, "factory", "<region-box> or <region-cylinder>");
      continue;
    }
    if (++regions > 1) {
      error(c->GetLineNum(), n, "", "a second region", "one region per factory");
      continue;
    }
    Region& r = f.region;
    if (n == "region-box") {
      check_attributes(c, {"min", "max"});
      r.kind = Region::Kind::box;
      const auto lo = vector(c, "min", Dimension::length, true);
      const auto hi = vector(c, "max", Dimension::length, true);
      if (lo) r.min = *lo;
      if (hi) r.max = *hi;
      if (lo && hi && !((*lo)[0] < (*hi)[0] && (*lo)[1] < (*hi)[1] && (*lo)[2] < (*hi)[2]))
        attr_error(c, c->FindAttribute("max"), quote(c->Attribute("max")),
                   "max > min in x, y and z (min " + format_vector(*lo, Dimension::length) + ")");
    } else {
      check_attributes(c, {"base", "axis", "radius", "height"});
      r.kind = Region::Kind::cylinder;
      r.base = vector(c, "base", Dimension::length, true).value_or(r.base);
      r.axis = direction(c, "axis", true).value_or(r.axis);
      r.radius = scalar(c, "radius", Dimension::length, kPositive, true).value_or(1.0);
      r.height = scalar(c, "height", Dimension::length, kPositive, true).value_or(1.0);
    }
  }
  if (regions == 0)
    error(e->GetLineNum(), "factory", "", "no region", "a <region-box> or <region-cylinder> child");
  if (type) {
    f.type = *type;
    deck_.factories.push_back(f);
  }
}

void DeckReader::read_simulation(const XMLElement* e) {
  check_attributes(e, {"gravity", "time_step", "duration", "save_interval", "gravity_turn_axis", "gravity_turn_rate",
                       "gravity_turn_start", "gravity_turn_end"});
  Simulation& s = deck_.simulation;
  s.source.line = e->GetLineNum();
  s.gravity = vector(e, "gravity", Dimension::acceleration, false).value_or(s.gravity);
  if (const XMLAttribute* a = e->FindAttribute("time_step")) {
    std::string_view v = a->Value();
    while (!v.empty() && (v.back() == ' ' || v.back() == '\t')) v.remove_suffix(1);
    const bool percent = !v.empty() && v.back() == '%';
    const auto ts = scalar(e, "time_step", percent ? Dimension::fraction : Dimension::time,
                           percent ? kFraction : kPositive, false);
    if (ts) s.time_step = TimeStep{percent, *ts};
  }
  if (const auto d = scalar(e, "duration", Dimension::time, kPositive, false)) s.duration = *d;
  if (const auto d = scalar(e, "save_interval", Dimension::time, kPositive, false)) s.save_interval = *d;
  read_gravity_turn(e, s.gravity_turn);
}

void DeckReader::read_gravity_turn(const XMLElement* e, GravityTurn& g) {
  const bool any = e->FindAttribute("gravity_turn_axis") || e->FindAttribute("gravity_turn_rate") ||
                   e->FindAttribute("gravity_turn_start") || e->FindAttribute("gravity_turn_end");
  if (!any) return;
  // All four or none: a turn without its rate or its end would be a silent constant gravity.
  g.axis = direction(e, "gravity_turn_axis", true).value_or(g.axis);
  g.rate = scalar(e, "gravity_turn_rate", Dimension::angular_velocity, kAny, true).value_or(0.0);
  g.start = scalar(e, "gravity_turn_start", Dimension::time, kNonNegative, true).value_or(0.0);
  const auto end = scalar(e, "gravity_turn_end", Dimension::time, kNonNegative, true);
  if (end && !(*end > g.start))
    error(e->GetLineNum(), e->Name(), "gravity_turn_end", format_scalar(*end, Dimension::time),
          "a time after gravity_turn_start (" + format_scalar(g.start, Dimension::time) + ")");
  else if (end)
    g.end = *end;
}

}  // namespace demcal::io::detail
