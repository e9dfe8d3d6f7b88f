// Validation: the named measurements simulated with the deck as the campaign left it, each
// compared with its lab value and, where the campaign gives one, its tolerance.
#include <cmath>

#include <fmt/format.h>

#include "demcal/calib/param_path.hpp"
#include "stage_context.hpp"

namespace demcal::calib {
namespace campaign_run {

namespace {

/// Whether an outcome is a compromise that set `path` (either pair order) weighing `ref`.
bool weighed_by_compromise(const StageOutcome& o, const std::string& path, const MeasurementRef& ref) {
  if (o.stage->method != StageMethod::compromise || !o.ok || !o.stage->parameter ||
      !same_parameter(o.stage->parameter->path, path))
    return false;
  for (const MeasurementRef& m : o.stage->measurements)
    if (m.text() == ref.text()) return true;
  return false;
}

/// The latest earlier pick-closer that had `ref` as an alternative and kept the other one, if any;
/// none when a compromise of the same parameter weighed `ref` after it (then both ways were kept,
/// each as near as the one coefficient lets it).
void mark_way_not_kept(const StageContext& c, ComparisonRow& row) {
  for (auto it = c.done.rbegin(); it != c.done.rend(); ++it) {
    const CampaignStage& p = *it->stage;
    if (p.method != StageMethod::pick_closer || !it->chosen) continue;
    for (auto later = c.done.rbegin(); later != it; ++later)
      if (p.parameter && weighed_by_compromise(*later, p.parameter->path, row.ref)) return;
    for (std::size_t k = 0; k < p.measurements.size(); ++k)
      if (p.measurements[k].text() == row.ref.text()) {
        if (static_cast<int>(k) == *it->chosen) return;
        row.way_not_kept_by = p.name;
        row.way_kept = p.measurements.at(static_cast<std::size_t>(*it->chosen)).text();
        return;
      }
  }
}

/// The interaction field a kind of board test reads most directly; nullptr for a pile (every pair
/// of a pile plays, none most directly).
const char* direct_field(const std::string& kind) {
  if (kind == "sliding") return "static_friction";
  if (kind == "rolling") return "rolling_friction";
  if (kind == "drop") return "restitution";
  return nullptr;
}

/// A test as the campaign file names it ("repose Chicken+Peanut+Scallion on PMMA").
MeasurementRef ref_of(const TestSpec& t) {
  MeasurementRef r;
  if (const auto k = io::parse_lab_kind(t.kind)) r.kind = *k;
  r.particle = t.particle;
  for (const BlendComponent& b : t.blend) r.blend.push_back(b.type);
  r.surface = t.surface;
  r.funnel = t.funnel;
  return r;
}

/// The tests an earlier stage ran for the values it set: a solve's, the kept alternative of a
/// pick-closer, a sweep's, the kept step of an ascent or candidate of an optimize stage.
std::vector<TestSpec> tests_of(const StageOutcome& o) {
  if (o.solve) return {o.solve->spec};
  if (o.chosen && *o.chosen >= 0 && static_cast<std::size_t>(*o.chosen) < o.sweeps.size())
    return {o.sweeps[static_cast<std::size_t>(*o.chosen)].spec};
  std::vector<TestSpec> out;
  for (const SweepResult& s : o.sweeps) out.push_back(s.spec);
  const std::vector<DesignRun>& runs = o.confirmations.empty() ? o.runs : o.confirmations;
  if (o.best_run && *o.best_run >= 0 && static_cast<std::size_t>(*o.best_run) < runs.size())
    out.push_back(runs[static_cast<std::size_t>(*o.best_run)].simulated.spec);
  return out;
}

/// A failed row's direct pair parameter (its lab measurement's particle and surface), when the
/// last earlier stage to set it ran another test for it or left it at its own bound, and this
/// stage did not <set> it itself.
void mark_set_elsewhere(const StageContext& c, const CampaignStage& s, ComparisonRow& row) {
  const io::LabMeasurement& lab = *row.lab;
  const char* field = direct_field(std::string(io::lab_kind_name(lab.kind)));
  if (!field || lab.particle.empty() || !row.way_not_kept_by.empty()) return;  // that one is said already
  std::string material;
  for (const io::ParticleType& t : c.deck.particle_types)
    if (t.name == lab.particle) material = t.material;
  if (material.empty()) return;
  const auto is_direct = [&](const std::string& path) {
    const ParameterPath p = parse_parameter_path(path);
    return p.kind == ParameterPath::Kind::interaction && p.field == field &&
           ((p.a == material && p.b == lab.surface) || (p.b == material && p.a == lab.surface));
  };
  for (const ParameterSetting& own : s.settings)
    if (is_direct(own.path)) return;
  for (auto it = c.done.rbegin(); it != c.done.rend(); ++it)
    for (const auto& [path, value] : it->set) {
      if (!is_direct(path)) continue;
      const std::vector<TestSpec> tests = tests_of(*it);
      if (tests.empty()) return;
      bool own = false;
      for (const TestSpec& t : tests)
        own = own || (t.kind == io::lab_kind_name(lab.kind) && t.particle == lab.particle && t.surface == lab.surface);
      row.at_bound = own && (is_bound(c.deck, path, value, value - 1.0) || is_bound(c.deck, path, value, value + 1.0));
      if (own && !row.at_bound) return;  // set from this very test, inside its range
      row.set_path = path;
      row.set_by = it->stage->name;
      row.set_from = own ? "" : ref_of(tests.front()).text();
      row.set_value = value;
      return;
    }
}

/// One row judged from its measurement (the tolerance resolved against its lab value).
ComparisonRow judged_row(const StageContext& c, const CampaignStage& s, std::size_t i, const io::LabMeasurement& lab,
                         const Measurement& m) {
  ComparisonRow row;
  row.stage = s.name;
  row.ref = s.measurements[i];
  mark_way_not_kept(c, row);
  row.lab = &lab;
  row.simulated = m;
  row.relative_error = relative_error(m, lab);
  const std::optional<Tolerance> tol = row.ref.tolerance ? row.ref.tolerance : s.tolerance;
  if (!tol) return row;
  row.tolerance = tol->relative ? tol->value * std::abs(lab.value) : tol->value;
  // One repeat gives no spread: its reading is taken at its word.
  row.uncertainty = m.half_width_95();
  const double miss = m.repeats_ok > 0 ? std::abs(m.value - lab.value) : NAN;
  row.verdict = judge_comparison(miss, row.uncertainty, *row.tolerance);
  row.within_tolerance = miss <= *row.tolerance;
  if (row.verdict == ComparisonRow::Verdict::fail) mark_set_elsewhere(c, s, row);
  return row;
}

/// The repeats an undecided row asks for next: what would know its mean to the tolerance, plus a
/// fifth (the spread is itself estimated), within max_repeats; 0 when it cannot use more.
int repeats_wanted(const ComparisonRow& row, int max_repeats) {
  if (row.verdict != ComparisonRow::Verdict::undecided) return 0;
  const int have = static_cast<int>(row.simulated.repeats.size());
  const double want = std::ceil(1.2 * row.repeats_for_tolerance());
  const int n = static_cast<int>(std::min<double>(max_repeats, want));
  return n > have ? n : 0;
}

}  // namespace

void run_validate_stage(StageContext& c, StageOutcome& out) {
  const CampaignStage& s = *out.stage;
  const io::Deck deck = c.stage_deck(s);
  std::vector<TestCase> cases;
  std::vector<const io::LabMeasurement*> labs;
  for (const MeasurementRef& ref : s.measurements) {
    labs.push_back(&c.lab_of(ref));
    cases.push_back({deck, test_spec(*labs.back())});
  }
  std::vector<Measurement> ms = run_virtual_tests(cases, c.options(s));
  for (const Measurement& m : ms) out.simulations += static_cast<int>(m.repeats.size());
  for (std::size_t i = 0; i < ms.size(); ++i) out.comparisons.push_back(judged_row(c, s, i, *labs[i], ms[i]));
  // max-repeats: undecided rows run again with the repeats their spread asks for (seeds 1..n: the
  // first ones come from the store), at most three times, since each round re-estimates the spread.
  for (int round = 0; round < 3; ++round) {
    bool any = false;
    for (std::size_t i = 0; i < ms.size(); ++i) {
      const int n = repeats_wanted(out.comparisons[i], s.measurements[i].max_repeats.value_or(s.max_repeats));
      if (n == 0) continue;
      TestOptions o = c.options(s);
      const int before = static_cast<int>(ms[i].repeats.size());
      o.repeats = n;
      ms[i] = run_virtual_tests({cases[i]}, o).front();
      out.simulations += n - before;
      out.comparisons[i] = judged_row(c, s, i, *labs[i], ms[i]);
      any = true;
    }
    if (!any) break;
  }
  int passed = 0, undecided = 0, judged = 0, failed_not_kept = 0;
  for (const ComparisonRow& row : out.comparisons) {
    if (!row.tolerance) continue;
    ++judged;
    passed += row.verdict == ComparisonRow::Verdict::pass ? 1 : 0;
    undecided += row.verdict == ComparisonRow::Verdict::undecided ? 1 : 0;
    failed_not_kept += row.verdict == ComparisonRow::Verdict::fail && !row.way_not_kept_by.empty() ? 1 : 0;
  }
  const std::string not_kept =
      failed_not_kept == 0 ? ""
                           : fmt::format(" ({} of the fails in a way a pick-closer did not keep: one coefficient "
                                         "serves both ways)",
                                         failed_not_kept);
  out.ok = true;
  double worst = 0;
  for (const auto& r : out.comparisons) worst = std::max(worst, r.relative_error);
  if (judged == 0)
    out.message = fmt::format("{} measurements; largest relative error {:.3g} %", out.comparisons.size(), 100 * worst);
  else if (undecided == 0)
    out.message = fmt::format("{} of {} within tolerance{}; largest relative error {:.3g} %", passed, judged, not_kept,
                              100 * worst);
  else
    out.message = fmt::format(
        "{} of {} pass, {} fail{}, {} undecided (the simulated mean is known to worse than the tolerance: more "
        "repeats would decide); largest relative error {:.3g} %",
        passed, judged, judged - passed - undecided, not_kept, undecided, 100 * worst);
}

}  // namespace campaign_run

ComparisonRow::Verdict judge_comparison(double miss, double uncertainty, double tolerance) {
  using V = ComparisonRow::Verdict;
  if (!std::isfinite(miss)) return V::fail;
  if (!(uncertainty > tolerance)) return miss <= tolerance ? V::pass : V::fail;
  return miss > tolerance + uncertainty ? V::fail : V::undecided;
}

int ComparisonRow::repeats_for_tolerance() const {
  if (verdict != Verdict::undecided || !tolerance || !(*tolerance > 0)) return 0;
  const double r = uncertainty / *tolerance;  // the row's own half-width (a caller may set it)
  return static_cast<int>(std::ceil(simulated.repeats_ok * r * r));
}

const char* ComparisonRow::verdict_name() const {
  switch (verdict) {
    case Verdict::pass: return "pass";
    case Verdict::fail: return "fail";
    case Verdict::undecided: return "undecided";
    case Verdict::report_only: break;
  }
  return "report only";
}

std::string ComparisonRow::verdict_text() const {
  const std::string way =
      way_not_kept_by.empty() ? "" : fmt::format("; the way not kept ({} kept {})", way_not_kept_by, way_kept);
  switch (verdict) {
    case Verdict::pass: return "pass" + way;
    case Verdict::fail:
      if (set_by.empty()) return "FAIL" + way;
      if (at_bound) return fmt::format("FAIL{}; {} is at its bound {:.4g}, set by {}", way, set_path, set_value, set_by);
      return fmt::format("FAIL{}; {} was set by {} from {}", way, set_path, set_by, set_from);
    case Verdict::report_only: return "report only" + way;
    case Verdict::undecided: break;
  }
  const double f = io::display_factor(simulated.display_unit, simulated.dimension);
  const std::string unit = simulated.display_unit.empty() ? "" : " " + simulated.display_unit;
  return fmt::format("undecided: mean known to +- {:.3g}{}, tolerance {:.3g}{} (about {} repeats would know it to the "
                     "tolerance)",
                     uncertainty / f, unit, tolerance.value_or(0.0) / f, unit, repeats_for_tolerance()) +
         way;
}

}  // namespace demcal::calib
