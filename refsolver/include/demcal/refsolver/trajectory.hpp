// A Trajectory: body states sampled at the save times, the only thing measurements see.
//
// Plain values, SI, world frame, independent of the engine that produced it (the bundled engine
// fills it here; a LIGGGHTS run reads its dump into the same struct). Orientation is the template
// frame's, as the deck writes it, so a particle placed with orientation q at t = 0 reads back q.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace demcal::refsolver {

/// One body at one saved time (a row of particles.csv).
struct BodySample {
  long id = -1;                              ///< stable particle id
  int type = -1;                             ///< index into Trajectory::type_names
  std::array<double, 3> position{};          ///< centre of mass, m
  std::array<double, 4> orientation{1, 0, 0, 0};  ///< template frame -> world, w x y z
  std::array<double, 3> velocity{};          ///< m/s
  std::array<double, 3> angular_velocity{};  ///< rad/s, world frame
};

/// All bodies at one saved time, in id order.
struct Frame {
  double t = 0.0;  ///< s
  std::vector<BodySample> bodies;
};

/// One sphere of a body's shape, relative to its centre of mass in the template frame (so that
/// its world centre is position + R(orientation) offset), scaled as the body was created.
struct ShapeSphere {
  std::array<double, 3> offset{};  ///< m
  double radius = 0.0;             ///< physical radius, m
  double contact_radius = 0.0;     ///< m
};

/// Constant description of one body (for writers that draw the spheres).
struct BodyShape {
  long id = -1;
  int type = -1;        ///< index into Trajectory::type_names
  double scale = 1.0;   ///< size scale factor
  double mass = 0.0;    ///< kg
  std::vector<ShapeSphere> spheres;
};

struct Trajectory {
  std::vector<std::string> type_names;  ///< particle type names, deck order
  std::vector<BodyShape> shapes;        ///< one per body, id order
  std::vector<Frame> frames;            ///< increasing t

  /// The frame whose time is closest to t (nullptr when there is none).
  const Frame* nearest(double t) const;
};

}  // namespace demcal::refsolver
