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
      {"calibrate", "Run a calibration campaign: stages, designs, surfaces; calibrated deck, results.json, report.html", add_calibrate,
       "demcal calibrate samples/kung-pao/campaign.xml --preset first-look -o kung-pao-calibration"},
      {"diagnose", "Find where a lab recording and the simulation differ, name the missing physics, fit it, write the deck", add_diagnose,
       "demcal diagnose samples/diagnosis/air-drag/experiment.xml -o air-drag-diagnosis"},
      {"test", "Run a virtual lab test (sliding, rolling, drop, repose) and print the measurement", add_test,
       "demcal test drop --deck samples/kung-pao/deck.xml --particle Chicken --surface PMMA --setup drop_height=300mm --repeats 20"},
      {"sweep", "Sweep one parameter through a virtual test, fit a curve, read the parameter off at the lab value", add_sweep,
       "demcal sweep sliding --deck samples/kung-pao/deck.xml --particle Chicken --surface PMMA --param interaction:Chicken:PMMA:static_friction --values 0.2:0.4:0.05 --target 18.6deg --repeats 10 --plot sweep.svg"},
      {"solve", "Find the parameter value whose simulated measurement equals the lab value (direct inverse)", add_solve,
       "demcal solve drop --deck samples/kung-pao/deck.xml --particle Chicken --surface PMMA --param interaction:Chicken:PMMA:restitution --bounds 0.3:0.7 --target 50.5mm --repeats 200"},
      {"fit", "Fit a curve through two CSV columns (a sweep) and evaluate it at a lab value or invert it", add_fit,
       "demcal fit samples/diagnosis/air-drag/recording.csv --x t --y z --model quadratic --at 0.2"},
      {"doe", "Write a design of experiments (Box-Behnken, CCD, Plackett-Burman, factorial, LHS) as CSV", add_doe,
       "demcal doe box-behnken --factor jkr:Chicken:Peanut:surface_energy=0:2 --factor jkr:Chicken:Scallion:surface_energy=0:2 --factor jkr:Peanut:Scallion:surface_energy=0:2 -o design.csv"},
      {"rsm", "Fit a response surface with its ANOVA table to a design's results; optimise it", add_rsm,
       "demcal rsm samples/kung-pao/table7-box-behnken.csv --factors X1,X2,X3 --response error --order 2"},
      {"check", "Validate a deck and summarise materials, interactions, particle types and time step", add_check,
       "demcal check samples/kung-pao/deck.xml --parameters"},
      {"convert", "Rewrite a deck as normalised XML, or export it as JSON or as a LIGGGHTS input", add_convert,
       "demcal convert samples/kung-pao/deck.xml --to liggghts -o kung-pao-liggghts"},
      {"simulate", "Run a deck with the reference solver: particles.csv and ParaView files", add_simulate,
       "demcal simulate samples/verification/drop.xml -o drop-run"},
      {"bench", "Time the reference solver on the benchmark scene (spheres settling in a box)", add_bench,
       "demcal bench"},
  };
  return table;
}

}  // namespace demcal::cli
