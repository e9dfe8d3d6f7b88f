// Measured-versus-expected lines of the verification tests. Silent by default; with the
// environment variable DEMCAL_VERIFY_REPORT set, each comparison prints one line on stderr
// (docs/verification.md quotes them), so the margins are visible, not just pass/fail.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace demcal::verify {

/// Relative error |measured - expected| / |expected|, printed when DEMCAL_VERIFY_REPORT is set.
inline double rel_error(const std::string& what, double measured, double expected) {
  const double err = std::abs(measured - expected) / std::abs(expected);
  if (std::getenv("DEMCAL_VERIFY_REPORT"))
    std::fprintf(stderr, "verify: %-58s measured %-14.8g expected %-14.8g rel.err %.2e\n",
                 what.c_str(), measured, expected, err);
  return err;
}

/// A plain value (an absolute error, a displacement), printed when DEMCAL_VERIFY_REPORT is set.
inline double report_value(const std::string& what, double value) {
  if (std::getenv("DEMCAL_VERIFY_REPORT"))
    std::fprintf(stderr, "verify: %-58s %.6g\n", what.c_str(), value);
  return value;
}

}  // namespace demcal::verify
