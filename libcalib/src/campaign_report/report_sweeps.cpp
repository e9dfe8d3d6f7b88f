// Report sections of the one-parameter methods: sweep (table, fit, estimate, plot), pick-closer
// (both alternatives and the choice), compromise (each test, the value kept, the misses' plot) and
// solve (evaluations, estimate, plot).
#include <cmath>

#include <fmt/core.h>

#include "campaign_report/report_internal.hpp"

namespace demcal::calib::report_detail {
namespace {

std::string fit_html(const FitResult& fit) {
  if (fit.parameters.size() == 0) return "<p class=\"message\">No fit: " + escape(fit.message) + "</p>\n";
  std::string o = "<p>Fitted curve (" + escape(to_string(fit.model)) + "):</p>\n<p class=\"equation\">" +
                  escape(fit.equation()) + "</p>\n";
  o += facts({{"R^2", num(fit.r_squared)},
              {"adjusted R^2", num(fit.adjusted_r_squared)},
              {"RMSE", num(fit.rmse)},
              {"points", std::to_string(fit.n)},
              {"converged", fit.converged ? "yes" : "no: " + fit.message}});
  Table t;
  t.caption = "Fit parameters";
  const int level = static_cast<int>(std::lround(fit.confidence * 100));
  t.header = {"parameter", "estimate", "std error", fmt::format("{} % interval", level)};
  t.numeric = {1, 2};
  for (Eigen::Index i = 0; i < fit.parameters.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const std::string ci = k < fit.confidence_intervals.size()
                               ? num(fit.confidence_intervals[k].first) + " .. " + num(fit.confidence_intervals[k].second)
                               : "";
    t.rows.push_back({k < fit.parameter_names.size() ? fit.parameter_names[k] : std::to_string(i), num(fit.parameters[i]),
                      i < fit.std_errors.size() ? num(fit.std_errors[i]) : "-", ci});
  }
  return o + t.html();
}

}  // namespace

/// Each of a stage's sweeps under a heading "WHAT K: measurement" (a pick-closer's alternatives,
/// a compromise's tests).
static std::string each_sweep_html(const StageOutcome& stage, const std::string& what) {
  std::string o;
  for (std::size_t i = 0; i < stage.sweeps.size(); ++i) {
    const std::string test = stage.stage && i < stage.stage->measurements.size() ? stage.stage->measurements[i].text()
                                                                               : stage.sweeps[i].spec.kind;
    o += "<h3>" + what + " " + std::to_string(i + 1) + ": " + escape(test) + "</h3>\n" + sweep_html(stage.sweeps[i]);
  }
  return o;
}

std::string sweep_html(const SweepResult& s) {
  const bool paper_way = s.direction == SweepOptions::Direction::parameter_of_measurement;
  const std::string p_unit = std::string(io::si_unit(s.parameter_dimension));
  const std::string m_unit = display_unit(s.measurement_dimension);
  Table t;
  t.caption = "Sweep of " + s.parameter + " (" + s.spec.kind + " test)";
  t.header = {"#", "parameter" + (p_unit.empty() ? "" : " [" + p_unit + "]"), s.quantity + " [" + m_unit + "]",
              "std dev [" + m_unit + "]", "repeats ok / failed", "in fit"};
  t.numeric = {0, 1, 2, 3};
  const double f = display_factor(s.measurement_dimension);
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const SweepPoint& p = s.points[i];
    t.rows.push_back({std::to_string(i + 1), num(p.parameter), num(p.measurement.value / f),
                      num(p.measurement.std_dev / f),
                      fmt::format("{} / {}", p.measurement.repeats_ok, p.measurement.repeats_failed),
                      p.fitted ? "yes" : "no"});
    if (!p.fitted) t.failed.push_back(static_cast<int>(i));
  }
  std::string o = t.html();
  const std::string pu = s.parameter_unit.empty() ? "" : " [" + s.parameter_unit + "]";
  o += "<p>Fitted in display units: " +
       escape(paper_way ? "x = " + s.quantity + " [" + s.measurement_unit + "], y = parameter" + pu + " (parameter of reading)"
                        : "x = parameter" + pu + ", y = " + s.quantity + " [" + s.measurement_unit + "] (reading of parameter)") +
       ".</p>\n";
  o += fit_html(s.fit);
  std::vector<std::pair<std::string, std::string>> e;
  e.push_back({"target (lab)", s.target_si ? reading(*s.target_si, s.measurement_dimension) : "none (fit only)"});
  if (s.estimate_si) {
    e.push_back({"estimate", parameter_value(*s.estimate_si, s.parameter_dimension) + " +- " +
                                 num(s.estimate_std_error_si)});
    e.push_back({"confidence interval",
                 num(s.estimate_interval_si.first) + " .. " + num(s.estimate_interval_si.second)});
    e.push_back({"inside the swept range", s.estimate_inside_range ? "yes" : "no (extrapolated)"});
  } else {
    e.push_back({"estimate", "none"});
  }
  if (!s.estimate_message.empty()) e.push_back({"note", s.estimate_message});
  e.push_back({"simulations", std::to_string(s.simulations)});
  o += facts(e);
  o += figure(s.plot().svg(), "Sweep of " + s.parameter + ": every repeat, the means, the fitted curve and the target.");
  return o;
}

