// Factor checks, unit conversion and number formatting shared by the doe/ files.
#include "design_util.hpp"

#include <cmath>
#include <set>

#include <fmt/core.h>

namespace demcal::calib::detail {

void check_factors(const std::vector<Factor>& factors) {
  if (factors.empty()) throw DesignError("a design needs at least one factor");
  std::set<std::string> names;
  for (const auto& f : factors) {
    if (f.name.empty()) throw DesignError("a factor has an empty name");
    if (!names.insert(f.name).second) throw DesignError(fmt::format("factor '{}' is given twice", f.name));
    if (!std::isfinite(f.low) || !std::isfinite(f.high) || !(f.low < f.high))
      throw DesignError(fmt::format("factor '{}': range {}:{} needs finite low < high", f.name, f.low, f.high));
  }
}

Eigen::MatrixXd to_actual(const std::vector<Factor>& factors, const Eigen::MatrixXd& coded) {
  Eigen::MatrixXd a(coded.rows(), coded.cols());
  for (Eigen::Index j = 0; j < coded.cols(); ++j)
    for (Eigen::Index i = 0; i < coded.rows(); ++i) a(i, j) = factors[j].to_actual(coded(i, j));
  return a;
}

Eigen::MatrixXd to_coded(const std::vector<Factor>& factors, const Eigen::MatrixXd& actual) {
  Eigen::MatrixXd c(actual.rows(), actual.cols());
  for (Eigen::Index j = 0; j < actual.cols(); ++j)
    for (Eigen::Index i = 0; i < actual.rows(); ++i) c(i, j) = factors[j].to_coded(actual(i, j));
  return c;
}

std::string format_number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  if (v == 0) return "0";
  return fmt::format("{:.4g}", v);
}

}  // namespace demcal::calib::detail
