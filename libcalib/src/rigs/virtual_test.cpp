// The virtual-test framework of virtual_test.hpp: spec checks, scenes built serially (so a bad spec
// throws before anything runs), repeats run on the job pool, each measured by its rig, failures
// recorded per repeat, statistics over the successful ones.
#include "demcal/calib/virtual_test.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "demcal/calib/jobs.hpp"
#include "demcal/calib/liggghts_engine.hpp"
#include "demcal/calib/repeat_cache.hpp"
#include "demcal/refsolver/output.hpp"
#include "text_trim.hpp"

namespace demcal::calib {

namespace {

std::string setup_names(const Rig& rig) {
  std::string s;
  for (const auto& p : rig.setup) s += (s.empty() ? "" : ", ") + std::string(p.name);
  return s.empty() ? "none" : s;
}

/// Run `body` (which simulates and fills `out`) and record its wall time; every exception ends up
/// in out.failure (out of memory and a signalled LIGGGHTS marked transient), so a repeat never throws.
template <class Body>
void guarded_repeat(RepeatResult& out, Body&& body) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    body();
  } catch (const std::bad_alloc&) {
    out.failure = "out of memory";
    out.transient = true;
  } catch (const LiggghtsInterrupted& e) {
    out.failure = e.what();
    out.transient = true;
  } catch (const std::exception& e) {
    out.failure = e.what();
  }
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Measure a finished run's trajectory into `out`.
void measure_into(const Rig& rig, const RigScene& scene, const refsolver::Trajectory& trajectory,
                  RepeatResult& out) {
  out.result = rig.measure(scene, trajectory);
  out.ok = std::isfinite(out.result.value);
  if (!out.ok) out.failure = "the measurement is not a finite number";
}

/// One repeat on LIGGGHTS: the same scene exported and run to its duration, measured the same way.
/// Returns LiggghtsNotRunnable's message when the executable could not be run (the repeat then
/// failed with it, transient), "" otherwise.
std::string run_repeat_liggghts(const Rig& rig, RigScene& scene, const TestOptions& test, RepeatResult& out) {
  LiggghtsRunOptions run;
  run.command = test.liggghts_command;
  run.mpi_ranks = test.mpi_ranks;
  std::string not_runnable;
  guarded_repeat(out, [&] {
    LiggghtsRun r;
    try {
      r = run_liggghts(scene.deck, scene.options, run);
    } catch (const LiggghtsNotRunnable& e) {
      not_runnable = out.failure = e.what();
      out.transient = true;  // the installation's fault, not the scene's: never kept
      return;
    }
    out.simulated_time = r.trajectory.frames.empty() ? 0.0 : r.trajectory.frames.back().t;
    out.steps = r.steps;
    measure_into(rig, scene, r.trajectory, out);
  });
  return not_runnable;
}

/// One repeat: run the scene on the bundled engine (one thread), measure it, fill `out`. Throws
/// nothing the caller must handle: every failure ends up in out.failure.
void run_repeat(const Rig& rig, RigScene& scene, const std::string& vtk_dir, int index,
                RepeatResult& out) {
  refsolver::Options options = scene.options;
  options.threads = 1;  // determinism and fair sharing: parallelism is across repeats
  options.throw_on_instability = false;
  options.record_trajectory = true;
  std::vector<refsolver::Observer*> observers;
  if (scene.stop) observers.push_back(scene.stop.get());
  std::unique_ptr<refsolver::OutputObserver> output;
  guarded_repeat(out, [&] {
    if (!vtk_dir.empty()) {
      const std::string dir = (std::filesystem::path(vtk_dir) / fmt::format("repeat_{}", index)).string();
      output = std::make_unique<refsolver::OutputObserver>(dir);
      observers.push_back(output.get());
    }
    const refsolver::RunResult r = refsolver::run(scene.deck, options, observers);
    out.simulated_time = r.summary.simulated_time;
    out.steps = r.summary.steps;
    if (r.summary.termination == refsolver::Termination::unstable)
      out.failure = "unstable simulation: " + r.summary.message;
    else
      measure_into(rig, scene, r.trajectory, out);
  });
}

}  // namespace

