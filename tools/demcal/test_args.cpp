// The shared options of the virtual-test commands (test_args.hpp).
#include "test_args.hpp"

#include <cstdlib>
#include <optional>
#include <stdexcept>

#include <fmt/core.h>

#include "command.hpp"
#include "common.hpp"
#include "demcal/calib/liggghts_engine.hpp"
#include "demcal/calib/param_path.hpp"
#include "demcal/io/units.hpp"

namespace demcal::cli {

namespace {

/// The unit a user would type for a set-up value (mm, deg, g, ...); nullptr where SI is it.
const char* usual_unit(io::Dimension d) {
  switch (d) {
    case io::Dimension::length: return "mm";
    case io::Dimension::angle: return "deg";
    case io::Dimension::angular_velocity: return "deg/s";
    case io::Dimension::velocity: return "mm/s";
    case io::Dimension::mass: return "g";
    default: return nullptr;  // a time in seconds is what a bare number says, and what is meant
  }
}

/// `text` when it is a non-zero number and nothing else (spaces aside), trimmed; nullopt otherwise.
/// A bare number is SI, which for a lab value or a set-up (metres, radians, kg) is almost never
/// what was meant; 0 is 0 in any unit.
std::optional<std::string> bare_nonzero_number(const std::string& text) {
  const auto b = text.find_first_not_of(' '), e = text.find_last_not_of(' ');
  if (b == std::string::npos) return std::nullopt;
  const std::string t = text.substr(b, e - b + 1);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || v == 0) return std::nullopt;
  return t;
}

/// A default in the unit a user would type (mm, deg, g, ...), SI when there is no such choice.
std::string display(double si, io::Dimension d) {
  const char* unit = usual_unit(d);
  const auto f = unit ? io::unit_factor(unit, d) : std::nullopt;
  if (!f) return io::format_scalar(si, d);
  return fmt::format("{:.6g} {}", si / *f, unit);
}

/// The --help text: what the command does and, generated from the rig table, every test's
/// set-up values with their defaults and dimensions.
std::string setup_help_text() {
  std::string s =
      "Set-up values (--setup NAME=VALUE, units accepted):\n";
  for (const calib::Rig& r : calib::rigs()) {
    s += fmt::format("  {} ({} in {}):\n", r.kind, r.quantity, r.display_unit);
    if (r.setup.empty()) s += "    none\n";
    for (const auto& p : r.setup)
      s += fmt::format("    {} = {} ({}): {}\n", p.name, display(p.default_value, p.dimension),
                       io::dimension_name(p.dimension), p.doc);
  }
  return s;
}

/// "NAME=VALUE" -> the rig's set-up value in SI, parsed with the dimension the rig gives it.
std::pair<std::string, double> parse_setup(const calib::Rig& rig, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError(fmt::format("--setup '{}': expected NAME=VALUE, e.g. drop_height=300mm", text));
  const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
  for (const auto& p : rig.setup) {
    if (p.name != name) continue;
    if (const char* unit = usual_unit(p.dimension); unit && bare_nonzero_number(value))
      throw UsageError(fmt::format("--setup {}: a number without its unit (it would be SI: {} {}), expected e.g. "
                                   "'{}={} {}' (a {})",
                                   text, value, io::si_unit(p.dimension), name, value, unit,
                                   io::dimension_name(p.dimension)));
    const io::ParsedValue v = io::parse_scalar(value, p.dimension);
    if (!v.value) throw UsageError(fmt::format("--setup {}: {}", name, v.error));
    return {name, *v.value};
  }
  std::string names;
  for (const auto& p : rig.setup) names += (names.empty() ? "" : ", ") + std::string(p.name);
  throw UsageError(fmt::format("--setup {}: the {} test has no such set-up value (it takes: {})", name,
                               rig.kind, names.empty() ? "none" : names));
}

}  // namespace

std::string setup_help() { return setup_help_text(); }

