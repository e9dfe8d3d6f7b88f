// The sample cases of samples/diagnosis/: which test of which piece, the hidden effect with its true
// parameters, and how the "camera" records it (frame rate, tracking noise, dropped frames).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "hidden_physics.hpp"

namespace demcal::recgen {

struct Case {
  std::string name;   ///< folder name, e.g. "air-drag"
  std::string title;  ///< the experiment's name attribute
  std::string story;  ///< one sentence: the piece and why the effect is there (README)
  std::string kind;   ///< drop | drop-series | sliding | rolling | repose
  std::string deck = "deck.xml";  ///< the deck, next to the generator's --deck (repose: pile-deck.xml)
  std::string particle, surface;
  /// Set-up values written to the experiment file, SI, by the experiment format's names.
  std::map<std::string, double> setup;
  /// Set-up values given to the rig only (sliding: settle_time = 0, so that t = 0 is the moment
  /// the board stands at start_angle and starts tilting).
  std::map<std::string, double> rig_setup;
  std::vector<double> drop_heights;  ///< drop-series: one trial per entry, m
  double duration = 0.0;             ///< time series: recorded time, s
  double fps = 0.0;                  ///< time series: frames per second
  double noise = 0.0;                ///< one standard deviation: m (absolute) or a fraction (relative)
  bool noise_relative = false;
  int dropped_frames = 0;            ///< time series: frames the tracker lost (removed at random)
  double profile_half_width = 0.0;   ///< repose: the photograph spans r = -w .. w, m
  double profile_step = 0.0;         ///< repose: one profile point every step, m
  HiddenEffect effect;
  unsigned long seed = 1;            ///< noise and dropped frames
  unsigned long rig_seed = 1;        ///< the rig's scene (a pile's fill); the single pieces use 1
};

/// Every sample case, in README order.
const std::vector<Case>& all_cases();

}  // namespace demcal::recgen
