// Simulating a case and recording it as a camera and a tracker would (cases.hpp).
//
// The scene is the virtual-test rig's (calib::find_rig(kind)->build(deck, spec, Case::rig_seed)), run on the
// bundled engine with HALF the deck's time step (so the recording is not the diagnosis' own
// discretisation) and the hidden effect as an external force. The recorded series are the ones
// experiment-format.md defines: drop: z of the centre of mass above the board surface; sliding:
// displacement of the centre of mass along the board, downhill positive, relative to the board and
// to its position at t = 0; rolling: path length of the centre of mass from release; drop-series:
// the highest point the lowest point of the piece reaches after the first impact, per trial;
// repose: the settled pile's side silhouette (the rig's first view) every profile_step, the hidden
// effect acting between all pieces and with the plate (pile_physics.hpp).
#pragma once

#include <string>
#include <vector>

#include "cases.hpp"
#include "demcal/io/deck.hpp"

namespace demcal::recgen {

/// A recording: x = time (s), drop height (m) or pile radius (m), y = the recorded value (m).
struct Series {
  std::vector<double> x, y;
};

struct SimulationStats {
  double time_step = 0.0;  ///< s, used (half the deck's unless told otherwise)
  long steps = 0;
  double wall_time = 0.0;  ///< s, all simulations of the case
};

/// The exact series of a case (no noise, no dropped frames): time series sampled at k / fps for
/// k = 0 .. floor(duration fps), linearly interpolated between engine steps (error ~ a dt^2 / 8,
/// micrometres); drop-series one value per drop height. `with_effect` false runs the base model
/// only; time_step_factor multiplies the deck's time step (0.5 for the recordings, 1 to time
/// what the diagnosis runs). Throws what the rig and the engine throw.
Series simulate_case(const io::Deck& deck, const Case& c, bool with_effect, double time_step_factor,
                     SimulationStats* stats = nullptr);

/// The series as the tracker reports it: Gaussian noise of one standard deviation c.noise
/// (absolute, or relative to each value) on y, and c.dropped_frames frames removed at random
/// (never the first or the last). Seeded by c.seed: the same case gives the same bytes.
Series add_tracking_noise(const Series& clean, const Case& c);

/// The recording CSV ("t [s], z [mm]" etc.; values in mm, 4 decimals; times in s, 6 decimals).
std::string recording_csv(const Case& c, const Series& s);
/// The experiment XML of a case: deck "../deck.xml", recording "recording.csv".
std::string experiment_xml(const Case& c);

}  // namespace demcal::recgen
