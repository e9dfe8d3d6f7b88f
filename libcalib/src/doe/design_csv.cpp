// Design::csv: the run table a user fills with responses and hands back to read_rsm_csv.
#include <fmt/core.h>

#include "demcal/calib/doe.hpp"

namespace demcal::calib {
namespace {

/// Quote a header cell when it holds a separator or a quote.
std::string cell(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::string Design::csv() const {
  std::string out = fmt::format("# demcal {} design: {}\n", to_string(kind), description);
  for (const auto& f : factors)
    out += fmt::format("# factor {}: low {:.10g}, high {:.10g}{}\n", f.name, f.low, f.high,
                       f.unit.empty() ? "" : " " + f.unit);
  out += "run,std_order,type";
  for (const auto& f : factors) out += "," + cell(f.name + " coded");
  for (const auto& f : factors) out += "," + cell(f.unit.empty() ? f.name : f.name + " [" + f.unit + "]");
  out += "\n";
  for (int i = 0; i < runs(); ++i) {
    out += fmt::format("{},{},{}", i + 1, standard_order[i], point_type[i]);
    // Coded values rounded so that -1/0/+1 print as such; actual values with full precision.
    for (Eigen::Index j = 0; j < coded.cols(); ++j) out += fmt::format(",{:.10g}", coded(i, j) == 0 ? 0.0 : coded(i, j));
    for (Eigen::Index j = 0; j < actual.cols(); ++j) out += fmt::format(",{:.12g}", actual(i, j));
    out += "\n";
  }
  return out;
}

}  // namespace demcal::calib
