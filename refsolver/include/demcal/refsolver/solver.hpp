// The bundled reference DEM engine: a deck in, a trajectory and a summary out.
//
// Worked example:
//
//   demcal::io::Deck deck = demcal::io::read_deck_or_throw("drop.xml");
//   demcal::refsolver::Options options;
//   options.rest_time = 0.2;            // stop once everything has been at rest for 0.2 s
//   demcal::refsolver::RunResult r = demcal::refsolver::run(deck, options);
//   std::cout << r.summary.BriefReport() << "\n";
//   for (const auto& frame : r.trajectory.frames) ...
//
// Or step by hand:
//
//   demcal::refsolver::System system(deck, options);
//   while (system.time() < 0.1) system.step();
//   Eigen::Vector3d x = system.position(0);
//
// What the engine does (details in the source files named):
//  - build (engine/build.cpp): explicit particles get ids 0, 1, ... in deck order, then each
//    factory's particles; every template is moved to its centre of mass and turned to its
//    principal axes; factories place particles without overlap at random uniform orientations.
//  - step (engine/step.cpp): velocity Verlet for translation, NO_SQUISH for rotation
//    (integrator/rigid_body.hpp), contact forces from ContactTable on a Verlet list
//    (src/neighbours/neighbours.hpp), walls from Walls, body forces (body_forces/).
//  - fixed particles (io::ExplicitParticle::fixed, deck <particle fixed="true" follow="GEOM">):
//    not integrated; they keep their pose, or move rigidly with the named geometry, act as
//    infinitely heavy in contacts (m* = the other body's mass, R* from both spheres), ignore walls
//    and each other, and are left out of kinetic_energy(), angular_momentum() and the rest check.
//  - determinism: same deck, options and seed give bitwise identical results, for any `threads`.
//
// Common mistakes:
//  - Options::time_step overrides the deck's; leave it at 0 to get the deck's choice.
//  - an InstabilityError usually means the time step is too large for the stiffness (see the
//    Summary's warnings) or a particle was created inside a wall.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "demcal/io/deck.hpp"
#include "demcal/refsolver/errors.hpp"
#include "demcal/refsolver/observer.hpp"
#include "demcal/refsolver/state.hpp"
#include "demcal/refsolver/trajectory.hpp"

namespace demcal::refsolver {

class Walls;

/// Where a run is, for progress displays.
struct Progress {
  double time = 0.0;          ///< simulated time, s
  double duration = 0.0;      ///< the run's duration, s
  long steps = 0;             ///< steps done
  double wall_seconds = 0.0;  ///< wall-clock time so far, s
};

struct Options {
  /// Simulated duration, s. 0 = the deck's simulation duration.
  double duration = 0.0;
  /// Time step, s. 0 = the deck's (a fixed time or a percentage of the Rayleigh time).
  double time_step = 0.0;
  /// Interval between saved states, s. 0 = the deck's save_interval. States are saved at the
  /// step nearest each multiple of it, at t = 0, and at the end.
  double save_interval = 0.0;
  /// Added to every factory's seed (0 = the deck's seeds as written), so replicate runs of one
  /// deck differ only here.
  unsigned long seed = 0;
  /// Threads for the contact forces (>= 1). Results are bitwise identical for any count: forces
  /// are computed in parallel into per-contact slots and summed serially in list order.
  int threads = 1;
  /// Neighbour skin as a fraction of the smallest contact radius (> 0). Larger: fewer list
  /// rebuilds, more candidate pairs per step. 0.5 suits settling and flowing packings.
  double skin = 0.5;
  /// Instability: an overlap larger than this fraction of the smaller contact radius of the pair
  /// (or of the sphere, against a wall). Hertz theory is meant for overlaps of a few percent;
  /// beyond half the radius the contact is meaningless and the step is far too large.
  double max_overlap_fraction = 0.5;
  /// Instability: kinetic energy above this factor times the energy budget (initial kinetic
  /// energy + the work done by gravity on the bodies since t = 0, sum m g . (x - x0), when
  /// positive + 2 M v_w^2 for the fastest surface speed v_w of a wall or fixed particle met in a
  /// contact + a floor of 0.5 M (0.01 m/s)^2; M = total mass of the bodies that are not fixed).
  double kinetic_energy_factor = 10.0;
  /// Interval at which observers' on_check, the rest condition, the energy check and progress
  /// run, s (> 0).
  double check_interval = 1e-3;
  /// Stop condition: stop once every body has been at rest for this long, s (0 = never stop early).
  /// At rest: |v| < rest_speed and |omega| * bounding radius < rest_speed.
  double rest_time = 0.0;
  /// Speed below which a body counts as at rest, m/s (> 0).
  double rest_speed = 1e-3;
  /// run() keeps every saved state in RunResult::trajectory; false keeps only the frame list
  /// empty (observers still see every save), for long runs streamed to disk.
  bool record_trajectory = true;
  /// run() rethrows InstabilityError (true) or returns with Summary::termination == unstable and
  /// the trajectory up to the failure (false). System::step() always throws.
  bool throw_on_instability = true;
  /// Called at every check interval and at the end; may be empty.
  std::function<void(const Progress&)> progress;
  /// Extra forces from outside the engine (e.g. a test harness' own physics), called at every
  /// force evaluation, after all of the engine's forces (body forces, contacts, walls, rolling
  /// constraints) and before the integrator uses them, with the time t (s) of the state. It may
  /// add to state.bodies.force (N, world) and state.bodies.torque (N m, world, about the centre of
  /// mass) and should change nothing else. Empty (default): not called, no cost. Not part of the
  /// deck: a run with it is not reproducible from the deck alone. The runaway check
  /// (kinetic_energy_factor) does not count the work these forces do: raise the factor when they
  /// feed energy in (a push), not when they only take it out (drag, damping).
  std::function<void(double t, State& state)> external_forces;

