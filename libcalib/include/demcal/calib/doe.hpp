// Design of experiments: the run tables of a response-surface campaign, in coded and actual units.
//
// A factor is a deck parameter with the range the user wants to study; every design is built in
// coded units (low = -1, centre = 0, high = +1) and converted to actual units by
//   actual = centre + coded * half_range,  centre = (low + high) / 2,  half_range = (high - low) / 2.
// The paper's workflow (Song et al. 2025, Tables 5-7) is a stepping path to find the region, then a
// Box-Behnken design around the best step:
//
//   std::vector<Factor> f = {{"X1", 0.4, 0.8, "J/m2"}, {"X2", 0.9, 1.5, "J/m2"}, {"X3", 0.6, 1.4, "J/m2"}};
//   DesignOptions o;
//   o.kind = DesignKind::box_behnken;
//   o.centre_points = 5;
//   Design d = make_design(f, o);        // 17 runs; d.actual(i, j) is factor j of run i
//   io::write_file_atomic("design.csv", d.csv());
//
// Warnings:
// - Rotatable central composite designs put the axial points at +-alpha > 1 coded, outside
//   [low, high]; set `inscribed` to shrink the whole design into the range instead.
// - Plackett-Burman designs alias main effects with two-factor interactions: screening only.
// - Invalid input (fewer factors than the design needs, low >= high, unknown generators) throws
//   DesignError, which the demcal command maps to exit code 2.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace demcal::calib {

/// Input a design cannot be built from.
struct DesignError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// One factor of a design: a name (a column header, often a parameter path) and its range.
struct Factor {
  std::string name;
  double low = -1.0;   ///< actual value at coded -1
  double high = 1.0;   ///< actual value at coded +1; must be > low
  std::string unit;    ///< a label only ("J/m2"); written in brackets after the column name

  double center() const { return 0.5 * (low + high); }
  double half_range() const { return 0.5 * (high - low); }
  double to_coded(double actual) const { return (actual - center()) / half_range(); }
  double to_actual(double coded) const { return center() + coded * half_range(); }
};

enum class DesignKind {
  full_factorial,        ///< every combination of `levels` levels per factor
  fractional_factorial,  ///< 2^(k-p) two-level fraction defined by generators
  plackett_burman,       ///< two-level screening design, runs a multiple of 4 (8..24)
  box_behnken,           ///< three-level response-surface design, 3 to 7 factors
  central_composite,     ///< 2^k factorial + 2k axial points at +-alpha + centre points
  latin_hypercube,       ///< space filling: one point per stratum per factor
  path                   ///< a steepest ascent/descent or manual stepping path
};

/// "full-factorial", "fractional-factorial", "plackett-burman", "box-behnken", "central-composite",
/// "latin-hypercube", "path".
std::string to_string(DesignKind kind);

struct DesignOptions {
  DesignKind kind = DesignKind::box_behnken;

  /// Centre points appended after the design (coded 0 for every factor). -1 = the design's usual
  /// number: 5 for Box-Behnken (as the paper and Design-Expert use for 3 factors), 6 for central
  /// composite, 0 otherwise. Replicated centre points are what the lack-of-fit test needs.
  int centre_points = -1;

  /// Full factorial: levels per factor, 2 (coded -1, +1) or 3 (-1, 0, +1).
  int levels = 2;

  /// Fractional factorial: one generator per generated factor, in factor letters (A = first factor):
  /// {"D=ABC"} for a 2^(4-1), {"E=ABC", "F=BCD"} for a 2^(6-2); a leading '-' takes the other half
  /// ("D=-ABC"). Generated factors are the last ones. Empty = the minimum-aberration generators of
  /// Montgomery's table for `fraction` generated factors.
  std::vector<std::string> generators;
  /// Fractional factorial with empty generators: p of 2^(k-p) (1 = half fraction, 2 = quarter, ...).
  int fraction = 1;

  /// Central composite: where the axial points go.
  enum class Alpha {
    rotatable,    ///< alpha = F^(1/4), F = 2^k factorial points (constant prediction variance on spheres)
    face_centred  ///< alpha = 1: three levels, the axial points on the faces of the cube
  };
  Alpha alpha_kind = Alpha::rotatable;
  /// Central composite: shrink the design by 1/alpha so that the axial points sit at the range's
  /// ends (the "inscribed" CCD) instead of beyond them.
  bool inscribed = false;

  /// Latin hypercube: number of runs (0 = 10 per factor). Plackett-Burman: number of runs, a
  /// multiple of 4 in 8..24 with runs > factors (0 = the smallest that fits).
  int runs = 0;
  /// Latin hypercube: draw this many random hypercubes and keep the one whose closest pair of
  /// points is farthest apart (maximin); 1 = a plain random hypercube.
  int lhs_candidates = 20;

  /// Copies of the whole design (before the centre points are added).
  int replicates = 1;
  /// Shuffle the run order (standard order is kept in Design::standard_order).
  bool randomize = false;
  /// Seed of the latin hypercube and of the randomisation (std::mt19937_64), so designs repeat.
  std::uint64_t seed = 1;

  /// True when every field is usable; otherwise false with the reason in *error (may be null).
  bool IsValid(std::string* error) const;
};

/// A run table. Rows are runs in run order; columns are factors in the order given.
struct Design {
  DesignKind kind = DesignKind::box_behnken;
  std::vector<Factor> factors;
  Eigen::MatrixXd coded;             ///< runs x factors, coded units
  Eigen::MatrixXd actual;            ///< runs x factors, actual units
  std::vector<int> standard_order;   ///< 1-based standard order of each run
  std::vector<std::string> point_type;  ///< "factorial", "axial", "edge", "centre", "lhs", "path", ...
  double alpha = 1.0;                ///< central composite: axial distance (coded); 1 otherwise
  std::string description;           ///< "Box-Behnken, 3 factors, 12 runs + 5 centre points"

  int runs() const { return static_cast<int>(coded.rows()); }
  /// The table as CSV: a '#' comment with the description and each factor's range, then
  /// "run,std_order,type,<name> coded...,<name> [unit]...": read back by read_rsm_csv once a
  /// response column is added.
  std::string csv() const;
};

/// Build a design of `options.kind` (not `path`) over `factors`. Throws DesignError on invalid
/// options or factors (no factors, low >= high, duplicate names, too many factors for the design).
Design make_design(const std::vector<Factor>& factors, const DesignOptions& options = {});

/// Steepest ascent (or descent) along the gradient of a first-order model, Box and Wilson's way:
/// from the centre, the factor with the largest |coefficient| moves `step` coded units per run
/// and every other factor moves in proportion to its coefficient, so the path follows the
/// gradient in coded units. `coefficients` are the model's linear coefficients in coded units
/// (b_1..b_k, as RsmFit::linear_coefficients gives them). Runs 0..steps (run 0 = the centre).
/// Throws DesignError when the sizes differ, every coefficient is zero, or step <= 0.
Design steepest_path(const std::vector<Factor>& factors, const Eigen::VectorXd& coefficients, double step = 1.0,
                     int steps = 5, bool ascent = true);

/// The paper's manual stepping (Table 5): run i (0-based) sets factor j to start_j + i * step_j in
/// actual units, for `runs` runs. Coded columns refer to the factors' ranges.
Design stepping_path(const std::vector<Factor>& factors, const Eigen::VectorXd& start, const Eigen::VectorXd& step,
                     int runs);

}  // namespace demcal::calib
