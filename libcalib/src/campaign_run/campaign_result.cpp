// CampaignResult's summaries (campaign.hpp): the changed parameters, the terminal text, results.json.
#include <cctype>
#include <cmath>
#include <functional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "demcal/calib/campaign.hpp"
#include "demcal/calib/param_path.hpp"
#include "json_number.hpp"
#include "run_ledger.hpp"

namespace demcal::calib {

namespace {

using nlohmann::ordered_json;

ordered_json number(double v) { return finite_or_null(v); }

ordered_json runs_json(const std::vector<DesignRun>& runs) {
  ordered_json a = ordered_json::array();
  for (const DesignRun& r : runs) {
    ordered_json j;
    j["actual_si"] = ordered_json::array();
    for (Eigen::Index k = 0; k < r.actual.size(); ++k) j["actual_si"].push_back(r.actual(k));
    j["ok"] = r.ok;
    j["response"] = number(r.response);
    j["measurement"] = ordered_json::parse(r.simulated.json());
    a.push_back(j);
  }
  return a;
}

ordered_json comparison_json(const ComparisonRow& r) {
  ordered_json j;
  j["stage"] = r.stage;
  j["measurement"] = r.ref.text();
  j["lab_si"] = r.lab ? number(r.lab->value) : ordered_json(nullptr);
  j["lab_std_si"] = r.lab && r.lab->std ? number(*r.lab->std) : ordered_json(nullptr);
  j["simulated_si"] = number(r.simulated.value);
  j["simulated_std_si"] = number(r.simulated.std_dev);
  j["unit"] = r.simulated.display_unit;
  j["relative_error"] = number(r.relative_error);
  j["tolerance_si"] = r.tolerance ? number(*r.tolerance) : ordered_json(nullptr);
  j["within_tolerance"] = r.within_tolerance;
  j["uncertainty_si"] = r.tolerance ? number(r.uncertainty) : ordered_json(nullptr);
  j["verdict"] = r.verdict_name();
  j["repeats_for_tolerance"] = r.repeats_for_tolerance();
  j["way_not_kept_by"] = r.way_not_kept_by.empty() ? ordered_json(nullptr) : ordered_json(r.way_not_kept_by);
  if (!r.set_by.empty())
    j["set_by"] = {{"path", r.set_path},
                   {"stage", r.set_by},
                   {"measurement", r.set_from.empty() ? ordered_json(nullptr) : ordered_json(r.set_from)},
                   {"value_si", number(r.set_value)},
                   {"at_bound", r.at_bound}};
  j["repeats_ok"] = r.simulated.repeats_ok;
  j["repeats_failed"] = r.simulated.repeats_failed;
  return j;
}

}  // namespace

std::string stage_engine_text(const CampaignStage& s) {
  if (s.engine != "liggghts") return s.engine;
  return s.mpi_ranks > 1 ? fmt::format("LIGGGHTS, {} MPI ranks", s.mpi_ranks) : std::string("LIGGGHTS");
}

namespace {

/// `s` with each number (digits, with a decimal part) written N.
std::string numbers_as_n(std::string_view s) {
  std::string t;
  auto digit = [&](std::size_t i) { return i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); };
  for (std::size_t i = 0; i < s.size();) {
    if (!digit(i)) {
      t += s[i++];
      continue;
    }
    while (digit(i)) ++i;
    if (i < s.size() && s[i] == '.' && digit(i + 1))
      for (++i; digit(i);) ++i;
    t += 'N';
  }
  return t;
}

}  // namespace

void StageOutcome::add_failure(const std::string& reason) {
  ++failed_simulations;
  const std::string why = reason.substr(0, reason.find_last_not_of(" \t\r\n") + 1);
  const std::string key = numbers_as_n(why);  // a text already written with N is its own key
  for (auto& [text, count] : failure_reasons)
    if (numbers_as_n(text) == key) {
      if (text != why) text = key;
      ++count;
      return;
    }
  failure_reasons.emplace_back(why, 1);
}

std::string StageOutcome::failures_text(std::size_t shown) const {
  std::string t;
  for (std::size_t i = 0; i < failure_reasons.size() && i < shown; ++i)
    t += fmt::format("{}{} (x{})", i ? "; " : "", failure_reasons[i].first, failure_reasons[i].second);
  if (failure_reasons.size() > shown) t += fmt::format("; {} more (results.json)", failure_reasons.size() - shown);
  return t;
}

std::string duration_text(double seconds) {
  if (seconds < 120.0) return fmt::format("{:.1f} s", seconds);
  if (seconds < 7200.0) return fmt::format("{:.1f} min", seconds / 60.0);
  return fmt::format("{:.{}f} h", seconds / 3600.0, seconds < 36000.0 ? 2 : 1);
}

std::string simulation_time_text(double seconds) { return duration_text(seconds) + " on one core"; }

CampaignResult::CampaignResult(const CampaignResult& other) { *this = other; }