void add_test_args(CLI::App& app, TestArgs& a, int default_repeats) {
  a.repeats = default_repeats;
  std::vector<std::string> kinds;
  for (const calib::Rig& r : calib::rigs()) kinds.emplace_back(r.kind);
  app.add_option("kind", a.kind, "Which test")->required()->check(CLI::IsMember(kinds));
  app.add_option("--deck", a.deck, "Deck file (materials, interactions, physics, particle types)")->required();
  app.add_option("--particle", a.particle, "Particle type tested");
  app.add_option("--surface", a.surface, "Material of the board (equipment: a plate; bulk: a cluster board)")
      ->required();
  app.add_option("--funnel", a.funnel, "Repose: material of the funnel (default: the deck's first steel, else first other equipment)");
  app.add_option("--blend", a.blend, "Repose of a mixture: \"TYPE:FRACTION,...\" by mass (instead of --particle)");
  app.add_option("--setup", a.setup, "Set-up value NAME=VALUE (with a unit), repeatable")->take_all();
  app.add_option("--set", a.set, "Change a deck parameter first, PATH=VALUE (as in demcal check), repeatable")
      ->take_all();
  app.add_option("--repeats", a.repeats, fmt::format("Repeats with seeds S, S+1, ... (default {})", default_repeats))
      ->check(CLI::Range(1, 100000));
  app.add_option("--seed", a.seed, "Seed of the first repeat (default 1)")->check(whole_number());
  app.add_option("--jobs", a.jobs, "Simulations at once (default 0 = all cores; results do not depend on it)")
      ->check(CLI::Range(0, 1024));
  app.add_option("--engine", a.engine,
                 "Engine: bundled (default) or liggghts (LIGGGHTS 3.8, Debian package `liggghts`; the same "
                 "scene exported and measured the same way, docs/liggghts.md)")
      ->check(CLI::IsMember({"bundled", "liggghts"}));
  app.add_option("--mpi", a.mpi, "--engine liggghts: MPI ranks per simulation (default 1; > 1 runs mpirun -np N)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--liggghts", a.liggghts,
                 "--engine liggghts: the executable (default: liggghts on PATH; one the shell cannot run is exit code 2)");
  app.add_flag("--json", a.json, "Print the result as JSON");
}

io::Deck load_test_deck(const TestArgs& a) {
  io::Deck deck = load_deck(a.deck);
  for (const auto& s : a.set) calib::apply_assignment(deck, s);
  return deck;
}

calib::TestSpec test_spec(const TestArgs& a) {
  const calib::Rig* rig = calib::find_rig(a.kind);
  if (!rig) throw UsageError(fmt::format("unknown test '{}'", a.kind));
  calib::TestSpec spec;
  spec.kind = a.kind;
  spec.particle = a.particle;
  spec.surface = a.surface;
  if (!a.funnel.empty() && a.kind != "repose")
    throw UsageError(fmt::format("--funnel {}: the {} test has no funnel (repose tests only)", a.funnel, a.kind));
  spec.funnel = a.funnel;
  if (!a.blend.empty()) {
    if (!a.particle.empty()) throw UsageError("give --particle or --blend, not both");
    spec.blend = calib::parse_blend(a.blend);
  } else if (a.particle.empty()) {
    throw UsageError("--particle is required (or --blend for a repose mixture)");
  }
  for (const auto& s : a.setup) {
    const auto [name, value] = parse_setup(*rig, s);
    if (!spec.setup.emplace(name, value).second)
      throw UsageError(fmt::format("--setup {}: given twice, expected each set-up value once", name));
  }
  return spec;
}

calib::TestOptions test_options(const TestArgs& a) {
  calib::TestOptions o;
  o.repeats = a.repeats;
  o.seed = a.seed;
  o.jobs = a.jobs;
  o.vtk_dir = a.vtk;
  o.engine = a.engine;
  o.mpi_ranks = a.mpi;
  o.liggghts_command = a.liggghts;
  if (a.engine == "liggghts") calib::find_liggghts(a.liggghts);  // a missing LIGGGHTS fails before any run
  return o;
}

double parse_measurement(const std::string& kind, const std::string& text, const std::string& option) {
  const calib::Rig* rig = calib::find_rig(kind);
  if (!rig) throw UsageError(fmt::format("unknown test '{}'", kind));
  // A bare number is SI (metres, radians), which a lab reading never is: "--target 20" for a
  // 20 mm rebound would be 20 m, and the sweep would read a restitution of 25. Asked for its unit.
  if (const auto number = bare_nonzero_number(text))
    throw UsageError(fmt::format("{} '{}': a number without its unit, expected e.g. '{} {}' (the {} test measures a {})",
                                 option, text, *number, rig->display_unit, kind, io::dimension_name(rig->dimension)));
  const io::ParsedValue v = io::parse_scalar(text, rig->dimension);
  if (!v.value)
    throw UsageError(fmt::format("{} '{}': {} (the {} test measures a {}, e.g. in {})", option, text, v.error, kind,
                                 io::dimension_name(rig->dimension), rig->display_unit));
  return *v.value;
}

}  // namespace demcal::cli
