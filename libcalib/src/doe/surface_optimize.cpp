// optimize_surface: Derringer-Suich desirability maximised by multi-start Nelder-Mead in coded units.
#include <algorithm>
#include <cmath>
#include <random>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "demcal/calib/surface_optimize.hpp"
#include "design_util.hpp"

namespace demcal::calib {
namespace {

using Goal = ResponseGoal::Goal;

/// The goals with NaN limits replaced by the observed range, checked.
std::vector<ResponseGoal> resolve(const std::vector<ResponseGoal>& goals) {
  if (goals.empty()) throw DesignError("optimize_surface: no goals");
  std::vector<ResponseGoal> out = goals;
  const auto& f0 = goals.front().model.factors;
  for (auto& g : out) {
    if (g.model.n == 0) throw DesignError("optimize_surface: a goal's model was not fitted");
    const auto& f = g.model.factors;
    bool same = f.size() == f0.size();
    for (std::size_t j = 0; same && j < f.size(); ++j)
      same = f[j].name == f0[j].name && f[j].low == f0[j].low && f[j].high == f0[j].high;
    if (!same) throw DesignError("optimize_surface: every goal's model must use the same factors and ranges");
    if (std::isnan(g.lower)) g.lower = g.model.y.minCoeff();
    if (std::isnan(g.upper)) g.upper = g.model.y.maxCoeff();
    const std::string who = "optimize_surface: goal on " + g.model.response;
    if (!(g.lower < g.upper) && g.goal != Goal::in_range)
      throw DesignError(fmt::format("{}: lower {} must be below upper {}", who, g.lower, g.upper));
    if (!(g.lower <= g.upper)) throw DesignError(fmt::format("{}: lower {} above upper {}", who, g.lower, g.upper));
    if (g.goal == Goal::target && !(g.target >= g.lower && g.target <= g.upper))
      throw DesignError(fmt::format("{}: target {} outside [{}, {}]", who, g.target, g.lower, g.upper));
    if (!(g.weight_lower > 0) || !(g.weight_upper > 0) || !(g.importance > 0))
      throw DesignError(who + ": weights and importance must be > 0");
  }
  return out;
}

/// How far y is from where its desirability becomes positive, in units of the goal's range.
double violation(const ResponseGoal& g, double y) {
  const double span = std::max(g.upper - g.lower, 1e-300);
  switch (g.goal) {
    case Goal::minimize: return std::max(0.0, y - g.upper) / span;
    case Goal::maximize: return std::max(0.0, g.lower - y) / span;
    default: return (std::max(0.0, g.lower - y) + std::max(0.0, y - g.upper)) / span;
  }
}

/// Tie-break among equally desirable points: distance from the ideal, in units of the range.
double closeness(const ResponseGoal& g, double y) {
  const double span = std::max(g.upper - g.lower, 1e-300);
  switch (g.goal) {
    case Goal::minimize: return (y - g.lower) / span;
    case Goal::maximize: return (g.upper - y) / span;
    case Goal::target: return std::abs(y - g.target) / span;
    case Goal::in_range: return 0.0;
  }
  return 0.0;
}

struct Evaluated {
  SurfaceSolution s;
  double objective = 0, tie = 0;
};

Evaluated evaluate(const std::vector<ResponseGoal>& goals, const Eigen::VectorXd& z) {
  Evaluated e;
  e.s.coded = z;
  e.s.actual = z;
  const auto& f = goals.front().model.factors;
  for (Eigen::Index j = 0; j < z.size(); ++j) e.s.actual[j] = f[static_cast<std::size_t>(j)].to_actual(z[j]);
  double log_sum = 0, weight = 0, miss = 0;
  bool zero = false;
  for (const auto& g : goals) {
    const double y = g.model.predict_coded(z);
    const double d = desirability(g, y);
    e.s.responses.push_back(y);
    e.s.desirabilities.push_back(d);
    weight += g.importance;
    if (d <= 0) zero = true, miss += violation(g, y);
    else log_sum += g.importance * std::log(d);
    e.tie += closeness(g, y);
  }
  e.s.desirability = zero ? 0.0 : std::exp(log_sum / weight);
  // Minimised: -D where some desirability exists, else the distance to it (continuous at D = 0).
  e.objective = zero ? miss : -e.s.desirability;
  return e;
}

Eigen::VectorXd clamp(const Eigen::VectorXd& z, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  return z.cwiseMax(lo).cwiseMin(hi);
}

/// Nelder-Mead (reflection 1, expansion 2, contraction 1/2, shrink 1/2) on f(clamp(z)).
Eigen::VectorXd nelder_mead(const std::vector<ResponseGoal>& goals, const Eigen::VectorXd& start,
                            const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, const SurfaceOptimizeOptions& o) {
  const auto k = start.size();
  auto f = [&](const Eigen::VectorXd& z) { return evaluate(goals, clamp(z, lo, hi)).objective; };
  std::vector<Eigen::VectorXd> x(static_cast<std::size_t>(k + 1), start);
  std::vector<double> fx(static_cast<std::size_t>(k + 1));
  for (Eigen::Index j = 0; j < k; ++j) {
    const double step = 0.25 * (hi[j] - lo[j]);
    x[static_cast<std::size_t>(j + 1)][j] += start[j] + step > hi[j] ? -step : step;
  }
  for (std::size_t i = 0; i < x.size(); ++i) fx[i] = f(x[i]);
  int evaluations = static_cast<int>(x.size());
  std::vector<std::size_t> idx(x.size());
  while (evaluations < o.max_evaluations) {
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return fx[a] < fx[b]; });
    const std::size_t best = idx.front(), worst = idx.back(), second = idx[idx.size() - 2];
    double size = 0;
    for (const auto& v : x) size = std::max(size, (v - x[best]).cwiseAbs().maxCoeff());
    if (size < o.tolerance) break;
    Eigen::VectorXd centroid = Eigen::VectorXd::Zero(k);
    for (std::size_t i = 0; i < x.size(); ++i)
      if (i != worst) centroid += x[i] / static_cast<double>(k);
    const Eigen::VectorXd r = centroid + (centroid - x[worst]);
    const double fr = f(r);
    ++evaluations;
    if (fr < fx[best]) {
      const Eigen::VectorXd e = centroid + 2.0 * (centroid - x[worst]);
      const double fe = f(e);
      ++evaluations;
      if (fe < fr) x[worst] = e, fx[worst] = fe;
      else x[worst] = r, fx[worst] = fr;
    } else if (fr < fx[second]) {
      x[worst] = r, fx[worst] = fr;
    } else {
      const Eigen::VectorXd c = fr < fx[worst] ? Eigen::VectorXd(centroid + 0.5 * (r - centroid))
                                               : Eigen::VectorXd(centroid + 0.5 * (x[worst] - centroid));
      const double fc = f(c);
      ++evaluations;
      if (fc < std::min(fr, fx[worst])) {
        x[worst] = c, fx[worst] = fc;
      } else {
        for (std::size_t i = 0; i < x.size(); ++i)
          if (i != best) x[i] = x[best] + 0.5 * (x[i] - x[best]), fx[i] = f(x[i]), ++evaluations;
      }
    }
  }
  const auto at = std::min_element(fx.begin(), fx.end()) - fx.begin();
  return clamp(x[static_cast<std::size_t>(at)], lo, hi);
}

}  // namespace

