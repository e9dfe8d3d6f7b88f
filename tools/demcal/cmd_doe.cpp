// demcal doe box-behnken|ccd|plackett-burman|factorial|lhs --factor NAME=LO:HI[:UNIT] ... [--center N]
//   [--seed S] [--fraction P | --generators "D=ABC,..."] [--runs N] [--levels 2|3] [--alpha rotatable|face]
//   [--inscribed] [--replicates N] [--randomize] [-o design.csv] [--json]
#include <memory>
#include <sstream>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common.hpp"
#include "demcal/calib/param_path.hpp"
#include "demcal/calib/doe.hpp"
#include "demcal/io/atomic_file.hpp"

namespace demcal::cli {
namespace {

struct Args {
  std::string kind, output, alpha = "rotatable", generators;
  std::vector<std::string> factors;
  int center = -1, runs = 0, levels = 2, replicates = 1, fraction = 0;
  std::uint64_t seed = 1;
  bool inscribed = false, randomize = false, json = false;
};

double number(const std::string& s, const std::string& what) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size()) throw UsageError(fmt::format("{}: '{}' is not a number", what, s));
  return v;
}

/// "NAME=LO:HI" or "NAME=LO:HI:UNIT"; the name may itself hold ':' (a parameter path), so split at
/// the last '='.
calib::Factor parse_factor(const std::string& text) {
  const auto eq = text.rfind('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError(fmt::format("--factor '{}': expected NAME=LO:HI or NAME=LO:HI:UNIT", text));
  calib::Factor f;
  f.name = text.substr(0, eq);
  std::vector<std::string> parts;
  std::stringstream range(text.substr(eq + 1));
  for (std::string p; std::getline(range, p, ':');) parts.push_back(p);
  if (parts.size() < 2 || parts.size() > 3)
    throw UsageError(fmt::format("--factor '{}': expected NAME=LO:HI or NAME=LO:HI:UNIT", text));
  f.low = number(parts[0], "--factor " + f.name + " low");
  f.high = number(parts[1], "--factor " + f.name + " high");
  if (parts.size() == 3) f.unit = parts[2];
  if (!(f.low < f.high)) throw UsageError(fmt::format("--factor '{}': low must be below high", text));
  return f;
}

calib::DesignOptions options_from(const Args& a) {
  calib::DesignOptions o;
  if (a.kind == "box-behnken" || a.kind == "bbd") o.kind = calib::DesignKind::box_behnken;
  else if (a.kind == "ccd" || a.kind == "central-composite") o.kind = calib::DesignKind::central_composite;
  else if (a.kind == "plackett-burman" || a.kind == "pb") o.kind = calib::DesignKind::plackett_burman;
  else if (a.kind == "lhs" || a.kind == "latin-hypercube") o.kind = calib::DesignKind::latin_hypercube;
  else if (a.kind == "factorial")
    o.kind = a.fraction > 0 || !a.generators.empty() ? calib::DesignKind::fractional_factorial
                                                     : calib::DesignKind::full_factorial;
  else
    throw UsageError("design '" + a.kind + "': expected box-behnken, ccd, plackett-burman, factorial or lhs");
  o.centre_points = a.center;
  o.runs = a.runs;
  o.levels = a.levels;
  o.replicates = a.replicates;
  o.fraction = a.fraction > 0 ? a.fraction : 1;
  std::stringstream gens(a.generators);
  for (std::string g; std::getline(gens, g, ',');)
    if (!g.empty()) o.generators.push_back(g);
  if (a.alpha == "face" || a.alpha == "face-centred" || a.alpha == "face-centered")
    o.alpha_kind = calib::DesignOptions::Alpha::face_centred;
  else if (a.alpha != "rotatable")
    throw UsageError("--alpha '" + a.alpha + "': expected rotatable or face");
  o.inscribed = a.inscribed;
  o.randomize = a.randomize;
  o.seed = a.seed;
  std::string error;
  if (!o.IsValid(&error)) throw UsageError(error);
  return o;
}

}  // namespace

