// campaign_report_html (campaign.hpp): the campaign's self-contained report, one section per stage
// in run order (status, what it set, cost, then the method's tables and plots), and a final section
// with every lab comparison and every changed parameter.
#include <cmath>

#include <fmt/core.h>

#include "campaign_report/report_internal.hpp"

namespace demcal::calib {
namespace {

using namespace report_detail;

std::string anchor(std::size_t i) { return fmt::format("stage-{}", i + 1); }

std::string stage_title(const StageOutcome& s, std::size_t i) {
  const std::string name = s.stage ? s.stage->name : "stage";
  const std::string method = s.stage ? std::string(stage_method_name(s.stage->method)) : "";
  return fmt::format("{}. {} ({})", i + 1, name, method);
}

/// Status, note, the stage's fixed settings, what it set (before -> after) and what it cost.
std::string stage_header(const CampaignResult& r, const StageOutcome& s, std::size_t i) {
  std::string o = "<section id=\"" + anchor(i) + "\">\n<h2>" + escape(stage_title(s, i)) + " " +
                  (s.ok ? "<span class=\"status ok\">ok</span>" : "<span class=\"status failed\">FAILED</span>") +
                  "</h2>\n";
  if (!s.message.empty()) o += "<p class=\"message\">" + escape(s.message) + "</p>\n";
  if (!s.superseded_by.empty())
    o += "<p class=\"message\">Superseded: " + escape(s.superseded_by) +
         " later calibrated what this stage would have, from the same test.</p>\n";
  if (s.stage && !s.stage->note.empty()) o += "<p>" + escape(s.stage->note) + "</p>\n";
  std::vector<std::pair<std::string, std::string>> f;
  if (s.stage) {
    std::string refs;
    for (const MeasurementRef& m : s.stage->measurements) refs += (refs.empty() ? "" : "; ") + m.text();
    if (!refs.empty()) f.push_back({"measurements", refs});
    std::string repeats = std::to_string(s.stage->repeats);
    for (const MeasurementRef& m : s.stage->measurements)  // a compromise's tests may have their own
      if (m.repeats) repeats += fmt::format("; {}: {}", m.text(), *m.repeats);
    f.push_back({"repeats per test", repeats});
    f.push_back({"engine", stage_engine_text(*s.stage)});
    for (const ParameterSetting& p : s.stage->settings)
      f.push_back({"fixed for this stage", p.path + " = " +
                                               parameter_value(p.value.value, parameter_dimension_or_none(r.initial_deck, p.path))});
  }
  f.push_back({"simulations", std::to_string(s.simulations)});
  if (s.failed_simulations > 0)
    f.push_back({"failed simulations", fmt::format("{}: {}", s.failed_simulations, s.failures_text())});
  f.push_back({"wall time", fmt::format("{:.1f} s", s.wall_time)});
  f.push_back({"simulation time", simulation_time_text(s.simulation_seconds)});
  o += facts(f);
  if (!s.set.empty()) {
    Table t;
    t.caption = "Parameters set by this stage";
    t.header = {"parameter", "before", "after"};
    for (const auto& [path, after] : s.set) {
      const io::Dimension d = parameter_dimension_or_none(r.initial_deck, path);
      const auto b = s.before.find(path);
      t.rows.push_back({path, b == s.before.end() ? "-" : parameter_value(b->second, d), parameter_value(after, d)});
    }
    o += t.html();
  }
  return o;
}

std::string method_body(const CampaignResult& r, const StageOutcome& s) {
  if (!s.stage) return "";
  switch (s.stage->method) {
    case StageMethod::sweep:
      return s.sweeps.empty() ? "" : sweep_html(s.sweeps.front());
    case StageMethod::pick_closer:
      return pick_closer_html(s);
    case StageMethod::compromise:
      return compromise_html(s);
    case StageMethod::solve:
      return s.solve ? solve_html(*s.solve) : "";
    case StageMethod::steepest_ascent:
      return steepest_ascent_html(r, s);
    case StageMethod::box_behnken:
    case StageMethod::ccd:
      return design_html(r, s);
    case StageMethod::optimize:
      return optimize_html(r, s);
    case StageMethod::validate:
      return "";
  }
  return "";
}

/// The stage's comparisons and, for repose rows, the simulated pile against the lab angle.
std::string stage_comparisons(const StageOutcome& s) {
  if (s.comparisons.empty()) return "";
  std::vector<const ComparisonRow*> rows;
  for (const ComparisonRow& c : s.comparisons) rows.push_back(&c);
  std::string o = "<h3>Comparison with the lab</h3>\n" + comparisons_html(rows, false);
  // The optimize section already draws the kept candidate's pile.
  if (s.stage && s.stage->method == StageMethod::optimize) return o;
  for (const ComparisonRow& c : s.comparisons)
    if (c.lab && c.lab->kind == io::LabKind::repose)
      o += pile_profile_html(c.simulated, c.lab->value, "Simulated pile of " + c.ref.text() + " against the lab angle of repose.");
  return o;
}

/// A report written while the campaign runs has not reached its end.
bool partial(const CampaignResult& r) { return r.stages.size() < r.campaign.stages.size(); }

const char* final_title(const CampaignResult& r) {
  return partial(r) ? "Comparison and parameters so far" : "Final comparison and calibrated parameters";
}

std::string final_section(const CampaignResult& r) {
  std::string o = std::string("<section id=\"final\">\n<h2>") + final_title(r) + "</h2>\n";
  std::vector<const ComparisonRow*> rows;
  for (const StageOutcome& s : r.stages)
    for (const ComparisonRow& c : s.comparisons) rows.push_back(&c);
  o += rows.empty() ? "<p>No lab measurement was compared.</p>\n" : comparisons_html(rows, true);
  const auto changes = r.changes();
  if (changes.empty()) {
    o += "<p>No parameter changed.</p>\n";
  } else {
    Table t;
    t.caption = "Changed parameters (initial deck -> calibrated deck)";
    t.header = {"parameter", "initial", "calibrated", "change"};
    t.numeric = {3};
    for (const auto& [path, v] : changes) {
      const io::Dimension d = parameter_dimension_or_none(r.initial_deck, path);
      t.rows.push_back({path, parameter_value(v.first, d), parameter_value(v.second, d),
                        v.first != 0 ? percent((v.second - v.first) / std::abs(v.first)) : "-"});
    }
    o += t.html();
  }
  return o + "</section>\n";
}

}  // namespace

std::string campaign_report_html(const CampaignResult& result) {
  const std::string name = result.campaign.name.empty() ? result.campaign.file : result.campaign.name;
  std::string body = "<h1>Calibration campaign " + escape(name) + "</h1>\n";
  const std::string superseded =
      result.superseded_stages == 0
          ? ""
          : fmt::format(", {} of them superseded by later stages", result.superseded_stages);
  body += facts({{"campaign file", result.campaign.file},
                 {"deck", result.campaign.deck_path.empty() ? result.campaign.deck_href : result.campaign.deck_path},
                 {"lab data", result.campaign.lab_path.empty() ? result.campaign.lab_href : result.campaign.lab_path},
                 {"stages", partial(result)
                                ? fmt::format("{} of {} finished when this report was written ({} failed{}); it is "
                                              "rewritten as stages end, and a stopped run continues with --resume",
                                              result.stages.size(), result.campaign.stages.size(), result.failed_stages,
                                              superseded)
                                : fmt::format("{} ({} failed{})", result.stages.size(), result.failed_stages,
                                              superseded)},
                 {"simulations", fmt::format("{} ({} found in the store)", result.simulations, result.reused)},
                 {"wall time", result.runs.size() > 1
                                   ? fmt::format("{:.1f} s this run; {} over the folder's {} runs (runs.json)", result.wall_time,
                                                 duration_text(result.wall_time_all_runs()), result.runs.size())
                                   : fmt::format("{:.1f} s", result.wall_time)},
                 {"simulation time", simulation_time_text(result.simulation_seconds) +
                                         " (what the campaign costs: each simulation's own time, those found in "
                                         "the store as they ran)"},
                 {"output folder", result.output_dir}});
  body += "<nav>\n<ol>\n";
  for (std::size_t i = 0; i < result.stages.size(); ++i) {
    const StageOutcome& s = result.stages[i];
    const char* status = s.ok ? "ok" : s.superseded_by.empty() ? "FAILED" : "FAILED, superseded";
    body += "<li><a href=\"#" + anchor(i) + "\">" + escape(stage_title(s, i)) + "</a> " + status + "</li>\n";
  }
  body += std::string("<li><a href=\"#final\">") + final_title(result) + "</a></li>\n</ol>\n</nav>\n";
  for (std::size_t i = 0; i < result.stages.size(); ++i) {
    const StageOutcome& s = result.stages[i];
    body += stage_header(result, s, i) + method_body(result, s) + stage_comparisons(s) + "</section>\n";
  }
  body += final_section(result);
  return page("demcal campaign " + name, body);
}

}  // namespace demcal::calib