std::string to_string(ResponseGoal::Goal goal) {
  switch (goal) {
    case Goal::minimize: return "minimize";
    case Goal::maximize: return "maximize";
    case Goal::target: return "target";
    case Goal::in_range: return "in-range";
  }
  return "unknown";
}

double desirability(const ResponseGoal& g, double y) {
  const double L = g.lower, U = g.upper, T = g.target;
  switch (g.goal) {
    case Goal::minimize:
      if (y <= L) return 1.0;
      if (y >= U) return 0.0;
      return std::pow((U - y) / (U - L), g.weight_upper);
    case Goal::maximize:
      if (y >= U) return 1.0;
      if (y <= L) return 0.0;
      return std::pow((y - L) / (U - L), g.weight_lower);
    case Goal::target:
      if (y < L || y > U) return 0.0;
      if (y <= T) return T == L ? 1.0 : std::pow((y - L) / (T - L), g.weight_lower);
      return U == T ? 1.0 : std::pow((U - y) / (U - T), g.weight_upper);
    case Goal::in_range: return y >= L && y <= U ? 1.0 : 0.0;
  }
  return 0.0;
}

bool SurfaceOptimizeOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string why) {
    if (error) *error = std::move(why);
    return false;
  };
  if (starts < 0) return fail("starts must be >= 0");
  if (solutions < 1) return fail("solutions must be >= 1");
  if (!(min_distance >= 0)) return fail("min_distance must be >= 0");
  if (max_evaluations < 10) return fail("max_evaluations must be >= 10");
  if (!(tolerance > 0)) return fail("tolerance must be > 0");
  if (lower_bounds.size() != upper_bounds.size()) return fail("lower_bounds and upper_bounds differ in size");
  if (lower_bounds.size() && !(lower_bounds.array() < upper_bounds.array()).all())
    return fail("every lower bound must be below its upper bound");
  return true;
}

