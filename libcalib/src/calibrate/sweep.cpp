// Sweep, fit, invert (sweep.hpp): the virtual test at each value in one pool, then the curve.
#include "demcal/calib/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "demcal/calib/param_path.hpp"
#include "calibrate/monotone_reading.hpp"
#include "calibrate/parameter_cases.hpp"
#include "json_number.hpp"

namespace demcal::calib {

namespace {

double parse_one(const std::string& text, io::Dimension d, const std::string& whole) {
  const io::ParsedValue v = io::parse_scalar(text, d);
  if (!v.value) throw std::invalid_argument(fmt::format("values '{}': '{}': {}", whole, text, v.error));
  return *v.value;
}

/// Why the fitted response curve is not read, when it runs against the trend physics gives
/// between the lowest and highest fitted parameter values; nullopt when it does not.
std::optional<std::string> runs_against(const SweepResult& s, SweepOptions::Trend trend) {
  if (trend == SweepOptions::Trend::none) return std::nullopt;
  const double pf = io::display_factor(s.parameter_unit, s.parameter_dimension);
  const auto [lo_si, hi_si] = s.fitted_range_si();
  if (!(lo_si < hi_si)) return std::nullopt;
  const double lo = lo_si / pf, hi = hi_si / pf;
  const double change = s.fit.evaluate(hi) - s.fit.evaluate(lo);
  const bool rising = trend == SweepOptions::Trend::rising;
  if (rising ? change >= 0 : change <= 0) return std::nullopt;
  return fmt::format("the fitted {} {} by {:.3g} {} from {:.4g} to {:.4g}, where the measurement is known to {} "
                     "with the parameter",
                     to_string(s.fit.model), change < 0 ? "falls" : "rises", std::abs(change), s.measurement_unit,
                     lo, hi, rising ? "rise" : "fall");
}

}  // namespace

std::pair<double, double> SweepResult::fitted_range_si() const {
  double lo = INFINITY, hi = -INFINITY;
  for (const SweepPoint& p : points)
    if (p.fitted) lo = std::min(lo, p.parameter), hi = std::max(hi, p.parameter);
  return {lo, hi};
}

double SweepResult::response(double x) const {
  return monotone.empty() ? fit.evaluate(x) : evaluate_monotone(monotone, x);
}

std::vector<double> parse_value_range(const std::string& text, io::Dimension dimension) {
  std::vector<double> values;
  if (text.find(':') == std::string::npos) {
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) values.push_back(parse_one(item, dimension, text));
    if (values.empty()) throw std::invalid_argument("values: empty list");
    return values;
  }
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ':')) parts.push_back(item);
  if (parts.size() != 3)
    throw std::invalid_argument(fmt::format("values '{}': expected FROM:TO:STEP, e.g. 0.1:0.5:0.05", text));
  const double from = parse_one(parts[0], dimension, text), to = parse_one(parts[1], dimension, text),
               step = parse_one(parts[2], dimension, text);
  if (!(step > 0)) throw std::invalid_argument(fmt::format("values '{}': STEP must be > 0", text));
  if (to < from) throw std::invalid_argument(fmt::format("values '{}': TO must be >= FROM", text));
  const double count = std::floor((to - from) / step + 1e-9);
  if (count > 10000) throw std::invalid_argument(fmt::format("values '{}': more than 10000 values", text));
  // from + i * step, not repeated addition: 0.1:0.5:0.05 gives 0.45 exactly as typed would.
  for (int i = 0; i <= static_cast<int>(count); ++i) values.push_back(from + i * step);
  return values;
}

std::string parameter_display_unit(io::Dimension dimension) {
  switch (dimension) {
    case io::Dimension::pressure: return "MPa";
    case io::Dimension::angle: return "deg";
    case io::Dimension::length: return "mm";
    case io::Dimension::mass: return "g";
    default: return "";
  }
}

