// demcal solve KIND --deck D --particle P --surface S --param PATH --target VALUE --bounds LO:HI
//   [--tolerance VALUE] [--max-evaluations N] [--plot FILE.svg] (+ the options of demcal test)
#include <memory>
#include <stdexcept>

#include <fmt/core.h>

#include "command.hpp"
#include "common.hpp"
#include "demcal/calib/param_path.hpp"
#include "demcal/calib/solve.hpp"
#include "demcal/calib/sweep.hpp"
#include "progress.hpp"
#include "test_args.hpp"

namespace demcal::cli {

void add_solve(CLI::App& app) {
  struct Args {
    TestArgs test;
    std::string param, target, bounds, tolerance, plot;
    int max_evaluations = 24, points = 1;
  };
  auto a = std::make_shared<Args>();
  app.description(
      "Direct inverse: find the value of one deck parameter at which the virtual test's mean\n"
      "measurement (over the same seeds at every value) equals the lab value. The bounds must\n"
      "bracket it; the bracket then shrinks by regula falsi with bisection safeguards. Stops when\n"
      "the measurement is\n"
      "within --tolerance of the target (default 1 % of it) or the bracket is 1/1000 of the bounds.\n"
      "--points-per-round N simulates N points per round (results then differ from N = 1).\n"
      "Prints every evaluation, the estimate with the standard error the repeats' scatter leaves in\n"
      "it, and how many simulations it took. Exit code 1 when it did not converge.\n" +
      setup_help());
  add_test_args(app, a->test, 3);
  app.add_option("--param", a->param, "Deck parameter solved for, e.g. interaction:Chicken:PMMA:static_friction")->required();
  app.add_option("--target", a->target, "Lab value of the measurement, with its unit (e.g. 18.6deg)")->required();
  app.add_option("--bounds", a->bounds, "LO:HI, the search interval of the parameter (units allowed)")->required();
  app.add_option("--tolerance", a->tolerance, "Accepted |measurement - target|, with its unit (default 1 % of the target)");
  app.add_option("--max-evaluations", a->max_evaluations, "Limit on evaluated parameter values (default 24)")
      ->check(CLI::Range(3, 10000));
  app.add_option("--points-per-round", a->points, "Points simulated per round inside the bracket, 1-4 (default 1; more use more cores, results differ)")
      ->check(CLI::Range(1, 4));
  app.add_option("--plot", a->plot, "Write the evaluations against the target to FILE.svg");
  app.callback([a] {
    check_output_file(a->plot, "--plot");  // before the simulations, not after
    const io::Deck deck = load_test_deck(a->test);
    const calib::TestSpec spec = test_spec(a->test);
    calib::SolveOptions o;
    o.parameter = a->param;
    const auto colon = a->bounds.find(':');
    if (colon == std::string::npos || a->bounds.find(':', colon + 1) != std::string::npos)
      throw UsageError(fmt::format("--bounds '{}': expected LO:HI, e.g. 0.1:0.9", a->bounds));
    const io::Dimension d = calib::parameter_dimension(deck, a->param);
    const auto lo = io::parse_scalar(a->bounds.substr(0, colon), d), hi = io::parse_scalar(a->bounds.substr(colon + 1), d);
    if (!lo.value || !hi.value) throw UsageError(fmt::format("--bounds '{}': {}", a->bounds, lo.value ? hi.error : lo.error));
    o.lower = *lo.value;
    o.upper = *hi.value;
    o.target = parse_measurement(a->test.kind, a->target, "--target");
    if (!a->tolerance.empty()) o.tolerance = parse_measurement(a->test.kind, a->tolerance, "--tolerance");
    o.max_evaluations = a->max_evaluations;
    o.points_per_round = a->points;
    o.test = test_options(a->test);
    JobProgressBar bar(fmt::format("solve {}", a->test.kind));
    o.test.progress = [&bar](const calib::JobProgress& p) { bar.update(p); };
    std::string error;
    if (!o.IsValid(&error)) throw UsageError(error);
    const calib::SolveResult r = calib::solve_parameter(deck, spec, o);
    bar.finish();
    if (!a->plot.empty()) r.plot().write(a->plot);
    print_result(a->test.json ? r.json() : r.text());
    if (!r.converged) throw std::runtime_error("the solve did not converge: " + r.message);
  });
}

}  // namespace demcal::cli
