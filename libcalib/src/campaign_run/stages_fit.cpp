// The one-parameter stages: sweep (fit a curve, read it at the lab value), solve (direct inverse),
// pick-closer (two alternative measurements of one pair parameter, the closer result kept) and
// compromise (several tests one parameter moves, the value that misses them least together).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "demcal/calib/compromise.hpp"
#include "demcal/calib/param_path.hpp"
#include "demcal/io/units.hpp"
#include "stage_context.hpp"

namespace demcal::calib::campaign_run {

namespace {

SweepOptions sweep_options(const StageContext& c, const CampaignStage& s, const io::LabMeasurement& lab) {
  SweepOptions o;
  o.parameter = s.parameter->path;
  o.values = s.parameter->values;
  o.model = s.fit.model;
  o.fit.loss = s.fit.loss;
  o.complete_points = s.fit.complete_points;
  o.trend = s.fit.trend;
  o.direction = s.fit.x == FitSpec::Abscissa::measurement ? SweepOptions::Direction::parameter_of_measurement
                                                          : SweepOptions::Direction::measurement_of_parameter;
  o.target = lab.value;
  o.target_std = lab.std.value_or(0.0);
  o.test = c.options(s);
  return o;
}

/// The sweep's estimate, or why there is none.
std::optional<double> estimate_of(const SweepResult& r, std::string* why) {
  if (!r.estimate_si) {
    *why = r.estimate_message.empty() ? r.fit.message : r.estimate_message;
    return std::nullopt;
  }
  return r.estimate_si;
}

/// The response curve (x = parameter; the monotone regression when the estimate is read there)
/// misses the lab value over the swept range, on the side of a swept end that is the parameter's
/// own bound, with the curve running away from the lab value into the range: the curve reaches
/// the lab value only past the bound (or not at all), so the bound is the closest the parameter
/// comes. nullopt otherwise.
std::optional<double> bound_beyond_curve(const io::Deck& deck, const std::string& path, const SweepResult& r) {
  if (r.direction != SweepOptions::Direction::measurement_of_parameter || !r.target_si ||
      (r.monotone.empty() && (r.fit.parameters.size() == 0 || !r.fit.converged)))
    return std::nullopt;
  const double pf = io::display_factor(r.parameter_unit, r.parameter_dimension);
  const double mf = io::display_factor(r.measurement_unit, r.measurement_dimension);
  const double target = *r.target_si / mf;
  const auto [lo, hi] = r.fitted_range_si();
  if (!(lo < hi)) return std::nullopt;
  // The curve on a fine grid of the swept range: its closest approach to the lab value.
  constexpr int kGrid = 200;
  double best = INFINITY, at = lo;
  bool crosses = false;
  double previous = NAN;
  for (int i = 0; i <= kGrid; ++i) {
    const double x = lo + (hi - lo) * i / kGrid;
    const double d = r.response(x / pf) - target;
    if (i > 0 && (d == 0 || (d > 0) != (previous > 0))) crosses = true;
    if (std::abs(d) < best) best = std::abs(d), at = x;
    previous = d;
  }
  if (crosses || (at != lo && at != hi)) return std::nullopt;
  const double beyond = at == lo ? lo - (hi - lo) : hi + (hi - lo);
  if (!is_bound(deck, path, at, beyond)) return std::nullopt;
  return at;
}

/// A solve whose bounds did not bracket the lab value, with the closer bound the parameter's own
/// (a rolling friction of 0, a restitution of 1) and closer beyond the repeats' noise (2 standard
/// errors of the difference): as for a sweep, the lab lies past what the parameter can do and the
/// bound is the closest the model comes. nullopt otherwise.
std::optional<double> bound_beyond_bracket(const io::Deck& deck, const SolveResult& r, const SolveOptions& o) {
  if (r.bracketed || r.evaluations.size() != 2) return std::nullopt;
  const bool at_lower = r.estimate == o.lower;
  const SolveEvaluation& near = r.evaluations[at_lower ? 0 : 1];
  const SolveEvaluation& far = r.evaluations[at_lower ? 1 : 0];
  const auto se = [](const SolveEvaluation& e) {  // one repeat has no spread to count
    return std::isfinite(e.measurement.std_error) ? e.measurement.std_error : 0.0;
  };
  const double noise = std::hypot(se(near), se(far));
  if (!(std::abs(far.residual) - std::abs(near.residual) > 2.0 * noise)) return std::nullopt;
  const double beyond = at_lower ? o.lower - (o.upper - o.lower) : o.upper + (o.upper - o.lower);
  if (!is_bound(deck, o.parameter, r.estimate, beyond)) return std::nullopt;
  return r.estimate;
}

/// The sweep's estimate when the parameter can take it, else nullopt and why: a fit extrapolated
/// past the lab value can read a negative friction or a restitution above 1. One exception: when
/// the sweep ran the parameter's own bound and the fit reads past it, the bound is taken (`note`
/// says so): the lab lies beyond what the parameter can do, and its bound is the closest the
/// model comes (a pile steeper than the lab's already without cohesion takes surface energy 0).
std::optional<double> usable_estimate(const io::Deck& deck, const std::string& path, const SweepResult& r,
                                      std::string* why, std::string* note) {
  const auto e = estimate_of(r, why);
  if (!e) {
    if (const auto b = bound_beyond_curve(deck, path, r)) {
      *note = fmt::format(" (the {} comes closest to the lab value at the parameter's bound {:.4g}, "
                          "and reaches it only past the bound: the bound is taken)",
                          r.monotone.empty() ? "fitted curve" : "monotone regression", *b);
      return b;
    }
    return e;
  }
  io::Deck probe = deck;
  try {
    set_parameter(probe, path, *e);
  } catch (const std::exception& ex) {
    const auto [lo, hi] = r.fitted_range_si();
    const double end = *e < lo ? lo : hi;
    if ((*e < lo || *e > hi) && is_bound(deck, path, end, *e)) {
      *note = fmt::format(" (the fit reads {:.4g}, past the parameter's bound {:.4g}: the bound is taken)", *e, end);
      return end;
    }
    *why = fmt::format("the fit reads a value the parameter cannot take ({})", ex.what());
    return std::nullopt;
  }
  return e;
}

/// The closed form of a test's reading, where one exists: sliding mu = tan(angle), drop
/// e = sqrt(h / H). The paper compares calibrated values against these (Tables 2 and 4).
double closed_form(const io::LabMeasurement& lab) {
  if (lab.kind == io::LabKind::sliding) return std::tan(lab.value);
  if (lab.kind == io::LabKind::drop) {
    const auto h = lab.setup.find("drop_height");
    return std::sqrt(lab.value / (h != lab.setup.end() ? h->second : 0.3));
  }
  throw std::invalid_argument("the closed-form rule needs a sliding or drop test");
}

}  // namespace

bool is_bound(const io::Deck& deck, const std::string& path, double end, double beyond) {
  const double step = 1e-9 * std::max(1.0, std::abs(end));
  io::Deck probe = deck;
  try {
    set_parameter(probe, path, end);
  } catch (const std::exception&) {
    return false;
  }
  try {
    set_parameter(probe, path, beyond < end ? end - step : end + step);
  } catch (const std::exception&) {
    return true;
  }
  return false;
}

void run_sweep_stage(StageContext& c, StageOutcome& out) {
  const CampaignStage& s = *out.stage;
  const io::LabMeasurement& lab = c.lab_of(s.measurements.at(0));
  out.sweeps.push_back(run_sweep(c.stage_deck(s), test_spec(lab), sweep_options(c, s, lab)));
  const SweepResult& r = out.sweeps.back();
  out.simulations += r.simulations;
  std::string why, note;
  const auto e = usable_estimate(c.stage_deck(s), s.parameter->path, r, &why, &note);
  if (!e) {
    out.message = why.rfind("no estimate", 0) == 0 ? why : "no estimate: " + why;  // said once
    return;
  }
  set_result(c, out, s.parameter->path, *e);
  out.ok = true;
  out.message = fmt::format("{} = {:.4g} +- {:.2g}{}", s.parameter->path, *e, r.estimate_std_error_si,
                            !note.empty()                ? note
                            : r.estimate_inside_range ? ""
                                                         : " (extrapolated beyond the swept range)");
}

void run_solve_stage(StageContext& c, StageOutcome& out) {
  const CampaignStage& s = *out.stage;
  std::size_t way = 0;
  std::string way_note;
  if (!s.way_of.empty()) {
    // The way an earlier pick-closer kept: known only once it ran, on this deck.
    const StageOutcome* pick = c.outcome(s.way_of);
    if (!pick || !pick->chosen) {
      out.message = fmt::format("stage '{}' kept no way to solve on (see that stage)", s.way_of);
      return;
    }
    way = static_cast<std::size_t>(*pick->chosen);
    way_note = fmt::format(" (on {}, the way '{}' kept)", s.measurements.at(way).text(), s.way_of);
  }
  const io::LabMeasurement& lab = c.lab_of(s.measurements.at(way));
  SolveOptions o;
  o.parameter = s.parameter->path;
  o.lower = s.parameter->min->value;
  o.upper = s.parameter->max->value;
  o.target = lab.value;
  if (s.tolerance) o.tolerance = s.tolerance->relative ? s.tolerance->value * std::abs(lab.value) : s.tolerance->value;
  o.max_evaluations = std::max(3, s.max_evaluations);  // the bounds and at least one point between
  o.test = c.options(s);
  const io::Deck deck = c.stage_deck(s);
  out.solve = solve_parameter(deck, test_spec(lab), o);
  out.simulations += out.solve->simulations;
  const std::optional<double> bound = bound_beyond_bracket(deck, *out.solve, o);
  if (!out.solve->converged && !bound) {
    out.message = out.solve->message;
    return;
  }
  set_result(c, out, s.parameter->path, out.solve->estimate);
  out.ok = true;
  if (bound) {
    // The solve's own message advises widening the bounds, which this bound cannot be.
    SolveResult& r = *out.solve;
    const double mf = io::display_factor(r.measurement_unit, r.measurement_dimension);
    const std::string unit = r.measurement_unit.empty() ? "" : " " + r.measurement_unit;
    r.message = fmt::format("the {} comes closest to the lab's {:.5g}{} at the parameter's own bound ({:.5g}{}) and "
                            "reaches it only past the bound: the bound is taken",
                            r.quantity, r.target / mf, unit, (r.target + r.residual) / mf, unit);
  }
  out.message = fmt::format("{} = {:.4g} after {} simulations{}: {}", s.parameter->path, out.solve->estimate,
                            out.solve->simulations, way_note, out.solve->message);
}

void run_pick_closer_stage(StageContext& c, StageOutcome& out) {
  const CampaignStage& s = *out.stage;
  const io::Deck deck = c.stage_deck(s);
  std::vector<const io::LabMeasurement*> labs;
  std::vector<std::optional<double>> estimates;
  std::string dropped;  // the alternatives without a usable estimate, and why
  std::vector<std::string> notes;  // an estimate that took the parameter's bound says so
  for (const MeasurementRef& ref : s.measurements) {
    labs.push_back(&c.lab_of(ref));
    out.sweeps.push_back(run_sweep(deck, test_spec(*labs.back()), sweep_options(c, s, *labs.back())));
    out.simulations += out.sweeps.back().simulations;
    std::string why;
    notes.emplace_back();
    estimates.push_back(usable_estimate(deck, s.parameter->path, out.sweeps.back(), &why, &notes.back()));
    if (!estimates.back()) dropped += fmt::format("; {}: {}", ref.text(), why);
  }
  const double inf = std::numeric_limits<double>::infinity();
  out.closer_errors.assign(labs.size(), inf);
  if (s.closer == CloserRule::closed_form) {
    for (std::size_t i = 0; i < labs.size(); ++i)
      if (estimates[i]) {
        const double cf = closed_form(*labs[i]);
        out.closer_errors[i] = std::abs(*estimates[i] - cf) / std::abs(cf);
      }
  } else {
    // Each way's value run in the other way's test: which one reproduces the other lab reading?
    std::vector<TestCase> cases;
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < labs.size(); ++i) {
      if (!estimates[i]) continue;
      TestCase tc{deck, test_spec(*labs[(i + 1) % labs.size()])};
      set_parameter(tc.deck, s.parameter->path, *estimates[i]);
      cases.push_back(std::move(tc));
      index.push_back(i);
    }
    const std::vector<Measurement> ms = run_virtual_tests(cases, c.options(s));
    for (std::size_t k = 0; k < ms.size(); ++k) {
      const std::size_t i = index[k];
      out.simulations += static_cast<int>(ms[k].repeats.size());
      out.closer_errors[i] = relative_error(ms[k], *labs[(i + 1) % labs.size()]);
      ComparisonRow row;
      row.stage = s.name;
      row.ref = s.measurements[(i + 1) % labs.size()];
      row.lab = labs[(i + 1) % labs.size()];
      row.simulated = ms[k];
      row.relative_error = out.closer_errors[i];
      out.comparisons.push_back(std::move(row));
    }
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < labs.size(); ++i)
    if (out.closer_errors[i] < out.closer_errors[best]) best = i;
  if (!std::isfinite(out.closer_errors[best])) {
    out.message = "no alternative gave an estimate (see the sweeps)" + dropped;
    return;
  }
  out.chosen = static_cast<int>(best);
  set_result(c, out, s.parameter->path, *estimates[best]);
  out.ok = true;
  out.message = fmt::format("{} = {:.4g}{} from {} (relative error {:.3g} %{})", s.parameter->path,
                            *estimates[best], notes[best], s.measurements[best].text(), 100 * out.closer_errors[best],
                            s.closer == CloserRule::closed_form ? " against the closed form" : " in the other test") +
                dropped;
}

