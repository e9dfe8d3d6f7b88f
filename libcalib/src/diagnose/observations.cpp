// The recording as points to fit, and the rig's simulation sampled at them. The series are those
// of experiment-format.md: drop z = height of the centre of mass above the board; sliding s =
// displacement along the board, downhill, relative to it and to t = 0; rolling s = length of the
// centre of mass's path from release; drop-series = rebound height of the lowest point per drop
// height (the drop rig's own measurement); repose h(r) = the pile's silhouette.
#include "diagnose/observations.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "demcal/calib/virtual_test.hpp"
#include "demcal/refsolver/observer.hpp"
#include "demcal/refsolver/solver.hpp"

namespace demcal::calib::diagnose_detail {
namespace {


/// Records body 0's centre of mass at every save.
class Track : public refsolver::Observer {
 public:
  std::vector<double> t;
  std::vector<refsolver::Vec3> x;
  void on_sample(double time, const refsolver::System& system) override {
    t.push_back(time);
    x.push_back(system.position(0));
  }
};

TestSpec test_spec(const io::Experiment& e) {
  TestSpec spec;
  spec.kind = e.kind == "drop-series" ? "drop" : e.kind;
  spec.particle = e.particle;
  spec.surface = e.surface;
  if (!e.blend.empty()) spec.blend = parse_blend(e.blend);
  for (const auto& [name, value] : e.setup) spec.setup[name] = value;
  // A recording's t = 0 is the moment the board stands at start_angle: tilting starts there.
  if (spec.kind == "sliding" && !spec.setup.count("settle_time")) spec.setup["settle_time"] = 0.0;
  // A recording's profile is compared with whatever a candidate's run leaves on the plate: a fill
  // that plugs the funnel is a poor fit (a small heap against the recorded pile), which the fit
  // needs to see, not a lost run.
  if (spec.kind == "repose" && !spec.setup.count("plug_fraction")) spec.setup["plug_fraction"] = 1.0;
  return spec;
}

/// Linear interpolation of (ts, ys) at t; constant beyond the ends.
double interpolate(const std::vector<double>& ts, const std::vector<double>& ys, double t) {
  if (ts.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (t <= ts.front()) return ys.front();
  if (t >= ts.back()) return ys.back();
  const auto it = std::upper_bound(ts.begin(), ts.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - ts.begin());
  const double w = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
  return ys[k - 1] + w * (ys[k] - ys[k - 1]);
}

/// The save interval for a recording: a quarter of its median frame spacing, within [50 us, 1 ms].
double save_interval_for(const std::vector<double>& t) {
  std::vector<double> dt;
  for (std::size_t i = 1; i < t.size(); ++i) dt.push_back(t[i] - t[i - 1]);
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  return std::clamp(0.25 * dt[dt.size() / 2], 5e-5, 1e-3);
}

struct Run {
  Track track;
  RigScene scene;
  long steps = 0;
};

/// Run the rig's scene to the recording's last time, tracking body 0.
void run_tracked(const io::Deck& deck, const TestSpec& spec, unsigned long seed,
                 const Observations& obs, Run& run) {
  const Rig* rig = find_rig(spec.kind);
  run.scene = rig->build(deck, spec, seed);
  refsolver::Options o = run.scene.options;
  o.duration = obs.x.back() + 0.01;
  o.save_interval = save_interval_for(obs.x);
  o.threads = 1;
  o.rest_time = 0.0;
  o.record_trajectory = false;
  o.throw_on_instability = false;
  o.progress = {};
  const refsolver::RunResult r = refsolver::run(run.scene.deck, o, {&run.track});
  if (r.summary.termination == refsolver::Termination::unstable)
    throw std::runtime_error("unstable simulation: " + r.summary.message);
  run.steps = r.summary.steps;
}

/// Drop: z of the centre of mass above the board; phases split at the simulated impacts.
Prediction predict_drop(const Observations& obs, Run& run) {
  const double board_z = run.scene.context.at("board_z");
  std::vector<double> z;
  for (const auto& x : run.track.x) z.push_back(x.z() - board_z);
  Prediction p;
  for (double t : obs.x) p.y.push_back(interpolate(run.track.t, z, t));
  // Impacts: local minima of z after which it rises by more than 0.1 mm (a bounce, not jitter).
  std::vector<double> impacts;
  for (std::size_t k = 1; k + 1 < z.size(); ++k) {
    if (!(z[k] < z[k - 1] && z[k] <= z[k + 1])) continue;
    double rise = 0;
    for (std::size_t j = k + 1; j < z.size() && z[j] >= z[j - 1]; ++j) rise = z[j] - z[k];
    if (rise > 1e-4) impacts.push_back(run.track.t[k]);
  }
  const double end = obs.x.back();
  double from = obs.x.front();
  const std::size_t named = std::min<std::size_t>(impacts.size(), 6);
  for (std::size_t k = 0; k <= named; ++k) {
    const double to = k < named ? impacts[k] : end;
    if (to <= from) continue;
    const std::string what = k == 0 ? "free fall"
                             : (k == named && impacts.size() > named) ? "later bounces and rest"
                             : (k == named) ? fmt::format("rebound {} and rest", k)
                                            : fmt::format("rebound {}", k);
    p.phases.push_back({what, from, to});
    from = to;
  }
  p.steps = run.steps;
  return p;
}

/// Sliding: displacement downhill along the board, relative to it; phases before and after onset.
Prediction predict_sliding(const Observations& obs, Run& run) {
  const auto& c = run.scene.context;
  // The rig's board stays at start_angle while gravity turns (sliding.cpp): the uphill direction
  // is that of the board at start_angle throughout.
  const double start = c.at("start_angle");
  auto along = [&](const refsolver::Vec3& x, double /*t*/) {
    return x.x() * std::cos(start) + x.z() * std::sin(start);  // uphill coordinate
  };
  std::vector<double> s;
  const double u0 = along(run.track.x.front(), run.track.t.front());
  for (std::size_t k = 0; k < run.track.t.size(); ++k)
    s.push_back(u0 - along(run.track.x[k], run.track.t[k]));
  Prediction p;
  for (double t : obs.x) p.y.push_back(interpolate(run.track.t, s, t));
  const double threshold = c.at("slide_threshold");
  double onset = obs.x.back();
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s[k] > threshold) {
      onset = run.track.t[k];
      break;
    }
  if (onset > obs.x.front()) p.phases.push_back({"before sliding", obs.x.front(), onset});
  if (onset < obs.x.back()) {
    const double mid = 0.5 * (onset + obs.x.back());
    p.phases.push_back({"sliding, first half", onset, mid});
    p.phases.push_back({"sliding, second half", mid, obs.x.back()});
  }
  p.steps = run.steps;
  return p;
}

/// Rolling: arc length of the centre of mass's path; phases on the ramp, on the flat, at rest.
Prediction predict_rolling(const Observations& obs, Run& run) {
  const auto& tr = run.track;
  std::vector<double> s{0.0};
  for (std::size_t k = 1; k < tr.x.size(); ++k) s.push_back(s.back() + (tr.x[k] - tr.x[k - 1]).norm());
  Prediction p;
  for (double t : obs.x) p.y.push_back(interpolate(tr.t, s, t));
  double foot = obs.x.back(), rest = obs.x.back();
  for (std::size_t k = 0; k < tr.x.size(); ++k)
    if (tr.x[k].x() >= 0.0) {
      foot = tr.t[k];
      break;
    }
  // At rest: the path grows by less than 1 mm/s from here on.
  for (std::size_t k = tr.t.size(); k-- > 1;) {
    if (tr.t[k] <= foot) break;
    const double speed = (s.back() - s[k - 1]) / std::max(1e-9, tr.t.back() - tr.t[k - 1]);
    if (speed > 1e-3) break;
    rest = tr.t[k - 1];
  }
  const double t0 = obs.x.front(), t1 = obs.x.back();
  if (foot > t0) p.phases.push_back({"ramp", t0, std::min(foot, t1)});
  if (rest > foot && foot < t1) p.phases.push_back({"flat", foot, std::min(rest, t1)});
  if (rest < t1) p.phases.push_back({"rest", rest, t1});
  p.steps = run.steps;
  return p;
}

/// One repeat of the virtual test itself (its stop observer, its measurement), on one thread.
RepeatValue run_measured(const io::Deck& deck, const TestSpec& spec, unsigned long seed, long& steps) {
  TestOptions o;
  o.repeats = 1;
  o.seed = seed;
  o.jobs = 1;
  const Measurement m = run_virtual_test(deck, spec, o);
  const RepeatResult& r = m.repeats.front();
  if (!r.ok) throw std::runtime_error(r.failure);
  steps += r.steps;
  return r.result;
}

Prediction predict_drop_series(const Observations& obs, const io::Deck& deck, const TestSpec& base,
                               unsigned long seed) {
  std::map<double, double> rebound;  // drop height -> simulated rebound height
  Prediction p;
  for (double h : obs.x) {
    if (rebound.count(h)) continue;
    TestSpec spec = base;
    spec.setup["drop_height"] = h;
    rebound[h] = run_measured(deck, spec, seed, p.steps).value;
  }
  for (double h : obs.x) p.y.push_back(rebound.at(h));
  // Conditions as phases: consecutive drop heights grouped until a group has 3 trials, so that
  // each can be tested (a height tried once or twice is no sample on its own).
  std::map<double, int> count;
  for (double h : obs.x) ++count[h];
  double from = 0;
  int n = 0;
  for (auto it = count.begin(); it != count.end(); ++it) {
    if (n == 0) from = it->first;
    n += it->second;
    const bool last = std::next(it) == count.end();
    if (n >= 3 || last) {
      const std::string what = from == it->first ? fmt::format("drops from {:.4g} mm", from * 1e3)
                                                 : fmt::format("drops from {:.4g} to {:.4g} mm", from * 1e3, it->first * 1e3);
      if (n < 3 && !p.phases.empty()) {
        p.phases.back().to = it->first;  // a short tail joins the group before it
        p.phases.back().what = fmt::format("drops from {:.4g} to {:.4g} mm", p.phases.back().from * 1e3, it->first * 1e3);
      } else {
        p.phases.push_back({what, from, it->first, true});
      }
      n = 0;
    }
  }
  return p;
}

Prediction predict_repose(const Observations& obs, const io::Deck& deck, const TestSpec& spec,
                          unsigned long seed) {
  Prediction p;
  p.y.assign(obs.x.size(), 0.0);
  const int repeats = std::max(1, obs.repeats);
  // Each pile is photographed from every view the rig takes (16 by default, over 180 degrees):
  // that many photographs of one pile, averaged with the other piles' into the prediction.
  std::vector<std::vector<double>> profiles;
  for (int k = 0; k < repeats; ++k) {
    const RepeatValue v = run_measured(deck, spec, seed + static_cast<unsigned long>(k), p.steps);
    for (int view = 1;; ++view) {
      const std::string suffix = view == 1 ? "" : fmt::format("_{}", view);
      const auto rit = v.series.find("profile_r" + suffix), hit = v.series.find("profile_h" + suffix);
      if (rit == v.series.end() || hit == v.series.end()) break;
      const auto& r = rit->second;
      const auto& h = hit->second;
      std::vector<std::size_t> order(r.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](auto a, auto b) { return r[a] < r[b]; });
      std::vector<double> rs, hs;
      for (auto i : order) {
        rs.push_back(r[i]);
        hs.push_back(h[i]);
      }
      std::vector<double> y;
      // Beyond the profile's ends the plate shows: height 0, not the end value held.
      for (double x : obs.x) y.push_back(rs.empty() || x < rs.front() || x > rs.back() ? 0.0 : interpolate(rs, hs, x));
      profiles.push_back(std::move(y));
    }
  }
  for (const auto& y : profiles)
    for (std::size_t i = 0; i < y.size(); ++i) p.y[i] += y[i] / static_cast<double>(profiles.size());
  p.trials = std::move(profiles);
  if (p.trials.size() == 1) p.trials.clear();
  const auto [lo, hi] = std::minmax_element(obs.x.begin(), obs.x.end());
  if (*lo < 0) p.phases.push_back({"left flank", *lo, std::min(0.0, *hi)});
  if (*hi > 0) p.phases.push_back({"right flank", std::max(0.0, *lo), *hi});
  return p;
}

}  // namespace

