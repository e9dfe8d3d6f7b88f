// The campaign file: the Kung Pao sample loads and validates against its deck and lab, its stages
// say what the paper did, presets thin it as documented, and each file of the broken corpus gives
// exactly one error, on the line and with the words asserted here.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <numbers>
#include <string>
#include <vector>

#include "demcal/calib/campaign_file.hpp"

using namespace demcal;
using calib::CampaignFile;
using calib::CampaignStage;
using calib::StageMethod;

namespace {

const std::string kSample = std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/campaign.xml";
const std::string kBroken = std::string(DEMCAL_TEST_DATA_DIR) + "/campaigns/broken/";
constexpr double kDeg = std::numbers::pi / 180.0;

const calib::CampaignLoadResult& sample() {
  static const calib::CampaignLoadResult r = calib::load_campaign(kSample);
  return r;
}

const CampaignStage& stage(const CampaignFile& c, const std::string& name) {
  const CampaignStage* s = c.stage(name);
  REQUIRE(s != nullptr);
  return *s;
}

std::size_t stage_index(const CampaignFile& c, const std::string& name) {
  const CampaignStage* s = &stage(c, name);
  return static_cast<std::size_t>(s - c.stages.data());
}

}  // namespace

TEST_CASE("the Kung Pao campaign loads and validates against its deck and lab", "[campaign]") {
  const auto& r = sample();
  INFO(r.diagnostics.format());
  REQUIRE(r.campaign);
  REQUIRE(r.deck);
  REQUIRE(r.lab);
  CHECK(r.diagnostics.items.empty());  // not even a warning
  const CampaignFile& c = *r.campaign;
  // 9 static friction + 9 rolling friction + 9 restitution + 3 surface energies + ascent, design,
  // optimum, a second pass of rolling friction and restitution on PMMA and on the six pairs'
  // cluster boards, a third pass of the cluster boards' rolling, the peanut's rolling friction
  // from its pile, the board validations
  // (PMMA sliding, PMMA rolling and drop, cluster-board sliding, cluster-board rolling and drop)
  // and the pile validations (the chicken's and scallion's apart: their cheaper piles run until
  // they decide).
  CHECK(c.stages.size() == 71);
  CHECK(stage(c, "validation-boards-sliding").measurements.size() == 9);
  CHECK(stage(c, "validation-boards").measurements.size() == 15);
  CHECK(c.defaults.repeats == 10);
  CHECK(c.deck_path == std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/deck.xml");

  // Every measurement reference selects exactly one lab measurement.
  for (const auto& s : c.stages)
    for (const auto& m : s.measurements) {
      INFO(s.name << ": " << m.text());
      CHECK(calib::match_lab_measurements(*r.lab, m).size() == 1);
    }
}

TEST_CASE("the sample's stages are the paper's procedure", "[campaign]") {
  const CampaignFile& c = *sample().campaign;

  // 3.2: mu from 0.1 to 0.5 in steps of 0.05 (9 values), quadratic mu(theta), 10 repeats.
  const auto& sf = stage(c, "sf-chicken-pmma");
  CHECK(sf.method == StageMethod::sweep);
  CHECK(sf.repeats == 10);
  REQUIRE(sf.parameter);
  CHECK(sf.parameter->path == "interaction:Chicken:PMMA:static_friction");
  REQUIRE(sf.parameter->values.size() == 9);
  for (std::size_t i = 0; i < 9; ++i) CHECK(sf.parameter->values[i] == Approx(0.1 + 0.05 * i).margin(1e-12));
  CHECK(sf.parameter->values.back() == 0.5);  // TO exactly as written, not 0.1 + 8 x 0.05
  REQUIRE(sf.fit.model);
  CHECK(*sf.fit.model == calib::CurveModel::quadratic);
  CHECK(sf.fit.x == calib::FitSpec::Abscissa::measurement);

  // Cross pairs measured both ways; static friction by the closed form, rolling by cross-check.
  const auto& cp = stage(c, "sf-chicken-peanut");
  CHECK(cp.method == StageMethod::pick_closer);
  CHECK(cp.closer == calib::CloserRule::closed_form);
  REQUIRE(cp.measurements.size() == 2);
  CHECK(cp.measurements[0].text() == "sliding Chicken on Peanut");
  CHECK(cp.measurements[1].text() == "sliding Peanut on Chicken");
  CHECK(stage(c, "rf-peanut-scallion").closer == calib::CloserRule::cross_check);
  CHECK(*stage(c, "rf-chicken-pmma").fit.model == calib::CurveModel::exponential);

  // 4.1: surface energy; the peanut's 0 .. 1.0 by 0.1 (above it a peanut fill plugs the funnel),
  // 3 piles per point; the scallion's 0 .. 0.6 by 0.1, 8 piles (its pile levels off above, where a
  // line over 0 .. 2.0 read 3 deg too high).
  const auto& scallion = stage(c, "jkr-scallion");
  REQUIRE(scallion.parameter->values.size() == 7);
  CHECK(scallion.parameter->values.back() == Approx(0.6));
  CHECK(scallion.repeats == 8);
  const auto& peanut = stage(c, "jkr-peanut");
  REQUIRE(peanut.parameter->values.size() == 11);
  CHECK(peanut.parameter->values[1] == Approx(0.1));
  CHECK(peanut.parameter->values.back() == Approx(1.0));
  const auto& jkr = stage(c, "jkr-chicken");
  CHECK(jkr.repeats == 20);  // 2 s a chicken pile: 20 piles know a value's mean to about 1.5 deg
  REQUIRE(jkr.fit.model);  // a line: the piles scatter too much for more
  CHECK(*jkr.fit.model == calib::CurveModel::linear);
  // Dice arch over the outlet at every energy now and then: every value has a plug or two.
  CHECK(!jkr.fit.complete_points);
  CHECK(stage(c, "jkr-scallion").fit.complete_points);  // there plugs come with the cohesion
  CHECK(stage(c, "validation-chicken-pile").max_repeats == 500);
  REQUIRE(jkr.parameter->values.size() == 11);
  CHECK(jkr.parameter->values.front() == 0.0);
  CHECK(jkr.parameter->values[1] == Approx(0.3));
  CHECK(jkr.parameter->values.back() == Approx(3.0));
  CHECK(jkr.parameter->unit_dimension == io::Dimension::surface_energy);

  // 4.2, Table 5: three factors; step k of X3 is 0.2 + 0.4 k J/m2.
  const auto& ascent = stage(c, "ascent");
  CHECK(ascent.method == StageMethod::steepest_ascent);
  REQUIRE(ascent.factors.size() == 3);
  CHECK(ascent.factors[2].start->value == Approx(0.2));
  CHECK(ascent.factors[2].step->value == Approx(0.4));
  CHECK(ascent.steps == 5);
  CHECK(ascent.stop == calib::AscentStop::first_rise);
  CHECK(ascent.response == calib::Response::relative_error);

  // 4.3, Tables 6-7: 12 edge runs + 5 centre points, ranges from the ascent; Table 9: 5 candidates.
  const auto& bbd = stage(c, "bbd");
  CHECK(bbd.method == StageMethod::box_behnken);
  CHECK(bbd.centre_points == 5);
  CHECK(bbd.repeats == 3);  // a mixture pile scatters by 4-7 deg: one pile per run left the surface not significant
  CHECK(bbd.model == calib::SurfaceModel::quadratic);
  for (const auto& f : bbd.factors) CHECK(f.from_stage == "ascent");
  const auto& opt = stage(c, "optimum");
  CHECK(opt.surface_stage == "bbd");
  CHECK(opt.solutions == 5);
  CHECK(opt.repeats == 10);

  // The mixture pile: its lab value and set-up become the virtual test.
  const auto& lab = *sample().lab;
  const io::LabMeasurement* mix = calib::find_lab_measurement(lab, ascent.measurements[0]);
  REQUIRE(mix);
  CHECK(mix->value == Approx(29.96 * kDeg).epsilon(1e-12));
  const calib::TestSpec spec = calib::test_spec(*mix);
  CHECK(spec.kind == "repose");
  CHECK(spec.particle.empty());
  REQUIRE(spec.blend.size() == 3);
  CHECK(spec.blend[0].type == "Chicken");
  CHECK(spec.blend[0].mass_fraction == 0.5);
  CHECK(spec.surface == "PMMA");
  CHECK(spec.funnel == "Steel304");  // the lab's funnel is simulated, not the rig's guess
  CHECK(spec.setup.at("mass") == Approx(0.25));
  CHECK(spec.setup.at("lift_speed") == Approx(0.02));

  const auto& v = stage(c, "validation");
  CHECK(v.measurements.size() == 2);  // the mixture and peanut piles; chicken's and scallion's apart
  CHECK(v.max_repeats == 60);  // the peanut pile's cap, should it be undecided (3 minutes a pile)
  // The mixture pile scatters by 6 deg: 60 piles left it undecided, 140 decide it.
  CHECK(v.measurements.at(0).blend.size() == 3);
  CHECK(v.measurements.at(0).max_repeats == 160);
  CHECK_FALSE(v.measurements.at(1).max_repeats);
  CHECK(stage(c, "validation-scallion-pile").max_repeats == 80);
  REQUIRE(v.tolerance);
  CHECK_FALSE(v.tolerance->relative);  // the issue's 1 deg on every angle of repose
  CHECK(v.tolerance->value == Approx(1.0 * std::numbers::pi / 180.0));
}

TEST_CASE("the quick preset caps repeats and thins sweeps, keeping both ends", "[campaign]") {
  const CampaignFile& c = *sample().campaign;
  const CampaignFile q = calib::apply_preset(c, "quick");
  REQUIRE(q.stages.size() == c.stages.size());
  CHECK(stage(q, "sf-chicken-pmma").repeats == 2);
  CHECK(stage(q, "jkr-chicken").repeats == 2);  // min(20, 2)
  CHECK(stage(q, "bbd").repeats == 2);          // min(3, 2)
  CHECK(stage(q, "bbd").centre_points == 2);
  CHECK(stage(q, "optimum").solutions == 2);
  // 9 values -> indices 0, 2, 4, 6, 8.
  const auto& sf = stage(q, "sf-chicken-pmma").parameter->values;
  REQUIRE(sf.size() == 5);
  CHECK(sf[0] == Approx(0.1));
  CHECK(sf[1] == Approx(0.2));
  CHECK(sf[4] == 0.5);
  // 10 values 0.02 .. 0.38 -> indices round(9 i / 4) = 0, 2, 5, 7, 9 (halves round up).
  const auto& rf = stage(q, "rf-chicken-pmma").parameter->values;
  REQUIRE(rf.size() == 5);
  CHECK(rf[1] == Approx(0.10));
  CHECK(rf[2] == Approx(0.22));
  CHECK(rf[3] == Approx(0.30));
  CHECK(rf[4] == Approx(0.38));
  // The original is untouched, and an unknown preset is an error that lists the known ones.
  CHECK(stage(c, "sf-chicken-pmma").parameter->values.size() == 9);
  CHECK_THROWS_WITH(calib::apply_preset(c, "fast"), Catch::Contains("presets: quick"));
}

TEST_CASE("thin_values keeps evenly spaced indices and both ends", "[campaign]") {
  std::vector<double> v;
  for (int i = 0; i < 21; ++i) v.push_back(i);
  CHECK(calib::thin_values(v, 5) == std::vector<double>{0, 5, 10, 15, 20});
  CHECK(calib::thin_values(v, 2) == std::vector<double>{0, 20});
  CHECK(calib::thin_values(v, 21) == v);
  CHECK(calib::thin_values(v, 40) == v);
  // 21 -> 4: i 20 / 3 = 0, 6.67, 13.33, 20 -> 0, 7, 13, 20.
  CHECK(calib::thin_values(v, 4) == std::vector<double>{0, 7, 13, 20});
  CHECK(calib::minimum_sweep_points({}) == 5);
  calib::FitSpec quad;
  quad.model = calib::CurveModel::quadratic;
  CHECK(calib::minimum_sweep_points(quad) == 4);
}

TEST_CASE("units of a sweep: one unit after STEP applies to all three, SI inside", "[campaign]") {
  const std::string text = R"(<campaign format="demcal-campaign" version="1">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <stage name="a" method="sweep">
    <parameter path="jkr:Chicken:Chicken:surface_energy" values="200:2000:200 mJ/m2"/>
    <measurement kind="repose" particle="Chicken"/>
  </stage>
  <stage name="b" method="solve" tolerance="0.3 deg" max-evaluations="8">
    <parameter path="interaction:Chicken:PMMA:static_friction" min="0.1" max="0.9"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
  </stage>
</campaign>)";
  const auto r = calib::read_campaign_string(text, "/some/dir/c.xml");
  INFO(r.diagnostics.format());
  REQUIRE(r.campaign);
  CHECK(r.campaign->deck_path == "/some/dir/deck.xml");
  const auto& a = r.campaign->stages[0].parameter->values;
  REQUIRE(a.size() == 10);
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i] == Approx(0.2 * (i + 1)).epsilon(1e-12));
  const auto& b = r.campaign->stages[1];
  REQUIRE(b.tolerance);
  CHECK_FALSE(b.tolerance->relative);
  CHECK(b.tolerance->value == Approx(0.3 * kDeg));
  CHECK(b.max_evaluations == 8);
  CHECK(b.parameter->min->value == 0.1);
  CHECK_FALSE(b.parameter->min->unit_dimension);
  CHECK(b.repeats == 10);  // no <defaults>: the documented default
}

