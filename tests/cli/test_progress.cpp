// The progress display of the demcal command, as a log (not a terminal) receives it.
#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

#include "progress.hpp"

namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
  return s;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST_CASE("progress in a log: a line a second at most, and a stage's second batch shows from its start", "[cli][progress]") {
  std::FILE* log = std::tmpfile();
  REQUIRE(log);
  demcal::cli::JobProgressBar bar("stage 70/71 validation-scallion-pile", true, log);
  using demcal::calib::JobProgress;
  // The first batch: 10 piles over 1360 s, reported every 20 s; one line per report, the last too.
  for (int k = 1; k <= 10; ++k) bar.update(JobProgress{k, 0, 10, 136.0 * k, 136.0 * (10 - k)});
  std::string s = contents(log);
  CHECK(lines(s) == 10);
  CHECK(s.find("stage 70/71 validation-scallion-pile: 1/10 done, 136.0 s elapsed, 1224.0 s left\n") == 0);
  // The second round: its clock starts at 0 again. Each report shows, not only those past 1360 s.
  for (int k = 1; k <= 5; ++k) bar.update(JobProgress{k, 0, 30, 40.0 * k, 40.0 * (30 - k)});
  s = contents(log);
  CHECK(lines(s) == 15);
  CHECK(s.find("1/30 done, 40.0 s elapsed") != std::string::npos);
  CHECK(s.find("5/30 done, 200.0 s elapsed") != std::string::npos);
  // Faster than one a second: one line for the second, then the next second's.
  bar.update(JobProgress{6, 1, 30, 200.5, 1000.0});
  bar.update(JobProgress{7, 1, 30, 201.1, 1000.0});
  s = contents(log);
  CHECK(lines(s) == 16);
  CHECK(s.find("7/30 done, 1 failed, 201.1 s elapsed") != std::string::npos);
  std::fclose(log);
}
