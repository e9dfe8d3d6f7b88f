// A user's own program on demcal's libraries: read a deck, look at a particle type's mass
// properties and a material's Rayleigh time, change a parameter by path and write the deck back.
//   consumer DECK OUT
#include <cstdio>
#include <exception>

#include "demcal/calib/param_path.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/mass_properties.hpp"
#include "demcal/refsolver/time_step.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer DECK OUT\n");
    return 2;
  }
  try {
    auto deck = demcal::io::read_deck_or_throw(argv[1]);
    for (const auto& type : deck.particle_types) {
      const auto* material = deck.material(type.material);
      const auto mp = demcal::io::effective_mass_properties(type, material->density);
      double smallest = type.spheres.front().radius;
      for (const auto& s : type.spheres) smallest = s.radius < smallest ? s.radius : smallest;
      std::printf("%s: mass %.6g kg, Rayleigh time %.6g s\n", type.name.c_str(), mp.mass,
                  demcal::refsolver::rayleigh_time(smallest, *material));
    }
    const auto& first = deck.interactions.front();
    const std::string path = "interaction:" + first.a + ":" + first.b + ":static_friction";
    demcal::calib::set_parameter(deck, path, 0.42);
    demcal::io::write_deck(deck, argv[2]);
    const auto back = demcal::io::read_deck_or_throw(argv[2]);
    std::printf("%s = %.6g after writing and reading back\n", path.c_str(),
                demcal::calib::get_parameter(back, path));
    return demcal::calib::get_parameter(back, path) == 0.42 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
}