TEST_CASE("an unknown attribute or element is a warning, not an error", "[campaign]") {
  const std::string text = R"(<campaign format="demcal-campaign" version="1" colour="red">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <stage name="a" method="validate">
    <measurement kind="repose" particle="Chicken"/>
    <picture href="pile.png"/>
  </stage>
</campaign>)";
  const auto r = calib::read_campaign_string(text, "w.xml");
  REQUIRE(r.campaign);
  REQUIRE(r.diagnostics.items.size() == 2);
  CHECK(r.diagnostics.items[0].format() ==
        "warning: w.xml:1: campaign@colour: found an unknown attribute (ignored), expected one of format, version, name");
  CHECK(r.diagnostics.items[1].format() ==
        "warning: w.xml:6: picture: found an unknown element <picture> in <stage> (ignored), expected one of <set, measurement>");
}

TEST_CASE("each broken campaign gives one error, on its line", "[campaign]") {
  struct Case {
    const char* file;
    const char* message;  // after "PATH:"; {dir} stands for the corpus folder
  };
  const Case cases[] = {
      {"ambiguous-measurement",
       "8: measurement: found 4 measurements sliding Chicken in ../../../../samples/kung-pao/lab.xml (lines 73, 76, 79, 82), expected exactly one: add surface or funnel"},
      {"bad-fit-points", "9: fit@points: found 'successful', expected one of all, complete"},
      {"bad-fit-trend", "9: fit@trend: found 'rising', expected a trend with x=\"parameter\" only (the response curve)"},
      {"bad-grid",
       "7: parameter@values: found '0.1:0.5:0.03', expected FROM:TO:STEP with FROM < TO and STEP > 0 dividing TO - FROM, e.g. '0.1:0.5:0.05'"},
      {"closed-form-rolling",
       "6: stage@rule: found the closed-form rule with a rolling measurement, expected rule=\"cross-check\" (only sliding, mu = tan(angle), and drop, e = sqrt(h/H), have a closed form)"},
      {"duplicate-stage",
       "11: stage@name: found 'sf', expected a stage name not used before"},
      {"later-stage-reference",
       "6: stage@surface: found 'bbd', expected the name of an earlier box-behnken or ccd stage"},
      {"low-above-high",
       "7: factor@high: found '0.4 J/m2', expected a value above low '0.8 J/m2'"},
      {"malformed",
       "6: document: found malformed XML (XML_ERROR_MISMATCHED_ELEMENT, XMLElement name=stage), expected well-formed XML"},
      {"empty",
       "1: document: found an empty file, expected an XML document with a <campaign format=\"demcal-campaign\"> root element"},
      {"truncated",
       "8: document: found the end of the file before </campaign>, expected a complete document (the file looks truncated)"},
      {"set-calibrated-parameter",
       "7: set@path: found 'interaction:Chicken:PMMA:static_friction', which the stage calibrates, expected a <set> of another parameter (the stage sets this one to each value it tries)"},
      {"set-calibrated-parameter-swapped",
       "7: set@path: found 'interaction:PMMA:Chicken:static_friction', which the stage calibrates, expected a <set> of another parameter (the stage sets this one to each value it tries)"},
      {"other-method-child-attribute",
       "8: parameter@values: found an attribute the <parameter> of a solve stage does not take, expected one of path, min, max"},
      {"empty-preset-name", "6: preset@name: found an empty name, expected a name for --preset, e.g. 'quick'"},
      {"tiny-time-step",
       "6: defaults@time-step-fraction: found '1e-7 %', expected a fraction of the Rayleigh time from 1 % to 100 % (EDEM's usual 20 %)"},
      {"huge-grid", "7: parameter@values: found '0:1e10:1' (1e+10 points), expected at most 1000 points"},
      {"seed-too-large", "6: stage@seed: found '4000000000', expected an integer from 0 to 1000000000"},
      {"too-few-evaluations", "6: stage@max-evaluations: found '2', expected an integer >= 3"},
      {"unknown-kind", "8: measurement@kind: found 'bounce', expected sliding, rolling, drop or repose"},
      {"mixed-dimension-tolerance",
       "6: stage@tolerance: found '1 deg', expected a relative tolerance ('5 %') for readings of different dimensions"},
      {"compromise-one-measurement",
       "6: stage: found a compromise stage with 1 <measurement>, expected two or more <measurement>, the tests the parameter moves (e.g. a roll and a pile)"},
      {"compromise-without-tolerance",
       "9: measurement@tolerance: found a test without a tolerance, expected a tolerance on the <measurement> or on its stage (a compromise counts each test's miss in it)"},
      {"compromise-paper-way-fit",
       "10: fit@x: found 'measurement', expected x=\"parameter\" in a compromise stage (it weighs each test's reading at one parameter value)"},
      {"compromise-same-lab-measurement",
       "9: measurement: found the lab measurement of line 196 of ../../../../samples/kung-pao/lab.xml again (as repose Peanut on PMMA (funnel Steel304)), expected different lab measurements: a compromise stage weighs its tests against each other"},
      {"measurement-repeats-in-sweep",
       "8: measurement@repeats: found '100', expected repeats of a measurement in compromise stages only (elsewhere the stage's repeats)"},
      {"preset-skips-source",
       "6: preset@stages: found 'bbd' without 'asc', expected every stage that 'bbd' builds on (add 'asc')"},
      {"missing-deck-file",
       "4: deck@href: found 'no-such-deck.xml' ({dir}no-such-deck.xml does not exist), expected the path of the deck file, relative to the campaign file's folder"},
      {"no-lab-measurement",
       "8: measurement: found no sliding Chicken on Steel304 in ../../../../samples/kung-pao/lab.xml, expected a measurement of the lab file, e.g. sliding Chicken on PMMA, sliding Chicken on Chicken, sliding Chicken on Peanut, sliding Chicken on Scallion"},
      {"other-method-attribute",
       "6: stage@centre-points: found an attribute sweep stages do not take, expected one of name, method, repeats, seed, note, engine, mpi"},
      {"out-of-range",
       "7: parameter@values: found '0.5:1.5:0.1' (value 1.1), expected a finite value > 0 and <= 1 (interaction:Chicken:PMMA:restitution)"},
      {"pick-closer-one-measurement",
       "6: stage: found a pick-closer stage with 1 <measurement>, expected two <measurement>, the alternatives (e.g. A on a B board and B on an A board)"},
      {"preset-too-few-points",
       "6: preset@points: found '3', which leaves stage 'sf' 3 points, expected at least 4 points (the fewest its fit can use)"},
      {"surface-not-a-design",
       "11: stage@surface: found 'sf' (a sweep stage), expected the name of an earlier box-behnken or ccd stage"},
      {"too-few-points",
       "7: parameter@values: found '0.1:0.3:0.1' (3 points), expected at least 4 points for the fit"},
      {"unknown-method",
       "6: stage@method: found 'sweeep', expected sweep, solve, pick-closer, compromise, steepest-ascent, box-behnken, ccd, optimize or validate"},
      {"unknown-path",
       "7: parameter@path: found 'interaction:Chicken:Beef:static_friction', expected a parameter of the deck (no interaction between 'Chicken' and 'Beef'); e.g. interaction:Chicken:Chicken:static_friction, interaction:Chicken:Peanut:static_friction, interaction:Chicken:Scallion:static_friction"},
      {"unknown-stage-reference",
       "13: factor@from: found 'ascnet', expected the name of an earlier steepest-ascent stage"},
      {"way-of-not-a-pick",
       "11: stage@way-of: found 'sf' (a sweep stage), expected the name of an earlier pick-closer stage"},
      {"wrong-unit",
       "7: parameter@values: found '0.2:2.0:0.2 mm' (a length), expected a surface energy (J/m2, mJ/m2, N/m, mN/m; a bare number is J/m2) for jkr:Chicken:Chicken:surface_energy"},
      {"wrong-version",
       "3: campaign@version: found '2', expected '1'"},

  };
  // Every file of the corpus has its row here.
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(kBroken)) files += e.path().extension() == ".xml";
  CHECK(files == std::size(cases));
  for (const Case& c : cases) {
    const std::string path = kBroken + c.file + ".xml";
    std::string message = c.message;
    if (const auto at = message.find("{dir}"); at != std::string::npos) message.replace(at, 5, kBroken);
    const auto r = calib::load_campaign(path);
    INFO(r.diagnostics.format());
    CHECK_FALSE(r.campaign);
    CHECK(r.diagnostics.warning_count() == 0);  // one mistake, one message
    REQUIRE(r.diagnostics.error_count() == 1);
    for (const auto& d : r.diagnostics.items)
      if (d.severity == io::Severity::error) CHECK(d.format() == path + ":" + message);
  }
}

