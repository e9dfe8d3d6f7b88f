// What the LIGGGHTS tests share: they run where LIGGGHTS is installed (CI installs it) and are
// skipped with a warning elsewhere, so a developer without the package still runs the rest.
#pragma once

#include <exception>

#include <catch2/catch.hpp>

#include "demcal/calib/liggghts_engine.hpp"

namespace demcal::test {

/// True when calib::find_liggghts() finds an executable; otherwise a Catch2 warning naming why.
inline bool have_liggghts() {
  try {
    calib::find_liggghts();
    return true;
  } catch (const std::exception& e) {
    WARN("LIGGGHTS test skipped: " << e.what());
    return false;
  }
}

}  // namespace demcal::test
