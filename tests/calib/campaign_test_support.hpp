// What the campaign-driver tests share: a deck and a lab whose drop has a closed form.
#pragma once

#include "deck_builders.hpp"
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

/// A lab with one drop of the Ball on the Plate from 0.3 m rebounding `rebound` m.
inline io::LabData ball_drop_lab(double rebound) {
  io::LabData lab;
  lab.name = "drop lab";
  io::LabMeasurement m;
  m.kind = io::LabKind::drop;
  m.particle = "Ball";
  m.surface = "Plate";
  m.value = rebound;
  m.setup["drop_height"] = 0.3;
  lab.measurements.push_back(m);
  return lab;
}

}  // namespace demcal::test