namespace {

/// Read campaign text and validate it against the sample deck and lab: every diagnostic.
io::Diagnostics check_text(const std::string& stages) {
  const std::string text = "<campaign format=\"demcal-campaign\" version=\"1\">\n"
                           "  <deck href=\"deck.xml\"/>\n"
                           "  <lab href=\"lab.xml\"/>\n" +
                           stages + "</campaign>\n";
  const auto r = calib::read_campaign_string(text, "t.xml");
  io::Diagnostics d = r.diagnostics;
  if (r.campaign) d.append(calib::validate_campaign(*r.campaign, *sample().deck, *sample().lab));
  return d;
}

}  // namespace

TEST_CASE("a rotatable CCD's axial points must be valid values too", "[campaign]") {
  const std::string ccd = R"(  <stage name="c" method="ccd" alpha="ALPHA">
    <factor path="interaction:Chicken:PMMA:static_friction" low="0.05" high="0.5"/>
    <factor path="interaction:Chicken:PMMA:rolling_friction" low="0.02" high="0.2"/>
    <measurement kind="rolling" particle="Chicken" surface="PMMA"/>
  </stage>
)";
  auto with = [&](const char* alpha) {
    std::string s = ccd;
    s.replace(s.find("ALPHA"), 5, alpha);
    return check_text(s);
  };
  // Two factors: alpha = (2^2)^(1/4) = sqrt 2; the low axial point of the first factor is
  // 0.275 - sqrt(2) 0.225 = -0.0432, a negative friction. The second: 0.11 - sqrt(2) 0.09 = -0.017.
  const io::Diagnostics d = with("rotatable");
  INFO(d.format());
  REQUIRE(d.error_count() == 2);
  const double axial = 0.275 - std::sqrt(2.0) * 0.225;
  CHECK(d.items[0].line == 5);
  CHECK(d.items[0].attribute == "low");
  CHECK(d.items[0].found == "an axial point at " + io::format_number(axial) + " (alpha " +
                                io::format_number(std::pow(4.0, 0.25)) + ")");
  CHECK(d.items[1].line == 6);
  // Face-centred and inscribed designs stay inside low .. high.
  CHECK(with("face").items.empty());
  CHECK(with("inscribed").items.empty());
  CHECK(with("spherical").format() ==
        "t.xml:4: stage@alpha: found 'spherical', expected one of rotatable, face, inscribed\n");
}