void add_doe(CLI::App& app) {
  auto args = std::make_shared<Args>();
  app.description(
      "Write a design of experiments as CSV: run, standard order, point type, each factor in coded units\n"
      "(low = -1, high = +1) and in actual units. Add a response column after running it and read it back\n"
      "with `demcal rsm`. Designs:\n"
      "  box-behnken      3 to 7 factors, three levels, default 5 centre points\n"
      "  ccd              central composite: 2^k factorial + 2k axial points (--alpha rotatable: alpha =\n"
      "                   (2^k)^(1/4), beyond the range unless --inscribed; face: alpha = 1), default 6 centres\n"
      "  plackett-burman  two-level screening in 8, 12, 16, 20 or 24 runs (--runs; default the smallest)\n"
      "  factorial        full (--levels 2|3) or fractional 2^(k-p) (--fraction P with Montgomery's\n"
      "                   generators, or --generators \"D=ABC,E=-AB\" in factor letters A, B, ...)\n"
      "  lhs              maximin latin hypercube, --runs N (default 10 per factor), --seed S\n"
      "Factors: --factor NAME=LO:HI or NAME=LO:HI:UNIT (repeat; the name may be a parameter path).");
  app.add_option("design", args->kind, "box-behnken | ccd | plackett-burman | factorial | lhs")->required();
  app.add_option("--factor", args->factors, "NAME=LO:HI[:UNIT], one per factor, in order")->required();
  app.add_option("--center", args->center, "Centre points (-1 = the design's default)")->capture_default_str();
  app.add_option("--runs", args->runs, "Runs of a latin hypercube or a Plackett-Burman design (0 = default)")
      ->capture_default_str();
  app.add_option("--levels", args->levels, "Levels of a full factorial, 2 or 3")->capture_default_str();
  app.add_option("--fraction", args->fraction, "p of a 2^(k-p) fractional factorial (standard generators)");
  app.add_option("--generators", args->generators, "Generators of a fractional factorial, e.g. \"D=ABC,E=AB\"");
  app.add_option("--alpha", args->alpha, "Central composite axial distance: rotatable | face")->capture_default_str();
  app.add_flag("--inscribed", args->inscribed, "Central composite: shrink so the axial points sit at LO and HI");
  app.add_option("--replicates", args->replicates, "Copies of the design before the centre points")
      ->capture_default_str();
  app.add_flag("--randomize", args->randomize, "Shuffle the run order (standard order kept in a column)");
  app.add_option("--seed", args->seed, "Seed of the latin hypercube and of --randomize")
      ->check(whole_number())
      ->capture_default_str();
  app.add_option("-o,--output", args->output, "CSV file to write (atomically); stdout when omitted");
  app.add_flag("--json", args->json, "Print the design as JSON (coded and actual runs) instead of a summary");
  app.callback([args] {
    const auto& a = *args;
    check_output_file(a.output, "-o");
    std::vector<calib::Factor> factors;
    for (const auto& f : a.factors) factors.push_back(parse_factor(f));
    const calib::Design d = calib::make_design(factors, options_from(a));
    // A factor that is a parameter path (written without a unit: SI) must stay where the
    // parameter can go: a rotatable central composite's axial points lie beyond the range.
    for (Eigen::Index j = 0; j < d.actual.cols(); ++j) {
      const calib::Factor& f = d.factors[static_cast<std::size_t>(j)];
      if (!f.unit.empty()) continue;
      for (const double v : {d.actual.col(j).minCoeff(), d.actual.col(j).maxCoeff()})
        if (const auto why = calib::parameter_value_problem(f.name, v))
          throw UsageError(fmt::format("--factor {}={}:{}: the design's runs reach {:.4g}, a value the parameter cannot "
                                       "take ({}){}",
                                       f.name, f.low, f.high, v, *why,
                                       d.kind == calib::DesignKind::central_composite
                                           ? ": the axial points lie beyond the range; narrow it, or use --alpha face "
                                             "or --inscribed"
                                           : ": narrow the range"));
    }
    if (!a.output.empty()) io::write_file_atomic(a.output, d.csv());
    if (a.json) {
      nlohmann::json j;
      j["design"] = calib::to_string(d.kind);
      j["description"] = d.description;
      j["alpha"] = d.alpha;
      j["runs"] = nlohmann::json::array();
      for (int i = 0; i < d.runs(); ++i) {
        std::vector<double> c(d.coded.cols()), v(d.actual.cols());
        for (Eigen::Index k = 0; k < d.coded.cols(); ++k) c[k] = d.coded(i, k), v[k] = d.actual(i, k);
        j["runs"].push_back({{"run", i + 1}, {"std_order", d.standard_order[i]}, {"type", d.point_type[i]},
                             {"coded", c}, {"actual", v}});
      }
      j["factors"] = nlohmann::json::array();
      for (const auto& f : d.factors) j["factors"].push_back({{"name", f.name}, {"low", f.low}, {"high", f.high}, {"unit", f.unit}});
      if (!a.output.empty()) j["output"] = a.output;
      print_result(j.dump(2) + "\n");
    } else if (a.output.empty()) {
      print_result(d.csv());
    } else {
      print_result(fmt::format("{}\n{} runs written to {}\n", d.description, d.runs(), a.output));
    }
  });
}

}  // namespace demcal::cli