std::vector<BlendComponent> parse_blend(const std::string& text) {
  std::vector<BlendComponent> blend;
  std::stringstream ss(text);
  std::string item;
  double sum = 0.0;
  while (std::getline(ss, item, ',')) {
    item = trim(item);
    const auto colon = item.rfind(':');
    if (colon == std::string::npos)
      throw std::invalid_argument(fmt::format("blend '{}': expected TYPE:FRACTION, got '{}'", text, item));
    BlendComponent c;
    c.type = trim(item.substr(0, colon));
    const std::string f = trim(item.substr(colon + 1));
    std::size_t used = 0;
    try {
      c.mass_fraction = std::stod(f, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (c.type.empty() || used == 0 || used != f.size() || !std::isfinite(c.mass_fraction) ||
        c.mass_fraction <= 0 || c.mass_fraction > 1)
      throw std::invalid_argument(fmt::format(
          "blend '{}': '{}' needs a particle type and a mass fraction in (0, 1]", text, item));
    for (const auto& b : blend)
      if (b.type == c.type)
        throw std::invalid_argument(fmt::format("blend '{}': type '{}' is given twice", text, c.type));
    sum += c.mass_fraction;
    blend.push_back(c);
  }
  if (blend.empty()) throw std::invalid_argument("blend is empty: expected e.g. \"Chicken:0.6,Peanut:0.4\"");
  if (std::abs(sum - 1.0) > 0.005)
    throw std::invalid_argument(fmt::format("blend '{}': mass fractions sum to {}, not 1", text, sum));
  return blend;
}

bool TestOptions::IsValid(std::string* error) const {
  std::string e;
  if (repeats < 1) e = fmt::format("repeats must be >= 1, got {}", repeats);
  else if (jobs < 0) e = fmt::format("jobs must be >= 0 (0 = all cores), got {}", jobs);
  else if (engine != "bundled" && engine != "liggghts")
    e = fmt::format("engine must be \"bundled\" or \"liggghts\", got \"{}\"", engine);
  else if (mpi_ranks < 1) e = fmt::format("mpi_ranks must be >= 1, got {}", mpi_ranks);
  if (error) *error = e;
  return e.empty();
}

double setup_value(const Rig& rig, const TestSpec& spec, std::string_view name) {
  for (const auto& p : rig.setup) {
    if (p.name != name) continue;
    const auto it = spec.setup.find(std::string(name));
    return it != spec.setup.end() ? it->second : p.default_value;
  }
  throw std::invalid_argument(fmt::format("the {} test has no set-up value '{}' (it takes: {})",
                                          rig.kind, name, setup_names(rig)));
}

double Measurement::display_value() const { return value / io::display_factor(display_unit, dimension); }

double Measurement::half_width_95() const {
  constexpr double kZ95 = 1.959963984540054;  // two-sided 95 % point of the normal distribution
  return repeats_ok > 1 && std::isfinite(std_error) ? kZ95 * std_error : 0.0;
}

int Measurement::repeats_for_half_width(double tolerance) const {
  const double r = half_width_95() / tolerance;
  return static_cast<int>(std::ceil(repeats_ok * r * r));
}

std::string Measurement::text() const {
  const double f = io::display_factor(display_unit, dimension);
  const std::string unit = display_unit.empty() ? "" : " " + display_unit;
  // The spread of one repeat and how well the mean is known, named: a bare "+-" reads as either.
  std::string s = fmt::format("{} {:.4g}{}", quantity, value / f, unit);
  if (repeats_ok > 1) s += fmt::format(", SD {:.2g}, standard error {:.2g}", std_dev / f, std_error / f);
  s += fmt::format(" ({} repeat{}", repeats_ok, repeats_ok == 1 ? "" : "s");
  s += repeats_failed > 0 ? fmt::format(", {} failed)\n", repeats_failed) : ")\n";
  for (const auto& [name, v] : extras) s += fmt::format("  {} {:.4g}\n", name, v);
  for (const auto& r : repeats)
    if (!r.ok) s += fmt::format("  seed {} failed: {}\n", r.seed, r.failure);
  s += fmt::format("  wall time {:.3g} s, simulated time {:.4g} s\n", wall_time, simulated_time);
  return s;
}

std::string Measurement::json() const {
  using nlohmann::ordered_json;
  const double f = io::display_factor(display_unit, dimension);
  ordered_json j;
  j["kind"] = kind;
  j["quantity"] = quantity;
  j["unit"] = display_unit;
  j["value"] = value / f;
  j["std_dev"] = std_dev / f;
  j["std_error"] = std_error / f;
  j["value_si"] = value;
  j["std_dev_si"] = std_dev;
  j["si_unit"] = std::string(io::si_unit(dimension));
  j["repeats_ok"] = repeats_ok;
  j["repeats_failed"] = repeats_failed;
  j["extras"] = ordered_json::object();
  for (const auto& [k, v] : extras) j["extras"][k] = v;
  j["wall_time"] = wall_time;
  j["simulated_time"] = simulated_time;
  ordered_json sp;
  sp["kind"] = spec.kind;
  sp["particle"] = spec.particle;
  sp["blend"] = ordered_json::array();
  for (const auto& b : spec.blend) sp["blend"].push_back({{"type", b.type}, {"mass_fraction", b.mass_fraction}});
  sp["surface"] = spec.surface;
  if (!spec.funnel.empty()) sp["funnel"] = spec.funnel;
  sp["setup"] = ordered_json::object();
  for (const auto& [k, v] : spec.setup) sp["setup"][k] = v;
  j["spec"] = sp;
  j["repeats"] = ordered_json::array();
  for (const auto& r : repeats) {
    ordered_json rj;
    rj["seed"] = r.seed;
    rj["ok"] = r.ok;
    if (!r.ok) rj["failure"] = r.failure;
    rj["value_si"] = r.result.value;
    rj["extras"] = ordered_json::object();
    for (const auto& [k, v] : r.result.extras) rj["extras"][k] = v;
    if (!r.result.series.empty()) {
      rj["series"] = ordered_json::object();
      for (const auto& [k, v] : r.result.series) rj["series"][k] = v;
    }
    rj["wall_time"] = r.wall_time;
    rj["simulated_time"] = r.simulated_time;
    rj["steps"] = r.steps;
    j["repeats"].push_back(rj);
  }
  return j.dump(2) + "\n";
}

namespace {

const Rig& checked_rig(const TestSpec& spec) {
  const Rig* rig = find_rig(spec.kind);
  if (!rig) {
    std::string kinds;
    for (const Rig& r : rigs()) kinds += (kinds.empty() ? "" : ", ") + std::string(r.kind);
    throw std::invalid_argument(fmt::format("unknown test '{}' (known: {})", spec.kind, kinds));
  }
  for (const auto& [name, v] : spec.setup) {
    setup_value(*rig, spec, name);  // throws for a name the rig does not take
    if (!std::isfinite(v))
      throw std::invalid_argument(fmt::format("set-up value {} must be finite", name));
  }
  return *rig;
}

/// Mean, spread and totals over the successful repeats of m.
void summarise(Measurement& m) {
  double sum = 0.0;
  std::map<std::string, std::pair<double, int>> extra_sums;
  for (const auto& r : m.repeats) {
    m.simulated_time += r.simulated_time;
    m.wall_time += r.wall_time;
    if (!r.ok) { ++m.repeats_failed; continue; }
    ++m.repeats_ok;
    sum += r.result.value;
    for (const auto& [k, v] : r.result.extras) {
      auto& e = extra_sums[k];
      e.first += v;
      ++e.second;
    }
  }
  if (m.repeats_ok == 0) return;
  m.value = sum / m.repeats_ok;
  double ss = 0.0;
  for (const auto& r : m.repeats)
    if (r.ok) ss += (r.result.value - m.value) * (r.result.value - m.value);
  m.std_dev = m.repeats_ok > 1 ? std::sqrt(ss / (m.repeats_ok - 1)) : 0.0;
  m.std_error = m.std_dev / std::sqrt(static_cast<double>(m.repeats_ok));
  for (const auto& [k, e] : extra_sums) m.extras[k] = e.first / e.second;
}

}  // namespace

std::vector<Measurement> run_virtual_tests(const std::vector<TestCase>& cases, const TestOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  const auto repeats = static_cast<std::size_t>(options.repeats);

  // Scenes first, serially: a spec the deck cannot serve throws here, before any simulation.
  // A repeat found in the cache needs no scene.
  struct Job {
    std::size_t test, repeat;
    std::string key;
    RigScene scene;
  };
  std::vector<Measurement> out(cases.size());
  std::vector<const Rig*> rig_of(cases.size());
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const TestCase& c = cases[i];
    const Rig& rig = checked_rig(c.spec);
    rig_of[i] = &rig;
    Measurement& m = out[i];
    m.kind = std::string(rig.kind);
    m.quantity = std::string(rig.quantity);
    m.dimension = rig.dimension;
    m.display_unit = std::string(rig.display_unit);
    m.spec = c.spec;
    m.repeats.resize(repeats);
    std::optional<RepeatKeys> keys;  // made at the first repeat that needs a key, once per case
    for (std::size_t k = 0; k < repeats; ++k) {
      const unsigned long seed = options.seed + c.seed_offset + k;
      m.repeats[k].seed = seed;
      std::string key;
      if (options.cache) {
        // The key of what the scene feels; a store written before answers under its earlier keys.
        if (!keys) keys.emplace(c.deck, c.spec, options.engine, options.mpi_ranks);  // engines differ
        key = keys->scene(seed);
        auto hit = options.cache->find(key);
        if (!hit)
          for (const std::string& earlier : keys->earlier(seed))
            if (earlier != key && (hit = options.cache->find(earlier))) break;
        if (hit) {
          m.repeats[k] = *hit;
          continue;
        }
      }
      jobs.push_back({i, k, std::move(key), rig.build(c.deck, c.spec, seed)});
    }
  }

  std::mutex store_mutex;
  std::string store_error;  // the first failure to keep a finished repeat: the store is incomplete
  std::string not_runnable;  // LIGGGHTS could not be run (LiggghtsNotRunnable): the jobs left do not try
  std::atomic<bool> cannot_run{false};
  const auto status = run_jobs(
      static_cast<int>(jobs.size()), options.jobs,
      [&](int j) {
        Job& job = jobs[static_cast<std::size_t>(j)];
        RepeatResult& r = out[job.test].repeats[job.repeat];
        std::string vtk;
        if (!options.vtk_dir.empty())
          vtk = cases.size() == 1 ? options.vtk_dir
                                  : (std::filesystem::path(options.vtk_dir) / fmt::format("case_{}", job.test)).string();
        if (options.engine == "liggghts") {
          if (cannot_run) {
            r.failure = "not run: the LIGGGHTS executable could not be run";
            r.transient = true;
          } else if (std::string why = run_repeat_liggghts(*rig_of[job.test], job.scene, options, r); !why.empty()) {
            const std::lock_guard<std::mutex> lock(store_mutex);
            if (not_runnable.empty()) not_runnable = why;
            cannot_run = true;
          }
        } else
          run_repeat(*rig_of[job.test], job.scene, vtk, static_cast<int>(job.repeat), r);
        job.scene = RigScene{};  // free the scene's memory as soon as it has run
        if (options.cache && !r.transient) {
          try {
            options.cache->store(job.key, r);
          } catch (const std::exception& e) {
            const std::lock_guard<std::mutex> lock(store_mutex);
            if (store_error.empty()) store_error = e.what();
          }
        }
        if (!r.ok) throw std::runtime_error(r.failure);  // counted as failed by the pool's progress
      },
      options.progress);
  (void)status;  // run_repeat already recorded every failure in the repeats
  if (!not_runnable.empty()) throw LiggghtsNotRunnable(not_runnable);  // once, not as N failed repeats
  if (!store_error.empty())
    throw std::runtime_error("cannot keep finished simulations in the store (a resume would redo them): " + store_error);
  for (Measurement& m : out) summarise(m);
  return out;
}

Measurement run_virtual_test(const io::Deck& deck, const TestSpec& spec, const TestOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Measurement> m = run_virtual_tests({TestCase{deck, spec}}, options);
  // One test: the batch's wall time is the test's (summarise added up the repeats' own times).
  m[0].wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return std::move(m[0]);
}

}  // namespace demcal::calib
