// demcal convert DECK --to xml|json|liggghts -o OUT
#include <filesystem>
#include <memory>

#include <fmt/core.h>

#include "command.hpp"
#include "common.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/deck_json.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/liggghts_export.hpp"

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
      "(SI, no units) for Python or MATLAB scripts; --to liggghts writes a LIGGGHTS 3.8 input into the\n"
      "folder OUT (main.in plus STL files; run it with `liggghts -in main.in` there; what has no exact\n"
      "twin is printed as a warning and written as a comment; docs/liggghts.md). The output is written\n"
      "atomically; the input deck is never overwritten unless --force is given.");
  app.add_option("deck", args->deck, "Deck file to read")->required();
  app.add_option("--to", args->to, "Output format")->required()->check(CLI::IsMember({"xml", "json", "liggghts"}));
  app.add_option("-o,--output", args->out, "Output file (--to liggghts: output folder)")->required();
  app.add_flag("--force", args->force, "Allow overwriting the input deck itself");
  app.callback([args] {
    if (args->to == "liggghts") check_output_folder(args->out, "-o");
    else check_output_file(args->out, "-o");
    const auto deck = load_deck(args->deck);
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!args->force && fs::exists(args->out) && fs::equivalent(args->out, args->deck, ec))
      throw UsageError(fmt::format("{} is the input deck; give another -o or --force", args->out));
    if (args->to == "liggghts") {
      const io::LiggghtsExport ex = io::export_liggghts(deck);
      io::write_liggghts(ex, args->out);
      for (const auto& w : ex.warnings) fmt::print(stderr, "warning: {}\n", w);
      fmt::print(stderr, "wrote {} ({} files); run: cd {} && liggghts -in {}\n",
                 (fs::path(args->out) / ex.main_file).string(), ex.files.size(), args->out, ex.main_file);
      return;
    }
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
