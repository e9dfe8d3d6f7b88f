// Lab data: what was measured on the real material, with each test's set-up, as plain SI values.
//
// A calibration fits deck parameters until the virtual tests reproduce these numbers. The file
// format is docs/lab-format.md (root <lab format="demcal-lab" version="1">); its values carry units
// like the deck's ("18.6 deg", "300 mm"), converted to SI once by read_lab.
//
//   LabReadResult r = read_lab("samples/kung-pao/lab.xml");
//   if (!r.lab) { std::cerr << r.diagnostics.format(); return 2; }
//   Diagnostics d = validate_lab_against_deck(*r.lab, deck, "lab.xml");
//   for (const LabMeasurement& m : r.lab->measurements)
//     if (m.kind == LabKind::sliding) ...  // m.value in rad, m.setup.at("start_angle") in rad
//
// Only primary readings are stored: a rebound height, not the restitution e = sqrt(h / H) the paper
// derives from it (derived_restitution() computes it), and a sliding angle, not tan(angle).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "demcal/io/deck.hpp"
#include "demcal/io/diagnostics.hpp"

namespace demcal::io {

/// The four bench tests, named as in docs/experiment-format.md.
enum class LabKind {
  sliding,  ///< inclined plane: the board angle at which the particle starts to slide (angle)
  rolling,  ///< ramp then flat board: distance rolled on the flat board (length)
  drop,     ///< drop on a board: highest rebound after the first impact (length)
  repose    ///< funnel lifted off a pile: the pile's angle of repose (angle)
};

/// "sliding", "rolling", "drop", "repose".
std::string_view lab_kind_name(LabKind k);
/// The inverse of lab_kind_name; nullopt for any other text.
std::optional<LabKind> parse_lab_kind(std::string_view name);

/// One component of a blend of particle types (a mixture pile).
struct LabBlendComponent {
  std::string type;       ///< particle type name
  double fraction = 0.0;  ///< mass fraction, 0 < fraction <= 1; the components sum to 1
  bool operator==(const LabBlendComponent&) const = default;
};

/// One measured value (the mean over `trials` repeats) and the set-up it was measured with.
struct LabMeasurement {
  LabKind kind = LabKind::sliding;
  /// Particle type tested; empty when `blend` is given (a repose test of a mixture).
  std::string particle;
  /// Mass fractions of a mixture (repose only); empty for a single particle type.
  std::vector<LabBlendComponent> blend;
  /// True when the blend's fractions were not measured but assumed (the file says assumed="true").
  bool blend_assumed = false;
  /// Material of the board or base the particle lies on, hits or rolls on. A bulk material means a
  /// "cluster board" covered with pieces of that material.
  std::string surface;
  /// Material of the repose funnel (repose only; empty = the rig's default).
  std::string funnel;
  /// The mean reading, SI: rad (sliding, repose) or m (rolling, drop).
  double value = 0.0;
  /// Standard deviation over the trials, same unit as value; nullopt when not reported.
  std::optional<double> std;
  /// Number of repeats the mean is over; 0 when not reported.
  int trials = 0;
  /// Set-up of the rig, SI, by the experiment format's names: sliding start_angle (rad), tilt_rate
  /// (rad/s); rolling ramp_angle (rad), release_distance (m); drop drop_height (m); repose mass
  /// (kg), lift_speed (m/s); on a cluster board (sliding, rolling, drop) board_pitch (times the
  /// pieces' equivalent diameter, kBoardPitchMin .. kBoardPitchMax) and board_random_share (0 .. 1).
  /// A name left out takes the virtual test's default.
  std::map<std::string, double> setup;
  /// Free text from the file (where in the source the value comes from, caveats).
  std::string note;
  SourceLine source;
  bool operator==(const LabMeasurement&) const = default;
};

/// The range of a cluster board's `board_pitch`, the lattice pitch over the pieces' equivalent
/// diameter. Below half a diameter the pieces overlap past recognition (and their count, and a
/// run's cost, grows as 1 / pitch^2); above 4 a piece meets one board piece at most.
inline constexpr double kBoardPitchMin = 0.5;
inline constexpr double kBoardPitchMax = 4.0;

/// One axis of a measured size distribution (e.g. 50 pieces measured with a caliper).
struct LabSize {
  std::string axis;           ///< "length", "width" or "height"
  double mean = 0.0;          ///< m
  std::optional<double> std;  ///< m (a file may give it as cv, a fraction of the mean)
  std::optional<double> min;  ///< m, smallest piece measured
  std::optional<double> max;  ///< m, largest piece measured
  int samples = 0;            ///< pieces measured; 0 when not reported
  bool operator==(const LabSize&) const = default;
};

/// Intrinsic properties of one material as measured (or, for poisson, taken from the literature).
/// Each value is optional: a lab may not have measured it.
struct LabMaterialProperties {
  std::string name;                      ///< material name, as in the deck
  std::optional<double> density;         ///< kg/m^3
  std::optional<double> moisture;        ///< mass fraction of water, 0..1
  std::optional<double> shear_modulus;   ///< Pa
  std::optional<double> poisson;         ///< dimensionless, 0 <= nu < 0.5
  std::vector<LabSize> sizes;            ///< per axis, each axis at most once
  SourceLine source;
  bool operator==(const LabMaterialProperties&) const = default;
};

struct LabData {
  std::string name;
  std::string reference;  ///< where the data come from (a citation); may be empty
  std::vector<LabMaterialProperties> materials;
  std::vector<LabMeasurement> measurements;
  bool operator==(const LabData&) const = default;

  const LabMaterialProperties* material(const std::string& n) const;
  /// Number of measurements of one kind.
  std::size_t count(LabKind k) const;
  /// The first measurement of `kind` of particle type `particle` on `surface`, or nullptr.
  const LabMeasurement* find(LabKind kind, const std::string& particle,
                             const std::string& surface) const;
};

struct LabReadResult {
  std::optional<LabData> lab;  ///< set when diagnostics has no error
  Diagnostics diagnostics;     ///< warnings and errors, in file order
};

/// Read a lab file (docs/lab-format.md). Every problem of the file is reported, with file and line:
/// malformed XML, a wrong root or version, an unknown kind, a missing or unparsable value, a unit
/// of the wrong dimension for the kind (sliding and repose take an angle, rolling and drop a
/// length), a set-up name the kind does not have, out-of-range values, a blend whose fractions do
/// not sum to 1 within 0.5 %, duplicate names. Unknown elements and attributes are warnings.
LabReadResult read_lab(const std::string& path);
/// Read lab data from text; `file_name` is used in messages.
LabReadResult read_lab_string(const std::string& text, const std::string& file_name);

/// Checks of lab data against the deck it calibrates: every particle and blend component is a
/// particle type of the deck, every surface and funnel a material of it, every lab material a
/// material of it, and the deck defines the interaction each measurement exercises (the particle
/// type's material with the surface). Errors carry the measurement's line.
Diagnostics validate_lab_against_deck(const LabData& lab, const Deck& deck,
                                      const std::string& file_name = "<lab>");

/// The lab data as XML text in the format read_lab reads: deterministic (same data, same bytes),
/// SI values with their unit spelled out and enough digits to read back the same double.
std::string write_lab_string(const LabData& lab);

/// Coefficient of restitution the paper derives from a drop measurement, e = sqrt(h / H), with h
/// the rebound height (value) and H the setup's drop_height. nullopt when `m` is not a drop or has
/// no drop_height.
std::optional<double> derived_restitution(const LabMeasurement& m);

}  // namespace demcal::io
