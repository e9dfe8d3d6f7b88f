// Every command's --help ends with an example a user can copy; the cheap ones are run here as
// written (from the repository's top folder, their outputs moved to a temporary folder).
#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"

using demcal::test::run_demcal;

namespace {

/// The commands `demcal --help` lists.
std::vector<std::string> command_names() {
  const auto r = run_demcal("--help");
  std::vector<std::string> names;
  std::istringstream in(r.out.substr(r.out.find("Subcommands:")));
  std::string line;
  const std::regex row(R"(^  ([a-z]+) {2,}.*)");
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_match(line, m, row)) names.push_back(m[1]);
  return names;
}

}  // namespace

TEST_CASE("every command's --help ends with an example that runs as written", "[cli]") {
  const std::vector<std::string> names = command_names();
  REQUIRE(names.size() == 12);
  const std::string dir = demcal::test::fresh_temp_dir("examples");
  const std::string marker = "Example (from the repository's top folder):\n  demcal ";
  for (const std::string& name : names) {
    INFO(name);
    const auto help = run_demcal(name + " --help");
    REQUIRE(help.exit_code == 0);
    const auto at = help.out.find(marker + name + " ");
    const auto bare = help.out.find(marker + name + "\n");
    REQUIRE((at != std::string::npos || bare != std::string::npos));
    // The minutes-long ones (a first-look calibration, a diagnosis, the benchmark) are run elsewhere.
    if (name == "calibrate" || name == "diagnose" || name == "bench") continue;
    std::string example = help.out.substr(at + marker.size());
    example = example.substr(0, example.find('\n'));
    // Sample paths from the source tree; what it writes, into the temporary folder.
    std::istringstream words(example);
    std::string args, word, previous;
    while (words >> word) {
      if (word.rfind("samples/", 0) == 0) word = std::string(DEMCAL_SOURCE_DIR) + "/" + word;
      else if (previous == "-o" || previous == "--plot") word = dir + "/" + word;
      args += word + " ";
      previous = word;
    }
    const auto r = run_demcal(args);
    INFO(args << "\n" << r.err);
    CHECK(r.exit_code == 0);
    CHECK_FALSE((r.out.empty() && r.err.empty()));  // it said what it did (convert says it on stderr)
  }
  std::filesystem::remove_all(dir);
}
