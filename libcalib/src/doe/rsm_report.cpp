// RsmFit's equations, text report (laid out like Design-Expert's ANOVA and fit statistics) and JSON.
#include <cmath>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "demcal/calib/rsm.hpp"
#include "design_util.hpp"

namespace demcal::calib {
namespace {

using detail::format_number;

std::string equation(const std::string& response, const std::vector<Term>& terms, const Eigen::VectorXd& c,
                     const std::vector<std::string>& names) {
  std::string s = response + " =";
  for (std::size_t t = 0; t < terms.size(); ++t) {
    const double v = c[static_cast<Eigen::Index>(t)];
    const std::string mag = format_number(std::abs(v));
    const char* sign = v < 0 ? "-" : (t == 0 ? "" : "+");
    s += t == 0 ? fmt::format(" {}{}", sign, mag) : fmt::format(" {} {}", sign, mag);
    if (terms[t].degree() > 0) s += " " + terms[t].name(names);
  }
  return s;
}

std::vector<std::string> factor_names(const std::vector<Factor>& f) {
  std::vector<std::string> n;
  for (const auto& x : f) n.push_back(x.name);
  return n;
}

std::string p_text(double p) {
  if (std::isnan(p)) return "";
  return p < 1e-4 ? "< 0.0001" : fmt::format("{:.4f}", p);
}

std::string row_text(const AnovaRow& r, const std::string& indent, const std::string& note = "") {
  return fmt::format("{:<22}{:>14}{:>5}{:>14}{:>11}{:>11}  {}\n", indent + r.source, format_number(r.sum_of_squares), r.df,
                     std::isnan(r.mean_square) ? "" : format_number(r.mean_square),
                     std::isnan(r.f) ? "" : fmt::format("{:.4g}", r.f), p_text(r.p), note);
}

/// NaN and infinities become null.
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json row_json(const AnovaRow& r) {
  return {{"source", r.source}, {"sum_of_squares", num(r.sum_of_squares)}, {"df", r.df},
          {"mean_square", num(r.mean_square)}, {"f", num(r.f)}, {"p", num(r.p)}};
}

}  // namespace

std::string RsmFit::equation_coded() const { return equation(response, terms, coefficients, factor_names(factors)); }

std::string RsmFit::equation_actual() const {
  return equation(response, actual_terms, actual_coefficients, factor_names(factors));
}

std::string RsmFit::text() const {
  if (n == 0) return message + "\n";
  const auto names = factor_names(factors);
  std::string out = fmt::format("Response {}: {} runs, {} terms (coded units: low = -1, high = +1)\n", response, n,
                                terms.size());
  for (const auto& f : factors)
    out += fmt::format("  factor {}: {} .. {}{}\n", f.name, format_number(f.low), format_number(f.high),
                       f.unit.empty() ? "" : " " + f.unit);
  out += "\nANOVA (partial sums of squares)\n";
  out += fmt::format("{:<22}{:>14}{:>5}{:>14}{:>11}{:>11}\n", "Source", "Sum of Squares", "df", "Mean Square", "F-value",
                     "p-value");
  const auto sig = [](double p) { return std::isnan(p) ? std::string() : p < 0.05 ? "significant" : "not significant"; };
  out += row_text(anova.model, "", sig(anova.model.p));
  for (const auto& r : anova.terms) out += row_text(r, "  ");
  out += row_text(anova.residual, "");
  if (anova.has_lack_of_fit) {
    out += row_text(anova.lack_of_fit, "  ", sig(anova.lack_of_fit.p));
    out += row_text(anova.pure_error, "  ");
  }
  out += row_text(anova.total, "");
  out += fmt::format("\n{:<16}{:>12}    {:<16}{:>10}\n", "Std. Dev.", format_number(std_dev), "R^2", format_number(r_squared));
  out += fmt::format("{:<16}{:>12}    {:<16}{:>10}\n", "Mean", format_number(mean), "Adjusted R^2",
                     format_number(adjusted_r_squared));
  out += fmt::format("{:<16}{:>12}    {:<16}{:>10}\n", "C.V. %", format_number(cv_percent), "Predicted R^2",
                     format_number(predicted_r_squared));
  out += fmt::format("{:<16}{:>12}    {:<16}{:>10}\n", "PRESS", format_number(press), "Adeq Precision",
                     format_number(adequate_precision));
  const int level = static_cast<int>(std::lround(confidence * 100));
  out += fmt::format("\nCoefficients (coded)\n{:<16}{:>12}{:>12}{:>12}{:>12}{:>8}\n", "Term", "Estimate", "Std Error",
                     fmt::format("{}% low", level), fmt::format("{}% high", level), "VIF");
  for (std::size_t t = 0; t < terms.size(); ++t) {
    const auto i = static_cast<Eigen::Index>(t);
    out += fmt::format("{:<16}{:>12}{:>12}{:>12}{:>12}{:>8}\n", terms[t].name(names), format_number(coefficients[i]),
                       format_number(std_errors[i]), format_number(confidence_intervals[t].first),
                       format_number(confidence_intervals[t].second), format_number(vif[i]));
  }
  if (!eliminated.empty()) {
    out += "\nEliminated (backward, by p-value):";
    for (const auto& e : eliminated) out += " " + e + ";";
    out.back() = '\n';
  }
  out += "\nEquation in coded factors:\n  " + equation_coded() + "\n";
  out += "Equation in actual factors:\n  " + equation_actual() + "\n";
  return out;
}

std::string RsmFit::json() const {
  const auto names = factor_names(factors);
  nlohmann::json j;
  j["response"] = response;
  j["message"] = message;
  j["runs"] = n;
  j["factors"] = nlohmann::json::array();
  for (const auto& f : factors) j["factors"].push_back({{"name", f.name}, {"low", f.low}, {"high", f.high}, {"unit", f.unit}});
  j["terms"] = nlohmann::json::array();
  for (std::size_t t = 0; t < terms.size(); ++t) {
    const auto i = static_cast<Eigen::Index>(t);
    j["terms"].push_back({{"term", terms[t].name(names)}, {"powers", terms[t].powers},
                          {"coefficient", num(coefficients[i])}, {"std_error", num(std_errors[i])},
                          {"ci_low", num(confidence_intervals[t].first)}, {"ci_high", num(confidence_intervals[t].second)},
                          {"vif", num(vif[i])}});
  }
  j["confidence"] = confidence;
  j["actual_terms"] = nlohmann::json::array();
  for (std::size_t t = 0; t < actual_terms.size(); ++t)
    j["actual_terms"].push_back({{"term", actual_terms[t].name(names)}, {"powers", actual_terms[t].powers},
                                 {"coefficient", num(actual_coefficients[static_cast<Eigen::Index>(t)])}});
  nlohmann::json a;
  a["model"] = row_json(anova.model);
  a["terms"] = nlohmann::json::array();
  for (const auto& r : anova.terms) a["terms"].push_back(row_json(r));
  a["residual"] = row_json(anova.residual);
  a["lack_of_fit"] = row_json(anova.lack_of_fit);
  a["pure_error"] = row_json(anova.pure_error);
  a["total"] = row_json(anova.total);
  a["has_lack_of_fit"] = anova.has_lack_of_fit;
  j["anova"] = a;
  j["mean"] = num(mean);
  j["std_dev"] = num(std_dev);
  j["r_squared"] = num(r_squared);
  j["adjusted_r_squared"] = num(adjusted_r_squared);
  j["predicted_r_squared"] = num(predicted_r_squared);
  j["press"] = num(press);
  j["cv_percent"] = num(cv_percent);
  j["adequate_precision"] = num(adequate_precision);
  j["eliminated"] = eliminated;
  j["equation_coded"] = n ? equation_coded() : "";
  j["equation_actual"] = n ? equation_actual() : "";
  return j.dump(2);
}

}  // namespace demcal::calib
