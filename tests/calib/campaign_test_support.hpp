// What the campaign-driver tests share: a deck and a lab whose drop has a closed form.
#pragma once

#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include "deck_builders.hpp"
#include "demcal/calib/campaign.hpp"
#include "demcal/io/deck.hpp"
#include "demcal/io/lab.hpp"

namespace demcal::test {

/// A 5 mm sphere "Ball" of a soft "Body" (G = 10 MPa) over a stiff "Plate", e = 0.5, RVD rolling
/// friction (LIGGGHTS' cdt is its twin; a drop does not roll), a fixed 2 us step: its rebound from
/// 0.3 m is e^2 H (75 mm), on either engine to 0.01 % (test_liggghts_engine.cpp).
inline io::Deck campaign_ball_deck() {
  io::Deck d;
  d.name = "campaign on liggghts";  // part of the store key test_campaign_liggghts.cpp pins
  d.materials.push_back(material("Body", io::MaterialType::bulk, 0.3, 1e7, 1000.0));
  d.materials.push_back(material("Plate", io::MaterialType::equipment, 0.3, 1e9, 2000.0));
  d.interactions.push_back(interaction("Body", "Plate", 0.5, 0.5, 0.0));
  d.interactions.push_back(interaction("Body", "Body", 0.5, 0.5, 0.0));
  d.interactions.push_back(interaction("Plate", "Plate", 0.5, 0.5, 0.0));
  use_hertz_mindlin_standard_rolling(d);
  for (auto* chain : {&d.physics.particle_particle, &d.physics.particle_geometry}) chain->models[1].type = "rvd";
  d.particle_types.push_back(sphere_type("Ball", "Body", 5e-3));
  d.simulation.time_step = {false, 2e-6};
  return d;
}

/// A lab of one measurement of the Ball: `kind` on `surface`, the lab's `value` (SI) with `setup`.
inline io::LabData ball_lab(io::LabKind kind, const std::string& surface, double value,
                            std::map<std::string, double> setup) {
  io::LabData lab;
  lab.name = "ball lab";
  io::LabMeasurement m;
  m.kind = kind;
  m.particle = "Ball";
  m.surface = surface;
  m.value = value;
  m.setup = std::move(setup);
  lab.measurements.push_back(m);
  return lab;
}

/// A lab with one drop of the Ball on the Plate from 0.3 m rebounding `rebound` m.
inline io::LabData ball_drop_lab(double rebound) {
  io::LabData lab = ball_lab(io::LabKind::drop, "Plate", rebound, {{"drop_height", 0.3}});
  lab.name = "drop lab";
  return lab;
}

/// Read `text` as a campaign file and run it on one job in a fresh temporary folder named after
/// `tag` and this process, removed afterwards.
inline calib::CampaignResult run_campaign_text(const std::string& text, const io::Deck& deck, const io::LabData& lab,
                                               const std::string& tag) {
  const auto read = calib::read_campaign_string(text, "camp.xml");
  INFO(read.diagnostics.format());
  REQUIRE(read.campaign);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("demcal-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  calib::CampaignOptions o;
  o.output_dir = dir.string();
  o.jobs = 1;
  calib::CampaignResult r = calib::run_campaign(*read.campaign, deck, lab, o);
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace demcal::test