CampaignResult& CampaignResult::operator=(const CampaignResult& other) {
  if (this == &other) return *this;
  // Every member (one added to the struct is added here too), then the pointers moved over to
  // this result's own campaign and lab data, at the same positions.
  campaign = other.campaign;
  lab = other.lab;
  initial_deck = other.initial_deck;
  final_deck = other.final_deck;
  stages = other.stages;
  simulations = other.simulations;
  reused = other.reused;
  uncopied = other.uncopied;
  uncopied_reason = other.uncopied_reason;
  failed_stages = other.failed_stages;
  superseded_stages = other.superseded_stages;
  wall_time = other.wall_time;
  simulation_seconds = other.simulation_seconds;
  runs = other.runs;
  runs_error = other.runs_error;
  output_dir = other.output_dir;
  liggghts_executable = other.liggghts_executable;
  const auto rebind = [](const auto* p, const auto& from, const auto& to) -> decltype(p) {
    const std::less<const void*> before;  // total order, also for a pointer from elsewhere
    if (!p || from.empty() || before(p, from.data()) || !before(p, from.data() + from.size())) return p;
    return to.data() + (p - from.data());
  };
  for (StageOutcome& o : stages) {
    o.stage = rebind(o.stage, other.campaign.stages, campaign.stages);
    for (ComparisonRow& row : o.comparisons) row.lab = rebind(row.lab, other.lab.measurements, lab.measurements);
  }
  return *this;
}

double CampaignResult::wall_time_all_runs() const {
  double sum = 0.0;
  for (const CampaignRun& r : runs) sum += r.wall_time;
  return runs.empty() ? wall_time : sum;
}

std::string StageOutcome::summary() const {
  std::string t = fmt::format("{}: {}, {} ({} simulations, {} from the store, {:.1f} s)\n", stage->name,
                              ok ? "ok" : "FAILED", message, simulations, reused, wall_time);
  for (const auto& [path, v] : set) t += fmt::format("  {} {:.4g} -> {:.4g}\n", path, before.at(path), v);
  if (failed_simulations > 0)
    t += fmt::format("  {} of {} simulations failed: {}\n", failed_simulations, simulations, failures_text());
  return t;
}

std::map<std::string, std::pair<double, double>> CampaignResult::changes() const {
  std::map<std::string, std::pair<double, double>> c;
  for (const StageOutcome& s : stages)
    for (const auto& [path, v] : s.set) {
      const double before = get_parameter(initial_deck, path), after = get_parameter(final_deck, path);
      if (before != after) c[path] = {before, after};
    }
  return c;
}

std::string CampaignResult::text() const {
  std::string s = fmt::format("campaign {}: {} stages, {} failed{}\n", campaign.name, stages.size(), failed_stages,
                              superseded_stages == 0
                                  ? ""
                                  : fmt::format(" ({} of them superseded: later stages calibrated what they would "
                                                "have, from the same test)",
                                                superseded_stages));
  if (!campaign.deck_path.empty()) s += fmt::format("  on the deck {}\n", campaign.deck_path);
  for (const StageOutcome& o : stages) {
    // The engine is said only where it is not the bundled one: a bundled campaign reads as before.
    const std::string engine = o.stage->engine == "bundled" ? "" : fmt::format("[{}] ", stage_engine_text(*o.stage));
    s += fmt::format("  {:<24} {:<16} {:<6} {}{}\n", o.stage->name, stage_method_name(o.stage->method),
                     o.ok ? "ok" : "FAILED", engine, o.message);
    if (!o.superseded_by.empty())
      s += fmt::format("  {:<24} superseded: {} calibrated what it would have, from the same test\n", "",
                       o.superseded_by);
    if (o.failed_simulations > 0)
      s += fmt::format("  {:<24} {} of {} simulations failed: {}\n", "", o.failed_simulations, o.simulations,
                       o.failures_text());
  }
  const auto ch = changes();
  if (!ch.empty()) s += "parameters changed (initial -> calibrated):\n";
  for (const auto& [path, v] : ch) s += fmt::format("  {:<48} {:.4g} -> {:.4g}\n", path, v.first, v.second);
  bool header = false;
  for (const StageOutcome& o : stages)
    for (const ComparisonRow& r : o.comparisons) {
      if (o.stage->method != StageMethod::validate) continue;
      if (!header) s += "validation (lab, simulated +- standard error, relative error):\n";
      header = true;
      const double f = 1.0 / io::display_factor(r.simulated.display_unit, r.simulated.dimension);
      const std::string verdict = r.verdict == ComparisonRow::Verdict::report_only ? "" : "  " + r.verdict_text();
      s += fmt::format("  {:<40} {:>9.4g} {:>9.4g} +- {:<8.2g} {} {:>6.2f} %{}\n", r.ref.text(), r.lab->value * f,
                       r.simulated.value * f, r.simulated.std_error * f, r.simulated.display_unit, 100 * r.relative_error,
                       verdict);
    }
  s += fmt::format("{} simulations ({} reused from the store), wall time {:.1f} s{}, simulation time {}; outputs in {}\n",
                   simulations, reused, wall_time,
                   runs.size() > 1 ? fmt::format(" ({} over the folder's {} runs)", duration_text(wall_time_all_runs()), runs.size())
                                   : "",
                   simulation_time_text(simulation_seconds), output_dir);
  if (!runs_error.empty())
    s += fmt::format("warning: {}/runs.json could not be written ({}): the wall time of this run is not kept for the next\n",
                     output_dir, runs_error);
  if (uncopied > 0)
    s += fmt::format("warning: {} simulation{} found in a --reuse folder could not be copied into this run's store "
                     "(the first: {}); a resume without that folder simulates {} again\n",
                     uncopied, uncopied == 1 ? "" : "s", uncopied_reason, uncopied == 1 ? "it" : "them");
  return s;
}