  /// True when the options are usable; otherwise false with the reason in *error (if not null).
  bool IsValid(std::string* error) const;
};

enum class Termination {
  not_run,         ///< sentinel: run() was not called
  completed,       ///< reached the duration
  stop_condition,  ///< the rest condition or an observer stopped it
  unstable,        ///< an InstabilityError ended it
};

/// How the time step was chosen.
enum class TimeStepSource { not_set, options, deck_fixed, deck_rayleigh_fraction };

/// What happened in a run: a plain record, fields start at sentinels.
struct Summary {
  Termination termination = Termination::not_run;
  std::string message = "run was not called";  ///< why it ended (stop reason, instability text)

  long bodies = -1;   ///< number of bodies
  long spheres = -1;  ///< number of spheres
  long steps = 0;     ///< steps taken
  double simulated_time = 0.0;  ///< s
  double wall_time = 0.0;       ///< s, the stepping loop only
  double build_time = 0.0;      ///< s, building the system (placement, mass properties)
  long contacts_processed = 0;  ///< sphere-sphere and sphere-wall contact evaluations, all steps
  double contacts_per_second = 0.0;       ///< contacts_processed / wall_time
  double sphere_steps_per_second = 0.0;   ///< spheres * steps / wall_time
  long neighbour_rebuilds = 0;  ///< Verlet list rebuilds

  double time_step = -1.0;       ///< s, used
  TimeStepSource time_step_source = TimeStepSource::not_set;
  double time_step_given = -1.0; ///< as given: s (fixed) or a fraction of T_R
  double rayleigh_time = -1.0;   ///< s, at the smallest radius present over particle materials
  double hertz_time = -1.0;      ///< s, shortest Hertz contact duration at the expected impact speed
  double expected_impact_speed = -1.0;  ///< m/s, used for hertz_time (see build.cpp)

  double max_overlap_fraction = 0.0;  ///< largest overlap seen / smaller contact radius
  long max_overlap_body = -1;         ///< id of a body in that contact
  double max_overlap_time = -1.0;     ///< s

  std::vector<std::string> warnings;  ///< e.g. time step above 40 % of T_R; factory not filled

  /// One line: termination, steps, simulated and wall time, speed.
  std::string BriefReport() const;
  /// Everything above, one item per line.
  std::string FullReport() const;
};

std::string to_string(Termination t);
std::string to_string(TimeStepSource s);

/// A system of rigid multi-sphere bodies built from a deck, stepped in time.
class System {
 public:
  /// Build from a deck (materials, physics, particle types, geometries, particles, factories,
  /// simulation settings). Throws std::invalid_argument when options are invalid or the contact
  /// chains/walls reject the deck, BuildError when the deck cannot become a system.
  System(const io::Deck& deck, const Options& options = {});
  System(System&&) noexcept;
  System& operator=(System&&) noexcept;
  ~System();

  /// Advance one time step. Throws InstabilityError when the state becomes unstable.
  void step();

  double time() const;       ///< s
  long step_count() const;   ///< steps taken
  double time_step() const;  ///< s
  double duration() const;   ///< s, the run's duration (options or deck)
  double save_interval() const;  ///< s

  /// The whole state, read-only (structure of arrays; body index == particle id).
  const State& state() const;
  std::size_t body_count() const;
  std::size_t sphere_count() const;
  /// Per-body accessors (body index b == particle id).
  long id(std::size_t b) const;
  const std::string& type_name(std::size_t b) const;
  Vec3 position(std::size_t b) const;          ///< centre of mass, m
  Quat orientation(std::size_t b) const;       ///< template frame -> world
  Vec3 velocity(std::size_t b) const;          ///< m/s
  Vec3 angular_velocity(std::size_t b) const;  ///< rad/s, world

  /// Kinetic energy, translational plus rotational, J, of the bodies that are not fixed.
  double kinetic_energy() const;
  /// Total world angular momentum about the origin, kg m^2/s (spin + orbital), of the bodies that
  /// are not fixed.
  Vec3 angular_momentum() const;
  /// Active contacts in the last force evaluation (sphere-sphere + sphere-wall).
  long contact_count() const;

  /// The current state as a trajectory frame (id order).
  Frame frame() const;
  /// Shapes of all bodies, id order (what Trajectory::shapes holds).
  std::vector<BodyShape> shapes() const;
  /// Particle type names in deck order.
  const std::vector<std::string>& type_names() const;
  /// The deck the system was built from.
  const io::Deck& deck() const;
  /// The walls at the current time.
  const Walls& walls() const;
  /// Build information and counters so far (time step choice, warnings, speed counters).
  const Summary& summary() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

struct RunResult {
  Trajectory trajectory;
  Summary summary;
};

/// Build a System from the deck and step it to the duration (or until the stop condition),
/// sampling at the save times into the trajectory and calling the observers (not owned, may be
/// empty). Throws as System's constructor, and InstabilityError unless
/// options.throw_on_instability is false.
RunResult run(const io::Deck& deck, const Options& options = {},
              std::vector<Observer*> observers = {});

}  // namespace demcal::refsolver
