// The table of subcommands: a new subcommand is a new cmd_*.cpp file and one row here.
#include "command.hpp"

namespace demcal::cli {

void add_check(CLI::App&);
void add_convert(CLI::App&);

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"check", "Validate a deck and summarise materials, interactions, particle types and time step", add_check},
      {"convert", "Rewrite a deck as normalised XML or export it as JSON", add_convert},
  };
  return table;
}

}  // namespace demcal::cli
