#include "diagnose/grid_fit.hpp"

#include <algorithm>
#include <cmath>

namespace demcal::calib::diagnose_detail {
namespace {

using Points = std::vector<std::pair<std::vector<double>, Prediction>>;

/// The SimFit of one simulated point (standard errors 0 until refine_grid_fit).
SimFit grid_result(const SimFitProblem& problem, const std::vector<double>& values, const Prediction& p,
                   const std::vector<char>& use) {
  SimFit out;
  out.values = values;
  out.std_errors.assign(values.size(), 0.0);
  out.chi2 = chi_square(*problem.observations, p, use);
  for (std::size_t i = 0; i < problem.observations->y.size(); ++i) out.points += in_use(use, i);
  out.prediction = p;
  out.deck = deck_with(problem, values);
  out.ok = true;
  return out;
}

/// Index of the point with the smallest chi-square over `use`, or -1 when every point failed.
int best_index(const SimFitProblem& problem, const Points& pts, const std::vector<char>& use) {
  int best = -1;
  double c = INFINITY;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (pts[k].second.y.empty()) continue;
    const double ck = chi_square(*problem.observations, pts[k].second, use);
    if (ck < c) c = ck, best = static_cast<int>(k);
  }
  return best;
}

/// Along parameter j through `at`: the simulated points that differ from it in j only, as
/// (internal coordinate, chi-square), sorted, one per coordinate.
std::vector<std::pair<double, double>> line_through(const SimFitProblem& problem, const Points& pts,
                                                    const std::vector<double>& at, std::size_t j) {
  std::vector<std::pair<double, double>> line;
  for (const auto& [v, p] : pts) {
    if (p.y.empty()) continue;
    bool same = true;
    for (std::size_t i = 0; i < v.size(); ++i) same = same && (i == j || v[i] == at[i]);
    if (same) line.push_back({to_internal(problem.parameters[j], v[j]), chi_square(*problem.observations, p, problem.use)});
  }
  std::sort(line.begin(), line.end());
  line.erase(std::unique(line.begin(), line.end(), [](auto a, auto b) { return a.first == b.first; }), line.end());
  return line;
}

/// Simulate the points not simulated yet and append them.
void simulate_into(const SimFitProblem& problem, const std::vector<std::vector<double>>& points, Points& pts) {
  std::vector<std::vector<double>> to_run;
  for (const auto& v : points) {
    const bool known = std::any_of(pts.begin(), pts.end(), [&](const auto& q) { return q.first == v; });
    if (!known && std::find(to_run.begin(), to_run.end(), v) == to_run.end()) to_run.push_back(v);
  }
  if (to_run.empty()) return;
  std::vector<std::string> failures;
  std::vector<Prediction> preds = simulate_batch(problem, to_run, &failures);
  for (std::size_t k = 0; k < to_run.size(); ++k) pts.push_back({to_run[k], std::move(preds[k])});
}

/// Standard errors of a grid fit's best point (refine_grid_fit's rule). Along a parameter where
/// the best point has no neighbour (it moved along another), the line through `before` (the best
/// before a refinement; may be null) gives the error.
void set_errors(const SimFitProblem& problem, const Points& pts, SimFit& out, const std::vector<double>* before) {
  const std::size_t n = problem.parameters.size();
  const double w = problem.observations->chi2_weight;
  for (std::size_t j = 0; j < n; ++j) {
    const FreeParameter& fp = problem.parameters[j];
    std::vector<double> at = out.values;
    auto line = line_through(problem, pts, at, j);
    if (line.size() < 2 && before) {
      at = *before;
      at[j] = out.values[j];
      line = line_through(problem, pts, at, j);
    }
    const double u0 = to_internal(fp, out.values[j]);
    std::size_t k = 0;
    while (k < line.size() && line[k].first != u0) ++k;
    double se = 0.0;  // no neighbour at all: nothing to say
    if (k > 0) se = u0 - line[k - 1].first;
    if (k + 1 < line.size()) se = se > 0 ? std::min(se, line[k + 1].first - u0) : line[k + 1].first - u0;
    if (k > 0 && k + 1 < line.size()) {
      // Inside the grid: the parabola's, however wide (a flat chi-square is a loose parameter).
      // The parabola through the three: its second derivative.
      const auto [ua, ca] = line[k - 1];
      const auto [ub, cb] = line[k + 1];
      const double c0 = line[k].second;
      const double curv = 2.0 * ((cb - c0) / (ub - u0) - (c0 - ca) / (u0 - ua)) / (ub - ua);
      if (curv > 0) se = std::sqrt(2.0 / (w * curv));
    }
    out.std_errors[j] = fp.log_scale ? out.values[j] * se : se;
  }
}

}  // namespace

SimFit fit_on_grid(const SimFitProblem& problem, const std::vector<std::vector<double>>& points,
                   const Prediction* first) {
  Points pts;
  if (first && !points.empty()) pts.push_back({points.front(), *first});
  simulate_into(problem, points, pts);
  const int b = best_index(problem, pts, problem.use);
  if (b < 0) {
    SimFit out;
    out.failure = "every simulation of the grid failed";
    return out;
  }
  SimFit out = grid_result(problem, pts[b].first, pts[b].second, problem.use);
  set_errors(problem, pts, out, nullptr);
  out.evaluated = std::move(pts);
  return out;
}

SimFit refine_grid_fit(const SimFitProblem& problem, SimFit fit) {
  if (!fit.ok) return fit;
  Points pts = std::move(fit.evaluated);
  const std::size_t n = problem.parameters.size();
  std::vector<std::vector<double>> next;
  for (std::size_t j = 0; j < n; ++j) {
    const FreeParameter& fp = problem.parameters[j];
    const auto line = line_through(problem, pts, fit.values, j);
    const double u0 = to_internal(fp, fit.values[j]);
    auto with = [&](double value) {
      std::vector<double> v = fit.values;
      v[j] = std::clamp(value, fp.lower, fp.upper);
      next.push_back(v);
    };
    if (line.size() < 2) {
      // Held at one value: step to its nearest probes.
      std::vector<double> probes = fp.probes;
      std::sort(probes.begin(), probes.end());
      const auto above = std::upper_bound(probes.begin(), probes.end(), fit.values[j]);
      if (above != probes.end()) with(*above);
      const auto below = std::lower_bound(probes.begin(), probes.end(), fit.values[j]);
      if (below != probes.begin()) with(*std::prev(below));
      continue;
    }
    std::size_t k = 0;
    while (k < line.size() && line[k].first != u0) ++k;
    if (k > 0) with(to_value(fp, 0.5 * (u0 + line[k - 1].first)));
    if (k + 1 < line.size()) with(to_value(fp, 0.5 * (u0 + line[k + 1].first)));
  }
  simulate_into(problem, next, pts);
  const int b = best_index(problem, pts, problem.use);
  SimFit out = grid_result(problem, pts[b].first, pts[b].second, problem.use);
  set_errors(problem, pts, out, &fit.values);
  out.evaluated = std::move(pts);
  return out;
}

SimFit refit_on_subset(const SimFitProblem& problem, const SimFit& grid_fit, const std::vector<char>& use) {
  const int b = best_index(problem, grid_fit.evaluated, use);
  if (b < 0) {
    SimFit out;
    out.failure = "no simulated point to refit";
    return out;
  }
  return grid_result(problem, grid_fit.evaluated[b].first, grid_fit.evaluated[b].second, use);
}

}  // namespace demcal::calib::diagnose_detail