void run_compromise_stage(StageContext& c, StageOutcome& out) {
  const CampaignStage& s = *out.stage;
  const io::Deck deck = c.stage_deck(s);
  std::vector<double> tolerances;
  for (const MeasurementRef& ref : s.measurements) {
    const io::LabMeasurement& lab = c.lab_of(ref);
    SweepOptions o = sweep_options(c, s, lab);
    if (ref.repeats) o.test.repeats = *ref.repeats;
    out.sweeps.push_back(run_sweep(deck, test_spec(lab), o));
    out.simulations += out.sweeps.back().simulations;
    const Tolerance t = ref.tolerance ? *ref.tolerance : *s.tolerance;  // the reader asked for one
    tolerances.push_back(t.relative ? t.value * std::abs(lab.value) : t.value);
  }
  out.compromise = compromise(out.sweeps, tolerances);
  const Compromise& r = *out.compromise;
  if (!r.ok) {
    out.message = "no estimate: " + r.message;
    return;
  }
  set_result(c, out, s.parameter->path, r.estimate_si);
  out.ok = true;
  // Each test at the value kept, and what it would have read alone (a sweep stage's estimate).
  std::string terms;
  for (std::size_t i = 0; i < r.terms.size(); ++i) {
    const SweepResult& w = out.sweeps[i];
    const double mf = io::display_factor(w.measurement_unit, w.measurement_dimension);
    const std::string unit = w.measurement_unit.empty() ? "" : " " + w.measurement_unit;
    const std::string alone = !w.estimate_si ? ""
                              : fmt::format(", alone it reads {:.4g}{}", *w.estimate_si,
                                            w.estimate_inside_range ? "" : ", extrapolated");
    terms += fmt::format("; {} {:.4g}{} against the lab's {:.4g}{} ({:+.2f} tolerances{})", w.quantity,
                         r.terms[i].reading_si / mf, unit, r.terms[i].target_si / mf, unit, r.terms[i].misses, alone);
  }
  const std::string error =
      std::isfinite(r.estimate_std_error_si) ? fmt::format(" +- {:.2g}", r.estimate_std_error_si) : "";
  out.message = fmt::format("{} = {:.4g}{}{}{}", s.parameter->path, r.estimate_si, error,
                            r.at_range_end ? " (at an end of the swept range)" : "", terms);
}

}  // namespace demcal::calib::campaign_run
