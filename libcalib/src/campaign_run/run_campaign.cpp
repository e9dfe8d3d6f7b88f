// run_campaign (campaign.hpp): the stages in order on one working deck, every simulation through
// the on-disk store, partial results written after every stage (results.json, the stage's plots,
// now and then the report), the calibrated deck and the final report at the end.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "demcal/calib/liggghts_engine.hpp"
#include "demcal/calib/param_path.hpp"
#include "demcal/calib/repeat_cache.hpp"
#include "demcal/calib/svg_plot.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/deck_xml.hpp"
#include "output_lock.hpp"
#include "run_ledger.hpp"
#include "stage_context.hpp"

namespace demcal::calib {

namespace fs = std::filesystem;

bool CampaignOptions::IsValid(std::string* error) const {
  std::string e;
  if (output_dir.empty()) e = "no output folder given";
  else if (jobs < 0) e = fmt::format("jobs must be >= 0 (0 = all cores), got {}", jobs);
  else if (!(report_interval >= 0)) e = fmt::format("report_interval must be >= 0 s, got {}", report_interval);
  else if (!(runs_interval > 0 && runs_interval < 1e9)) e = fmt::format("runs_interval must be > 0 s, got {}", runs_interval);
  if (error) *error = e;
  return e.empty();
}

namespace {

void run_stage(campaign_run::StageContext& c, StageOutcome& out) {
  switch (out.stage->method) {
    case StageMethod::sweep: return campaign_run::run_sweep_stage(c, out);
    case StageMethod::solve: return campaign_run::run_solve_stage(c, out);
    case StageMethod::pick_closer: return campaign_run::run_pick_closer_stage(c, out);
    case StageMethod::compromise: return campaign_run::run_compromise_stage(c, out);
    case StageMethod::steepest_ascent: return campaign_run::run_ascent_stage(c, out);
    case StageMethod::box_behnken:
    case StageMethod::ccd: return campaign_run::run_design_stage(c, out);
    case StageMethod::optimize: return campaign_run::run_optimize_stage(c, out);
    case StageMethod::validate: return campaign_run::run_validate_stage(c, out);
  }
}

/// The LIGGGHTS executable the campaign's liggghts stages will run ("" when none does). A missing
/// executable (or mpirun for ranks > 1) refuses the campaign before anything runs: an EDEM user
/// expects a wrong installation to stop the job at once, not a stage to fail after hours of the
/// stages before it. The message names the first stage that needs it and the package.
std::string check_engines(const CampaignFile& campaign, const CampaignOptions& options) {
  std::string exe;
  bool mpirun = false;
  for (const CampaignStage& s : campaign.stages) {
    if (s.engine != "liggghts") continue;
    const std::string where = fmt::format("{}:{}: stage '{}' runs on LIGGGHTS", campaign.file, s.source.line, s.name);
    if (exe.empty()) {
      try {
        exe = find_liggghts(options.liggghts_command);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(where + ", but " + e.what());
      }
    }
    if (s.mpi_ranks > 1 && !mpirun) {
      try {
        find_liggghts("mpirun");  // the engine's own lookup: a name on PATH, as run_liggghts finds it
        mpirun = true;
      } catch (const std::invalid_argument&) {
        throw std::invalid_argument(fmt::format("{} with mpi=\"{}\", but mpirun is not on PATH (Debian package "
                                                "`openmpi-bin`: apt-get install openmpi-bin)",
                                                where, s.mpi_ranks));
      }
    }
  }
  return exe;
}

/// The failed repeats of every test the stage simulated, by reason (an optimize stage's comparison
/// repeats its kept confirmation and is not counted twice).
void record_failures(StageOutcome& o) {
  std::vector<const Measurement*> ms;
  for (const SweepResult& s : o.sweeps)
    for (const SweepPoint& p : s.points) ms.push_back(&p.measurement);
  if (o.solve)
    for (const SolveEvaluation& e : o.solve->evaluations) ms.push_back(&e.measurement);
  for (const DesignRun& r : o.runs) ms.push_back(&r.simulated);
  for (const DesignRun& r : o.confirmations) ms.push_back(&r.simulated);
  if (o.stage->method != StageMethod::optimize)
    for (const ComparisonRow& c : o.comparisons) ms.push_back(&c.simulated);
  for (const Measurement* m : ms)
    for (const RepeatResult& r : m->repeats)
      if (!r.ok) o.add_failure(r.failure);
}

/// The stage a file of plots/ is the plot of: its name without ".svg" and a "+K" suffix; "" for
/// a file that is no SVG.
std::string plot_stage(const fs::path& file) {
  if (file.extension() != ".svg") return "";
  const std::string stem = file.stem().string();
  const auto plus = stem.rfind('+');
  if (plus == std::string::npos || plus + 1 == stem.size()) return stem;
  for (std::size_t i = plus + 1; i < stem.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(stem[i]))) return stem;
  return stem.substr(0, plus);
}

/// Whether `file` is a plot demcal wrote (is_demcal_plot): an SVG a user keeps in plots/ is never
/// removed, whatever its name.
bool written_by_demcal(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return false;  // a FIFO would block the read
  std::ifstream in(file, std::ios::binary);
  std::string head(kPlotHeadBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return is_demcal_plot(head);
}

/// A plot left by an earlier run that this one does not rewrite passes for this run's: a stage's
/// STAGE+K.svg from when it was a pick-closer, or the plot of a stage the campaign file no longer
/// has. So each stage removes its own before writing them, and the run first removes every plot
/// of plots/ that is no stage's of the campaign file: all its stages, whatever the preset, since a
/// preset's run shares the folder with the whole campaign's. Only demcal's own plots go.
void remove_plots_if(const fs::path& out_dir, const std::function<bool(const std::string&)>& of) {
  std::error_code ec;
  std::vector<fs::path> gone;
  for (auto it = fs::directory_iterator(out_dir / "plots", ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (const std::string stage = plot_stage(it->path()); !stage.empty() && of(stage) && written_by_demcal(it->path()))
      gone.push_back(it->path());
  for (const fs::path& f : gone) fs::remove(f, ec);
}

/// The stage's plots (each sweep, a solve's search, a compromise's misses) as DIR/plots/STAGE.svg,
/// a pick-closer's alternatives and a compromise's tests as STAGE+K.svg: '+' is no stage-name character (letters, digits, '-', '_', '.';
/// docs/campaign-format.md), so no other stage's plot has that name, as "pc-1.svg" could (a
/// later stage named pc-1 overwrote the first alternative of pick-closer pc).
void write_stage_plots(const fs::path& out_dir, const StageOutcome& s) {
  remove_plots_if(out_dir, [&](const std::string& stage) { return stage == s.stage->name; });
  for (std::size_t k = 0; k < s.sweeps.size(); ++k)
    s.sweeps[k].plot().write(
        (out_dir / "plots" / fmt::format("{}{}.svg", s.stage->name, s.sweeps.size() > 1 ? fmt::format("+{}", k + 1) : ""))
            .string());
  if (s.solve) s.solve->plot().write((out_dir / "plots" / (s.stage->name + ".svg")).string());
  if (s.compromise && s.compromise->ok)
    compromise_plot(s.sweeps, *s.compromise).write((out_dir / "plots" / (s.stage->name + ".svg")).string());
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

bool has_entries(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && !fs::is_empty(dir, ec);
}

/// Refuses a folder whose results.json is of another campaign (by name): resuming into it, or
/// starting afresh there, would overwrite that run's results, calibrated deck and report. Another
/// deck (--deck) or preset of the same campaign is the same campaign (the store keys hash the
/// deck; presets are how a campaign runs in parts). A results.json that does not say is no one's.
void refuse_other_campaign(const fs::path& out_dir, const CampaignFile& campaign) {
  const fs::path file = out_dir / "results.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return;
  const nlohmann::json j = nlohmann::json::parse(io::read_file(file.string()), nullptr, false);
  if (!j.is_object() || !j.contains("campaign") || !j["campaign"].is_string()) return;
  const std::string name = j["campaign"].get<std::string>();
  if (name == campaign.name) return;
  const std::string from = j.contains("file") && j["file"].is_string() ? j["file"].get<std::string>() : "unknown";
  throw std::invalid_argument(fmt::format(
      "{} holds a run of campaign '{}' (file {}), not of '{}' ({}): its results.json, calibrated deck and report "
      "would be overwritten; choose another folder",
      out_dir.string(), name, from, campaign.name, campaign.file));
}

}  // namespace

CampaignResult run_campaign(const CampaignFile& file, const io::Deck& deck, const io::LabData& lab,
                            const CampaignOptions& options) {
  const auto t0 = Clock::now();
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  CampaignResult result;
  result.campaign = options.preset.empty() ? file : apply_preset(file, options.preset);
  result.lab = lab;  // the rows point into the result's copy, which lives as long as they do
  result.output_dir = options.output_dir;
  result.liggghts_executable = check_engines(result.campaign, options);  // before anything is written
  const fs::path out_dir(options.output_dir), store_dir = out_dir / "simulations";
  for (const std::string& earlier : options.reuse) {  // before anything is written
    std::error_code e;
    if (!fs::is_directory(fs::path(earlier) / "simulations", e))
      throw std::invalid_argument(fmt::format(
          "{}: no simulations/ folder in it: expected the output folder of an earlier demcal calibrate run", earlier));
  }
  const campaign_run::OutputFolderLock lock(options.output_dir);  // held until the outputs are written
  refuse_other_campaign(out_dir, result.campaign);
  if (has_entries(store_dir) && !options.resume)
    throw std::invalid_argument(fmt::format(
        "{} holds simulations of an earlier run: add --resume to continue it (finished simulations are reused), "
        "or choose another output folder",
        options.output_dir));
  // A file where the run's own folders go is bad input (exit 2), as a file in -o's place is.
  for (const fs::path& sub : {store_dir, out_dir / "plots"}) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(sub, ec)) && !fs::is_directory(sub, ec))
      throw std::invalid_argument(fmt::format(
          "{} is a file, not a folder: the run keeps its {} there; move it or choose another output folder",
          sub.string(), sub == store_dir ? "simulations" : "plots"));
  }
  campaign_run::RunLedger ledger(out_dir, file.name, options.resume, options.jobs, options.preset, t0,
                                options.runs_interval);
  auto store = std::make_shared<DirectoryRepeatCache>(store_dir.string());
  for (const std::string& earlier : options.reuse) store->add_fallback((fs::path(earlier) / "simulations").string());
  store->remove_stale_temp_files();  // of an earlier run's interrupted writes: safe under the lock
  std::error_code ec;
  fs::create_directories(out_dir / "plots", ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create the folder: {}", (out_dir / "plots").string(), ec.message()));
  std::set<std::string> stage_names;
  for (const CampaignStage& st : file.stages) stage_names.insert(st.name);
  remove_plots_if(out_dir, [&](const std::string& stage) { return !stage_names.count(stage); });

  result.initial_deck = deck;
  io::Deck working = deck;
  const auto fraction = result.campaign.defaults.time_step_fraction;
  if (fraction) set_parameter(working, "simulation:time_step_fraction", *fraction);

  const CampaignFile& campaign = result.campaign;
  result.stages.reserve(campaign.stages.size());
  auto last_report = Clock::now();
  double report_cost = 0.0;  // s, the last rewrite of report.html
  for (std::size_t i = 0; i < campaign.stages.size(); ++i) {
    const CampaignStage& stage = campaign.stages[i];
    const auto ts = Clock::now();
    const int hits_before = store->hits();
    const double seconds_before = store->distinct_seconds();
    campaign_run::StageContext c{campaign, result.lab, working, {}, result.stages};
    c.test.jobs = options.jobs;
    c.test.cache = store;
    c.test.liggghts_command = result.liggghts_executable;  // the one resolved above, for every stage
    if (options.progress)
      c.test.progress = [&](const JobProgress& p) {
        options.progress(CampaignProgress{static_cast<int>(i), static_cast<int>(campaign.stages.size()), stage.name, p});
      };
    StageOutcome out;
    out.stage = &stage;
    const io::Deck before = working;
    try {
      run_stage(c, out);
    } catch (const LiggghtsNotRunnable& e) {
      // No LIGGGHTS run can succeed: the campaign stops rather than record every repeat of this
      // and each later LIGGGHTS stage as failed. Nothing of this stage is kept (the store holds
      // none of those repeats), so the same command with --resume, once the executable runs,
      // continues here.
      throw LiggghtsNotRunnable(fmt::format(
          "{}:{}: stage '{}' runs on LIGGGHTS, but {}; the campaign stopped there ({}): fix the executable "
          "(--liggghts) and run the same command with --resume",
          campaign.file, stage.source.line, stage.name, e.what(),
          i == 0 ? std::string("no stage had finished")
                 : fmt::format("the {} stage(s) before it are in {}", i, (out_dir / "results.json").string())));
    } catch (const std::exception& e) {
      out.ok = false;
      out.message = e.what();
    }
    record_failures(out);
    if (!out.ok) {
      working = before;  // a failed stage changes nothing
      out.set.clear();
      out.before.clear();
      ++result.failed_stages;
    }
    out.wall_time = seconds_since(ts);
    out.reused = store->hits() - hits_before;
    // A LIGGGHTS repeat's time is its N ranks' elapsed time: N cores' worth.
    out.simulation_seconds = (store->distinct_seconds() - seconds_before) *
                             (stage.engine == "liggghts" ? std::max(1, stage.mpi_ranks) : 1);
    result.simulations += out.simulations;
    result.reused += out.reused;
    result.uncopied = store->failed_copies();
    result.uncopied_reason = store->failed_copy_reason();
    result.simulation_seconds += out.simulation_seconds;
    result.stages.push_back(std::move(out));
    campaign_run::mark_superseded(result);
    result.final_deck = working;
    result.wall_time = seconds_since(t0);
    ledger.write_now();
    result.runs = ledger.runs();
    result.runs_error = ledger.write_error();
    // What is finished is on disk after every stage, not only at the end.
    io::write_file_atomic((out_dir / "results.json").string(), result.json());
    write_stage_plots(out_dir, result.stages.back());
    const double since = seconds_since(last_report);
    if (options.write_report && i + 1 < campaign.stages.size() &&
        since >= std::max(options.report_interval, 10 * report_cost)) {
      const auto tr = Clock::now();
      io::write_file_atomic((out_dir / "report.html").string(), campaign_report_html(result));
      report_cost = seconds_since(tr);
      last_report = Clock::now();
    }
    if (options.stage_finished)
      options.stage_finished(result.stages.back(), static_cast<int>(i), static_cast<int>(campaign.stages.size()));
  }
  result.final_deck = working;

  io::DeckWriteOptions wo;
  wo.relative_to = out_dir.string();
  io::write_file_atomic((out_dir / "calibrated-deck.xml").string(), io::write_deck_string(working, wo));
  result.wall_time = seconds_since(t0);
  // The ledger says "finished" last, once results.json and the report are on disk: a run killed
  // while it wrote them is not finished, and its resume writes them again.
  result.runs = ledger.runs_when_finished(result.wall_time);
  io::write_file_atomic((out_dir / "results.json").string(), result.json());
  if (options.write_report) io::write_file_atomic((out_dir / "report.html").string(), campaign_report_html(result));
  ledger.finish(result.wall_time);
  result.runs_error = ledger.write_error();
  return result;
}

}  // namespace demcal::calib