TEST_CASE("every step of a steepest-ascent path must be a valid value", "[campaign]") {
  auto path = [](int steps) {
    return check_text("  <stage name=\"a\" method=\"steepest-ascent\" steps=\"" + std::to_string(steps) + R"(">
    <factor path="interaction:Chicken:PMMA:restitution" start="0.2" step="0.2"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
  </stage>
)");
  };
  CHECK(path(5).items.empty());  // 0.2, 0.4, 0.6, 0.8, 1.0: e <= 1 holds
  const io::Diagnostics d = path(6);  // step 6 sets e = 1.2
  REQUIRE(d.error_count() == 1);
  CHECK(d.items[0].format() ==
        "t.xml:5: factor@step: found '0.2' (step 6 of the path sets 1.2), expected a finite value > 0 "
        "and <= 1 (interaction:Chicken:PMMA:restitution)");
}

TEST_CASE("stage settings are checked like parameters; an unrelated pair is a warning", "[campaign]") {
  const io::Diagnostics d = check_text(R"(  <stage name="s" method="sweep">
    <set path="interaction:Chicken:PMMA:rolling_friction" value="0.3 deg"/>
    <parameter path="interaction:Peanut:PMMA:static_friction" values="0.1:0.5:0.05"/>
    <measurement kind="sliding" particle="Chicken" surface="PMMA"/>
  </stage>
)");
  REQUIRE(d.items.size() == 2);
  CHECK(d.items[0].format() ==
        "t.xml:5: set@value: found '0.3 deg' (an angle), expected a number without unit, as "
        "interaction:Chicken:PMMA:rolling_friction is dimensionless");
  CHECK(d.items[1].severity == io::Severity::warning);
  CHECK(d.items[1].line == 6);
  CHECK_THAT(d.items[1].found, Catch::Contains("does not bring into contact"));
}

