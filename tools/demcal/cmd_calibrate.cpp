// demcal calibrate CAMPAIGN.xml -o DIR [--preset quick] [--deck DECK] [--jobs N] [--resume] [--reuse EARLIER]
//     [--liggghts PATH] [--no-report] [--json]
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "command.hpp"
#include "common.hpp"
#include "demcal/calib/campaign.hpp"
#include "progress.hpp"

namespace demcal::cli {

void add_calibrate(CLI::App& app) {
  struct Args {
    std::string campaign, out, preset, deck;
    int jobs = 0;
    bool resume = false, no_report = false, json = false;
    std::string liggghts;
    std::vector<std::string> reuse;
  };
  auto a = std::make_shared<Args>();
  app.description(
      "Run a whole calibration campaign (format: docs/campaign-format.md): its stages in order, each\n"
      "on the deck the earlier stages left (sweeps with fits, direct solves, pick-closer, compromise\n"
      "of several tests, steepest ascent, Box-Behnken or central composite designs with response\n"
      "surfaces and ANOVA, optimum candidates confirmed by simulation, validation). Writes\n"
      "DIR/calibrated-deck.xml, DIR/results.json (every simulation, fit, design, ANOVA),\n"
      "DIR/report.html (self-contained) and DIR/plots/STAGE.svg (a pick-closer's and a compromise's\n"
      "tests: STAGE+1.svg, STAGE+2.svg, ...), the report and plots also while it runs, as stages\n"
      "end; each stage's finding is printed as it ends. Every finished\n"
      "simulation is kept in DIR/simulations/: after a crash or a kill, the same command with\n"
      "--resume simulates only what is missing and gives the same results; DIR/runs.json keeps\n"
      "every run's wall time, so the summary says what the parts took together. A failed simulation or\n"
      "stage is recorded and the campaign goes on; the exit code is 1 when a stage failed that no\n"
      "later stage superseded (calibrated every parameter it would have from the same test, as a\n"
      "solve after a first-pass sweep does), 2 for a bad campaign, deck or lab file. A validation\n"
      "outside its tolerance is reported (FAIL), not a failure: the stages ran as written. One run\n"
      "per folder: a second run into DIR while the first is running exits 2 naming the first one's\n"
      "pid; so does a DIR that cannot be made (a file, a path through one), naming it, and a DIR\n"
      "holding a run of another campaign (by the name its results.json gives; another --deck or\n"
      "--preset of the same campaign may share DIR), with nothing written.\n"
      "Re-running the lab tests on a calibrated deck: --deck runs the campaign on another deck than\n"
      "the one it names, so the Kung Pao sample's validation stages alone on a run's result are\n"
      "  demcal calibrate samples/kung-pao/campaign.xml --preset validations \\\n"
      "      --deck DIR/calibrated-deck.xml -o DIR-check --reuse DIR\n"
      "(--reuse DIR: the simulations the run already made on that deck, its validation stages' on\n"
      "the final values, come from its store instead of being made again).");
  app.add_option("campaign", a->campaign, "Campaign file (XML)")->required();
  app.add_option("-o,--output", a->out, "Output folder")->required();
  app.add_option("--preset", a->preset, "A preset of the campaign file, e.g. quick (fewer repeats and points)")
      ->check(CLI::Validator(  // --preset "$P" with P unset must not start the whole campaign
          [](std::string& v) { return v.empty() ? std::string("a preset name, not an empty one") : ""; },
          ""));
  app.add_option("--deck", a->deck,
                 "Run on this deck instead of the campaign's <deck href> (e.g. a calibrated deck, with a preset of "
                 "validation stages)");
  app.add_option("--jobs", a->jobs, "Simulations at once (default 0 = all cores; results do not depend on it)")
      ->check(CLI::Range(0, 1024));
  app.add_flag("--resume", a->resume, "Continue a run in DIR, reusing its finished simulations");
  app.add_option("--reuse", a->reuse,
                 "Also take finished simulations from EARLIER, another run's output folder (read only; "
                 "repeat the option for more): what is found there is not simulated again, and is copied into DIR")
      ->type_name("EARLIER")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  app.add_option("--liggghts", a->liggghts,
                 "Stages with engine=\"liggghts\": the LIGGGHTS executable (default: liggghts on PATH); one the "
                 "shell cannot run stops the campaign (exit code 2, nothing of that stage kept: --resume once it runs)");
  app.add_flag("--no-report", a->no_report, "Do not write report.html");
  app.add_flag("--json", a->json, "Print results.json instead of the summary");
  app.callback([a] {
    calib::CampaignLoadResult in = calib::load_campaign(a->campaign, a->deck);
    if (!in.campaign) throw io::InputError(in.diagnostics);
    for (const auto& d : in.diagnostics.items) std::fprintf(stderr, "%s\n", d.format().c_str());
    calib::CampaignOptions o;
    o.output_dir = a->out;
    o.preset = a->preset;
    o.jobs = a->jobs;
    o.resume = a->resume;
    o.reuse = a->reuse;
    o.liggghts_command = a->liggghts;
    o.write_report = !a->no_report;
    std::unique_ptr<JobProgressBar> bar;
    int shown = -1;
    o.progress = [&](const calib::CampaignProgress& p) {
      if (p.stage != shown) {
        if (bar) bar->finish();
        bar = std::make_unique<JobProgressBar>(fmt::format("stage {}/{} {}", p.stage + 1, p.stages, p.stage_name));
        shown = p.stage;
      }
      bar->update(p.jobs);
    };
    // What each stage found, as it ends: a campaign runs for hours, and its log should say more
    // than how far it is.
    o.stage_finished = [&](const calib::StageOutcome& s, int stage, int stages) {
      if (bar) bar->finish();
      bar.reset();
      shown = -1;
      std::fprintf(stderr, "stage %d/%d %s", stage + 1, stages, s.summary().c_str());
    };
    const calib::CampaignResult r = calib::run_campaign(*in.campaign, *in.deck, *in.lab, o);
    if (bar) bar->finish();
    print_result(a->json ? r.json() : r.text());
    // A stage whose parameters later stages calibrated from its own test (superseded) leaves no
    // gap in the calibrated deck: the summary says so, and the run succeeds.
    if (r.failed_stages > r.superseded_stages)
      throw std::runtime_error(fmt::format("{} stage(s) failed{} (see the summary and {}/{})",
                                           r.failed_stages - r.superseded_stages,
                                           r.superseded_stages == 0
                                               ? ""
                                               : fmt::format(", and {} more that later stages superseded",
                                                             r.superseded_stages),
                                           a->out, a->no_report ? "results.json" : "report.html"));
  });
}

}  // namespace demcal::cli