std::string CampaignResult::json() const {
  ordered_json j;
  j["campaign"] = campaign.name;
  j["file"] = campaign.file;
  j["deck"] = campaign.deck_path;  // the deck the stages started from (the command's --deck, when given)
  j["lab"] = campaign.lab_path;
  j["simulations"] = simulations;
  j["reused"] = reused;
  j["uncopied"] = uncopied;
  j["failed_stages"] = failed_stages;
  j["superseded_stages"] = superseded_stages;
  j["wall_time"] = wall_time;
  j["wall_time_all_runs"] = wall_time_all_runs();
  j["runs"] = campaign_run::runs_json(runs);
  j["simulation_seconds"] = simulation_seconds;
  if (!liggghts_executable.empty()) j["liggghts"] = liggghts_executable;
  j["changes"] = ordered_json::object();
  for (const auto& [path, v] : changes()) j["changes"][path] = {{"initial_si", v.first}, {"calibrated_si", v.second}};
  j["stages"] = ordered_json::array();
  for (const StageOutcome& o : stages) {
    ordered_json sj;
    sj["name"] = o.stage->name;
    sj["method"] = std::string(stage_method_name(o.stage->method));
    sj["ok"] = o.ok;
    sj["message"] = o.message;
    if (!o.ok) sj["superseded_by"] = o.superseded_by;
    sj["set_si"] = ordered_json::object();
    for (const auto& [p, v] : o.set) sj["set_si"][p] = {{"before", number(o.before.at(p))}, {"after", number(v)}};
    sj["engine"] = o.stage->engine;
    if (o.stage->engine == "liggghts") sj["mpi_ranks"] = o.stage->mpi_ranks;
    sj["simulations"] = o.simulations;
    sj["reused"] = o.reused;
    sj["failed_simulations"] = o.failed_simulations;
    sj["failures"] = ordered_json::array();
    for (const auto& [reason, n] : o.failure_reasons) sj["failures"].push_back({{"reason", reason}, {"count", n}});
    sj["wall_time"] = o.wall_time;
    sj["simulation_seconds"] = o.simulation_seconds;
    if (!o.sweeps.empty()) {
      sj["sweeps"] = ordered_json::array();
      for (const SweepResult& s : o.sweeps) sj["sweeps"].push_back(ordered_json::parse(s.json()));
    }
    if (o.chosen) {
      sj["chosen"] = *o.chosen;
      sj["closer_errors"] = ordered_json::array();
      for (const double e : o.closer_errors) sj["closer_errors"].push_back(number(e));
    }
    if (o.compromise) {
      const Compromise& c = *o.compromise;
      ordered_json terms = ordered_json::array();
      for (const CompromiseTerm& t : c.terms)
        terms.push_back({{"target_si", number(t.target_si)},
                         {"tolerance_si", number(t.tolerance_si)},
                         {"reading_si", number(t.reading_si)},
                         {"reading_std_error_si", number(t.reading_std_error_si)},
                         {"misses_in_tolerances", number(t.misses)}});
      sj["compromise"] = {{"ok", c.ok},
                          {"message", c.message},
                          {"estimate_si", number(c.estimate_si)},
                          {"estimate_std_error_si", number(c.estimate_std_error_si)},
                          {"range_si", {number(c.range_lo_si), number(c.range_hi_si)}},
                          {"at_range_end", c.at_range_end},
                          {"cost", number(c.cost)},
                          {"terms", terms}};
    }
    if (o.solve) sj["solve"] = ordered_json::parse(o.solve->json());
    if (o.design) {
      sj["design"] = {{"description", o.design->description}, {"csv", o.design->csv()}};
      sj["runs"] = runs_json(o.runs);
    }
    if (o.best_run) sj["best_run"] = *o.best_run;
    if (o.surface) sj["surface"] = ordered_json::parse(o.surface->json());
    if (o.optimum) {
      if (o.stage) sj["keep"] = o.stage->keep == OptimumKeep::closest ? "closest" : "consistent";
      sj["optimum"] = ordered_json::parse(o.optimum->json());
      sj["confirmations"] = runs_json(o.confirmations);
    }
    if (!o.comparisons.empty()) {
      sj["comparisons"] = ordered_json::array();
      for (const ComparisonRow& r : o.comparisons) sj["comparisons"].push_back(comparison_json(r));
    }
    j["stages"].push_back(sj);
  }
  return j.dump(2) + "\n";
}

}  // namespace demcal::calib
