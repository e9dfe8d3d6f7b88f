// Report pieces about results against the lab: comparison tables, the simulated pile against the
// lab angle of repose, and the look-ups the sections share (lab value of a reference, kept optimum).
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "campaign_report/report_internal.hpp"

namespace demcal::calib::report_detail {
namespace {

/// Same measurement, wherever the reference was written (its source line is not compared).
bool same_measurement(const MeasurementRef& a, const MeasurementRef& b) {
  return a.kind == b.kind && a.particle == b.particle && a.blend == b.blend && a.surface == b.surface &&
         a.funnel == b.funnel;
}

/// r at which the profile, walked from the summit `s` in direction `step` (-1 left, +1 right),
/// first comes down to height `h`; NaN when it never does on that side.
double crossing(const std::vector<double>& r, const std::vector<double>& hgt, std::size_t s, int step, double h) {
  for (std::size_t i = s;;) {
    const std::size_t j = i + static_cast<std::size_t>(step);  // wraps below 0: caught by the bound
    if (j >= r.size()) return std::numeric_limits<double>::quiet_NaN();
    if (hgt[j] <= h) return r[i] + (h - hgt[i]) / (hgt[j] - hgt[i]) * (r[j] - r[i]);
    i = j;
  }
}

/// What the lab file says of a measurement beyond its value that a reviewer must weigh: an assumed
/// blend, and a cluster board laid otherwise than the rigs' default (flat, touching), e.g.
/// " (board_random_share 20 %; blend assumed)"; empty when there is nothing to say.
std::string lab_notes(const io::LabMeasurement* lab) {
  if (!lab) return "";
  std::vector<std::string> notes;
  // The rigs' defaults (rig_util::with_board_setup): pitch 1, no piece askew.
  if (const auto it = lab->setup.find("board_pitch"); it != lab->setup.end() && it->second != 1.0)
    notes.push_back("board_pitch " + num(it->second));
  if (const auto it = lab->setup.find("board_random_share"); it != lab->setup.end() && it->second != 0.0)
    notes.push_back("board_random_share " + num(100.0 * it->second) + " %");
  if (lab->blend_assumed) notes.push_back("blend assumed");
  if (notes.empty()) return "";
  std::string out = " (";
  for (std::size_t i = 0; i < notes.size(); ++i) out += (i ? "; " : "") + notes[i];
  return out + ")";
}

}  // namespace

const io::LabMeasurement* find_lab(const CampaignResult& result, const MeasurementRef& ref) {
  for (const StageOutcome& s : result.stages)
    for (const ComparisonRow& row : s.comparisons)
      if (row.lab && same_measurement(row.ref, ref)) return row.lab;
  return nullptr;
}

const StageOutcome* find_outcome(const CampaignResult& result, const std::string& name) {
  for (const StageOutcome& s : result.stages)
    if (s.stage && s.stage->name == name) return &s;
  return nullptr;
}

std::optional<int> kept_candidate(const CampaignResult& result, const StageOutcome& stage) {
  (void)result;
  if (!stage.optimum || stage.optimum->solutions.empty()) return std::nullopt;
  const int n = static_cast<int>(stage.optimum->solutions.size());
  if (stage.best_run && *stage.best_run >= 0 && *stage.best_run < n) return stage.best_run;
  if (stage.set.empty()) return std::nullopt;
  // The candidate whose factor values the stage wrote into the deck.
  const auto& factors = stage.optimum->factors;
  std::optional<int> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const SurfaceSolution& s = stage.optimum->solutions[static_cast<std::size_t>(i)];
    double d2 = 0;
    bool any = false;
    for (std::size_t j = 0; j < factors.size() && static_cast<Eigen::Index>(j) < s.actual.size(); ++j) {
      const auto it = stage.set.find(factors[j].name);
      if (it == stage.set.end()) continue;
      const double dc = factors[j].to_coded(it->second) - factors[j].to_coded(s.actual[static_cast<Eigen::Index>(j)]);
      d2 += dc * dc;
      any = true;
    }
    if (any && d2 < best_distance) {
      best_distance = d2;
      best = i;
    }
  }
  // Only a candidate the deck really holds (within rounding) counts as kept.
  return best && best_distance < 1e-6 ? best : std::nullopt;
}

