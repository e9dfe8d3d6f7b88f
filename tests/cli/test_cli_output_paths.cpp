// An output the command could not write is refused before any work, exit 2, naming the option and
// the path: a sweep or a diagnosis does not run its simulations only to lose them at the end.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.hpp"

using demcal::test::run_demcal;
namespace fs = std::filesystem;

TEST_CASE("every command refuses an output it could not write, before any work, exit 2", "[cli]") {
  const std::string src = std::string(DEMCAL_SOURCE_DIR) + "/samples/";
  const std::string deck = "\"" + src + "kung-pao/deck.xml\"";
  const std::string dir = demcal::test::fresh_temp_dir("output-paths");
  const std::string afile = dir + "/afile", adir = dir + "/adir";
  std::ofstream(afile) << "not a folder\n";
  fs::create_directory(adir);
  const std::string drop = "drop --deck " + deck + " --particle Peanut --surface PMMA --repeats 1";
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"sweep " + drop + " --param interaction:Peanut:PMMA:restitution --values 0.1:0.5:0.2 --target 20mm --plot " +
           adir,
       "--plot " + adir + ": is a folder, expected a file to write"},
      {"solve " + drop + " --param interaction:Peanut:PMMA:restitution --bounds 0.1:0.6 --target 20mm --plot " +
           afile + "/x.svg",
       "--plot " + afile + "/x.svg: " + afile + " is a file, not a folder"},
      {"test " + drop + " --vtk " + afile, "--vtk " + afile + ": is a file, expected a folder (created if missing)"},
      {"simulate " + deck + " --duration '0.01 s' -o " + afile,
       "-o " + afile + ": is a file, expected a folder (created if missing)"},
      {"convert " + deck + " --to liggghts -o " + afile,
       "-o " + afile + ": is a file, expected a folder (created if missing)"},
      {"convert " + deck + " --to xml -o " + adir, "-o " + adir + ": is a folder, expected a file to write"},
      {"doe box-behnken --factor A=0:1 --factor B=0:1 --factor C=0:1 -o " + dir + "/none/x.csv",
       "-o " + dir + "/none/x.csv: the folder " + dir + "/none does not exist"},
      {"fit \"" + src + "diagnosis/air-drag/recording.csv\" --x 1 --y 2 --plot " + adir,
       "--plot " + adir + ": is a folder, expected a file to write"},
      {"diagnose \"" + src + "diagnosis/air-drag/experiment.xml\" --effect air-drag -o " + afile,
       "-o " + afile + ": is a file, expected a folder (created if missing)"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const auto r = run_demcal(c.args);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err == "demcal: " + c.message + "\n");
    CHECK(r.out.empty());  // no table of simulations that ran anyway
  }
  CHECK(demcal::test::slurp(afile) == "not a folder\n");
  CHECK(fs::is_empty(adir));
  fs::remove_all(dir);
}
