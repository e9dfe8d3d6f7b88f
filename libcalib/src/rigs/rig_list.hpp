// The rigs compiled into libcalib, one function per file libcalib/src/rigs/<kind>.cpp; registry.cpp
// lists them in rigs(). A new rig declares its function here and adds one line to registry.cpp.
#pragma once

#include "demcal/calib/virtual_test.hpp"

namespace demcal::calib {

/// Sliding on a board tilted slowly until the particle slides (sliding.cpp).
const Rig& sliding_rig();
/// Release on a ramp, distance rolled on the flat until rest (rolling.cpp).
const Rig& rolling_rig();
/// Drop onto a board, rebound height of the lowest point after the first impact (drop.cpp).
const Rig& drop_rig();
/// Funnel angle of repose (repose.cpp).
const Rig& repose_rig();

}  // namespace demcal::calib
