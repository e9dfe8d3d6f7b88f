// Model names, evaluation of a fitted curve, predictions and the text / JSON reports.
#include <boost/math/distributions/students_t.hpp>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>

#include "fit/models.hpp"

namespace demcal::calib {
namespace {

using fit_detail::visit_model;

void require_parameters(const FitResult& f) {
  if (f.parameters.size() != parameter_count(f.model))
    throw FitError("the fit has no parameters (" + f.message + ")");
}

/// A coefficient in an equation: 5 significant digits, "-0.023", "0.0001", "1.2e+05".
std::string num(double v, int digits = 5) { return fmt::format("{:.{}g}", v, digits); }

/// " + 0.013 x" / " - 0.013 x" for a term after the first.
std::string signed_term(double v, const std::string& suffix) {
  return fmt::format(" {} {}{}", v < 0 ? '-' : '+', num(std::abs(v)), suffix);
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

}  // namespace

const std::vector<CurveModel>& all_curve_models() {
  static const std::vector<CurveModel> all = {CurveModel::linear,      CurveModel::quadratic, CurveModel::cubic,
                                              CurveModel::exponential, CurveModel::power,     CurveModel::logistic};
  return all;
}

std::string to_string(CurveModel m) {
  switch (m) {
    case CurveModel::linear: return "linear";
    case CurveModel::quadratic: return "quadratic";
    case CurveModel::cubic: return "cubic";
    case CurveModel::exponential: return "exponential";
    case CurveModel::power: return "power";
    case CurveModel::logistic: break;
  }
  return "logistic";
}

std::optional<CurveModel> curve_model_from_string(std::string_view name) {
  std::string s(name);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (CurveModel m : all_curve_models())
    if (s == to_string(m)) return m;
  if (s == "line" || s == "poly1") return CurveModel::linear;
  if (s == "poly2") return CurveModel::quadratic;
  if (s == "poly3") return CurveModel::cubic;
  if (s == "exp") return CurveModel::exponential;
  if (s == "sigmoid") return CurveModel::logistic;
  return std::nullopt;
}

int parameter_count(CurveModel m) {
  return visit_model(m, [](auto model) { return decltype(model)::kParams; });
}

std::vector<std::string> parameter_names(CurveModel m) {
  static const char* names[] = {"a", "b", "c", "d"};
  return std::vector<std::string>(names, names + parameter_count(m));
}

double FitResult::evaluate(double xv) const {
  require_parameters(*this);
  return visit_model(model, [&](auto m) { return decltype(m)::eval(parameters.data(), xv); });
}

double FitResult::derivative(double xv) const {
  require_parameters(*this);
  return visit_model(model, [&](auto m) {
    double d = 0;
    fit_detail::value_and_gradients<decltype(m)>(parameters.data(), xv, nullptr, &d);
    return d;
  });
}

Eigen::VectorXd FitResult::parameter_gradient(double xv) const {
  require_parameters(*this);
  Eigen::VectorXd g(parameters.size());
  visit_model(model, [&](auto m) {
    fit_detail::value_and_gradients<decltype(m)>(parameters.data(), xv, g.data(), nullptr);
    return 0;
  });
  return g;
}

std::string FitResult::equation(const std::string& xn, const std::string& yn) const {
  if (parameters.size() != parameter_count(model)) return yn + " = ? (no fit)";
  const auto& p = parameters;
  std::string s = yn + " = ";
  switch (model) {
    case CurveModel::linear:
    case CurveModel::quadratic:
    case CurveModel::cubic:
      s += num(p[0]);
      for (int k = 1; k < p.size(); ++k) s += signed_term(p[k], k > 1 ? fmt::format(" {}^{}", xn, k) : fmt::format(" {}", xn));
      return s;
    case CurveModel::exponential:  // c with more digits: it is raised to the power x
      return s + num(p[0]) + signed_term(p[1], " * " + num(p[2], 7) + "^" + xn);
    case CurveModel::power: return s + num(p[0]) + " " + xn + "^" + num(p[1]);
    case CurveModel::logistic: break;
  }
  return s + num(p[3]) + signed_term(p[0], " / (1 + exp(-" + num(p[1]) + " (" + xn +
                                                 (p[2] < 0 ? " + " : " - ") + num(std::abs(p[2])) + ")))");
}

std::string FitResult::brief() const {
  if (parameters.size() == 0) return "no fit: " + message;
  return fmt::format("{} fit of {} points: R^2 {:.6g}, RMSE {:.4g}, AICc {:.6g}, {}", to_string(model), n, r_squared,
                     rmse, aicc, converged ? "converged" : "NOT converged");
}

std::string FitResult::text() const {
  if (parameters.size() == 0) return "No fit: " + message + "\n";
  std::string s = fmt::format("Fit: {}   {}\n", to_string(model), equation());
  s += fmt::format("  {} points, {} parameters, {} dof; loss {}; {} ({} iterations)\n", n, parameters.size(), dof,
                   loss, converged ? "converged" : "NOT converged", iterations);
  const int level = static_cast<int>(std::lround(confidence * 100));
  s += fmt::format("  {:<9} {:>14} {:>12}   {}% confidence interval\n", "parameter", "value", "std error", level);
  for (int j = 0; j < parameters.size(); ++j)
    s += fmt::format("  {:<9} {:>14.6g} {:>12.4g}   [{:.6g}, {:.6g}]\n", parameter_names[j], parameters[j],
                     std_errors[j], confidence_intervals[j].first, confidence_intervals[j].second);
  s += fmt::format("  R^2 {:.6g} (adjusted {:.6g}), RMSE {:.4g}, residual std {:.4g}\n", r_squared,
                   adjusted_r_squared, rmse, residual_std);
  s += fmt::format("  AICc {:.6g}, BIC {:.6g}; x range [{:.6g}, {:.6g}]\n", aicc, bic, x_min, x_max);
  if (!candidates.empty()) {
    s += "  candidates:\n";
    for (const auto& c : candidates) {
      if (!c.fitted)
        s += fmt::format("    {:<12} skipped: {}\n", to_string(c.model), c.message);
      else
        s += fmt::format("  {} {:<12} AICc {:>10.4f}  BIC {:>10.4f}  RSS {:.4g}{}\n", c.chosen ? "*" : " ",
                         to_string(c.model), c.aicc, c.bic, c.rss, c.converged ? "" : "  (not converged)");
    }
  }
  if (message != "converged") s += "  " + message + "\n";  // the summary line says so already
  return s;
}

std::string FitResult::json() const {
  nlohmann::json j;
  j["model"] = to_string(model);
  j["equation"] = equation();
  j["converged"] = converged;
  j["message"] = message;
  j["loss"] = loss;
  j["iterations"] = iterations;
  j["n"] = n;
  j["dof"] = dof;
  j["confidence"] = confidence;
  nlohmann::json params = nlohmann::json::array();
  for (int k = 0; k < parameters.size(); ++k)
    params.push_back({{"name", parameter_names[k]},
                      {"value", number_or_null(parameters[k])},
                      {"std_error", number_or_null(std_errors[k])},
                      {"interval", {number_or_null(confidence_intervals[k].first),
                                    number_or_null(confidence_intervals[k].second)}}});
  j["parameters"] = params;
  nlohmann::json cov = nlohmann::json::array();
  for (int r = 0; r < covariance.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < covariance.cols(); ++c) row.push_back(number_or_null(covariance(r, c)));
    cov.push_back(row);
  }
  j["covariance"] = cov;
  for (auto [key, v] : {std::pair{"rss", rss}, {"tss", tss}, {"r_squared", r_squared},
                        {"adjusted_r_squared", adjusted_r_squared}, {"rmse", rmse}, {"residual_std", residual_std},
                        {"aicc", aicc}, {"bic", bic}, {"x_min", x_min}, {"x_max", x_max}})
    j[key] = number_or_null(v);
  j["residuals"] = residuals;
  nlohmann::json cands = nlohmann::json::array();
  for (const auto& c : candidates)
    cands.push_back({{"model", to_string(c.model)}, {"fitted", c.fitted}, {"converged", c.converged},
                     {"rss", number_or_null(c.fitted ? c.rss : NAN)}, {"aicc", number_or_null(c.fitted ? c.aicc : NAN)},
                     {"bic", number_or_null(c.fitted ? c.bic : NAN)}, {"chosen", c.chosen}, {"message", c.message}});
  j["candidates"] = cands;
  return j.dump(2) + "\n";
}

Prediction predict(const FitResult& fit, double x, double confidence) {
  require_parameters(fit);
  if (!(confidence > 0 && confidence < 1)) throw FitError(fmt::format("confidence must be in (0, 1); got {}", confidence));
  Prediction p;
  p.x = x;
  p.value = fit.evaluate(x);
  const Eigen::VectorXd g = fit.parameter_gradient(x);
  p.std_error = std::sqrt(std::max(0.0, g.dot(fit.covariance * g)));
  p.prediction_std = std::hypot(p.std_error, fit.residual_std);
  const double t = boost::math::quantile(
      boost::math::complement(boost::math::students_t(fit.dof), 0.5 * (1.0 - confidence)));
  p.interval = {p.value - t * p.std_error, p.value + t * p.std_error};
  p.inside_data_range = x >= fit.x_min && x <= fit.x_max;
  return p;
}

}  // namespace demcal::calib
