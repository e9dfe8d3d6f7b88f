// demcal-recording-generator: makes the synthetic lab recordings of samples/diagnosis/ (README.md
// there) from the sample deck plus one hidden effect per case. Not installed: a tool of this
// repository, not of demcal's users.
//
//   demcal-recording-generator --deck samples/diagnosis/deck.xml --out samples/diagnosis
//   demcal-recording-generator --deck samples/diagnosis/deck.xml --truth      # the truth table
//   demcal-recording-generator --deck samples/diagnosis/deck.xml --check      # effect vs base, timing
//   demcal-recording-generator --deck samples/diagnosis/deck.xml --self-test  # laws vs closed forms
//
// Deterministic: the same command writes the same bytes (the engine is deterministic, the noise is
// drawn from raw std::mt19937_64 outputs seeded per case).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "cases.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/deck_xml.hpp"
#include "recorder.hpp"
#include "self_test.hpp"

namespace {

using namespace demcal;
using namespace demcal::recgen;

std::string noise_text(const Case& c) {
  return c.noise_relative ? fmt::format("{:g} %", c.noise * 100) : fmt::format("{:g} mm", c.noise * 1e3);
}

/// Markdown table: case, kind, piece, effect, true parameters, camera.
void print_truth(const std::vector<const Case*>& cases) {
  fmt::print("| case | test | piece | hidden effect | true parameters | recording |\n");
  fmt::print("|---|---|---|---|---|---|\n");
  for (const Case* c : cases) {
    std::string params;
    for (const auto& d : hidden_effect_parameters(c->effect.name))
      params += fmt::format("{}{} = {:g}{}", params.empty() ? "" : ", ", d.name, c->effect.params.at(d.name),
                            d.unit.empty() ? "" : " " + d.unit);
    const std::string camera =
        c->kind == "drop-series" ? fmt::format("{} trials, noise {}", c->drop_heights.size(), noise_text(*c))
        : c->kind == "repose"
            ? fmt::format("profile r = -{0:g} .. {0:g} mm every {1:g} mm, noise {2}, {3} points dropped",
                          c->profile_half_width * 1e3, c->profile_step * 1e3, noise_text(*c), c->dropped_frames)
            : fmt::format("{:g} s at {:g} fps, noise {}, {} frames dropped", c->duration, c->fps,
                          noise_text(*c), c->dropped_frames);
    fmt::print("| {} | {} | {} on {} | {} | {} | {} |\n", c->name, c->kind, c->particle, c->surface,
               c->effect.name, params.empty() ? "-" : params, camera);
  }
}

/// Largest and root-mean-square difference of two series of a case, in noise sigmas.
struct Distance {
  double max = 0.0, rms = 0.0;
};
Distance distance(const Case& c, const Series& a, const Series& b) {
  Distance d;
  for (std::size_t i = 0; i < a.y.size(); ++i) {
    const double sigma = c.noise_relative ? c.noise * std::abs(a.y[i]) : c.noise;
    const double z = (b.y[i] - a.y[i]) / sigma;
    d.max = std::max(d.max, std::abs(z));
    d.rms += z * z;
  }
  d.rms = std::sqrt(d.rms / static_cast<double>(a.y.size()));
  return d;
}

/// The one base-model value a diagnosis fits first for a kind, as (interaction of the particle's
/// material with the surface, field): restitution for drops, static friction for sliding, rolling
/// friction for rolling.
double& fitted_value(io::Deck& deck, const Case& c) {
  const io::ParticleType* pt = deck.particle_type(c.particle);
  io::Interaction* in = deck.interaction(pt->material, c.surface);
  if (c.kind == "sliding") return in->static_friction;
  if (c.kind == "rolling") return in->rolling_friction;
  return in->restitution;
}

/// The base model (deck time step) with that one value fitted to `target` by golden-section
/// search on [0.6, 1.4] x the deck's value (restitution capped at 1); its distance from target.
Distance refit(const io::Deck& deck, const Case& c, const Series& target, double* fitted) {
  io::Deck d = deck;
  double& value = fitted_value(d, c);
  const double v0 = value;
  auto cost = [&](double v) {
    value = v;
    const Series s = simulate_case(d, c, false, 1.0);
    const Distance x = distance(c, target, s);
    return x.rms;
  };
  double lo = 0.3 * v0, hi = c.kind == "drop" || c.kind == "drop-series" ? std::min(1.0, 1.5 * v0) : 1.5 * v0;
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = hi - r * (hi - lo), b = lo + r * (hi - lo), fa = cost(a), fb = cost(b);
  for (int i = 0; i < 30; ++i) {
    if (fa < fb) {
      hi = b, b = a, fb = fa, a = hi - r * (hi - lo), fa = cost(a);
    } else {
      lo = a, a = b, fa = fb, b = lo + r * (hi - lo), fb = cost(b);
    }
  }
  *fitted = 0.5 * (lo + hi);
  value = *fitted;
  return distance(c, target, simulate_case(d, c, false, 1.0));
}

/// Per case, in noise sigmas (max and rms over the values): the discretisation floor (the base
/// model at the deck's time step, its first value refitted, against the base model at half the
/// step: what a diagnosis cannot explain away, it must stay near 1) and the effect (the same refit
/// against the hidden-effect recording without noise: what the diagnosis has to find). And what one
/// base simulation at the deck's time step costs (the diagnosis runs dozens).
void print_check(const io::Deck& deck, const Case& c) {
  if (c.kind == "repose") {
    // A pile is chaotic: no refit of one value makes two piles alike (the diagnosis averages
    // several and counts their scatter as noise); the heights show the effect's size instead.
    SimulationStats deck_stats;
    const Series base = simulate_case(deck, c, false, 1.0, &deck_stats);
    const Series base_half = simulate_case(deck, c, false, 0.5);
    const Series hidden = simulate_case(deck, c, true, 0.5);
    // Height and width (where the silhouette stands above 1 mm) of the pile, mm.
    auto shape = [](const Series& s) {
      double top = 0, lo = 0, hi = 0;
      for (std::size_t i = 0; i < s.y.size(); ++i) {
        top = std::max(top, s.y[i]);
        if (s.y[i] > 1e-3) lo = std::min(lo, s.x[i]), hi = std::max(hi, s.x[i]);
      }
      return fmt::format("{:.1f} x {:.0f}", top * 1e3, (hi - lo) * 1e3);
    };
    fmt::print("{:30} {:4} values  pile height x width (mm): {} at the deck's dt, {} at half, {} with the "
               "effect  base at dt {:.3g} s: {:.3f} s wall, {} steps\n",
               c.name, base.y.size(), shape(base), shape(base_half), shape(hidden), deck_stats.time_step,
               deck_stats.wall_time, deck_stats.steps);
    return;
  }
  SimulationStats deck_stats;
  simulate_case(deck, c, false, 1.0, &deck_stats);
  const Series base_half = simulate_case(deck, c, false, 0.5);
  const Series hidden = simulate_case(deck, c, true, 0.5);
  double v_floor = 0.0, v_effect = 0.0;
  const Distance floor = refit(deck, c, base_half, &v_floor);
  const Distance effect = refit(deck, c, hidden, &v_effect);
  const double runs = c.kind == "drop-series" ? static_cast<double>(c.drop_heights.size()) : 1.0;
  io::Deck d = deck;
  fmt::print("{:30} {:4} values  floor: max {:5.2f} rms {:5.2f} sigma (fit {:.4f})  effect: max {:6.1f} rms {:6.1f} "
             "sigma (fit {:.4f}, deck {:.4f})  base at dt {:.3g} s: {:.3f} s wall, {} steps\n",
             c.name, base_half.y.size(), floor.max, floor.rms, v_floor, effect.max, effect.rms, v_effect,
             fitted_value(d, c), deck_stats.time_step, deck_stats.wall_time / runs,
             static_cast<long>(static_cast<double>(deck_stats.steps) / runs));
  if (c.kind == "drop-series")
    for (std::size_t i = 0; i < hidden.y.size(); ++i)
      fmt::print("    H = {:5.1f} mm: rebound {:7.3f} mm (e {:.4f}) with the effect, {:7.3f} mm (e {:.4f}) without\n",
                 hidden.x[i] * 1e3, hidden.y[i] * 1e3, std::sqrt(hidden.y[i] / hidden.x[i]), base_half.y[i] * 1e3,
                 std::sqrt(base_half.y[i] / base_half.x[i]));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"demcal-recording-generator: the synthetic recordings of samples/diagnosis (base model "
               "plus one hidden effect per case, half the deck's time step, camera noise, dropped frames)."};
  std::string deck_path = "samples/diagnosis/deck.xml", out_dir;
  std::vector<std::string> only;
  bool list = false, truth = false, check = false, self_test = false;
  app.add_option("--deck", deck_path, "the sample deck")->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "write DIR/<case>/{experiment.xml, recording.csv}");
  app.add_option("--case", only, "only these cases (default: all)");
  app.add_flag("--list", list, "list the cases");
  app.add_flag("--truth", truth, "print the truth table (markdown)");
  app.add_flag("--self-test", self_test, "check the hidden laws against closed forms (exit 1 on a failure)");
  app.add_flag("--check", check, "print how far each effect moves the recording, and the base run's cost");
  CLI11_PARSE(app, argc, argv);

  try {
    std::vector<const Case*> cases;
    for (const Case& c : all_cases())
      if (only.empty() || std::find(only.begin(), only.end(), c.name) != only.end()) cases.push_back(&c);
    if (cases.size() < (only.empty() ? 1 : only.size())) {
      std::fprintf(stderr, "unknown case; the cases are:");
      for (const Case& c : all_cases()) std::fprintf(stderr, " %s", c.name.c_str());
      std::fprintf(stderr, "\n");
      return 2;
    }
    if (list) {
      for (const Case* c : cases) fmt::print("{:32} {:12} {} ({})\n", c->name, c->kind, c->title, c->effect.name);
      return 0;
    }
    if (truth) {
      print_truth(cases);
      return 0;
    }
    const io::Deck deck = io::read_deck_or_throw(deck_path);
    if (self_test) return run_self_test(deck) == 0 ? 0 : 1;
    // A case's deck lies next to --deck (the piles have their own: pile-deck.xml).
    std::map<std::string, io::Deck> decks;
    auto deck_of = [&](const Case& c) -> const io::Deck& {
      if (!decks.count(c.deck))
        decks[c.deck] = c.deck == std::filesystem::path(deck_path).filename().string()
                            ? deck
                            : io::read_deck_or_throw((std::filesystem::path(deck_path).parent_path() / c.deck).string());
      return decks.at(c.deck);
    };
    if (check) {
      for (const Case* c : cases) print_check(deck_of(*c), *c);
      return 0;
    }
    if (out_dir.empty()) {
      std::fprintf(stderr, "give --out DIR (or --list, --truth, --check, --self-test)\n");
      return 2;
    }
    for (const Case* c : cases) {
      SimulationStats stats;
      const Series clean = simulate_case(deck_of(*c), *c, true, 0.5, &stats);
      const Series recorded = add_tracking_noise(clean, *c);
      const std::filesystem::path dir = std::filesystem::path(out_dir) / c->name;
      std::filesystem::create_directories(dir);
      io::write_file_atomic((dir / "experiment.xml").string(), experiment_xml(*c));
      io::write_file_atomic((dir / "recording.csv").string(), recording_csv(*c, recorded));
      fmt::print("{:32} {:4} rows  dt {:.3g} s, {} steps, {:.2f} s wall\n", c->name, recorded.x.size(),
                 stats.time_step, stats.steps, stats.wall_time);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "demcal-recording-generator: %s\n", e.what());
    return 1;
  }
}
