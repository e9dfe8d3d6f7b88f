// read_rsm_csv: factor and response columns of a design table with results, through read_xy_csv.
#include <fmt/core.h>

#include "demcal/calib/fit.hpp"
#include "demcal/calib/rsm.hpp"

namespace demcal::calib {

RsmData read_rsm_csv(const std::string& path, const std::vector<std::string>& factor_columns,
                     const std::string& response_column, const std::vector<Factor>& ranges) {
  if (factor_columns.empty()) throw RsmError("read_rsm_csv: no factor columns given");
  for (const std::string& f : factor_columns)
    if (f == response_column)
      throw RsmError(fmt::format("{}: the response column '{}' is also a factor: a response cannot explain itself", path,
                                 f));
  if (!ranges.empty() && ranges.size() != factor_columns.size())
    throw RsmError(fmt::format("read_rsm_csv: {} ranges for {} factor columns", ranges.size(), factor_columns.size()));
  RsmData d;
  // One pass of the two-column reader per factor: it owns the CSV dialect, the unit brackets and
  // the file:line diagnostics, and every pass pairs the factor with the same response rows.
  for (std::size_t j = 0; j < factor_columns.size(); ++j) {
    const XYData xy = read_xy_csv(path, factor_columns[j], response_column);
    if (j == 0) {
      d.actual.resize(static_cast<Eigen::Index>(xy.x.size()), static_cast<Eigen::Index>(factor_columns.size()));
      d.y = Eigen::Map<const Eigen::VectorXd>(xy.y.data(), static_cast<Eigen::Index>(xy.y.size()));
      d.response = xy.y_name;
      d.lines = xy.lines;
    }
    for (std::size_t i = 0; i < xy.x.size(); ++i) d.actual(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = xy.x[i];
    Factor f;
    f.name = xy.x_name;
    f.unit = xy.x_unit;
    if (!ranges.empty() && ranges[j].low < ranges[j].high) {
      f.low = ranges[j].low;
      f.high = ranges[j].high;
    } else {
      f.low = d.actual.col(static_cast<Eigen::Index>(j)).minCoeff();
      f.high = d.actual.col(static_cast<Eigen::Index>(j)).maxCoeff();
      if (!(f.low < f.high))
        throw RsmError(fmt::format("{}: factor column '{}' is constant ({}), so it has no range to code", path,
                                   f.name, f.low));
    }
    d.factors.push_back(f);
  }
  return d;
}

}  // namespace demcal::calib
