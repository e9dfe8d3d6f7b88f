// demcal test KIND --deck D --particle P --surface S [--blend "A:0.6,B:0.4"] [--setup NAME=VALUE ...]
//   [--set PATH=VALUE ...] [--repeats N] [--seed S] [--jobs N] [--json] [--vtk DIR]
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "command.hpp"
#include "common.hpp"
#include "demcal/calib/param_path.hpp"
#include "demcal/calib/virtual_test.hpp"
#include "demcal/io/units.hpp"
#include "progress.hpp"

namespace demcal::cli {

namespace {

/// A default in the unit a user would type (mm, deg, g, ...), SI when there is no such choice.
std::string display(double si, io::Dimension d) {
  const char* unit = nullptr;
  switch (d) {
    case io::Dimension::length: unit = "mm"; break;
    case io::Dimension::angle: unit = "deg"; break;
    case io::Dimension::angular_velocity: unit = "deg/s"; break;
    case io::Dimension::velocity: unit = "mm/s"; break;
    case io::Dimension::mass: unit = "g"; break;
    default: break;
  }
  const auto f = unit ? io::unit_factor(unit, d) : std::nullopt;
  if (!f) return io::format_scalar(si, d);
  return fmt::format("{:.6g} {}", si / *f, unit);
}

/// The --help text: what the command does and, generated from the rig table, every test's
/// set-up values with their defaults and dimensions.
std::string description() {
  std::string s =
      "Run a virtual lab test (the seed paper's bench tests) on the deck's materials, interactions,\n"
      "physics and particle types: the test builds its own scene (the deck's geometry, particles and\n"
      "factories are ignored), runs it on the bundled engine and measures it as the lab does. Repeats\n"
      "draw orientation and size with seeds S, S+1, ...; prints the mean, its spread and every\n"
      "repeat's value (--json: the same as JSON). A repeat that fails (unstable, nothing measured)\n"
      "is reported, not fatal; exit code 1 when every repeat failed, 2 for a bad spec.\n"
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

void add_test(CLI::App& app) {
  struct Args {
    std::string kind, deck, particle, surface, blend, vtk;
    std::vector<std::string> setup, set;
    int repeats = 1, jobs = 0;
    unsigned long seed = 1;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  app.description(description());
  std::vector<std::string> kinds;
  for (const calib::Rig& r : calib::rigs()) kinds.emplace_back(r.kind);
  app.add_option("kind", args->kind, "Which test")->required()->check(CLI::IsMember(kinds));
  app.add_option("--deck", args->deck, "Deck file (materials, interactions, physics, particle types)")->required();
  app.add_option("--particle", args->particle, "Particle type tested");
  app.add_option("--surface", args->surface, "Material of the board (equipment: a plate; bulk: a cluster board)")
      ->required();
  app.add_option("--blend", args->blend, "Repose of a mixture: \"TYPE:FRACTION,...\" by mass (instead of --particle)");
  app.add_option("--setup", args->setup, "Set-up value NAME=VALUE (with a unit), repeatable")->take_all();
  app.add_option("--set", args->set, "Change a deck parameter first, PATH=VALUE (as in demcal check), repeatable")
      ->take_all();
  app.add_option("--repeats", args->repeats, "Repeats with seeds S, S+1, ... (default 1)")->check(CLI::Range(1, 100000));
  app.add_option("--seed", args->seed, "Seed of the first repeat (default 1)");
  app.add_option("--jobs", args->jobs, "Simulations at once (default 0 = all cores; results do not depend on it)")
      ->check(CLI::Range(0, 1024));
  app.add_flag("--json", args->json, "Print the measurement as JSON");
  app.add_option("--vtk", args->vtk, "Write ParaView files of every repeat to DIR/repeat_K/");
  app.callback([args] {
    const calib::Rig* rig = calib::find_rig(args->kind);
    if (!rig) throw UsageError(fmt::format("unknown test '{}'", args->kind));
    io::Deck deck = load_deck(args->deck);
    for (const auto& a : args->set) calib::apply_assignment(deck, a);

    calib::TestSpec spec;
    spec.kind = args->kind;
    spec.particle = args->particle;
    spec.surface = args->surface;
    if (!args->blend.empty()) {
      if (!args->particle.empty()) throw UsageError("give --particle or --blend, not both");
      spec.blend = calib::parse_blend(args->blend);
    } else if (args->particle.empty()) {
      throw UsageError("--particle is required (or --blend for a repose mixture)");
    }
    for (const auto& s : args->setup) spec.setup.insert(parse_setup(*rig, s));

    calib::TestOptions options;
    options.repeats = args->repeats;
    options.seed = args->seed;
    options.jobs = args->jobs;
    options.vtk_dir = args->vtk;
    JobProgressBar bar(args->kind);
    options.progress = [&bar](const calib::JobProgress& p) { bar.update(p); };
    const calib::Measurement m = calib::run_virtual_test(deck, spec, options);
    bar.finish();
    print_result(args->json ? m.json() : m.text());
    if (m.repeats_ok == 0)
      throw std::runtime_error(fmt::format("every repeat of the {} test failed", m.kind));
  });
}

}  // namespace demcal::cli