SurfaceOptimum optimize_surface(const std::vector<ResponseGoal>& input, const SurfaceOptimizeOptions& o) {
  std::string error;
  if (!o.IsValid(&error)) throw DesignError(error);
  const auto goals = resolve(input);
  const auto& factors = goals.front().model.factors;
  const auto k = static_cast<Eigen::Index>(factors.size());
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(k, -1.0), hi = Eigen::VectorXd::Constant(k, 1.0);
  if (o.lower_bounds.size()) {
    if (o.lower_bounds.size() != k) throw DesignError("optimize_surface: bounds need one value per factor");
    lo = o.lower_bounds, hi = o.upper_bounds;
  }
  // Starts: the centre, the corners (k <= 6), then uniform random points.
  std::vector<Eigen::VectorXd> starts{0.5 * (lo + hi)};
  if (k <= 6)
    for (int c = 0; c < (1 << k); ++c) {
      Eigen::VectorXd z(k);
      for (Eigen::Index j = 0; j < k; ++j) z[j] = (c >> j) & 1 ? hi[j] : lo[j];
      starts.push_back(z);
    }
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int s = 0; s < o.starts; ++s) {
    Eigen::VectorXd z(k);
    for (Eigen::Index j = 0; j < k; ++j) z[j] = lo[j] + u(rng) * (hi[j] - lo[j]);
    starts.push_back(z);
  }
  std::vector<Evaluated> found;
  for (const auto& s : starts) found.push_back(evaluate(goals, nelder_mead(goals, s, lo, hi, o)));
  std::stable_sort(found.begin(), found.end(), [](const Evaluated& a, const Evaluated& b) {
    if (std::abs(a.s.desirability - b.s.desirability) > 1e-9) return a.s.desirability > b.s.desirability;
    if (a.s.desirability == 0 && a.objective != b.objective) return a.objective < b.objective;
    return a.tie < b.tie;
  });
  SurfaceOptimum out;
  out.factors = factors;
  out.starts = static_cast<int>(starts.size());
  for (const auto& g : goals) {
    out.responses.push_back(g.model.response);
    out.goals.push_back(fmt::format("{}{} [{}, {}]", to_string(g.goal),
                                    g.goal == Goal::target ? " " + detail::format_number(g.target) : "",
                                    detail::format_number(g.lower), detail::format_number(g.upper)));
  }
  for (const auto& e : found) {
    if (static_cast<int>(out.solutions.size()) >= o.solutions) break;
    const bool distinct = std::all_of(out.solutions.begin(), out.solutions.end(), [&](const SurfaceSolution& s) {
      return (s.coded - e.s.coded).norm() >= o.min_distance;
    });
    if (distinct) out.solutions.push_back(e.s);
  }
  return out;
}

std::string SurfaceOptimum::text() const {
  std::string out = fmt::format("Optimisation on the fitted surface: {} starts, {} distinct solutions\n", starts,
                                solutions.size());
  for (std::size_t g = 0; g < responses.size(); ++g) out += fmt::format("  {}: {}\n", responses[g], goals[g]);
  out += fmt::format("{:>4}", "No.");
  for (const auto& f : factors) out += fmt::format("{:>14}", f.name);
  for (const auto& r : responses) out += fmt::format("{:>14}", r);
  out += fmt::format("{:>14}\n", "Desirability");
  for (std::size_t i = 0; i < solutions.size(); ++i) {
    out += fmt::format("{:>4}", i + 1);
    for (Eigen::Index j = 0; j < solutions[i].actual.size(); ++j) out += fmt::format("{:>14.6g}", solutions[i].actual[j]);
    for (const double y : solutions[i].responses) out += fmt::format("{:>14.6g}", y);
    out += fmt::format("{:>14.4f}\n", solutions[i].desirability);
  }
  return out;
}

std::string SurfaceOptimum::json() const {
  nlohmann::json j;
  j["starts"] = starts;
  j["factors"] = nlohmann::json::array();
  for (const auto& f : factors) j["factors"].push_back({{"name", f.name}, {"low", f.low}, {"high", f.high}, {"unit", f.unit}});
  j["responses"] = responses;
  j["goals"] = goals;
  j["solutions"] = nlohmann::json::array();
  for (const auto& s : solutions)
    j["solutions"].push_back({{"coded", std::vector<double>(s.coded.data(), s.coded.data() + s.coded.size())},
                              {"actual", std::vector<double>(s.actual.data(), s.actual.data() + s.actual.size())},
                              {"responses", s.responses},
                              {"desirabilities", s.desirabilities},
                              {"desirability", s.desirability}});
  return j.dump(2);
}

}  // namespace demcal::calib
