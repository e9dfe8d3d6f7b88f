// demcal convert DECK --to xml|json -o OUT
#include <filesystem>
#include <memory>

#include <fmt/core.h>

#include "command.hpp"
#include "common.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/deck_json.hpp"
#include "demcal/io/deck_xml.hpp"

namespace demcal::cli {

void add_convert(CLI::App& app) {
  struct Args {
    std::string deck, to, out;
    bool force = false;
  };
  auto args = std::make_shared<Args>();
  app.description(
      "Rewrite a deck: --to xml writes it normalised (SI values with their unit spelled out, canonical\n"
      "order, every default explicit where the format needs it); --to json exports every field as JSON\n"
      "(SI, no units) for Python or MATLAB scripts. The output is written atomically; the input deck is\n"
      "never overwritten unless --force is given.");
  app.add_option("deck", args->deck, "Deck file to read")->required();
  app.add_option("--to", args->to, "Output format")->required()->check(CLI::IsMember({"xml", "json"}));
  app.add_option("-o,--output", args->out, "Output file")->required();
  app.add_flag("--force", args->force, "Allow overwriting the input deck itself");
  app.callback([args] {
    const auto deck = load_deck(args->deck);
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!args->force && fs::exists(args->out) && fs::equivalent(args->out, args->deck, ec))
      throw UsageError(fmt::format("{} is the input deck; give another -o or --force", args->out));
    if (args->to == "json") {
      io::write_file_atomic(args->out, io::deck_to_json(deck));
    } else {
      const auto dir = fs::absolute(args->out).parent_path().string();
      io::write_file_atomic(args->out, io::write_deck_string(deck, {dir}));
    }
    fmt::print(stderr, "wrote {}\n", args->out);
  });
}

}  // namespace demcal::cli
