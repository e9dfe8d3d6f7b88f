// Virtual lab tests: the seed paper's bench tests run as simulations and measured as the lab does.
//
// A rig turns the user's deck plus its set-up values into a complete scene (a Deck: board, ramp or
// funnel as geometry, the particle placed, the duration), runs it on an engine, and measures the
// trajectory with a pure function. Repeats draw the particle's orientation and size from its type's
// distribution with seeds seed, seed + 1, ...: the same seeds for every parameter value, so that a
// sweep sees common random numbers and its response is smooth.
//
//   calib::TestSpec spec;
//   spec.kind = "sliding"; spec.particle = "Chicken"; spec.surface = "PMMA";
//   calib::TestOptions options;
//   options.repeats = 10;
//   calib::Measurement m = calib::run_virtual_test(deck, spec, options);
//   std::cout << m.text();            // "sliding angle 18.4 deg +- 0.6 (10 repeats)"
//
// A new rig is a new file in libcalib/src/rigs/ and one row in rigs/registry.cpp.
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "demcal/calib/liggghts_engine.hpp"  // LiggghtsNotRunnable, which run_virtual_test throws
#include "demcal/io/deck.hpp"
#include "demcal/io/units.hpp"
#include "demcal/refsolver/observer.hpp"
#include "demcal/refsolver/solver.hpp"
#include "demcal/refsolver/trajectory.hpp"

namespace demcal::calib {

/// One component of a blend (repose of a mixture): particle type and mass fraction (0..1).
struct BlendComponent {
  std::string type;
  double mass_fraction = 0.0;
  bool operator==(const BlendComponent&) const = default;
};

/// What to test: which particle (or blend) on which surface, with which set-up values.
struct TestSpec {
  std::string kind;                   ///< "sliding" | "rolling" | "drop" | "repose"
  std::string particle;               ///< particle type; empty when `blend` is given
  std::vector<BlendComponent> blend;  ///< repose only: mixture by mass fractions summing to 1
  std::string surface;                ///< material of the board (equipment: a plate; bulk: a cluster board)
  /// Set-up values by name, SI (names as in docs/experiment-format.md: drop_height,
  /// ramp_angle, release_distance, start_angle, tilt_rate, mass, lift_speed, ...). A value left out
  /// takes the rig's default (Rig::setup).
  std::map<std::string, double> setup;
  /// repose only: material of the funnel; empty = the rig's choice (first equipment material
  /// named "steel", else the first equipment material other than the surface).
  std::string funnel;
};

/// Parse "Chicken:0.6,Peanut:0.4" (fractions must sum to 1 within 0.5 %; throws std::invalid_argument).
std::vector<BlendComponent> parse_blend(const std::string& text);

/// Progress of a batch of independent simulations.
struct JobProgress {
  int done = 0;        ///< finished (succeeded or failed)
  int failed = 0;
  int total = 0;
  double elapsed = 0;  ///< s, wall
  double estimated_remaining = 0;  ///< s, wall
};

class RepeatCache;  // repeat_cache.hpp

struct TestOptions {
  /// Repeats (>= 1): repeat k runs with seed + k (orientation and size drawn from the type's
  /// distribution). The paper used 10 per sweep point.
  int repeats = 1;
  /// Seed of repeat 0.
  unsigned long seed = 1;
  /// Simulations run at once (0 = all cores). Each simulation is single-threaded, so results do not
  /// depend on this.
  int jobs = 0;
  /// Folder for ParaView output of every repeat (DIR/repeat_K/...); empty = none.
  std::string vtk_dir;
  /// Called as simulations finish; may be empty.
  std::function<void(const JobProgress&)> progress;
  /// Where finished repeats are kept between runs (a campaign's resume): a repeat found there is
  /// not simulated again, a repeat simulated is stored as soon as it finishes. Null = none.
  std::shared_ptr<RepeatCache> cache;
  /// Engine the scenes run on: "bundled" (refsolver, default) or "liggghts" (LIGGGHTS 3.8 through
  /// liggghts_engine.hpp: the same scene exported, run to its duration without the rig's stop
  /// observer, its dumps measured by the same measure(); vtk_dir is not written).
  std::string engine = "bundled";
  /// liggghts only: MPI ranks per simulation (>= 1; > 1 runs mpirun -np N).
  int mpi_ranks = 1;
  /// liggghts only: the executable, a path or a name on PATH ("" = "liggghts").
  std::string liggghts_command;
  bool IsValid(std::string* error) const;
};

/// A scene ready to run: the seam between rigs and engines. `deck` is complete (any engine and
/// `demcal simulate` can run it); `options` carries the duration, save interval and stop
/// condition; `context` holds numbers the rig's measure() needs (board angle rate, particle id...).
struct RigScene {
  io::Deck deck;
  refsolver::Options options;
  std::map<std::string, double> context;
  /// Optional observer that stops the run early once the measurement is decided (bundled engine
  /// only; an engine without observers runs to the duration and measures the same trajectory).
  std::shared_ptr<refsolver::Observer> stop;
};

/// One repeat's measured value (SI) and the secondary values rigs report (e.g. "restitution",
/// "left_angle", "right_angle"), plus series for plots (e.g. the pile profile "profile_r"/"profile_h").
struct RepeatValue {
  double value = std::numeric_limits<double>::quiet_NaN();
  std::map<std::string, double> extras;
  std::map<std::string, std::vector<double>> series;
};

struct RepeatResult {
  unsigned long seed = 0;
  bool ok = false;
  std::string failure;        ///< why the repeat failed (instability message, no rebound seen, ...)
  /// The failure came from the machine (out of memory), not from the inputs: it is not kept in a
  /// RepeatCache, so a resumed run tries again.
  bool transient = false;
  RepeatValue result;
  double wall_time = 0;       ///< s
  double simulated_time = 0;  ///< s
  long steps = 0;
};

/// What a virtual test returns: the mean over successful repeats with its spread, every repeat,
/// and the totals. Prints as text and as JSON from the same fields.
struct Measurement {
  std::string kind;      ///< e.g. "sliding"
  std::string quantity;  ///< e.g. "sliding angle"
  io::Dimension dimension = io::Dimension::dimensionless;  ///< of value (angle, length)
  std::string display_unit;  ///< e.g. "deg", "mm"
  double value = std::numeric_limits<double>::quiet_NaN();  ///< SI, mean of successful repeats
  double std_dev = 0;     ///< SI, sample standard deviation over repeats (0 for one)
  double std_error = 0;   ///< SI, std_dev / sqrt(n)
  int repeats_ok = 0, repeats_failed = 0;
  std::vector<RepeatResult> repeats;
  std::map<std::string, double> extras;  ///< mean over successful repeats
  double wall_time = 0;        ///< s: run_virtual_test: the whole call; run_virtual_tests: sum over its repeats
  double simulated_time = 0;   ///< s, summed over repeats
  TestSpec spec;