std::string comparisons_html(const std::vector<const ComparisonRow*>& rows, bool with_stage) {
  Table t;
  t.caption = "Lab against simulation";
  if (with_stage) t.header.push_back("stage");
  t.header.insert(t.header.end(), {"measurement", "lab value", "simulated", "relative error", "tolerance", "result"});
  const int off = with_stage ? 1 : 0;
  t.numeric = {off + 1, off + 3, off + 4};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ComparisonRow& c = *rows[i];
    std::vector<std::string> row;
    if (with_stage) row.push_back(c.stage);
    row.push_back(c.ref.text() + lab_notes(c.lab));
    if (c.lab) {
      const io::Dimension d = reading_dimension(c.lab->kind);
      row.push_back(reading(c.lab->value, d) + (c.lab->std ? " +- " + num(*c.lab->std / display_factor(d)) : ""));
    } else {
      row.push_back("-");
    }
    row.push_back(measurement_text(c.simulated));
    row.push_back(percent(c.relative_error));
    row.push_back(c.tolerance ? "+- " + reading(*c.tolerance, c.simulated.dimension) : "report only");
    row.push_back(c.verdict == ComparisonRow::Verdict::report_only ? "-" : c.verdict_text());
    if (c.verdict == ComparisonRow::Verdict::fail) t.failed.push_back(static_cast<int>(i));
    t.rows.push_back(row);
  }
  return t.html();
}

std::string pile_profile_html(const Measurement& m, double lab_angle, const std::string& caption) {
  const RepeatResult* rep = nullptr;
  for (const RepeatResult& r : m.repeats) {
    const auto ir = r.result.series.find("profile_r"), ih = r.result.series.find("profile_h");
    if (r.ok && ir != r.result.series.end() && ih != r.result.series.end() && !ir->second.empty() &&
        ir->second.size() == ih->second.size()) {
      rep = &r;
      break;
    }
  }
  if (!rep) return "";
  std::vector<double> r = rep->result.series.at("profile_r"), h = rep->result.series.at("profile_h");
  for (double& v : r) v *= 1e3;  // mm
  for (double& v : h) v *= 1e3;
  const std::size_t s = static_cast<std::size_t>(std::max_element(h.begin(), h.end()) - h.begin());
  const double top = h[s];
  Plot p;
  p.title = fmt::format("Pile profile (seed {}): simulated silhouette against the lab angle {} deg", rep->seed,
                        num(lab_angle * 180 / M_PI));
  p.x_label = "distance from the funnel axis r [mm]";
  p.y_label = "height above the plate h [mm]";
  p.add_line("simulated silhouette", r, h).width = 1.6;
  // The lab's slope, drawn through each flank where the silhouette is at half the pile's height,
  // so the eye compares slopes where the flank is straight (not at the rounded summit or the foot).
  const double slope = std::tan(lab_angle);
  bool labelled = false;
  for (const int side : {-1, 1}) {
    const double rc = crossing(r, h, s, side, 0.5 * top);
    if (!std::isfinite(rc) || !(slope > 0)) continue;
    const double run = 0.5 * top / slope;  // horizontal extent from mid-height to top or foot
    // Left flank rises towards the axis (+r), right flank falls.
    PlotSeries& line = p.add_line(labelled ? "" : "lab angle", {rc - run, rc + run},
                                  side < 0 ? std::vector<double>{0.0, top} : std::vector<double>{top, 0.0});
    line.dashed = true;
    line.color = "#D55E00";
    labelled = true;
  }
  // Equal scales on both axes, so that angles on the page are the angles of the pile.
  const double reach = std::max(std::abs(*std::min_element(r.begin(), r.end())), std::abs(*std::max_element(r.begin(), r.end())));
  const double aspect = (p.height - 106.0) / (p.width - 102.0);
  double half = std::max(reach, 1e-9), height = 2 * half * aspect;
  if (height < 1.1 * top) {
    height = 1.1 * top;
    half = 0.5 * height / aspect;
  }
  p.x_min = -half;
  p.x_max = half;
  p.y_min = 0;
  p.y_max = height;
  std::string angles;
  const auto la = rep->result.extras.find("left_angle"), ra = rep->result.extras.find("right_angle");
  if (la != rep->result.extras.end() && ra != rep->result.extras.end())
    angles = fmt::format(" Fitted flanks of this repeat: left {} deg, right {} deg.", num(la->second * 180 / M_PI),
                         num(ra->second * 180 / M_PI));
  return figure(p.svg(), caption + angles);
}

}  // namespace demcal::calib::report_detail