TEST_CASE("the example of docs/campaign-format.md reads and validates", "[campaign]") {
  std::ifstream in(std::string(DEMCAL_SOURCE_DIR) + "/docs/campaign-format.md");
  REQUIRE(in);
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto begin = doc.find("```xml\n");
  REQUIRE(begin != std::string::npos);
  const auto end = doc.find("```", begin + 7);
  const std::string xml = doc.substr(begin + 7, end - begin - 7);
  const auto r = calib::read_campaign_string(xml, std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/example.xml");
  INFO(r.diagnostics.format());
  REQUIRE(r.campaign);
  CHECK(r.diagnostics.items.empty());
  const io::Diagnostics v = calib::validate_campaign(*r.campaign, *sample().deck, *sample().lab);
  INFO(v.format());
  CHECK(v.items.empty());

  const CampaignFile& c = *r.campaign;
  // One stage per method.
  std::set<StageMethod> methods;
  for (const auto& s : c.stages) methods.insert(s.method);
  CHECK(methods.size() == 9);
  const auto& rf = stage(c, "rf-peanut");
  REQUIRE(rf.measurements.size() == 2);
  CHECK(rf.measurements[0].repeats == 1000);
  CHECK_FALSE(rf.measurements[1].repeats);  // the stage's 10
  CHECK(rf.measurements[0].tolerance->relative);
  CHECK(rf.measurements[1].tolerance->value == Approx(1 * kDeg));
  CHECK(rf.fit.x == calib::FitSpec::Abscissa::parameter);  // a compromise's default
  const CampaignFile quick = calib::apply_preset(c, "quick");
  CHECK(stage(quick, "rf-peanut").measurements[0].repeats == 2);  // capped as the stage's
  REQUIRE(c.defaults.time_step_fraction);
  CHECK(*c.defaults.time_step_fraction == Approx(0.2));
  const auto& solve = stage(c, "e-chicken-pmma");
  CHECK(solve.tolerance->value == Approx(0.5e-3));
  CHECK(solve.max_evaluations == 10);
  CHECK(solve.parameter->max->value == 0.9);
  const auto& ccd = stage(c, "ccd-peanut");
  CHECK(ccd.alpha == calib::CcdAlpha::face_centred);
  CHECK(ccd.response == calib::Response::value);
  CHECK(ccd.centre_points == 6);  // the CCD default
  REQUIRE(ccd.settings.size() == 1);
  CHECK(ccd.settings[0].value.value == 0.15);
  CHECK(stage(c, "bbd").centre_points == 5);
  CHECK(stage(c, "bbd").engine == "liggghts");
  CHECK(stage(c, "bbd").mpi_ranks == 2);
  CHECK(stage(c, "ascent").engine == "bundled");
  CHECK(stage(c, "ascent").mpi_ranks == 1);
  const auto& val = stage(c, "validation");
  CHECK(val.measurements[1].tolerance->value == Approx(0.5 * kDeg));
  CHECK(calib::apply_preset(c, "quick").stages[3].steps == 4);  // ascent: min(5, 4)
  CHECK(stage(calib::apply_preset(c, "quick"), "bbd").repeats == 1);  // min(1, 2): a cap never raises
}

TEST_CASE("a preset may run a subset of the stages, never one without what it builds on", "[campaign]") {
  const CampaignFile& c = *sample().campaign;
  const CampaignFile first = calib::apply_preset(c, "first-look");
  REQUIRE(first.stages.size() == 17);
  CHECK(first.stages.front().name == "sf-chicken-pmma");
  CHECK(first.stages.back().name == "validation-pmma");
  CHECK(first.stages[0].repeats == 10);
  CHECK(first.stages[0].parameter->values.size() == 5);
  // No repeats cap: the cheap PMMA rolling and drop stages keep their own hundreds of repeats,
  // and their second pass is a root search on the simulation.
  CHECK(stage(first, "rf-chicken-pmma").repeats == 400);
  CHECK(stage(first, "rf-chicken-pmma").fit.x == calib::FitSpec::Abscissa::parameter);
  CHECK(stage(first, "rf-chicken-pmma-2").method == StageMethod::solve);
  CHECK(stage(first, "e-scallion-pmma-2").repeats == 1000);
  CHECK(stage(first, "validation-pmma").repeats == 1000);
  // Every board test of every pair with its validations, no pile.
  const CampaignFile boards = calib::apply_preset(c, "boards");
  CHECK(boards.stages.size() == 61);
  // Static friction on the boards solved again on 200 slides, a cross pair in the way kept.
  CHECK(stage(boards, "sf-chicken-chicken-2").repeats == 200);
  CHECK(stage(boards, "sf-peanut-scallion-2").way_of == "sf-peanut-scallion");
  CHECK(stage(boards, "rf-chicken-peanut-3").way_of == "rf-chicken-peanut");
  CHECK(stage(boards, "e-peanut-scallion-2").repeats == 1500);
  // The second pass on the cluster boards: a root search on the simulation, 200 rolling repeats.
  CHECK(stage(boards, "rf-peanut-scallion-2").method == StageMethod::solve);
  CHECK(stage(boards, "rf-peanut-scallion-2").repeats == 200);
  CHECK(stage(boards, "validation-boards").repeats == 1000);
  CHECK(stage(boards, "validation-boards-sliding").max_repeats == 500);
  // The quick preset's 2 repeats cap the extension too.
  CHECK(stage(calib::apply_preset(c, "quick"), "validation-boards-sliding").max_repeats == 2);
  // The third pass solves the boards' rolling again, after the second pass's restitutions.
  CHECK(stage(boards, "rf-scallion-scallion-3").method == StageMethod::solve);
  CHECK(stage_index(boards, "rf-scallion-scallion-3") > stage_index(boards, "e-scallion-scallion-2"));
  for (const auto& s : boards.stages)
    for (const auto& m : s.measurements) CHECK(m.kind != io::LabKind::repose);
  CHECK(boards.stages.back().name == "validation-boards");
  // Every lab test on a deck and nothing calibrated (run with --deck): exactly the validation
  // stages, with their own repeats and sets, and together they measure every lab measurement.
  const CampaignFile checks = calib::apply_preset(c, "validations");
  std::size_t validate_stages = 0, measured = 0;
  for (const auto& s : c.stages) validate_stages += s.method == StageMethod::validate;
  CHECK(checks.stages.size() == validate_stages);
  for (const auto& s : checks.stages) {
    CHECK(s.method == StageMethod::validate);
    measured += s.measurements.size();
  }
  CHECK(measured == sample().lab->measurements.size());
  CHECK(stage(checks, "validation-chicken-pile").max_repeats == 500);
  CHECK(stage(checks, "validation").measurements.at(0).max_repeats == 160);
  // A preset's repeats cap a measurement's max-repeats as they cap the stage's.
  CHECK(stage(calib::apply_preset(c, "quick"), "validation").measurements.at(0).max_repeats == 2);
  CHECK(stage(checks, "validation-boards-sliding").settings.size() == stage(c, "validation-boards-sliding").settings.size());
  // The sliding stages measure a body that cannot roll (their own <set>, not the deck's value).
  REQUIRE(first.stages[0].settings.size() == 1);
  CHECK(first.stages[0].settings[0].path == "interaction:Chicken:PMMA:rolling_friction");

  const std::string head = R"(<campaign format="demcal-campaign" version="1"><deck href="d.xml"/><lab href="l.xml"/>)";
  const std::string stages = R"(
<stage name="path" method="steepest-ascent" steps="3">
  <factor path="jkr:Chicken:Peanut:surface_energy" start="0.2" step="0.2"/>
  <measurement kind="repose" particle="Chicken" surface="PMMA"/>
</stage>
<stage name="bbd" method="box-behnken">
  <factor path="a:b:c:d" low="0" high="1"/><factor path="a:b:c:e" low="0" high="1"/><factor path="a:b:c:f" low="0" high="1"/>
  <measurement kind="repose" particle="Chicken" surface="PMMA"/>
</stage></campaign>)";
  const auto unknown = calib::read_campaign_string(head + "\n<preset name=\"p\" stages=\"path nope\"/>" + stages, "c.xml");
  CHECK_FALSE(unknown.campaign);
  CHECK_THAT(unknown.diagnostics.format(), Catch::Contains("c.xml:2: preset@stages: found 'nope', expected the name of a stage"));
  const auto fine = calib::read_campaign_string(head + "\n<preset name=\"p\" stages=\"path\"/>" + stages, "c.xml");
  INFO(fine.diagnostics.format());
  CHECK(fine.campaign);
}

