// The demcal command's plumbing: subcommands register themselves in one table (commands.cpp), each
// a thin layer that parses options with CLI11, calls one public library function and prints the
// result as text or JSON. Errors travel as exceptions and become exit codes in main():
//   0 success, 1 internal failure, 2 bad input (io::InputError, UsageError), 3 unstable simulation.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace demcal::cli {

/// Bad command-line use or an input the user must fix (exit code 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// For an unsigned option such as --seed: CLI11 would read "-1" as 2^64 - 1, silently.
inline CLI::Validator whole_number() {
  return CLI::Validator(
      [](std::string& s) {
        return s.empty() || s.find_first_not_of("0123456789") != std::string::npos ? "expected a whole number >= 0, got " + s
                                                                                     : std::string();
      },
      "N>=0");
}

/// A subcommand: `add` declares its options on `app` and sets app's callback to do the work.
struct Command {
  const char* name;
  const char* summary;
  void (*add)(CLI::App& app);
  /// A command line that runs as written from the repository's top folder, shown at the end of
  /// the command's --help (tests/cli/test_cli_check_convert.cpp runs the cheap ones).
  const char* example;
};

/// Every subcommand, in the order --help lists them (defined in commands.cpp).
const std::vector<Command>& commands();

}  // namespace demcal::cli
