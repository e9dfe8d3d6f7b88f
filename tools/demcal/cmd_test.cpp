// demcal test KIND --deck D --particle P --surface S [--blend "A:0.6,B:0.4"] [--setup NAME=VALUE ...]
//   [--set PATH=VALUE ...] [--repeats N] [--seed S] [--jobs N] [--json] [--vtk DIR]
#include <memory>
#include <stdexcept>

#include <fmt/core.h>

#include "command.hpp"
#include "common.hpp"
#include "progress.hpp"
#include "test_args.hpp"

namespace demcal::cli {

void add_test(CLI::App& app) {
  auto args = std::make_shared<TestArgs>();
  app.description(
      "Run a virtual lab test (the seed paper's bench tests) on the deck's materials, interactions,\n"
      "physics and particle types: the test builds its own scene (the deck's geometry, particles and\n"
      "factories are ignored), runs it on the bundled engine and measures it as the lab does. Repeats\n"
      "draw orientation and size with seeds S, S+1, ...; prints the mean, its spread and every\n"
      "repeat's value (--json: the same as JSON). A repeat that fails (unstable, nothing measured)\n"
      "is reported, not fatal; exit code 1 when every repeat failed, 2 for a bad spec.\n" +
      setup_help());
  add_test_args(app, *args);
  app.add_option("--vtk", args->vtk, "Write ParaView files of every repeat to DIR/repeat_K/");
  app.callback([args] {
    check_output_folder(args->vtk, "--vtk");
    const io::Deck deck = load_test_deck(*args);
    const calib::TestSpec spec = test_spec(*args);
    calib::TestOptions options = test_options(*args);
    JobProgressBar bar(args->kind);
    options.progress = [&bar](const calib::JobProgress& p) { bar.update(p); };
    const calib::Measurement m = calib::run_virtual_test(deck, spec, options);
    bar.finish();
    print_result(args->json ? m.json() : m.text());
    if (m.repeats_ok == 0)
      throw std::runtime_error(fmt::format("every repeat of the {} test failed", m.kind));
  });
}

}  // namespace demcal::cli