TEST_CASE("a stage's engine and MPI ranks: the stage's, else the defaults'; ranks only for LIGGGHTS", "[campaign]") {
  const std::string validate = R"(method="validate"><measurement kind="sliding" particle="Chicken" surface="PMMA"/></stage>
)";
  auto read = [&](const std::string& defaults, const std::vector<std::string>& stage_attributes) {
    std::string text = "<campaign format=\"demcal-campaign\" version=\"1\">\n  <deck href=\"deck.xml\"/>\n"
                       "  <lab href=\"lab.xml\"/>\n  <defaults " + defaults + "/>\n";
    for (std::size_t i = 0; i < stage_attributes.size(); ++i)
      text += "  <stage name=\"s" + std::to_string(i) + "\" " + stage_attributes[i] + " " + validate;
    return calib::read_campaign_string(text + "</campaign>\n", "e.xml");
  };

  SECTION("defaults: bundled, one rank") {
    const auto r = read("repeats=\"2\"", {"", "engine=\"liggghts\"", "engine=\"liggghts\" mpi=\"3\""});
    INFO(r.diagnostics.format());
    REQUIRE(r.campaign);
    CHECK(r.diagnostics.items.empty());
    const auto& st = r.campaign->stages;
    CHECK(st[0].engine == "bundled");
    CHECK(st[0].mpi_ranks == 1);
    CHECK(st[1].engine == "liggghts");
    CHECK(st[1].mpi_ranks == 1);
    CHECK(st[2].mpi_ranks == 3);
  }
  SECTION("a LIGGGHTS campaign: the defaults' ranks go with the defaults' engine") {
    const auto r = read("engine=\"liggghts\" mpi=\"4\"", {"", "mpi=\"2\"", "engine=\"bundled\""});
    INFO(r.diagnostics.format());
    REQUIRE(r.campaign);
    const auto& st = r.campaign->stages;
    CHECK(r.campaign->defaults.engine == "liggghts");
    CHECK(r.campaign->defaults.mpi_ranks == 4);
    CHECK((st[0].engine == "liggghts" && st[0].mpi_ranks == 4));
    CHECK((st[1].engine == "liggghts" && st[1].mpi_ranks == 2));
    CHECK((st[2].engine == "bundled" && st[2].mpi_ranks == 1));  // explicit bundled: no ranks
  }
  SECTION("each mistake is one error naming file, line, element, attribute, found and expected") {
    struct Case {
      std::string defaults, stage, message;
    };
    const Case cases[] = {
        {"", "engine=\"edem\"", "e.xml:5: stage@engine: found 'edem', expected one of bundled, liggghts"},
        {"engine=\"LIGGGHTS\"", "", "e.xml:4: defaults@engine: found 'LIGGGHTS', expected one of bundled, liggghts"},
        {"", "engine=\"liggghts\" mpi=\"0\"", "e.xml:5: stage@mpi: found '0', expected an integer >= 1"},
        {"", "engine=\"liggghts\" mpi=\"two\"", "e.xml:5: stage@mpi: found 'two', expected an integer >= 1"},
        {"", "mpi=\"2\"",
         "e.xml:5: stage@mpi: found '2' for a stage on the bundled engine, expected engine=\"liggghts\" (on the "
         "stage or in <defaults>) with mpi, or no mpi: MPI ranks are LIGGGHTS' only"},
        {"engine=\"liggghts\"", "engine=\"bundled\" mpi=\"2\"",
         "e.xml:5: stage@mpi: found '2' for a stage on the bundled engine, expected engine=\"liggghts\" (on the "
         "stage or in <defaults>) with mpi, or no mpi: MPI ranks are LIGGGHTS' only"},
        {"mpi=\"2\"", "",
         "e.xml:4: defaults@mpi: found '2' for <defaults> on the bundled engine, expected engine=\"liggghts\" (on "
         "the stage or in <defaults>) with mpi, or no mpi: MPI ranks are LIGGGHTS' only"},
    };
    for (const Case& c : cases) {
      const auto r = read(c.defaults, {c.stage});
      INFO(c.defaults << " | " << c.stage << "\n" << r.diagnostics.format());
      CHECK_FALSE(r.campaign);
      CHECK(r.diagnostics.warning_count() == 0);
      REQUIRE(r.diagnostics.error_count() == 1);
      CHECK(r.diagnostics.items[0].format() == c.message);
    }
  }
}

