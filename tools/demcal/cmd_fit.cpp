// demcal fit DATA.csv --x COL --y COL [--model MODEL|auto] [--at X] [--target Y] [--json] [--plot FILE.svg]
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string_view>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "common.hpp"
#include "demcal/calib/fit.hpp"
#include "demcal/calib/svg_plot.hpp"

namespace demcal::cli {
namespace {

struct Args {
  std::string data, x_column, y_column, model = "auto", loss = "none", criterion = "aicc", plot;
  std::string at_text, target_text;  // as typed: a number in the CSV column's unit
  std::optional<double> at, target;
  double target_std = 0, confidence = 0.95, loss_scale = 0;
  bool json = false;
};

/// "theta [deg]" for axis labels and the equation's variable name.
std::string label(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : fmt::format("{} [{}]", name, unit);
}

calib::FitOptions options_from(const Args& a) {
  calib::FitOptions o;
  o.confidence = a.confidence;
  o.loss_scale = a.loss_scale;
  if (a.loss == "huber") o.loss = calib::FitOptions::Loss::huber;
  else if (a.loss == "cauchy") o.loss = calib::FitOptions::Loss::cauchy;
  else if (a.loss != "none") throw UsageError("--loss '" + a.loss + "': expected none, huber or cauchy");
  if (a.criterion == "bic") o.criterion = calib::FitOptions::Criterion::bic;
  else if (a.criterion != "aicc") throw UsageError("--criterion '" + a.criterion + "': expected aicc or bic");
  std::string error;
  if (!o.IsValid(&error)) throw UsageError(error);
  return o;
}

void write_plot(const Args& a, const calib::XYData& d, const calib::FitResult& f,
                const std::optional<calib::Prediction>& at, const std::optional<calib::Inversion>& inv) {
  calib::Plot plot;
  plot.title = fmt::format("{} fit of {} against {}", calib::to_string(f.model), d.y_name, d.x_name);
  plot.x_label = label(d.x_name, d.x_unit);
  plot.y_label = label(d.y_name, d.y_unit);
  plot.add_scatter("data", d.x, d.y).hollow = true;
  // The curve over the data and any point marked beyond it (an extrapolated inversion).
  double lo = f.x_min, hi = f.x_max;
  if (inv) lo = std::min(lo, inv->x), hi = std::max(hi, inv->x);
  if (at) lo = std::min(lo, at->x), hi = std::max(hi, at->x);
  if (f.model == calib::CurveModel::power) lo = std::max(lo, 1e-6 * f.x_min);
  std::vector<double> cx, cy;
  for (int i = 0; i <= 400; ++i) {
    cx.push_back(lo + (hi - lo) * i / 400);
    cy.push_back(f.evaluate(cx.back()));
  }
  plot.add_line(f.equation(d.x_name, d.y_name), cx, cy);
  if (a.target) plot.add_horizontal_line(*a.target, fmt::format("target {} = {:.4g}", d.y_name, *a.target));
  if (inv) {
    auto& p = plot.add_scatter(fmt::format("inverted {} = {:.4g}", d.x_name, inv->x), {inv->x}, {*a.target});
    p.color = "#CC79A7";
    p.marker_radius = 6;
    plot.add_vertical_line(inv->x, "").color = "#CC79A7";
  }
  if (at) {
    auto& p = plot.add_scatter(fmt::format("{} at {} = {:.4g}: {:.4g}", d.y_name, d.x_name, at->x, at->value), {at->x},
                               {at->value});
    p.color = "#009E73";
    p.marker_radius = 6;
  }
  plot.write(a.plot);
}

}  // namespace

void add_fit(CLI::App& app) {
  auto args = std::make_shared<Args>();
  app.description(
      "Fit a curve y = f(x) through two columns of a CSV file (a sweep's results) and read it off:\n"
      "the paper's way, y (the parameter) evaluated at a lab value of x (--at), or the other way round,\n"
      "x found where the curve reaches a target y (--target, inverted with a delta-method std error).\n"
      "Models: linear, quadratic, cubic, exponential (y = a + b c^x), power (y = a x^b), logistic\n"
      "(y = d + a / (1 + exp(-b (x - c)))), or auto (lowest AICc, or BIC with --criterion bic).\n"
      "The CSV has a header row; a header may carry a unit in brackets, \"theta [deg]\"; columns are\n"
      "chosen by name or 1-based number; values are used as written. Bad cells exit 2 with file:line.");
  app.add_option("data", args->data, "CSV file with a header row")->required();
  app.add_option("--x", args->x_column, "Column of x (name, name [unit], or number)")->required();
  app.add_option("--y", args->y_column, "Column of y (name, name [unit], or number)")->required();
  app.add_option("--model", args->model, "linear | quadratic | cubic | exponential | power | logistic | auto")
      ->capture_default_str();
  app.add_option("--at", args->at_text,
                 "Evaluate the fit at this x (a number in the x column's unit), with the std error of the fitted mean");
  app.add_option("--target", args->target_text,
                 "Invert the fit: the x at which the curve equals this y (a number in the y column's unit)");
  app.add_option("--target-std", args->target_std, "Standard deviation of the target itself (adds to the x error)")
      ->capture_default_str();
  app.add_option("--confidence", args->confidence, "Level of the confidence intervals")->capture_default_str();
  app.add_option("--loss", args->loss, "none | huber | cauchy (robust fits for sweeps with failed runs)")
      ->capture_default_str();
  app.add_option("--loss-scale", args->loss_scale, "Residual size where the robust loss starts (0 = automatic)")
      ->capture_default_str();
  app.add_option("--criterion", args->criterion, "aicc | bic, for --model auto")->capture_default_str();
  app.add_flag("--json", args->json, "Print the fit (and prediction / inversion) as JSON");
  app.add_option("--plot", args->plot, "Write an SVG plot: data, fitted curve, target and inverted point");
  app.callback([args] {
    // The CSV's numbers carry no unit, so neither do these: "20deg" is said, not CLI11's "Could not convert".
    const auto number = [](const std::string& text, const char* option, const char* column) -> std::optional<double> {
      if (text.empty()) return std::nullopt;
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || std::string_view(end).find_first_not_of(' ') != std::string_view::npos ||
          !std::isfinite(v))
        throw UsageError(fmt::format("{} '{}': expected a number in the unit of the CSV's {} column, without a unit "
                                     "(the CSV's numbers have none)",
                                     option, text, column));
      return v;
    };
    args->at = number(args->at_text, "--at", "x");
    args->target = number(args->target_text, "--target", "y");
    const auto& a = *args;
    check_output_file(a.plot, "--plot");
    const calib::FitOptions options = options_from(a);
    if (!(a.target_std >= 0)) throw UsageError("--target-std must be >= 0");
    const calib::XYData d = calib::read_xy_csv(a.data, a.x_column, a.y_column);
    calib::FitResult f;
    if (a.model == "auto") {
      f = calib::fit_curve_auto(d.x, d.y, options);
    } else {
      const auto m = calib::curve_model_from_string(a.model);
      if (!m) throw UsageError("--model '" + a.model + "': expected linear, quadratic, cubic, exponential, power, "
                               "logistic or auto");
      f = calib::fit_curve(d.x, d.y, *m, options);
    }
    std::optional<calib::Prediction> at;
    std::optional<calib::Inversion> inv;
    if (a.at) at = calib::predict(f, *a.at, a.confidence);
    if (a.target) inv = calib::invert_curve(f, *a.target, a.target_std, a.confidence);
    if (!a.plot.empty()) write_plot(a, d, f, at, inv);

    const int level = static_cast<int>(std::lround(a.confidence * 100));
    if (a.json) {
      auto j = nlohmann::json::parse(f.json());
      j["equation"] = f.equation(d.x_name, d.y_name);
      j["x_column"] = {{"name", d.x_name}, {"unit", d.x_unit}};
      j["y_column"] = {{"name", d.y_name}, {"unit", d.y_unit}};
      if (at)
        j["prediction"] = {{"x", at->x}, {"value", at->value}, {"std_error", at->std_error},
                           {"prediction_std", at->prediction_std}, {"interval", {at->interval.first, at->interval.second}},
                           {"inside_data_range", at->inside_data_range}};
      if (inv)
        j["inversion"] = {{"target", *a.target}, {"target_std", a.target_std}, {"x", inv->x},
                          {"std_error", inv->std_error}, {"interval", {inv->interval.first, inv->interval.second}},
                          {"slope", inv->slope}, {"inside_data_range", inv->inside_data_range},
                          {"other_roots", inv->other_roots}, {"message", inv->message}};
      if (!a.plot.empty()) j["plot"] = a.plot;
      print_result(j.dump(2) + "\n");
      return;
    }
    std::string out = fmt::format("{}: {} points of {} against {}\n", a.data, f.n, label(d.y_name, d.y_unit),
                                  label(d.x_name, d.x_unit));
    std::string report = f.text();
    // Name the variables in the printed equation.
    const auto eq = report.find(f.equation());
    if (eq != std::string::npos) report.replace(eq, f.equation().size(), f.equation(d.x_name, d.y_name));
    out += report;
    if (at)
      out += fmt::format("At {} = {:.6g}: {} = {:.6g} +- {:.3g} (std error of the fitted mean), {}% CI [{:.6g}, {:.6g}]{}\n",
                         d.x_name, at->x, d.y_name, at->value, at->std_error, level, at->interval.first,
                         at->interval.second, at->inside_data_range ? "" : "  (extrapolated)");
    if (inv)
      out += fmt::format("Inverted at {} = {:.6g}: {} = {:.6g} +- {:.3g}, {}% CI [{:.6g}, {:.6g}]; {}\n", d.y_name,
                         *a.target, d.x_name, inv->x, inv->std_error, level, inv->interval.first, inv->interval.second,
                         inv->message);
    if (!a.plot.empty()) out += "Plot written to " + a.plot + "\n";
    print_result(out);
  });
}

}  // namespace demcal::cli
