// demcal check DECK [--json] [--parameters]
#include <memory>

#include <fmt/format.h>

#include "command.hpp"
#include "common.hpp"
#include "demcal/calib/deck_summary.hpp"
#include "demcal/calib/param_path.hpp"

namespace demcal::cli {

void add_check(CLI::App& app) {
  struct Args {
    std::string deck;
    bool json = false, parameters = false;
  };
  auto args = std::make_shared<Args>();
  app.description(
      "Validate a deck and summarise it: materials (Poisson, G, E, density, Rayleigh time), the table of\n"
      "interactions of every material pair (missing pairs flagged), each particle type's mass [g], volume\n"
      "[mm3], principal inertia [kg m2], equivalent-sphere diameter [mm] and sphericity, the recommended\n"
      "time step (20 % of the smallest Rayleigh time, as EDEM advises) and the particle count of each\n"
      "factory. Errors (file:line: element[@attribute]: found X, expected Y) exit with code 2.");
  app.add_option("deck", args->deck, "Deck file (EDEM-style XML, demcal-deck format)")->required();
  app.add_flag("--json", args->json, "Print the summary as JSON (SI units) instead of text");
  app.add_flag("--parameters", args->parameters,
               "List every parameter path of the deck, one a line, with its value (SI), for --set, --param and "
               "campaign files");
  app.callback([args] {
    io::Diagnostics warnings;
    const auto deck = load_deck(args->deck, &warnings);
    if (args->parameters) {
      std::string text;
      for (const std::string& path : calib::list_parameters(deck))
        text += fmt::format("{} = {:.6g}\n", path, calib::get_parameter(deck, path));
      print_result(text);
      return;
    }
    auto summary = calib::summarize_deck(deck, args->deck);
    summary.diagnostics = warnings;
    print_result(args->json ? summary.json() : summary.text());
    if (summary.missing_interactions > 0) throw UsageError("the deck lacks needed interactions");
  });
}

}  // namespace demcal::cli
