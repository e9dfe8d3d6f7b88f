// demcal: calibrate DEM material parameters. See `demcal --help`.
#include <cstdio>
#include <string>
#include <exception>

#include <fmt/core.h>

#include "command.hpp"
#include "demcal/io/diagnostics.hpp"
#include "exit_codes.hpp"

int main(int argc, char** argv) {
  using namespace demcal;
  CLI::App app{
      "demcal: calibrate discrete element (DEM) material parameters from lab tests.\n"
      "Decks are EDEM-style XML (materials, interactions, physics, particle types); values take units\n"
      "(\"1.19 MPa\", \"300 mm\", \"18.6 deg\") and are SI when none is written.",
      "demcal"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "demcal 0.1.0");
  app.footer("Exit codes: 0 success; 1 no result (a calibration stage failed that nothing later replaced,\n"
             "every repeat of a test failed, a curve could not be fitted) or an internal error; 2 bad\n"
             "input (deck, lab, campaign, experiment or option: named); 3 unstable simulation.\n"
             "Run `demcal <command> --help` for the options of a command.");
  for (const auto& c : cli::commands()) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    c.add(*sub);
    // `demcal --help` lists one line per command; a command's long text belongs to its own --help.
    const std::string text = sub->get_description();
    if (text != c.summary) sub->description(c.summary);
    sub->footer((text != c.summary ? text + "\n" : std::string()) + "Example (from the repository's top folder):\n  " +
                c.example);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0 in CLI11.
    const int code = app.exit(e);
    return code == 0 ? 0 : cli::exit_bad_input;
  } catch (const io::InputError& e) {
    std::fputs(e.diagnostics.format().c_str(), stderr);
    fmt::print(stderr, "demcal: {} error(s); nothing written\n", e.diagnostics.error_count());
    return cli::exit_bad_input;
  } catch (const cli::UsageError& e) {
    fmt::print(stderr, "demcal: {}\n", e.what());
    return cli::exit_bad_input;
  } catch (const std::exception& e) {
    const int code = cli::exit_code_for(e);
    fmt::print(stderr, "demcal: {}\n", e.what());
    return code;
  }
  return 0;
}
