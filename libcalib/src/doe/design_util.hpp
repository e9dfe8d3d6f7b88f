// Helpers shared by the design, response-surface and optimisation files (internal).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "demcal/calib/doe.hpp"

namespace demcal::calib::detail {

/// Throws DesignError unless there is at least one factor, every name is non-empty and unique and
/// every range has finite low < high.
void check_factors(const std::vector<Factor>& factors);

/// Coded (n x k) to actual units, column j through factors[j].
Eigen::MatrixXd to_actual(const std::vector<Factor>& factors, const Eigen::MatrixXd& coded);
/// Actual (n x k) to coded units.
Eigen::MatrixXd to_coded(const std::vector<Factor>& factors, const Eigen::MatrixXd& actual);

/// A number for tables and equations: 4 significant digits, no trailing noise ("0.0123", "1.5e-05").
std::string format_number(double v);

}  // namespace demcal::calib::detail
