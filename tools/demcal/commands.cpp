// The table of subcommands: a new subcommand is a new cmd_*.cpp file and one row here. Listed in
// the order a user needs them: the calibration first, then its pieces, then deck tools.
#include "command.hpp"

namespace demcal::cli {

void add_check(CLI::App&);
void add_convert(CLI::App&);
void add_simulate(CLI::App&);
void add_bench(CLI::App&);
void add_fit(CLI::App&);
void add_test(CLI::App&);
void add_doe(CLI::App&);
void add_rsm(CLI::App&);
void add_sweep(CLI::App&);
void add_solve(CLI::App&);
void add_calibrate(CLI::App&);
void add_diagnose(CLI::App&);

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"calibrate", "Run a calibration campaign: stages, designs, surfaces; calibrated deck, results.json, report.html", add_calibrate},
      {"diagnose", "Find where a lab recording and the simulation differ, name the missing physics, fit it, write the deck", add_diagnose},
      {"test", "Run a virtual lab test (sliding, rolling, drop, repose) and print the measurement", add_test},
      {"sweep", "Sweep one parameter through a virtual test, fit a curve, read the parameter off at the lab value", add_sweep},
      {"solve", "Find the parameter value whose simulated measurement equals the lab value (direct inverse)", add_solve},
      {"fit", "Fit a curve through two CSV columns (a sweep) and evaluate it at a lab value or invert it", add_fit},
      {"doe", "Write a design of experiments (Box-Behnken, CCD, Plackett-Burman, factorial, LHS) as CSV", add_doe},
      {"rsm", "Fit a response surface with its ANOVA table to a design's results; optimise it", add_rsm},
      {"check", "Validate a deck and summarise materials, interactions, particle types and time step", add_check},
      {"convert", "Rewrite a deck as normalised XML, or export it as JSON or as a LIGGGHTS input", add_convert},
      {"simulate", "Run a deck with the reference solver: particles.csv and ParaView files", add_simulate},
      {"bench", "Time the reference solver on the benchmark scene (spheres settling in a box)", add_bench},
  };
  return table;
}

}  // namespace demcal::cli
