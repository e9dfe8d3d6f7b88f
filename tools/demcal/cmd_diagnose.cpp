// demcal diagnose EXPERIMENT.xml -o DIR [--json] [--jobs N] [--effect NAME ...] [--seed S] [--alpha A]
//                 [--pile-repeats R]
//   Where a lab recording and the simulation differ, which physics the model left out, fitted, and
//   the improvement shown: DIR/diagnosis.json, DIR/report.html and DIR/deck-diagnosed.xml.
#include <algorithm>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "common.hpp"
#include "demcal/calib/diagnose.hpp"
#include "demcal/io/experiment.hpp"

namespace demcal::cli {

void add_diagnose(CLI::App& app) {
  struct Args {
    std::string experiment, out;
    bool json = false, quiet = false;
    int jobs = 0;
    unsigned long seed = 1;
    double alpha = 0.01;
    int pile_repeats = 3;
    std::vector<std::string> effects;
  };
  auto args = std::make_shared<Args>();
  app.add_option("EXPERIMENT", args->experiment, "Experiment file (docs/experiment-format.md)")->required();
  app.add_option("-o,--out", args->out, "Folder for diagnosis.json, report.html and deck-diagnosed.xml")->required();
  app.add_flag("--json", args->json, "Print diagnosis.json on standard output instead of the text summary");
  app.add_option("--jobs", args->jobs, "Simulations at once (0 = all cores); results do not depend on it")
      ->capture_default_str();
  app.add_option("--effect", args->effects,
                 fmt::format("Try only these effects (repeatable): {}", fmt::join(calib::diagnosis_effects(), ", ")))
      ->expected(1)  // one name per --effect: "--effect air-drag EXPERIMENT.xml" keeps its file
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->allow_extra_args(false);
  app.add_option("--seed", args->seed, "Seed of the rig's scene (particle orientation and size draw)")
      ->check(whole_number())
      ->capture_default_str();
  app.add_option("--alpha", args->alpha, "False-alarm rate over the whole catalogue (Bonferroni)")->capture_default_str();
  app.add_option("--pile-repeats", args->pile_repeats,
                 "Repose: simulated piles averaged per evaluation (>= 2; docs/diagnosis.md, Piles)")
      ->capture_default_str();
  app.add_flag("-q,--quiet", args->quiet, "No progress lines on standard error");
  app.callback([args] {
    const auto& a = *args;
    check_output_folder(a.out, "-o");  // before the simulations, not after
    if (a.jobs < 0) throw UsageError("--jobs must be >= 0");
    if (!(a.alpha > 0 && a.alpha < 1)) throw UsageError("--alpha must be in (0, 1)");
    if (a.pile_repeats < 2) throw UsageError("--pile-repeats must be >= 2");
    const auto known = calib::diagnosis_effects();
    for (const std::string& e : a.effects)  // before the base fit's simulations, not after
      if (std::find(known.begin(), known.end(), e) == known.end())
        throw UsageError(fmt::format("--effect '{}': expected one of {}", e, fmt::join(known, ", ")));
    const io::Experiment ex = io::read_experiment(a.experiment);
    for (const auto& w : ex.warnings.items) std::cerr << w.format() << "\n";
    calib::DiagnoseOptions o;
    o.jobs = a.jobs;
    o.seed = a.seed;
    o.alpha = a.alpha;
    o.pile_repeats = a.pile_repeats;
    o.effects = a.effects;
    std::string last;
    if (!a.quiet)
      o.progress = [&last](const calib::DiagnoseProgress& p) {
        if (p.step == last) return;
        last = p.step;
        std::cerr << fmt::format("diagnose: {} ({} simulations, {:.1f} s)\n", p.step, p.simulations, p.elapsed);
      };
    calib::Diagnosis d = calib::diagnose(ex, o);
    calib::write_diagnosis(d, ex, a.out);
    print_result(a.json ? d.json() : d.text());
  });
}

}  // namespace demcal::cli