std::string pick_closer_html(const StageOutcome& stage) {
  std::string o = each_sweep_html(stage, "Alternative");
  const bool closed = !stage.stage || stage.stage->closer == CloserRule::closed_form;
  o += "<h3>Choice</h3>\n<p>" +
       escape(closed ? "Rule closed-form: each alternative's calibrated value against the value its lab reading gives by "
                       "the closed form of its test (sliding mu = tan(angle), drop e = sqrt(h / H)); the smaller "
                       "relative error is kept."
                     : "Rule cross-check: each alternative's calibrated value run in the other alternative's test, "
                       "relative error of that reading against the other's lab value; the smaller is kept.") +
       "</p>\n";
  Table t;
  t.caption = "Alternatives (kept one highlighted, marked *)";
  t.header = {"alternative", "measurement", "estimate", "relative error", "kept"};
  t.numeric = {2, 3};
  for (std::size_t i = 0; i < stage.sweeps.size(); ++i) {
    const SweepResult& s = stage.sweeps[i];
    const bool kept = stage.chosen && *stage.chosen == static_cast<int>(i);
    t.rows.push_back({std::to_string(i + 1),
                      stage.stage && i < stage.stage->measurements.size() ? stage.stage->measurements[i].text() : "",
                      s.estimate_si ? parameter_value(*s.estimate_si, s.parameter_dimension) : "none",
                      i < stage.closer_errors.size() ? percent(stage.closer_errors[i]) : "-", kept ? "*" : ""});
    if (kept) t.highlighted.push_back(static_cast<int>(i));
  }
  return o + t.html();
}

std::string compromise_html(const StageOutcome& stage) {
  std::string o = each_sweep_html(stage, "Test");
  if (!stage.compromise || !stage.compromise->ok) return o;
  const Compromise& c = *stage.compromise;
  o += "<h3>The value kept</h3>\n<p>" +
       escape("The value that minimises the sum of each test's squared miss, counted in its tolerance, over the range "
              "every test's curve was fitted on; each test alone would read its own value (its sweep's estimate).") +
       "</p>\n";
  o += facts({{"estimate", parameter_value(c.estimate_si, stage.sweeps.front().parameter_dimension) + " +- " +
                               num(c.estimate_std_error_si)},
              {"sum of squared misses", num(c.cost)},
              {"at an end of the swept range", c.at_range_end ? "yes" : "no"}});
  Table t;
  t.caption = "Each test at the value kept (outside its tolerance highlighted)";
  t.header = {"measurement", "lab", "tolerance", "reading at the value kept", "miss in tolerances", "alone it reads"};
  t.numeric = {4};
  for (std::size_t i = 0; i < c.terms.size() && i < stage.sweeps.size(); ++i) {
    const SweepResult& s = stage.sweeps[i];
    const CompromiseTerm& term = c.terms[i];
    t.rows.push_back({stage.stage && i < stage.stage->measurements.size() ? stage.stage->measurements[i].text() : "",
                      reading(term.target_si, s.measurement_dimension), reading(term.tolerance_si, s.measurement_dimension),
                      reading(term.reading_si, s.measurement_dimension), fmt::format("{:+.2f}", term.misses),
                      s.estimate_si ? parameter_value(*s.estimate_si, s.parameter_dimension) : "none"});
    if (std::abs(term.misses) > 1) t.failed.push_back(static_cast<int>(i));
  }
  o += t.html();
  o += figure(compromise_plot(stage.sweeps, c).svg(),
              "Each test's miss in its tolerances against the parameter (curves: the fits; circles: the swept means), "
              "the band where a test is within its tolerance, and the value kept.");
  return o;
}

std::string solve_html(const SolveResult& s) {
  const double f = display_factor(s.measurement_dimension);
  const std::string unit = display_unit(s.measurement_dimension);
  std::string o = facts({{"parameter", s.parameter},
                         {"target (lab)", reading(s.target, s.measurement_dimension)},
                         {"tolerance", reading(s.tolerance, s.measurement_dimension)},
                         {"converged", s.converged ? "yes" : "no"},
                         {"how it ended", s.message},
                         {"estimate", parameter_value(s.estimate, s.parameter_dimension) + " +- " + num(s.estimate_std_error)},
                         {"residual at the best point", reading(s.residual, s.measurement_dimension)},
                         {"bracket", num(s.bracket.first) + " .. " + num(s.bracket.second)},
                         {"simulations", std::to_string(s.simulations)}});
  Table t;
  t.caption = "Evaluations, in the order simulated";
  const std::string pu(io::si_unit(s.parameter_dimension));
  t.header = {"#", "parameter" + (pu.empty() ? "" : " [" + pu + "]"), s.quantity + " [" + unit + "]",
              "std dev [" + unit + "]", "residual [" + unit + "]", "repeats ok / failed"};
  t.numeric = {0, 1, 2, 3, 4};
  for (std::size_t i = 0; i < s.evaluations.size(); ++i) {
    const SolveEvaluation& e = s.evaluations[i];
    t.rows.push_back({std::to_string(i + 1), num(e.parameter), num(e.measurement.value / f), num(e.measurement.std_dev / f),
                      num(e.residual / f),
                      fmt::format("{} / {}", e.measurement.repeats_ok, e.measurement.repeats_failed)});
    if (!std::isfinite(e.residual)) t.failed.push_back(static_cast<int>(i));
  }
  o += t.html();
  o += figure(s.plot().svg(), "Solve of " + s.parameter + ": every evaluation with its spread, the target and the estimate.");
  return o;
}

}  // namespace demcal::calib::report_detail
