// demcal rsm DATA.csv (--factors A,B,C | --factor NAME[=LO:HI] ...) --response COL
//   [--coded-levels NAME=LO:HI,...] [--order 1|2fi|2] [--terms "A,B,A*B"] [--eliminate P] [--no-hierarchy]
//   [--minimize | --maximize | --target T] [--lower L] [--upper U] [--solutions N] [--seed S] [--json]
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common.hpp"
#include "demcal/calib/rsm.hpp"
#include "demcal/calib/surface_optimize.hpp"

namespace demcal::cli {
namespace {

struct Args {
  std::string data, response, order = "2", terms;
  std::vector<std::string> factors, factor_list, coded_levels;
  double eliminate = 0, lower = NAN, upper = NAN;
  std::optional<double> target;
  bool no_hierarchy = false, minimize = false, maximize = false, json = false;
  int solutions = 5;
  std::uint64_t seed = 1;
};

/// "NAME" (range from the data) or "NAME=LO:HI" (the coding range given).
std::pair<std::string, calib::Factor> parse_factor(const std::string& text, const char* option = "--factor") {
  const auto eq = text.rfind('=');
  calib::Factor range{"", 0.0, 0.0, ""};  // low >= high: "from the data"
  if (eq == std::string::npos) return {text, range};
  const std::string name = text.substr(0, eq), spec = text.substr(eq + 1);
  const auto colon = spec.find(':');
  try {
    std::size_t u1 = 0, u2 = 0;
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    range.low = std::stod(spec.substr(0, colon), &u1);
    range.high = std::stod(spec.substr(colon + 1), &u2);
    if (u1 != colon || u2 != spec.size() - colon - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw UsageError(fmt::format("{} '{}': expected NAME or NAME=LO:HI", option, text));
  }
  if (!(range.low < range.high)) throw UsageError(fmt::format("{} '{}': low must be below high", option, text));
  return {name, range};
}

/// --coded-levels NAME=LO:HI: the column holds coded levels -1 .. +1 (as a published design table
/// prints them) and LO, HI are the actual values at -1 and +1, so the equation comes out in actual
/// units too. The data is mapped to actual values once; the fit then codes them back exactly.
/// NAME is the factor as given (`columns`) or its header name; `ranges` are --factor's (low >= high: none).
void apply_coded_levels(const std::vector<std::string>& specs, const std::vector<std::string>& columns,
                        const std::vector<calib::Factor>& ranges, const std::string& path, calib::RsmData& d) {
  std::vector<bool> done(d.factors.size(), false);
  for (const auto& spec : specs) {
    auto [name, levels] = parse_factor(spec, "--coded-levels");
    if (!(levels.low < levels.high))
      throw UsageError(fmt::format("--coded-levels '{}': expected NAME=LO:HI (the actual values at -1 and +1)", spec));
    std::size_t i = 0;
    while (i < d.factors.size() && d.factors[i].name != name && columns[i] != name) ++i;
    if (i == d.factors.size())
      throw UsageError(fmt::format("--coded-levels '{}': {} is not one of the factors", spec, name));
    if (done[i]) throw UsageError(fmt::format("--coded-levels: {} is given twice", name));
    if (ranges[i].low < ranges[i].high)
      throw UsageError(fmt::format("--coded-levels '{}': --factor gives {} a range already; give it once", spec, name));
    done[i] = true;
    const double mid = 0.5 * (levels.low + levels.high), half = 0.5 * (levels.high - levels.low);
    for (Eigen::Index r = 0; r < d.actual.rows(); ++r) {
      const double c = d.actual(r, static_cast<Eigen::Index>(i));
      if (!(std::abs(c) <= 1.0 + 1e-9))
        throw UsageError(fmt::format("{}:{}: column {} holds {}; --coded-levels expects coded levels between -1 "
                                     "and +1", path, d.lines.at(static_cast<std::size_t>(r)), name, c));
      d.actual(r, static_cast<Eigen::Index>(i)) = mid + c * half;
    }
    d.factors[i].low = levels.low;
    d.factors[i].high = levels.high;
  }
}

calib::RsmOptions options_from(const Args& a) {
  calib::RsmOptions o;
  if (a.order == "1" || a.order == "linear") o.order = calib::RsmOptions::Order::linear;
  else if (a.order == "2fi") o.order = calib::RsmOptions::Order::two_factor_interaction;
  else if (a.order == "2" || a.order == "quadratic") o.order = calib::RsmOptions::Order::quadratic;
  else throw UsageError("--order '" + a.order + "': expected 1, 2fi or 2");
  std::stringstream terms(a.terms);
  for (std::string t; std::getline(terms, t, ',');)
    if (!t.empty()) o.terms.push_back(t);
  o.eliminate_p = a.eliminate;
  o.hierarchical = !a.no_hierarchy;
  std::string error;
  if (!o.IsValid(&error)) throw UsageError(error);
  return o;
}

}  // namespace

void add_rsm(CLI::App& app) {
  auto args = std::make_shared<Args>();
  app.description(
      "Fit a response surface to a design's results (a CSV with a header row, e.g. the output of\n"
      "`demcal doe` with a response column added) and print the ANOVA table Design-Expert users read:\n"
      "model and per-term partial sums of squares, df, mean squares, F and p; residual, lack of fit and\n"
      "pure error (from replicated runs); R^2, adjusted and predicted R^2 (PRESS), C.V. %, adequate\n"
      "precision; the coefficients and the equations in coded and actual units.\n"
      "Factors are coded over the range of their column (low = -1, high = +1) unless --factor NAME=LO:HI\n"
      "gives one. With --minimize, --maximize or --target the surface is optimised (desirability,\n"
      "multiple starts) within the coded box [-1, 1] and the best distinct settings are listed, ranked,\n"
      "in actual units, for confirmation by simulation.");
  app.add_option("data", args->data, "CSV file with a header row")->required();
  // Two spellings of one list; CLI11 refills an option's vector, so they may not share one.
  auto* one = app.add_option("--factor", args->factors, "Factor column NAME or NAME=LO:HI (repeat, in order)");
  app.add_option("--factors", args->factor_list, "The factor columns in one list, e.g. A,B,C (each NAME or NAME=LO:HI)")
      ->delimiter(',')
      ->excludes(one);
  app.add_option("--coded-levels", args->coded_levels,
                 "NAME=LO:HI,...: the column holds coded levels -1..+1; LO, HI are the actual values at -1, +1")
      ->delimiter(',');
  app.add_option("--response", args->response, "Response column (name or 1-based number)")->required();
  app.add_option("--order", args->order, "Model: 1 (linear), 2fi (with interactions), 2 (quadratic)")
      ->capture_default_str();
  app.add_option("--terms", args->terms, "Explicit model terms instead of --order, e.g. \"X1,X2,X1*X2,X1^2\"");
  app.add_option("--eliminate", args->eliminate, "Backward elimination: drop terms while some p exceeds P (0 = off)")
      ->capture_default_str();
  app.add_flag("--no-hierarchy", args->no_hierarchy, "Let elimination drop a term that a kept term contains");
  auto* mn = app.add_flag("--minimize", args->minimize, "Optimise: the smallest response");
  auto* mx = app.add_flag("--maximize", args->maximize, "Optimise: the largest response");
  auto* tg = app.add_option("--target", args->target, "Optimise: the response closest to this value");
  mn->excludes(mx)->excludes(tg);
  mx->excludes(tg);
  app.add_option("--lower", args->lower, "Desirability lower limit (default: the smallest observed response)");
  app.add_option("--upper", args->upper, "Desirability upper limit (default: the largest observed response)");
  app.add_option("--solutions", args->solutions, "Distinct optimisation solutions to list")->capture_default_str();
  app.add_option("--seed", args->seed, "Seed of the optimiser's random starts")
      ->check(whole_number())
      ->capture_default_str();
  app.add_flag("--json", args->json, "Print the fit (and the solutions) as JSON");
  app.callback([args] {
    const auto& a = *args;
    std::vector<std::string> factors = a.factors;  // --factor, or else --factors (they exclude each other)
    factors.insert(factors.end(), a.factor_list.begin(), a.factor_list.end());
    if (factors.empty()) throw UsageError("no factors: give the factor columns, --factors A,B,C");
    const calib::RsmOptions options = options_from(a);
    std::vector<std::string> columns;
    std::vector<calib::Factor> ranges;
    for (const auto& f : factors) {
      auto [name, range] = parse_factor(f);
      columns.push_back(name);
      ranges.push_back(range);
    }
    calib::RsmData d = calib::read_rsm_csv(a.data, columns, a.response, ranges);
    apply_coded_levels(a.coded_levels, columns, ranges, a.data, d);
    const calib::RsmFit fit = calib::fit_rsm(d.factors, d.actual, d.y, options, d.response);
    std::optional<calib::SurfaceOptimum> best;
    if (a.minimize || a.maximize || a.target) {
      calib::ResponseGoal g;
      g.model = fit;
      g.goal = a.minimize ? calib::ResponseGoal::Goal::minimize
                          : a.maximize ? calib::ResponseGoal::Goal::maximize : calib::ResponseGoal::Goal::target;
      g.lower = a.lower;
      g.upper = a.upper;
      if (a.target) {
        g.target = *a.target;
        // A target outside the observed range still needs a ramp on both sides of it.
        if (std::isnan(g.lower)) g.lower = std::min(fit.y.minCoeff(), *a.target);
        if (std::isnan(g.upper)) g.upper = std::max(fit.y.maxCoeff(), *a.target);
      }
      calib::SurfaceOptimizeOptions o;
      o.solutions = a.solutions;
      o.seed = a.seed;
      std::string error;
      if (!o.IsValid(&error)) throw UsageError(error);
      best = calib::optimize_surface({g}, o);
    }
    if (a.json) {
      auto j = nlohmann::json::parse(fit.json());
      j["data"] = a.data;
      if (best) j["optimization"] = nlohmann::json::parse(best->json());
      print_result(j.dump(2) + "\n");
      return;
    }
    std::string out = fmt::format("{}: ", a.data) + fit.text();
    if (best) out += "\n" + best->text();
    print_result(out);
  });
}

}  // namespace demcal::cli