double independent_points(const Observations& obs) {
  return obs.effective_points > 0 ? obs.effective_points : static_cast<double>(obs.y.size());
}

Observations make_observations(const io::Experiment& e) {
  Observations o;
  o.kind = e.kind;
  const auto need = [&](const char* name) -> const io::RecordingColumn& {
    const io::RecordingColumn* c = e.column(name);
    if (!c) throw std::invalid_argument(fmt::format("{}: the recording has no column '{}'", e.file.string(), name));
    return *c;
  };
  std::string xn, yn;
  if (e.kind == "drop") xn = "t", yn = "z";
  else if (e.kind == "sliding" || e.kind == "rolling") xn = "t", yn = "s";
  else if (e.kind == "drop-series") xn = "drop_height", yn = "rebound_height";
  else if (e.kind == "repose") xn = "r", yn = "h";
  else throw std::invalid_argument(fmt::format("{}: unknown test kind '{}'", e.file.string(), e.kind));
  o.x = need(xn.c_str()).values;
  o.y = need(yn.c_str()).values;
  o.x_name = xn;
  o.y_name = yn;
  o.x_unit = xn == "t" ? "s" : "mm";
  o.x_factor = xn == "t" ? 1.0 : 1e3;
  o.y_unit = "mm";
  o.y_factor = 1e3;
  o.relative_noise = e.noise.relative;
  double ymax = 0;
  for (double v : o.y) ymax = std::max(ymax, std::abs(v));
  for (double v : o.y) {
    double s = e.noise.relative ? e.noise.value * std::max(std::abs(v), 1e-3 * ymax) : e.noise.value;
    if (!(s > 0)) s = 1e-3 * std::max(ymax, 1e-6);  // no noise given: weights of 0.1 % of the range
    o.sigma.push_back(s);
  }
  return o;
}

Prediction predict(const io::Experiment& e, const Observations& obs, const io::Deck& deck,
                   unsigned long seed) {
  const TestSpec spec = test_spec(e);
  if (e.kind == "drop-series") return predict_drop_series(obs, deck, spec, seed);
  if (e.kind == "repose") return predict_repose(obs, deck, spec, seed);
  Run run;
  run_tracked(deck, spec, seed, obs, run);
  if (run.track.t.size() < 2) throw std::runtime_error("the simulation saved fewer than two frames");
  if (e.kind == "drop") return predict_drop(obs, run);
  if (e.kind == "sliding") return predict_sliding(obs, run);
  return predict_rolling(obs, run);
}

}  // namespace demcal::calib::diagnose_detail