bool SweepOptions::IsValid(std::string* error) const {
  std::string e;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  if (parameter.empty()) e = "no parameter path given";
  else if (std::unique(sorted.begin(), sorted.end()) - sorted.begin() < 2)
    e = "a sweep needs at least 2 distinct values";
  else if (std::any_of(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }))
    e = "sweep values must be finite";
  else if (target && !std::isfinite(*target)) e = "the target must be finite";
  else if (!(target_std >= 0)) e = "the target's std must be >= 0";
  else if (trend != Trend::none && direction != Direction::measurement_of_parameter)
    e = "a trend needs the response curve (measurement as a function of the parameter)";
  else if (!test.IsValid(&e)) {
  } else fit.IsValid(&e);
  if (error) *error = e;
  return e.empty();
}

SweepResult run_sweep(const io::Deck& deck, const TestSpec& spec, const SweepOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const Rig* rig = find_rig(spec.kind);
  if (!rig) throw std::invalid_argument(fmt::format("unknown test '{}'", spec.kind));

  SweepResult s;
  s.parameter = options.parameter;
  s.parameter_dimension = parameter_dimension(deck, options.parameter);  // throws for an unknown path
  s.parameter_unit = parameter_display_unit(s.parameter_dimension);
  s.quantity = std::string(rig->quantity);
  s.measurement_unit = std::string(rig->display_unit);
  s.measurement_dimension = rig->dimension;
  s.spec = spec;
  s.direction = options.direction;
  s.target_si = options.target;

  std::vector<Measurement> measured =
      run_virtual_tests(cases_at(deck, spec, options.parameter, options.values), options.test);
  for (std::size_t i = 0; i < measured.size(); ++i) {
    s.simulations += static_cast<int>(measured[i].repeats.size());
    SweepPoint p{options.values[i], std::move(measured[i]), false};
    p.fitted = p.measurement.repeats_ok > 0 && (!options.complete_points || p.measurement.repeats_failed == 0);
    s.points.push_back(std::move(p));
  }

  const double pf = io::display_factor(s.parameter_unit, s.parameter_dimension);
  const double mf = io::display_factor(s.measurement_unit, s.measurement_dimension);
  const bool paper_way = options.direction == SweepOptions::Direction::parameter_of_measurement;
  std::vector<double> x, y;
  for (const SweepPoint& p : s.points) {
    if (!p.fitted) continue;
    const double par = p.parameter / pf, meas = p.measurement.value / mf;
    x.push_back(paper_way ? meas : par);
    y.push_back(paper_way ? par : meas);
  }
  try {
    s.fit = options.model ? fit_curve(x, y, *options.model, options.fit) : fit_curve_auto(x, y, options.fit);
  } catch (const FitError& e) {
    s.fit.message = fmt::format("no fit: {} ({} of {} points succeeded)", e.what(), x.size(), s.points.size());
  }

  if (options.target && s.fit.parameters.size() > 0 && !s.fit.converged) {
    s.estimate_message = "no estimate: the fit did not converge: " + s.fit.message;
  } else if (options.target && s.fit.parameters.size() > 0) {
    const double target = *options.target / mf, target_std = options.target_std / mf;
    if (paper_way) {
      const Prediction pr = predict(s.fit, target, s.fit.confidence);
      // The lab value's own spread carried through the curve's slope.
      const double se = std::hypot(pr.std_error, s.fit.derivative(target) * target_std);
      const double half = (pr.interval.second - pr.interval.first) / 2 * (pr.std_error > 0 ? se / pr.std_error : 1.0);
      s.estimate_si = pr.value * pf;
      s.estimate_std_error_si = se * pf;
      s.estimate_interval_si = {(pr.value - half) * pf, (pr.value + half) * pf};
      s.estimate_inside_range = pr.inside_data_range;
      s.estimate_message = pr.inside_data_range ? "the curve evaluated at the target"
                                                : "the target lies outside the simulated measurements: extrapolated";
    } else if (const auto against = runs_against(s, options.trend)) {
      const MonotoneReading m = read_monotone(s.points, pf, mf, options.trend == SweepOptions::Trend::rising,
                                              target, target_std, s.fit.confidence);
      s.monotone = m.curve;
      s.estimate_message = (m.x ? "" : "no estimate: ") + *against + ": " + m.message;
      if (m.x) {
        s.estimate_si = *m.x * pf;
        s.estimate_std_error_si = m.std_error * pf;
        s.estimate_interval_si = {m.interval.first * pf, m.interval.second * pf};
        s.estimate_inside_range = true;
      }
    } else {
      try {
        const Inversion inv = invert_curve(s.fit, target, target_std, s.fit.confidence);
        s.estimate_si = inv.x * pf;
        s.estimate_std_error_si = inv.std_error * pf;
        s.estimate_interval_si = {inv.interval.first * pf, inv.interval.second * pf};
        s.estimate_inside_range = inv.inside_data_range;
        s.estimate_message = inv.message;
      } catch (const FitError& e) {
        s.estimate_message = e.what();
      }
    }
  } else if (options.target) {
    s.estimate_message = "no estimate: " + s.fit.message;
  }
  s.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

std::string SweepResult::text() const {
  const double pf = io::display_factor(parameter_unit, parameter_dimension);
  const double mf = io::display_factor(measurement_unit, measurement_dimension);
  const std::string pu = parameter_unit.empty() ? "" : " [" + parameter_unit + "]";
  std::string s = fmt::format("sweep of {} ({} test)\n", parameter, spec.kind);
  s += fmt::format("  {:>14}  {:>16}  {:>10}  {}\n", parameter_unit.empty() ? "value" : parameter_unit,
                   quantity, "std", "repeats");
  for (const SweepPoint& p : points) {
    const Measurement& m = p.measurement;
    s += fmt::format("  {:>14.6g}  {:>16.5g}  {:>10.3g}  {}{}\n", p.parameter / pf, m.value / mf, m.std_dev / mf,
                     m.repeats_ok, m.repeats_failed ? fmt::format(" ({} failed)", m.repeats_failed) : "");
  }
  s += fmt::format("  ({} in {})\n", quantity, measurement_unit);
  const bool paper_way = direction == SweepOptions::Direction::parameter_of_measurement;
  const std::string xn = paper_way ? "x" : "p", yn = paper_way ? "p" : "x";
  s += fmt::format("fit, p = {}{}, x = {} [{}]:\n", parameter, pu, quantity, measurement_unit);
  if (fit.parameters.size() > 0) {
    s += "  " + fit.equation(xn, yn) + "\n";
    s += "  " + fit.brief() + "\n";
    if (fit.r_squared < 0.8)
      s += fmt::format("  WARNING: the curve explains only {:.0f} % of the variation: the response is noisy or not\n"
                       "  monotone over this range; use more repeats, a narrower range or another model\n",
                       100 * std::max(0.0, fit.r_squared));
  } else {
    s += "  " + fit.message + "\n";
  }
  if (target_si) {
    s += fmt::format("target {} = {:.5g} {}\n", quantity, *target_si / mf, measurement_unit);
    if (estimate_si)
      s += fmt::format("estimate {} = {:.5g}{} +- {:.2g} ({:.0f} % interval {:.5g} .. {:.5g}){}\n", parameter,
                       *estimate_si / pf, parameter_unit.empty() ? "" : " " + parameter_unit,
                       estimate_std_error_si / pf, fit.confidence * 100, estimate_interval_si.first / pf,
                       estimate_interval_si.second / pf, estimate_inside_range ? "" : " EXTRAPOLATED");
    s += "  " + estimate_message + "\n";
    if (!monotone.empty()) {
      s += "monotone regression of the means:";
      for (const auto& [x, y] : monotone) s += fmt::format(" ({:.4g}, {:.4g})", x, y);
      s += "\n";
    }
  }
  s += fmt::format("{} simulations, wall time {:.3g} s\n", simulations, wall_time);
  return s;
}

std::string SweepResult::json() const {
  using nlohmann::ordered_json;
  const double pf = io::display_factor(parameter_unit, parameter_dimension);
  ordered_json j;
  j["parameter"] = parameter;
  j["parameter_unit"] = parameter_unit;
  j["quantity"] = quantity;
  j["measurement_unit"] = measurement_unit;
  j["direction"] = direction == SweepOptions::Direction::parameter_of_measurement ? "parameter_of_measurement"
                                                                                   : "measurement_of_parameter";
  j["points"] = ordered_json::array();
  for (const SweepPoint& p : points) {
    ordered_json pj;
    pj["parameter"] = p.parameter / pf;
    pj["parameter_si"] = p.parameter;
    pj["fitted"] = p.fitted;
    pj["measurement"] = ordered_json::parse(p.measurement.json());
    j["points"].push_back(pj);
  }
  j["fit"] = ordered_json::parse(fit.json());
  j["target_si"] = target_si ? finite_or_null(*target_si) : ordered_json(nullptr);
  j["estimate"] = estimate_si ? finite_or_null(*estimate_si / pf) : ordered_json(nullptr);
  j["estimate_si"] = estimate_si ? finite_or_null(*estimate_si) : ordered_json(nullptr);
  j["estimate_std_error_si"] = finite_or_null(estimate_std_error_si);
  j["estimate_interval_si"] = {finite_or_null(estimate_interval_si.first), finite_or_null(estimate_interval_si.second)};
  j["estimate_inside_range"] = estimate_inside_range;
  j["estimate_message"] = estimate_message;
  j["monotone"] = ordered_json::array();
  for (const auto& [x, y] : monotone) j["monotone"].push_back({finite_or_null(x), finite_or_null(y)});
  j["simulations"] = simulations;
  j["wall_time"] = wall_time;
  return j.dump(2) + "\n";
}

Plot SweepResult::plot() const {
  const double pf = io::display_factor(parameter_unit, parameter_dimension);
  const double mf = io::display_factor(measurement_unit, measurement_dimension);
  const bool paper_way = direction == SweepOptions::Direction::parameter_of_measurement;
  const std::string p_label = parameter + (parameter_unit.empty() ? "" : " [" + parameter_unit + "]");
  const std::string m_label = quantity + " [" + measurement_unit + "]";
  Plot plot;
  plot.title = fmt::format("{} test: {}", spec.kind, parameter);
  plot.x_label = paper_way ? m_label : p_label;
  plot.y_label = paper_way ? p_label : m_label;
  std::vector<double> rx, ry, mx, my;
  for (const SweepPoint& p : points) {
    for (const RepeatResult& r : p.measurement.repeats) {
      if (!r.ok) continue;
      (paper_way ? rx : ry).push_back(r.result.value / mf);
      (paper_way ? ry : rx).push_back(p.parameter / pf);
    }
    if (!p.fitted) continue;
    (paper_way ? mx : my).push_back(p.measurement.value / mf);
    (paper_way ? my : mx).push_back(p.parameter / pf);
  }
  PlotSeries& repeats = plot.add_scatter("repeats", rx, ry);
  repeats.hollow = true;
  repeats.marker_radius = 2.5;
  plot.add_scatter("mean of repeats", mx, my);
  if (fit.parameters.size() > 0 && !mx.empty()) {
    double lo = *std::min_element(mx.begin(), mx.end()), hi = *std::max_element(mx.begin(), mx.end());
    if (target_si) {
      const double t = *target_si / mf, e = estimate_si ? *estimate_si / pf : t;
      const double at = paper_way ? t : e;
      lo = std::min(lo, at);
      hi = std::max(hi, at);
    }
    std::vector<double> cx, cy;
    for (int i = 0; i <= 200; ++i) {
      const double v = lo + (hi - lo) * i / 200.0;
      cx.push_back(v);
      cy.push_back(fit.evaluate(v));
    }
    plot.add_line(to_string(fit.model) + " fit", cx, cy);
  }
  if (!monotone.empty()) {
    std::vector<double> ix, iy;
    for (const auto& [x, y] : monotone) ix.push_back(x), iy.push_back(y);
    plot.add_line("monotone regression (estimate read here)", ix, iy);
  }
  if (target_si) {
    const double t = *target_si / mf;
    if (paper_way) plot.add_vertical_line(t, fmt::format("target {:.4g} {}", t, measurement_unit));
    else plot.add_horizontal_line(t, fmt::format("target {:.4g} {}", t, measurement_unit));
    if (estimate_si) {
      const double e = *estimate_si / pf;
      PlotSeries& est = paper_way ? plot.add_scatter(fmt::format("estimate {:.4g}", e), {t}, {e})
                                  : plot.add_scatter(fmt::format("estimate {:.4g}", e), {e}, {t});
      est.marker_radius = 6;
      est.color = "#d62728";
    }
  }
  return plot;
}

}  // namespace demcal::calib
