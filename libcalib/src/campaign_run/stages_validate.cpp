// Validation: the named measurements simulated with the deck as the campaign left it, each
// compared with its lab value and, where the campaign gives one, its tolerance.
#include <cmath>

#include <fmt/format.h>

#include "stage_context.hpp"

namespace demcal::calib::campaign_run {

void run_validate_stage(StageContext& c, StageOutcome& out) {
  const CampaignStage& s = *out.stage;
  const io::Deck deck = c.stage_deck(s);
  std::vector<TestCase> cases;
  for (const MeasurementRef& ref : s.measurements) cases.push_back({deck, test_spec(c.lab_of(ref))});
  const std::vector<Measurement> ms = run_virtual_tests(cases, c.options(s));
  int passed = 0, judged = 0;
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
      row.within_tolerance = ms[i].repeats_ok > 0 && std::abs(ms[i].value - row.lab->value) <= *row.tolerance;
      ++judged;
      passed += row.within_tolerance ? 1 : 0;
    }
    out.comparisons.push_back(std::move(row));
  }
  out.ok = true;
  double worst = 0;
  for (const auto& r : out.comparisons) worst = std::max(worst, r.relative_error);
  out.message = judged > 0 ? fmt::format("{} of {} within tolerance; largest relative error {:.3g} %", passed, judged, 100 * worst)
                           : fmt::format("{} measurements; largest relative error {:.3g} %", out.comparisons.size(), 100 * worst);
}

}  // namespace demcal::calib::campaign_run
