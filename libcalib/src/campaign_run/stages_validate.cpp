// Validation: the named measurements simulated with the deck as the campaign left it, each
// compared with its lab value and, where the campaign gives one, its tolerance.
#include <cmath>

#include <fmt/format.h>

#include "stage_context.hpp"

namespace demcal::calib {
namespace {
constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % point of the normal distribution
}  // namespace

namespace campaign_run {

void run_validate_stage(StageContext& c, StageOutcome& out) {
  const CampaignStage& s = *out.stage;
  const io::Deck deck = c.stage_deck(s);
  std::vector<TestCase> cases;
  for (const MeasurementRef& ref : s.measurements) cases.push_back({deck, test_spec(c.lab_of(ref))});
  const std::vector<Measurement> ms = run_virtual_tests(cases, c.options(s));
  int passed = 0, undecided = 0, judged = 0;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    ComparisonRow row;
    row.stage = s.name;
    row.ref = s.measurements[i];
    row.lab = &c.lab_of(row.ref);
    row.simulated = ms[i];
    out.simulations += static_cast<int>(ms[i].repeats.size());
    row.relative_error = relative_error(ms[i], *row.lab);
    const std::optional<Tolerance> tol = row.ref.tolerance ? row.ref.tolerance : s.tolerance;
    if (tol) {
      row.tolerance = tol->relative ? tol->value * std::abs(row.lab->value) : tol->value;
      // One repeat gives no spread: its reading is taken at its word.
      row.uncertainty = ms[i].repeats_ok > 1 && std::isfinite(ms[i].std_error) ? kZ95 * ms[i].std_error : 0.0;
      const double miss = ms[i].repeats_ok > 0 ? std::abs(ms[i].value - row.lab->value) : NAN;
      row.verdict = judge_comparison(miss, row.uncertainty, *row.tolerance);
      row.within_tolerance = miss <= *row.tolerance;
      ++judged;
      passed += row.verdict == ComparisonRow::Verdict::pass ? 1 : 0;
      undecided += row.verdict == ComparisonRow::Verdict::undecided ? 1 : 0;
    }
    out.comparisons.push_back(std::move(row));
  }
  out.ok = true;
  double worst = 0;
  for (const auto& r : out.comparisons) worst = std::max(worst, r.relative_error);
  if (judged == 0)
    out.message = fmt::format("{} measurements; largest relative error {:.3g} %", out.comparisons.size(), 100 * worst);
  else if (undecided == 0)
    out.message = fmt::format("{} of {} within tolerance; largest relative error {:.3g} %", passed, judged, 100 * worst);
  else
    out.message = fmt::format(
        "{} of {} pass, {} fail, {} undecided (the simulated mean is known to worse than the tolerance: more "
        "repeats would decide); largest relative error {:.3g} %",
        passed, judged, judged - passed - undecided, undecided, 100 * worst);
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
  const double r = uncertainty / *tolerance;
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

}  // namespace demcal::calib
