// Simulate a case on the rig's scene and record it (recorder.hpp).
#include "recorder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>

#include "demcal/calib/virtual_test.hpp"
#include "demcal/io/size_sampling.hpp"
#include "demcal/refsolver/solver.hpp"
#include "pile_physics.hpp"

namespace demcal::recgen {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Lowest point of body 0 along z, m (its spheres' centres minus their contact radii).
double lowest_point(const refsolver::State& s) {
  const int first = s.body_constants.first_sphere[0], n = s.body_constants.sphere_count[0];
  double low = std::numeric_limits<double>::infinity();
  for (int k = first; k < first + n; ++k)
    low = std::min(low, s.spheres.position[k].z() - s.sphere_constants.contact_radius[k]);
  return low;
}

struct Run {
  calib::RigScene scene;
  refsolver::Options options;
  Board board;
};

/// The rig's scene for a case (drop-series: one trial at drop height H) with the engine options of
/// the recording: time step factor x the deck's, the hidden force when asked.
Run prepare(const io::Deck& deck, const Case& c, bool with_effect, double dt_factor, double H) {
  calib::TestSpec spec;
  spec.kind = c.kind == "drop-series" ? "drop" : c.kind;
  spec.particle = c.particle;
  spec.surface = c.surface;
  spec.setup = c.setup;
  for (const auto& [k, v] : c.rig_setup) spec.setup[k] = v;
  if (c.kind == "drop-series") spec.setup["drop_height"] = H;
  const calib::Rig* rig = calib::find_rig(spec.kind);
  if (!rig) throw std::invalid_argument("no rig for kind " + spec.kind);
  Run r;
  r.scene = rig->build(deck, spec, c.rig_seed);
  r.options = r.scene.options;
  if (c.kind != "drop-series" && c.kind != "repose") r.options.duration = c.duration + 0.01;
  if (c.kind == "sliding") {
    r.board.angle = spec.setup.at("start_angle");
    r.board.rate = spec.setup.at("tilt_rate");
  }
  const double deck_dt = refsolver::System(r.scene.deck, r.options).time_step();
  r.options.time_step = dt_factor * deck_dt;
  if (with_effect)
    r.options.external_forces =
        c.kind == "repose" ? make_pile_force(c.effect)
                           : make_hidden_force(c.effect, r.board, r.scene.deck, c.surface, r.scene.deck.simulation.gravity);
  return r;
}

/// The recorded quantity of a time series, evaluated after every step (rolling accumulates).
std::function<double(const refsolver::System&)> quantity(const Case& c, const Run& r) {
  if (c.kind == "drop") {
    const double board_z = r.scene.context.at("board_z");
    return [board_z](const refsolver::System& s) { return s.position(0).z() - board_z; };
  }
  if (c.kind == "sliding") {
    // Board coordinate along uphill u(theta) = (cos, 0, sin); downhill positive, from t = 0.
    const Board b = r.board;
    auto along = [b](const refsolver::System& s) {
      const double th = b.angle + b.rate * s.time();
      const refsolver::Vec3 x = s.position(0);
      return x.x() * std::cos(th) + x.z() * std::sin(th);
    };
    return [along, start = std::optional<double>()](const refsolver::System& s) mutable {
      if (!start) start = along(s);
      return *start - along(s);
    };
  }
  if (c.kind == "rolling") {
    return [path = 0.0, prev = std::optional<refsolver::Vec3>()](const refsolver::System& s) mutable {
      const refsolver::Vec3 x = s.position(0);
      if (prev) path += (x - *prev).norm();
      prev = x;
      return path;
    };
  }
  throw std::invalid_argument("no time series for kind " + c.kind);
}

void add_stats(SimulationStats* stats, const refsolver::System& s, double wall) {
  if (!stats) return;
  stats->time_step = s.time_step();
  stats->steps += s.step_count();
  stats->wall_time += wall;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Series time_series(const io::Deck& deck, const Case& c, bool with_effect, double dt_factor,
                   SimulationStats* stats) {
  const Run r = prepare(deck, c, with_effect, dt_factor, 0.0);
  const auto t0 = std::chrono::steady_clock::now();
  refsolver::System sys(r.scene.deck, r.options);
  auto value = quantity(c, r);
  const long frames = std::lround(std::floor(c.duration * c.fps + 1e-9));
  Series out;
  double t_prev = 0.0, v_prev = value(sys);
  out.x.push_back(0.0);
  out.y.push_back(v_prev);
  long k = 1;
  while (k <= frames) {
    sys.step();
    const double t = sys.time(), v = value(sys);
    for (; k <= frames && static_cast<double>(k) / c.fps <= t; ++k) {
      const double tk = static_cast<double>(k) / c.fps;
      out.x.push_back(tk);
      out.y.push_back(v_prev + (v - v_prev) * (tk - t_prev) / (t - t_prev));
    }
    t_prev = t;
    v_prev = v;
  }
  add_stats(stats, sys, seconds_since(t0));
  return out;
}

/// Highest point of the lowest point after the first impact: the first apex once free of the
/// board (single spheres rebound highest the first time), sampled every step.
double rebound_height(const io::Deck& deck, const Case& c, bool with_effect, double dt_factor, double H,
                      SimulationStats* stats) {
  const Run r = prepare(deck, c, with_effect, dt_factor, H);
  const auto t0 = std::chrono::steady_clock::now();
  refsolver::System sys(r.scene.deck, r.options);
  const double board_z = r.scene.context.at("board_z");
  bool impacted = false, rising = false;
  double best = -std::numeric_limits<double>::infinity();
  while (sys.time() < r.options.duration) {
    sys.step();
    const bool touching = sys.contact_count() > 0;
    const double vz = sys.velocity(0).z();
    impacted = impacted || touching;
    if (!impacted) continue;
    best = std::max(best, lowest_point(sys.state()) - board_z);
    if (!touching && vz > 0.0) rising = true;
    if (rising && !touching && vz <= 0.0) {
      add_stats(stats, sys, seconds_since(t0));
      return best;
    }
  }
  throw std::runtime_error(c.name + ": no rebound from " + std::to_string(H * 1e3) + " mm before " +
                           std::to_string(r.options.duration) + " s");
}

/// The settled pile photographed from the side: the rig's own silhouette (first view), sampled
/// every profile_step over r = -w .. w; the plate (height 0) beyond the pile.
Series pile_profile(const io::Deck& deck, const Case& c, bool with_effect, double dt_factor, SimulationStats* stats) {
  Run r = prepare(deck, c, with_effect, dt_factor, 0.0);
  const auto t0 = std::chrono::steady_clock::now();
  r.options.record_trajectory = true;
  r.options.threads = 1;
  std::vector<refsolver::Observer*> observers;
  if (r.scene.stop) observers.push_back(r.scene.stop.get());
  const refsolver::RunResult run = refsolver::run(r.scene.deck, r.options, observers);
  if (stats) {
    stats->time_step = r.options.time_step;
    stats->steps += run.summary.steps;
    stats->wall_time += seconds_since(t0);
  }
  const calib::RepeatValue v = calib::find_rig("repose")->measure(r.scene, run.trajectory);
  const std::vector<double>& pr = v.series.at("profile_r");
  const std::vector<double>& ph = v.series.at("profile_h");
  Series out;
  const long half = std::lround(c.profile_half_width / c.profile_step);
  for (long k = -half; k <= half; ++k) {
    const double x = static_cast<double>(k) * c.profile_step;
    double h = 0.0;
    for (std::size_t i = 1; i < pr.size(); ++i)
      if (pr[i - 1] <= x && x <= pr[i]) {
        h = ph[i - 1] + (ph[i] - ph[i - 1]) * (x - pr[i - 1]) / (pr[i] - pr[i - 1]);
        break;
      }
    out.x.push_back(x);
    out.y.push_back(h);
  }
  return out;
}

/// A standard normal deviate from two raw generator outputs (Box-Muller), so the same seed gives
/// the same noise with any standard library.
double gaussian(std::mt19937_64& rng) {
  const double u1 = io::uniform01(rng), u2 = io::uniform01(rng);
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

Series simulate_case(const io::Deck& deck, const Case& c, bool with_effect, double dt_factor,
                     SimulationStats* stats) {
  if (c.kind == "repose") return pile_profile(deck, c, with_effect, dt_factor, stats);
  if (c.kind != "drop-series") return time_series(deck, c, with_effect, dt_factor, stats);
  Series out;
  for (const double H : c.drop_heights) {
    out.x.push_back(H);
    out.y.push_back(rebound_height(deck, c, with_effect, dt_factor, H, stats));
  }
  return out;
}

Series add_tracking_noise(const Series& clean, const Case& c) {
  std::mt19937_64 rng(c.seed);
  Series noisy = clean;
  for (double& y : noisy.y) y += (c.noise_relative ? c.noise * std::abs(y) : c.noise) * gaussian(rng);
  std::set<std::size_t> lost;
  const std::size_t n = noisy.x.size();
  while (n > 2 && static_cast<int>(lost.size()) < std::min<int>(c.dropped_frames, static_cast<int>(n) - 2))
    lost.insert(1 + static_cast<std::size_t>(io::uniform01(rng) * static_cast<double>(n - 2)));
  Series out;
  for (std::size_t i = 0; i < n; ++i) {
    if (lost.count(i)) continue;
    out.x.push_back(noisy.x[i]);
    out.y.push_back(noisy.y[i]);
  }
  return out;
}

std::string recording_csv(const Case& c, const Series& s) {
  std::string text;
  if (c.kind == "drop-series") {
    text = "drop_height [mm], rebound_height [mm]\n";
    for (std::size_t i = 0; i < s.x.size(); ++i)
      text += fixed(s.x[i] * 1e3, 1) + ", " + fixed(s.y[i] * 1e3, 4) + "\n";
    return text;
  }
  if (c.kind == "repose") {
    text = "r [mm], h [mm]\n";
    for (std::size_t i = 0; i < s.x.size(); ++i)
      text += fixed(s.x[i] * 1e3, 2) + ", " + fixed(s.y[i] * 1e3, 4) + "\n";
    return text;
  }
  text = c.kind == "drop" ? "t [s], z [mm]\n" : "t [s], s [mm]\n";
  for (std::size_t i = 0; i < s.x.size(); ++i)
    text += fixed(s.x[i], 6) + ", " + fixed(s.y[i] * 1e3, 4) + "\n";
  return text;
}

std::string experiment_xml(const Case& c) {
  std::string setup;
  for (const auto& [name, v] : c.setup) {
    const bool angle = name == "start_angle" || name == "ramp_angle";
    const std::string text = angle                  ? number(v / kDeg) + " deg"
                             : name == "tilt_rate"  ? number(v / kDeg) + " deg/s"
                             : name == "mass"       ? number(v * 1e3) + " g"
                             : name == "lift_speed" ? number(v * 1e3) + " mm/s"
                             : name == "settle_time" ? number(v) + " s"
                                                     : number(v * 1e3) + " mm";
    setup += " " + name + "=\"" + text + "\"";
  }
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<!-- Made by demcal-recording-generator (tools/recording_generator); see ../README.md. -->\n";
  s += "<experiment format=\"demcal-experiment\" version=\"1\" name=\"" + c.title + "\">\n";
  s += "  <deck file=\"../" + c.deck + "\"/>\n";
  s += "  <test kind=\"" + c.kind + "\" particle=\"" + c.particle + "\" surface=\"" + c.surface + "\"";
  s += setup.empty() ? "/>\n" : ">\n    <setup" + setup + "/>\n  </test>\n";
  s += "  <recording file=\"recording.csv\"" +
       std::string(c.kind == "drop-series" || c.kind == "repose" ? "" : " time=\"t\"") + "/>\n";
  s += "  <noise position=\"" +
       (c.noise_relative ? number(c.noise * 100) + " %" : number(c.noise * 1e3) + " mm") + "\"/>\n";
  s += "</experiment>\n";
  return s;
}

}  // namespace demcal::recgen
