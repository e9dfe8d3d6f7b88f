// The sample cases (cases.hpp). Effect sizes are chosen to stand several noise sigmas above the
// base model over many frames while staying what such a piece plausibly does; README.md gives the
// numbers a diagnosis should recover.
#include "cases.hpp"

#include <numbers>

namespace demcal::recgen {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMm = 1e-3;
}  // namespace

const std::vector<Case>& all_cases() {
  static const std::vector<Case> cases = [] {
    std::vector<Case> c;
    {
      Case k;
      k.name = "drop-null";
      k.title = "pea drop on PMMA, 300 mm, 500 fps (no hidden effect)";
      k.story = "A fresh pea dropped on a PMMA board: the base model alone, through four bounces.";
      k.kind = "drop";
      k.particle = "Pea";
      k.surface = "PMMA";
      k.setup = {{"drop_height", 300 * kMm}};
      k.duration = 0.9;
      k.fps = 500;
      k.noise = 0.2 * kMm;
      k.dropped_frames = 6;
      k.seed = 101;
      c.push_back(k);
    }
    {
      Case k;
      k.name = "air-drag";
      k.title = "puffed corn ball drop on PMMA, 500 mm, 400 fps";
      k.story = "A puffed corn ball (110 kg/m3) falls 0.5 m in still room air: drag and buoyancy are "
                "a few percent of its weight near impact.";
      k.kind = "drop";
      k.particle = "Puff";
      k.surface = "PMMA";
      k.setup = {{"drop_height", 500 * kMm}};
      k.duration = 0.75;
      k.fps = 400;
      k.noise = 0.2 * kMm;
      k.dropped_frames = 5;
      k.effect = {"air-drag", {{"fluid_density", 1.204}, {"viscosity", 1.81e-5}}};
      k.seed = 102;
      c.push_back(k);
    }
    {
      Case k;
      k.name = "liquid-bridge";
      k.title = "sauced pea drop series on PMMA, 20-450 mm";
      k.story = "Peas coated in a thin sauce, dropped from eight heights: at every impact a sauce "
                "bridge forms, its viscous drag holds the pea back as it leaves the board and it "
                "breaks 2 mm out. The slower the impact, the larger the share of the rebound it takes.";
      k.kind = "drop-series";
      k.particle = "Pea";
      k.surface = "PMMA";
      k.drop_heights = {20 * kMm, 50 * kMm, 50 * kMm, 100 * kMm, 200 * kMm, 300 * kMm, 300 * kMm, 450 * kMm};
      k.noise = 0.01;
      k.noise_relative = true;
      k.effect = {"liquid-bridge",
                  {{"viscosity", 0.05}, {"rupture_distance", 2 * kMm}, {"film_gap", 0.2 * kMm},
                   {"surface_tension", 0.01}}};
      k.seed = 103;
      c.push_back(k);
    }
    {
      Case k;
      k.name = "velocity-dependent-restitution";
      k.title = "pea drop series on PMMA, 20-450 mm";
      k.story = "Peas dropped from eight heights: the faster the impact, the more of it the pea's "
                "flesh dissipates, so the restitution falls with the drop height.";
      k.kind = "drop-series";
      k.particle = "Pea";
      k.surface = "PMMA";
      k.drop_heights = {20 * kMm, 50 * kMm, 50 * kMm, 100 * kMm, 200 * kMm, 300 * kMm, 300 * kMm, 450 * kMm};
      k.noise = 0.01;
      k.noise_relative = true;
      k.effect = {"velocity-dependent-restitution", {{"damping", 600.0}}};
      k.seed = 104;
      c.push_back(k);
    }
    {
      Case k;
      k.name = "adhesion";
      k.title = "gummy ball drop series on PMMA, 5-250 mm";
      k.story = "A sticky gummy ball: each impact makes a neck that pulls it back until it tears "
                "0.5 mm out, which costs the low drops most of their rebound.";
      k.kind = "drop-series";
      k.particle = "Gummy";
      k.surface = "PMMA";
      k.drop_heights = {5 * kMm, 10 * kMm, 10 * kMm, 20 * kMm, 20 * kMm, 40 * kMm, 80 * kMm, 150 * kMm, 250 * kMm, 250 * kMm};
      k.noise = 0.2 * kMm;
      k.effect = {"adhesion", {{"surface_energy", 1.2}, {"range", 0.5 * kMm}}};
      k.seed = 105;
      c.push_back(k);
    }
    for (const bool hidden : {true, false}) {
      Case k;
      k.name = hidden ? "viscous-rolling-resistance" : "rolling-null";
      k.title = hidden ? "cherry tomato rolling on PMMA, ramp 20 deg, 80 mm, 200 fps"
                       : "cherry tomato rolling on PMMA, ramp 20 deg, 80 mm, 200 fps (no hidden effect)";
      k.story = hidden ? "A ripe cherry tomato: its soft flesh flexes as it rolls and brakes it in "
                         "proportion to its spin, not only to its weight."
                       : "The same tomato with the base model alone.";
      k.kind = "rolling";
      k.particle = "Tomato";
      k.surface = "PMMA";
      k.setup = {{"ramp_angle", 20 * kDeg}, {"release_distance", 80 * kMm}};
      k.duration = hidden ? 1.6 : 1.9;
      k.fps = 200;
      k.noise = 0.3 * kMm;
      k.dropped_frames = 4;
      if (hidden) k.effect = {"viscous-rolling-resistance", {{"coefficient", 0.4e-6}}};
      k.seed = hidden ? 106 : 107;
      c.push_back(k);
    }
    for (const bool hidden : {true, false}) {
      Case k;
      k.name = hidden ? "kinetic-friction" : "sliding-null";
      k.title = hidden ? "mini cracker on a tilting PMMA board, from 21 deg at 10 deg/s, 250 fps"
                       : "mini cracker on a tilting PMMA board, from 21 deg at 10 deg/s, 250 fps (no hidden effect)";
      k.story = hidden ? "A mini cracker on a tilting board: once it breaks loose its friction drops "
                         "from static to kinetic within a few mm/s, and it shoots off."
                       : "The same cracker with the base model alone (equal static and kinetic friction).";
      k.kind = "sliding";
      k.particle = "Cracker";
      k.surface = "PMMA";
      k.setup = {{"start_angle", 21 * kDeg}, {"tilt_rate", 10 * kDeg}};
      k.rig_setup = {{"settle_time", 0.0}};
      k.duration = 0.7;
      k.fps = 250;
      k.noise = 0.2 * kMm;
      k.dropped_frames = 4;
      if (hidden) k.effect = {"kinetic-friction", {{"kinetic_friction", 0.32}, {"stribeck_speed", 0.01}}};
      k.seed = hidden ? 108 : 109;
      c.push_back(k);
    }
    for (const bool hidden : {true, false}) {
      Case k;
      k.name = hidden ? "pile-adhesion" : "pile-null";
      k.title = hidden ? "pile of sauced lentils on PMMA, 8 g from a 25 mm funnel"
                       : "pile of lentils on PMMA, 8 g from a 25 mm funnel (no hidden effect)";
      k.story = hidden ? "Lentils tossed in a sticky glaze: where two touch, a neck of glaze holds them "
                         "together until they are pulled 0.3 mm apart, and the pile stands steeper."
                       : "The same lentils dry: the base model alone.";
      k.kind = "repose";
      k.deck = "pile-deck.xml";
      k.particle = "Lentil";
      k.surface = "PMMA";
      k.setup = {{"mass", 8e-3},
                 {"lift_speed", 40 * kMm},
                 {"settle_time", 0.3},
                 {"funnel_top_diameter", 60 * kMm},
                 {"funnel_outlet_diameter", 25 * kMm},
                 {"funnel_cone_height", 30 * kMm}};
      k.profile_half_width = 50 * kMm;
      k.profile_step = 1 * kMm;
      k.noise = 0.3 * kMm;
      k.dropped_frames = 3;
      if (hidden) k.effect = {"adhesion", {{"surface_energy", 0.4}, {"range", 0.3 * kMm}}};
      k.seed = hidden ? 110 : 111;
      k.rig_seed = hidden ? 210 : 211;
      c.push_back(k);
    }
    return c;
  }();
  return cases;
}

}  // namespace demcal::recgen
