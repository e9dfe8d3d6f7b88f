// The virtual tests of one spec at several values of one parameter: what a sweep and a solve
// simulate (internal to libcalib).
#pragma once

#include <string>
#include <vector>

#include "demcal/calib/param_path.hpp"
#include "demcal/calib/virtual_test.hpp"

namespace demcal::calib {

/// One case per value, the deck with `path` set to it. Throws (naming the path and the valid
/// range) for a value the parameter does not accept, before anything is simulated.
inline std::vector<TestCase> cases_at(const io::Deck& deck, const TestSpec& spec, const std::string& path,
                                      const std::vector<double>& values) {
  std::vector<TestCase> cases;
  cases.reserve(values.size());
  for (const double v : values) {
    TestCase c{deck, spec};
    set_parameter(c.deck, path, v);
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace demcal::calib
