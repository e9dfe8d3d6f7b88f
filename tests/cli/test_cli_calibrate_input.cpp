// `demcal calibrate` on input that is not a campaign: each refused with exit 2, a message naming
// the file and what was wrong, and nothing written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.hpp"

using demcal::test::fresh_temp_dir;
using demcal::test::run_demcal;
namespace fs = std::filesystem;

namespace {

const std::string kCampaign = std::string(DEMCAL_TEST_DATA_DIR) + "/campaign-run/drop-campaign.xml";

}  // namespace

TEST_CASE("demcal calibrate: an empty --preset is refused, not read as no preset", "[cli][calibrate]") {
  // A script's --preset "$P" with P unset would otherwise start the whole campaign.
  const std::string dir = fresh_temp_dir("calibrate-empty-preset") + "/out";
  const auto r = run_demcal("calibrate " + kCampaign + " --preset '' -o " + dir);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--preset") != std::string::npos);
  CHECK(r.err.find("a preset name, not an empty one") != std::string::npos);
  CHECK_FALSE(fs::exists(dir));
}

TEST_CASE("demcal calibrate: a folder given as the campaign or its lab file is named as one",
          "[cli][calibrate]") {
  const std::string tmp = fresh_temp_dir("calibrate-folder-input");
  fs::create_directory(tmp + "/campaign.xml");
  const auto folder = run_demcal("calibrate " + tmp + "/campaign.xml -o " + tmp + "/out");
  CHECK(folder.exit_code == 2);
  CHECK(folder.err.find("campaign.xml") != std::string::npos);
  CHECK(folder.err.find("Is a directory") != std::string::npos);
  CHECK_FALSE(fs::exists(tmp + "/out"));

  // The drop campaign with its lab href pointing at a folder.
  std::ifstream in(kCampaign);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("<lab href=\"");
  REQUIRE(at != std::string::npos);
  const auto end = text.find('"', at + 11);
  text.replace(at + 11, end - (at + 11), tmp + "/lab-folder.xml");
  const auto deck_at = text.find("<deck href=\"");
  REQUIRE(deck_at != std::string::npos);
  const auto deck_end = text.find('"', deck_at + 12);
  const std::string deck = text.substr(deck_at + 12, deck_end - (deck_at + 12));
  text.replace(deck_at + 12, deck_end - (deck_at + 12),
               (fs::path(kCampaign).parent_path() / deck).lexically_normal().string());
  fs::create_directory(tmp + "/lab-folder.xml");
  std::ofstream(tmp + "/lab-as-folder.xml") << text;
  const auto lab = run_demcal("calibrate " + tmp + "/lab-as-folder.xml -o " + tmp + "/out2");
  CHECK(lab.exit_code == 2);
  CHECK(lab.err.find("lab-folder.xml") != std::string::npos);
  CHECK(lab.err.find("Is a directory") != std::string::npos);
  CHECK_FALSE(fs::exists(tmp + "/out2"));
}
