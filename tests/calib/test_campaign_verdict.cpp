// A validation row's verdict weighs the miss against the tolerance and against how well the
// repeats pin the simulated mean down (judge_comparison): a mean known only to +- 6 deg can neither
// pass nor fail a 1 deg tolerance unless it misses by more than both.
#include <catch2/catch.hpp>

#include <cmath>

#include "demcal/calib/campaign.hpp"

using demcal::calib::ComparisonRow;
using demcal::calib::judge_comparison;
using V = ComparisonRow::Verdict;

TEST_CASE("validation verdict: a precise mean passes or fails on the tolerance alone", "[campaign][verdict]") {
  CHECK(judge_comparison(0.4, 0.0, 0.5) == V::pass);
  CHECK(judge_comparison(0.5, 0.0, 0.5) == V::pass);  // on the edge counts as within, as before
  CHECK(judge_comparison(0.6, 0.0, 0.5) == V::fail);
  // An uncertainty up to the tolerance still decides.
  CHECK(judge_comparison(0.4, 0.5, 0.5) == V::pass);
  CHECK(judge_comparison(0.6, 0.5, 0.5) == V::fail);
  CHECK(judge_comparison(NAN, 0.0, 0.5) == V::fail);  // nothing measured
}

TEST_CASE("validation verdict: an imprecise mean is undecided unless it misses by more than tolerance + uncertainty",
          "[campaign][verdict]") {
  CHECK(judge_comparison(0.0, 2.0, 1.0) == V::undecided);  // dead on, but known to +- 2
  CHECK(judge_comparison(2.9, 2.0, 1.0) == V::undecided);  // the interval still reaches the band
  CHECK(judge_comparison(3.1, 2.0, 1.0) == V::fail);
  // Session 9's board validations (deg; uncertainty = 1.96 standard errors of 10 repeats):
  // chicken on a chicken board 50.76 (SE 2.98) against 51.00, tolerance 1;
  CHECK(judge_comparison(std::abs(50.76 - 51.00), 1.96 * 2.98, 1.0) == V::undecided);
  // chicken on a peanut board, the way not kept: 26.23 (SE 5.06) against 41.60.
  CHECK(judge_comparison(std::abs(26.23 - 41.60), 1.96 * 5.06, 1.0) == V::fail);
}

TEST_CASE("validation verdict: names", "[campaign][verdict]") {
  ComparisonRow r;
  CHECK(std::string(r.verdict_name()) == "report only");
  r.verdict = V::undecided;
  CHECK(std::string(r.verdict_name()) == "undecided");
  r.verdict = V::fail;
  CHECK(std::string(r.verdict_name()) == "fail");
}
