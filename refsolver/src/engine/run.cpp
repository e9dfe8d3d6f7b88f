// run(): build, then step to the duration, sampling at the save times and checking at the check
// interval (observers, rest condition, progress). Save k happens at the step nearest
// k * save_interval; the final state is always saved.
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "demcal/refsolver/solver.hpp"

namespace demcal::refsolver {

RunResult run(const io::Deck& deck, const Options& options, std::vector<Observer*> observers) {
  RunResult result;
  System system(deck, options);
  result.trajectory.type_names = system.type_names();
  result.trajectory.shapes = system.shapes();
  const double dt = system.time_step();
  const long total = std::max(1L, std::lround(system.duration() / dt));
  const double save = system.save_interval();
  const long check_every = std::max(1L, std::lround(options.check_interval / dt));
  long save_index = 1;
  // Save k at the step nearest k * save (save <= 0: only the first and the final state).
  auto save_step = [&](long k) { return std::lround(k * save / dt); };
  long last_saved = -1;
  auto sample = [&] {
    if (last_saved == system.step_count()) return;
    last_saved = system.step_count();
    if (options.record_trajectory) result.trajectory.frames.push_back(system.frame());
    for (auto* o : observers) o->on_sample(system.time(), system);
  };
  for (auto* o : observers) o->on_start(system);
  sample();

  Summary& summary = result.summary;
  summary.termination = Termination::completed;
  summary.message = "reached the duration";
  const auto t0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  double rest_since = -1.0;  // s; -1 = not at rest
  try {
    while (system.step_count() < total) {
      system.step();
      const long n = system.step_count();
      while (save > 0 && save_step(save_index) <= n) {
        if (save_step(save_index) == n) sample();
        ++save_index;
      }
      if (n % check_every != 0) continue;
      const double t = system.time();
      if (options.progress) options.progress({t, system.duration(), n, wall()});
      bool stop = false;
      const char* reason = nullptr;
      for (auto* o : observers)
        if (o->on_check(t, system, &reason)) stop = true;
      if (stop) {
        summary.termination = Termination::stop_condition;
        summary.message = reason ? reason : "an observer stopped the run";
        break;
      }
      if (options.rest_time > 0) {
        const State& s = system.state();
        bool rest = true;
        for (std::size_t b = 0; b < s.body_count() && rest; ++b)
          rest = s.body_constants.fixed[b] ||  // fixed particles may move with their geometry
                 (s.bodies.velocity[b].norm() < options.rest_speed &&
                 s.bodies.angular_velocity[b].norm() * s.body_constants.bounding_radius[b] <
                     options.rest_speed);
        if (!rest) {
          rest_since = -1.0;
        } else if (rest_since < 0) {
          rest_since = t;
        } else if (t - rest_since >= options.rest_time - 0.5 * dt) {
          summary.termination = Termination::stop_condition;
          summary.message = fmt::format("all bodies at rest (speed < {:.3g} m/s) for {:.6g} s",
                                        options.rest_speed, t - rest_since);
          break;
        }
      }
    }
  } catch (const InstabilityError& e) {
    if (options.throw_on_instability) throw;
    summary.termination = Termination::unstable;
    summary.message = e.what();
  }
  sample();
  const double wt = wall();
  // Counters from the system, then this run's outcome.
  const Summary& built = system.summary();
  const Termination term = summary.termination;
  const std::string message = summary.message;
  summary = built;
  summary.termination = term;
  summary.message = message;
  summary.steps = system.step_count();
  summary.simulated_time = system.time();
  summary.wall_time = wt;
  if (wt > 0) {
    summary.contacts_per_second = static_cast<double>(summary.contacts_processed) / wt;
    summary.sphere_steps_per_second =
        static_cast<double>(system.sphere_count()) * static_cast<double>(summary.steps) / wt;
  }
  if (options.progress) options.progress({system.time(), system.duration(), summary.steps, wt});
  for (auto* o : observers) o->on_finish(system, summary);
  return result;
}

}  // namespace demcal::refsolver