TEST_CASE("a stage's absolute tolerance serves only the measurements without their own", "[campaign]") {
  // The roll has its own 5 %, so the stage's 1 deg serves the pile alone: one dimension, no error.
  const io::Diagnostics ok = check_text(R"(
  <stage name="rf" method="compromise" tolerance="1 deg">
    <parameter path="interaction:Peanut:Peanut:rolling_friction" values="0.03:0.12:0.015"/>
    <measurement kind="rolling" particle="Peanut" surface="Peanut" repeats="100" tolerance="5 %"/>
    <measurement kind="repose" particle="Peanut" surface="PMMA"/>
    <fit model="linear"/>
  </stage>
  <stage name="check" method="validate" tolerance="1 deg">
    <measurement kind="rolling" particle="Peanut" surface="Peanut" tolerance="5 mm"/>
    <measurement kind="sliding" particle="Peanut" surface="PMMA"/>
  </stage>
)");
  INFO(ok.format());
  CHECK(ok.items.empty());
  // Without the roll's own, the stage's 1 deg would have to serve a length too.
  const io::Diagnostics bad = check_text(R"(
  <stage name="check" method="validate" tolerance="1 deg">
    <measurement kind="rolling" particle="Peanut" surface="Peanut"/>
    <measurement kind="sliding" particle="Peanut" surface="PMMA"/>
  </stage>
)");
  REQUIRE(bad.error_count() == 1);
  CHECK_THAT(bad.format(), Catch::Contains("a relative tolerance ('5 %') for readings of different dimensions"));
}
