// demcal simulate DECK -o DIR [--duration T] [--save-interval T] [--seed S] [--threads N]
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <fmt/core.h>

#include "command.hpp"
#include "common.hpp"
#include "demcal/io/units.hpp"
#include "demcal/refsolver/output.hpp"
#include "demcal/refsolver/solver.hpp"

namespace demcal::cli {

namespace {

/// A time option ("0.5", "500 ms"), or nothing when not given.
std::optional<double> parse_time(const std::string& option, const std::string& text) {
  if (text.empty()) return std::nullopt;
  const io::ParsedValue v = io::parse_scalar(text, io::Dimension::time);
  if (!v.value) throw UsageError(fmt::format("{} '{}': {}", option, text, v.error));
  if (!(*v.value > 0)) throw UsageError(fmt::format("{} '{}': must be > 0 s", option, text));
  return v.value;
}

/// A one-line progress bar on stderr, redrawn at most 10 times a second, shown only on a terminal
/// and only once the run has taken 2 s (short runs stay quiet).
class ProgressBar {
 public:
  ProgressBar() : enabled_(isatty(fileno(stderr)) != 0) {}
  void update(const refsolver::Progress& p) {
    if (!enabled_ || p.wall_seconds < 2.0 || p.duration <= 0) return;
    if (shown_ && p.wall_seconds - last_ < 0.1 && p.time < p.duration) return;
    last_ = p.wall_seconds;
    shown_ = true;
    const double f = std::min(1.0, p.time / p.duration);
    const int width = 30, filled = static_cast<int>(f * width);
    const double eta = f > 0 ? p.wall_seconds * (1 - f) / f : 0.0;
    fmt::print(stderr, "\r[{}{}] {:5.1f} %  t = {:.4g} s  {} steps  {:.0f} s left ",
               std::string(filled, '#'), std::string(width - filled, ' '), 100 * f, p.time, p.steps,
               eta);
    std::fflush(stderr);
  }
  void finish() {
    if (shown_) fmt::print(stderr, "\n");
  }

 private:
  bool enabled_;
  bool shown_ = false;
  double last_ = 0.0;
};

/// The kind of an instability from its message (run() keeps only the message when it does not
/// throw; see solver.hpp), so the rethrown error still maps to exit code 3 with the same text.
refsolver::InstabilityError::Kind kind_of(const std::string& message) {
  using Kind = refsolver::InstabilityError::Kind;
  if (message.find("kinetic energy") != std::string::npos) return Kind::kinetic_energy;
  if (message.find("overlap") != std::string::npos) return Kind::overlap;
  return Kind::non_finite;
}

}  // namespace

void add_simulate(CLI::App& app) {
  struct Args {
    std::string deck, out, duration, save_interval;
    unsigned long seed = 0;
    int threads = 1;
  };
  auto args = std::make_shared<Args>();
  app.description(
      "Run a deck with the bundled reference solver and write DIR/particles.csv (header\n"
      "t,id,type,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz; SI; one row per particle per saved time) and\n"
      "ParaView files (DIR/vtk/*.vtp per saved time, spheres and geometry, indexed by DIR/simulation.pvd).\n"
      "Every file is written atomically. At the end prints the steps, simulated and wall time, contacts\n"
      "per second and the largest overlap seen. Times take units (\"0.5 s\", \"2 ms\"). Exit codes: 2 bad\n"
      "deck or option, 3 the run became unstable (the message names the body; the output holds the\n"
      "states saved before the failure).");
  app.add_option("deck", args->deck, "Deck file (EDEM-style XML, demcal-deck format)")->required();
  app.add_option("-o,--output", args->out, "Output folder (created if missing)")->required();
  app.add_option("--duration", args->duration, "Simulated time (default: the deck's)");
  app.add_option("--save-interval", args->save_interval, "Time between saved states (default: the deck's)");
  app.add_option("--seed", args->seed, "Added to every factory's seed (default 0: the deck's seeds)")
      ->check(whole_number());
  app.add_option("--threads", args->threads, "Threads for the contact forces (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  app.callback([args] {
    check_output_folder(args->out, "-o");
    const io::Deck deck = load_deck(args->deck);
    refsolver::Options options;
    if (auto t = parse_time("--duration", args->duration)) options.duration = *t;
    if (auto t = parse_time("--save-interval", args->save_interval)) options.save_interval = *t;
    options.seed = args->seed;
    options.threads = args->threads;
    options.record_trajectory = false;     // streamed to disk by the observer
    options.throw_on_instability = false;  // keep (and write) the states saved before a failure
    ProgressBar bar;
    options.progress = [&bar](const refsolver::Progress& p) { bar.update(p); };

    std::filesystem::create_directories(args->out);
    refsolver::OutputObserver output(args->out);
    const refsolver::RunResult r = refsolver::run(deck, options, {&output});
    bar.finish();
    const refsolver::Summary& s = r.summary;
    for (const auto& w : s.warnings) fmt::print(stderr, "demcal: warning: {}\n", w);

    std::string text;
    text += fmt::format("Simulated {} ({} bodies, {} spheres)\n", args->deck, s.bodies, s.spheres);
    text += fmt::format("Termination          {}: {}\n", refsolver::to_string(s.termination), s.message);
    text += fmt::format("Steps                {} (time step {:.6g} s)\n", s.steps, s.time_step);
    text += fmt::format("Simulated time       {:.6g} s\n", s.simulated_time);
    text += fmt::format("Wall time            {:.3f} s (build {:.3f} s)\n", s.wall_time, s.build_time);
    text += fmt::format("Contacts per second  {:.4g} ({} contact evaluations)\n", s.contacts_per_second,
                        s.contacts_processed);
    if (s.max_overlap_body >= 0)
      text += fmt::format("Largest overlap      {:.3g} % of the smaller radius (body {}, t = {:.6g} s)\n",
                          100 * s.max_overlap_fraction, s.max_overlap_body, s.max_overlap_time);
    else
      text += "Largest overlap      none (no contact)\n";
    text += fmt::format("Output               {}/particles.csv, {}/simulation.pvd\n", args->out, args->out);
    print_result(text);
    if (s.termination == refsolver::Termination::unstable)
      throw refsolver::InstabilityError(kind_of(s.message), -1, "", s.simulated_time, s.steps, 0.0,
                                        s.message);
  });
}

}  // namespace demcal::cli
