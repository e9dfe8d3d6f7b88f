// Options::IsValid and the Summary's reports.
#include <cmath>

#include <fmt/format.h>

#include "demcal/refsolver/solver.hpp"

namespace demcal::refsolver {

namespace {
bool fail(std::string* error, std::string text) {
  if (error) *error = std::move(text);
  return false;
}
bool non_negative(double v) { return std::isfinite(v) && v >= 0; }
bool positive(double v) { return std::isfinite(v) && v > 0; }
}  // namespace

bool Options::IsValid(std::string* error) const {
  if (!non_negative(duration)) return fail(error, fmt::format("duration must be >= 0 s (0 = the deck's), got {}", duration));
  if (!non_negative(time_step)) return fail(error, fmt::format("time_step must be >= 0 s (0 = the deck's), got {}", time_step));
  if (!non_negative(save_interval)) return fail(error, fmt::format("save_interval must be >= 0 s (0 = the deck's), got {}", save_interval));
  if (threads < 1 || threads > 256) return fail(error, fmt::format("threads must be in 1..256, got {}", threads));
  if (!positive(skin) || skin > 10) return fail(error, fmt::format("skin must be in (0, 10] (fraction of the smallest radius), got {}", skin));
  if (!positive(max_overlap_fraction) || max_overlap_fraction > 2) return fail(error, fmt::format("max_overlap_fraction must be in (0, 2], got {}", max_overlap_fraction));
  if (!(std::isfinite(kinetic_energy_factor) && kinetic_energy_factor >= 1)) return fail(error, fmt::format("kinetic_energy_factor must be >= 1, got {}", kinetic_energy_factor));
  if (!positive(check_interval)) return fail(error, fmt::format("check_interval must be > 0 s, got {}", check_interval));
  if (!non_negative(rest_time)) return fail(error, fmt::format("rest_time must be >= 0 s (0 = off), got {}", rest_time));
  if (!positive(rest_speed)) return fail(error, fmt::format("rest_speed must be > 0 m/s, got {}", rest_speed));
  if (rest_time > 0 && rest_time < check_interval) return fail(error, fmt::format("rest_time {} s is shorter than check_interval {} s", rest_time, check_interval));
  return true;
}

std::string to_string(Termination t) {
  switch (t) {
    case Termination::not_run: return "not run";
    case Termination::completed: return "completed";
    case Termination::stop_condition: return "stop condition";
    case Termination::unstable: return "unstable";
  }
  return "?";
}

std::string to_string(TimeStepSource s) {
  switch (s) {
    case TimeStepSource::not_set: return "not set";
    case TimeStepSource::options: return "options override";
    case TimeStepSource::deck_fixed: return "deck, fixed";
    case TimeStepSource::deck_rayleigh_fraction: return "deck, fraction of the Rayleigh time";
  }
  return "?";
}

std::string Summary::BriefReport() const {
  return fmt::format("{}: {} steps, {:.6g} s simulated in {:.3g} s wall ({:.3g} sphere-steps/s), {}",
                     to_string(termination), steps, simulated_time, wall_time,
                     sphere_steps_per_second, message);
}

std::string Summary::FullReport() const {
  std::string s;
  s += fmt::format("Termination          {}\n", to_string(termination));
  s += fmt::format("Message              {}\n", message);
  s += fmt::format("Bodies / spheres     {} / {}\n", bodies, spheres);
  s += fmt::format("Steps                {}\n", steps);
  s += fmt::format("Simulated time       {:.6g} s\n", simulated_time);
  s += fmt::format("Build time           {:.3g} s\n", build_time);
  s += fmt::format("Wall time            {:.3g} s\n", wall_time);
  s += fmt::format("Contacts processed   {} ({:.3g} /s)\n", contacts_processed, contacts_per_second);
  s += fmt::format("Sphere-steps/s       {:.3g}\n", sphere_steps_per_second);
  s += fmt::format("Neighbour rebuilds   {}\n", neighbour_rebuilds);
  s += fmt::format("Time step            {:.6g} s ({}; given {:.6g})\n", time_step, to_string(time_step_source), time_step_given);
  s += fmt::format("Rayleigh time        {:.6g} s{}\n", rayleigh_time, rayleigh_time > 0 && time_step > 0 ? fmt::format(" (step = {:.1f} %)", 100 * time_step / rayleigh_time) : "");
  s += fmt::format("Hertz time           {:.6g} s at {:.4g} m/s\n", hertz_time, expected_impact_speed);
  s += fmt::format("Largest overlap      {:.4g} of the radius (body {}, t = {:.6g} s)\n", max_overlap_fraction, max_overlap_body, max_overlap_time);
  for (const auto& w : warnings) s += fmt::format("Warning              {}\n", w);
  return s;
}

}  // namespace demcal::refsolver
