// demcal sweep KIND --deck D --particle P --surface S --param PATH --values FROM:TO:STEP
//   [--fit MODEL|auto] [--target VALUE] [--target-std VALUE] [--direction paper|response]
//   [--trend rising|falling]
//   [--repeats N] [--seed S] [--jobs N] [--json] [--plot FILE.svg] (+ the options of demcal test)
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/core.h>

#include "command.hpp"
#include "common.hpp"
#include "demcal/calib/param_path.hpp"
#include "demcal/calib/sweep.hpp"
#include "progress.hpp"
#include "test_args.hpp"

namespace demcal::cli {

void add_sweep(CLI::App& app) {
  struct Args {
    TestArgs test;
    std::string param, values, model = "auto", target, target_std, direction = "paper", trend = "none", plot;
  };
  auto a = std::make_shared<Args>();
  app.description(
      "The seed paper's sweep-fit-invert step: run the virtual test at each value of one deck\n"
      "parameter (the same seeds at every value, so the response is smooth), fit a curve and read\n"
      "the parameter off at the lab value. --direction paper (default) fits the parameter as a\n"
      "function of the measurement and evaluates it at the target, as the paper does; response fits\n"
      "the measurement as a function of the parameter and inverts it. Prints the table of simulated\n"
      "values, the fit with R^2 and standard errors, and the estimate with its standard error and\n"
      "confidence interval; --plot writes every repeat, the means, the curve and the target as SVG.\n"
      "Exit code 1 when the curve cannot be fitted or does not reach the target.\n" +
      setup_help());
  add_test_args(app, a->test, 3);
  app.add_option("--param", a->param, "Deck parameter swept, e.g. interaction:Chicken:PMMA:static_friction")->required();
  app.add_option("--values", a->values, "FROM:TO:STEP (inclusive, units allowed) or V1,V2,...")->required();
  app.add_option("--fit", a->model, "Curve: linear, quadratic, cubic, exponential, power, logistic or auto (AICc)");
  app.add_option("--target", a->target, "Lab value of the measurement, with its unit (e.g. 18.6deg, 25mm)");
  app.add_option("--target-std", a->target_std, "Standard deviation of the lab value (carried into the estimate)");
  app.add_option("--direction", a->direction, "paper (parameter = f(measurement)) or response (measurement = f(parameter))")
      ->check(CLI::IsMember({"paper", "response"}));
  app.add_option("--trend", a->trend,
                 "rising or falling: what physics says of the measurement as the parameter grows (a pile's angle\n"
                 "does not fall as cohesion rises). A fitted curve that runs the other way is not read: the\n"
                 "estimate comes from the monotone regression of the means. Needs --direction response")
      ->check(CLI::IsMember({"none", "rising", "falling"}));
  app.add_option("--plot", a->plot, "Write the sweep's plot to FILE.svg");
  app.callback([a] {
    check_output_file(a->plot, "--plot");  // before the simulations, not after
    const io::Deck deck = load_test_deck(a->test);
    const calib::TestSpec spec = test_spec(a->test);
    calib::SweepOptions o;
    o.parameter = a->param;
    o.values = calib::parse_value_range(a->values, calib::parameter_dimension(deck, a->param));
    if (a->model != "auto") {
      o.model = calib::curve_model_from_string(a->model);
      if (!o.model) throw UsageError(fmt::format("--fit '{}': expected linear, quadratic, cubic, exponential, power, logistic or auto", a->model));
    }
    if (!a->target.empty()) o.target = parse_measurement(a->test.kind, a->target, "--target");
    if (!a->target_std.empty()) o.target_std = parse_measurement(a->test.kind, a->target_std, "--target-std");
    o.direction = a->direction == "paper" ? calib::SweepOptions::Direction::parameter_of_measurement
                                          : calib::SweepOptions::Direction::measurement_of_parameter;
    using T = calib::SweepOptions::Trend;
    o.trend = a->trend == "rising" ? T::rising : a->trend == "falling" ? T::falling : T::none;
    if (o.trend != T::none && o.direction != calib::SweepOptions::Direction::measurement_of_parameter)
      throw UsageError("--trend needs --direction response (the measurement as a function of the parameter)");
    o.test = test_options(a->test);
    JobProgressBar bar(fmt::format("sweep {}", a->test.kind));
    o.test.progress = [&bar](const calib::JobProgress& p) { bar.update(p); };
    const calib::SweepResult s = calib::run_sweep(deck, spec, o);
    bar.finish();
    if (!a->plot.empty()) s.plot().write(a->plot);
    print_result(a->test.json ? s.json() : s.text());
    if (s.fit.parameters.size() == 0) throw std::runtime_error("the sweep could not be fitted: " + s.fit.message);
    if (o.target && !s.estimate_si) throw std::runtime_error("no estimate at the target: " + s.estimate_message);
    // An extrapolated curve can read a value the parameter cannot take (a restitution of 25): said
    // as no result (exit 1), not printed as an estimate.
    if (s.estimate_si) {
      io::Deck probe = deck;
      try {
        calib::set_parameter(probe, o.parameter, *s.estimate_si);
      } catch (const std::exception& e) {
        throw std::runtime_error(fmt::format("no usable estimate: the curve reads {:.4g} at the target, a value {} cannot "
                                             "take ({}){}",
                                             *s.estimate_si, o.parameter, e.what(),
                                             s.estimate_inside_range ? "" : "; the target lies outside the swept readings"));
      }
    }
  });
}

}  // namespace demcal::cli
