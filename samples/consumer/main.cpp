// A user's own program on demcal's libraries, the steps an EDEM user takes by hand:
//  1. read a deck, look at a particle type's mass properties and a material's Rayleigh time;
//  2. change a parameter by path and write the deck back;
//  3. run a virtual lab test (the chicken's drop on PMMA) on the bundled engine;
//  4. sweep the restitution through that test, fit a curve and read the value at the lab's rebound.
//   consumer DECK OUT
#include <cstdio>
#include <exception>
#include <iostream>

#include "demcal/calib/param_path.hpp"
#include "demcal/calib/sweep.hpp"
#include "demcal/calib/virtual_test.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/mass_properties.hpp"
#include "demcal/io/units.hpp"
#include "demcal/refsolver/time_step.hpp"

namespace calib = demcal::calib;
namespace io = demcal::io;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer DECK OUT\n");
    return 2;
  }
  try {
    // 1. The deck: every value SI from here on.
    auto deck = io::read_deck_or_throw(argv[1]);
    for (const auto& type : deck.particle_types) {
      const auto* material = deck.material(type.material);
      const auto mp = io::effective_mass_properties(type, material->density);
      double smallest = type.spheres.front().radius;
      for (const auto& s : type.spheres) smallest = s.radius < smallest ? s.radius : smallest;
      std::printf("%s: mass %.6g kg, Rayleigh time %.6g s\n", type.name.c_str(), mp.mass,
                  demcal::refsolver::rayleigh_time(smallest, *material));
    }

    // 2. A parameter by path, written and read back.
    const auto& first = deck.interactions.front();
    const std::string path = "interaction:" + first.a + ":" + first.b + ":static_friction";
    calib::set_parameter(deck, path, 0.42);
    io::write_deck(deck, argv[2]);
    const auto back = io::read_deck_or_throw(argv[2]);
    std::printf("%s = %.6g after writing and reading back\n", path.c_str(), calib::get_parameter(back, path));
    if (calib::get_parameter(back, path) != 0.42) return 1;

    // 3. A virtual test: the chicken dropped from 300 mm on the PMMA board, 20 repeats (seeds 1-20).
    calib::TestSpec drop;
    drop.kind = "drop";
    drop.particle = "Chicken";
    drop.surface = "PMMA";
    drop.setup["drop_height"] = 0.3;  // m
    calib::TestOptions test;
    test.repeats = 20;
    const calib::Measurement m = calib::run_virtual_test(back, drop, test);
    std::printf("rebound of Chicken on PMMA: %.4g mm +- %.2g mm (%d repeats)\n", m.value * 1e3,
                m.std_error * 1e3, m.repeats_ok);

    // 4. The paper's sweep-fit-invert: restitution 0.3 to 0.7, read at the lab's 50.5 mm.
    calib::SweepOptions sweep;
    sweep.parameter = "interaction:Chicken:PMMA:restitution";
    sweep.values = calib::parse_value_range("0.3:0.7:0.1", io::Dimension::dimensionless);
    sweep.model = calib::CurveModel::quadratic;
    sweep.target = 0.0505;  // m, SI
    sweep.test = test;
    const calib::SweepResult s = calib::run_sweep(back, drop, sweep);
    std::cout << s.text();
    if (!s.estimate_si) return 1;
    std::printf("restitution Chicken-PMMA at 50.5 mm: %.4g\n", *s.estimate_si);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
}
