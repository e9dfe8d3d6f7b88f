// Runs the demcal binary as a user would, capturing exit code, stdout and stderr.
#pragma once

#include <string>

namespace demcal::test {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
};

/// Run `DEMCAL_BINARY args` through the shell (args are passed as written: quote paths yourself).
CommandResult run_demcal(const std::string& args);

/// A fresh empty folder under the system temp dir, unique per call.
std::string fresh_temp_dir(const std::string& tag);

std::string slurp(const std::string& path);

}  // namespace demcal::test
