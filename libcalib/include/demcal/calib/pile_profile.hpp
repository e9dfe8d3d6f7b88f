// The angle of repose of a pile, measured as the seed paper does from a photograph of its side.
//
// The lab photographs the settled pile from one side, extracts the outer contour and fits a straight
// line to each flank; the angle of repose is the line's inclination. Here the "photograph" is the
// side silhouette of the pile's spheres: every sphere (world centre, radius) projects onto a
// vertical plane through the funnel axis as a disc, and the silhouette height at a signed distance
// r from the axis is the highest point of any disc above r. Sampling r in bins gives the profile
// h(r); r < 0 is the left flank, r > 0 the right.
//
//   calib::PileProfileOptions options;          // one view along +y, band 20 % .. 80 % of the height
//   calib::PileProfile p = calib::measure_pile_profile(calib::frame_spheres(trajectory, frame), options);
//   std::cout << p.mean_angle * 180 / M_PI;     // deg
//
// What is fitted. From the summit (the highest bin) the profile is walked outwards on each side up
// to the foot: the first bin whose height drops below the band's lower edge (an empty bin, where
// the plate shows through, counts as height 0). Of the bins walked, those whose height lies inside
// the band [band_low, band_high] x pile height are fitted by least squares with h = a + b r; the
// flank's angle is atan |b|. The band's defaults (20 % .. 80 %) keep out the rounded top under the
// funnel outlet and the foot, where a pile of grains a few diameters high thins into a single
// scattered layer (for a Kung Pao pile one piece is 15 % to 30 % of the height); the fraction is of
// the pile's height above the plate. Particles not connected to the pile (strays that bounced away)
// are dropped first, so neither the summit nor the foot can be theirs.
//
// Several views. The lab sees one side and averages 10 piles; a simulated pile of a few hundred
// pieces seen from one side is as noisy as one photo, so view_count > 1 averages the angles seen
// from view_count directions spread evenly over 180 degrees around the axis (each direction gives both
// flanks; 180 to 360 would repeat them mirrored). This lowers the spread over repeats without
// changing what is measured; view_count = 1 is the single photograph.
#pragma once

#include <array>
#include <vector>

#include "demcal/refsolver/trajectory.hpp"

namespace demcal::calib {

/// One sphere of the pile in world coordinates, m.
struct PileSphere {
  std::array<double, 3> centre{};
  double radius = 0.0;
};

struct PileProfileOptions {
  /// A point of the funnel axis (vertical, +z), m; only x and y are used.
  std::array<double, 3> axis_point{0, 0, 0};
  /// Height of the base plate's surface, m: heights are measured from it.
  double base_z = 0.0;
  /// Number of viewing directions (>= 1), spread evenly over 180 degrees starting at first_view.
  int view_count = 1;
  /// Azimuth of the first view's in-plane axis r, rad: 0 puts r along +x (the camera looks along
  /// +y), so the left flank is at x < axis x.
  double first_view = 0.0;
  /// Width of the bins in r, m (> 0), or 0 for half the median sphere radius of the pile, which
  /// resolves every disc's cap with at least two samples.
  double bin_width = 0.0;
  /// The fitted height band, as fractions of the pile's height above the plate
  /// (0 <= band_low < band_high <= 1). See the header comment for why 0.2 and 0.8.
  double band_low = 0.2;
  double band_high = 0.8;
  /// Connectivity: two spheres belong to the same cluster when the gap between their surfaces is
  /// below connect_gap times the smaller radius (>= 0). The pile is the largest cluster (by sphere
  /// count) that rests on the plate (a sphere within connect_gap times its radius of base_z), or
  /// the largest cluster when none does: grains stuck in a lifted funnel are not the pile.
  /// Touching grains have gap <= 0; 0.5 also bridges the small gaps of a loose packing.
  double connect_gap = 0.5;
  /// Keep only the largest connected cluster (true) or every sphere (false).
  bool drop_strays = true;
  /// Fewest bins per flank for the least-squares fit (>= 2); a flank with fewer takes the line
  /// through the band's edge crossings instead (PileFlank::fitted = false).
  int min_points = 4;
};

/// One flank of one view: the line h = intercept + slope r fitted to its band.
struct PileFlank {
  double angle = 0.0;      ///< rad, atan |slope|
  double slope = 0.0;      ///< dh/dr
  double intercept = 0.0;  ///< m, height above the plate at r = 0
  int points = 0;          ///< bins fitted
  double rms = 0.0;        ///< m, root mean square residual of the fit
  double foot = 0.0;       ///< m, r of the last bin walked before the foot (signed)
  /// true: least squares over the band's bins; false: the flank had fewer than min_points bins in
  /// the band (steeper than the bins resolve, e.g. a cohesive plug that keeps the outlet's shape)
  /// and the line joins the points where the profile crosses the band's edges.
  bool fitted = true;
};

struct PileView {
  double azimuth = 0.0;  ///< rad, direction of this view's r axis
  PileFlank left, right;
  /// This view's profile, as PileProfile::r and h are the first view's.
  std::vector<double> r, h;
};

struct PileProfile {
  /// The first view's profile: bin centres r (m, signed, from the axis) and silhouette heights h
  /// above the plate (m, 0 where the plate shows), from the pile's leftmost to its rightmost bin.
  std::vector<double> r, h;
  double height = 0.0;        ///< m, the pile's highest silhouette point above the plate
  double summit_r = 0.0;      ///< m, r of the first view's highest bin
  double band_low = 0.0;      ///< m, the fitted band's edges above the plate
  double band_high = 0.0;
  double bin_width = 0.0;     ///< m, used
  std::vector<PileView> views;
  /// Means over the views, rad: of the left flanks, of the right flanks, and of both.
  double left_angle = 0.0, right_angle = 0.0, mean_angle = 0.0;
  int spheres_used = 0;       ///< in the pile's cluster
  int spheres_dropped = 0;    ///< strays removed
};

/// Measure the side profile and angle of repose of a pile of spheres, as described at the top of
/// this header. Throws std::invalid_argument on invalid options or no spheres.
PileProfile measure_pile_profile(const std::vector<PileSphere>& spheres,
                                 const PileProfileOptions& options = {});

/// Every sphere of every body of `frame` in world coordinates, with its physical radius (what a
/// photograph shows): centre = position + R(orientation) offset, from trajectory.shapes.
/// Throws std::runtime_error when a body of the frame has no shape.
std::vector<PileSphere> frame_spheres(const refsolver::Trajectory& trajectory,
                                      const refsolver::Frame& frame);

}  // namespace demcal::calib