  /// The value in the display unit (e.g. degrees).
  double display_value() const;
  /// SI, the 95 % half-width of the mean, 1.96 x std_error (normal); 0 below two successful
  /// repeats (one reading has no spread to judge by).
  double half_width_95() const;
  /// The repeats that would know the mean to +- `tolerance` (SI, > 0) at 95 %, the spread taken as
  /// measured: n (half_width_95 / tolerance)^2, rounded up.
  int repeats_for_half_width(double tolerance) const;
  std::string text() const;
  std::string json() const;
};

/// A set-up value a rig takes: its name (as in TestSpec::setup), dimension, default and meaning.
struct RigSetupParam {
  std::string_view name;
  io::Dimension dimension;
  double default_value;  ///< SI
  std::string_view doc;  ///< one line, with the paper's value where it has one
};

/// One virtual test.
struct Rig {
  std::string_view kind;          ///< "sliding"
  std::string_view quantity;      ///< "sliding angle"
  io::Dimension dimension;        ///< of the measured value
  std::string_view display_unit;  ///< "deg"
  std::string_view doc;           ///< what the rig does and how it measures, for --help
  std::vector<RigSetupParam> setup;
  /// The scene for one repeat (seed draws orientation and size). Throws std::invalid_argument on a
  /// spec the deck cannot serve (unknown particle type or material, missing interaction).
  RigScene (*build)(const io::Deck& deck, const TestSpec& spec, unsigned long seed);
  /// Measure a trajectory of that scene: a pure function. Throws std::runtime_error when the
  /// trajectory does not show what is measured (no sliding before the end, no rebound).
  RepeatValue (*measure)(const RigScene& scene, const refsolver::Trajectory& trajectory);
};

/// Every rig, in a fixed order (sliding, rolling, drop, repose).
const std::vector<Rig>& rigs();
/// The rig of a kind, or nullptr.
const Rig* find_rig(std::string_view kind);
/// A set-up value of spec: given, else the rig's default. Throws std::invalid_argument for a name
/// the rig does not take (listing those it does).
double setup_value(const Rig& rig, const TestSpec& spec, std::string_view name);

/// Run a virtual test: `repeats` scenes built with seeds seed, seed + 1, ..., run in parallel on the
/// bundled engine, each measured; failures are recorded, not thrown (the Measurement says how many).
/// Throws std::invalid_argument for a bad spec (unknown kind, particle, surface or set-up name),
/// and LiggghtsNotRunnable (an std::invalid_argument) after the batch when the shell could not run
/// the LIGGGHTS executable (engine "liggghts"): such repeats are not kept in options.cache.
Measurement run_virtual_test(const io::Deck& deck, const TestSpec& spec, const TestOptions& options = {});

/// One test of a batch: the deck with its parameter values, and what to test on it.
struct TestCase {
  io::Deck deck;
  TestSpec spec;
  /// Repeat k of this case uses seed options.seed + seed_offset + k. 0 (common random numbers
  /// across cases) except for replicated runs of a design, which need independent draws.
  unsigned long seed_offset = 0;
};

/// Run several virtual tests (the points of a sweep or a design) as one pool of simulations, so
/// every core stays busy: cases.size() x options.repeats jobs, repeats of every case with the same
/// seeds (common random numbers). Same results as run_virtual_test on each case in turn; progress
/// counts all simulations. Throws std::invalid_argument for a bad spec before anything runs, and
/// LiggghtsNotRunnable as run_virtual_test does (once the first repeat met it, the jobs not yet
/// started do not try). With options.vtk_dir set, case i writes to DIR/case_I/repeat_K/.
std::vector<Measurement> run_virtual_tests(const std::vector<TestCase>& cases, const TestOptions& options = {});

}  // namespace demcal::calib
