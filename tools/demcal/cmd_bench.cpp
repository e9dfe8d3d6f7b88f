// demcal bench [--spheres N] [--threads N] [--steps N] [--engine liggghts [--mpi N] [--liggghts PATH]]
#include <memory>
#include <string>

#include <fmt/core.h>

#include "command.hpp"
#include "common.hpp"
#include "demcal/calib/liggghts_engine.hpp"
#include "demcal/refsolver/bench.hpp"
#include "demcal/refsolver/solver.hpp"

namespace demcal::cli {

void add_bench(CLI::App& app) {
  struct Args {
    long spheres = 4000;
    long steps = 20000;
    int threads = 1;
    std::string engine = "bundled", liggghts;
    int mpi = 1;
  };
  auto args = std::make_shared<Args>();
  app.description(
      "Time the reference solver on the benchmark scene (refsolver/include/demcal/refsolver/bench.hpp;\n"
      "the same scene for LIGGGHTS is samples/bench/): N soft spheres of radius 3 mm on a jittered\n"
      "lattice in a square box, settling under gravity with Hertz-Mindlin, friction and rolling\n"
      "friction, time step 2e-5 s, no output.\n"
      "Prints sphere-steps per second, contacts per second and the wall time of the stepping loop.\n"
      "--engine liggghts also exports the same deck (demcal convert --to liggghts), runs it on LIGGGHTS\n"
      "(--mpi N ranks) in the same session and prints both engines' figures side by side.");
  app.add_option("--spheres", args->spheres, "Number of spheres N")->check(CLI::Range(1L, 100000000L))->capture_default_str();
  app.add_option("--steps", args->steps, "Number of time steps")->check(CLI::Range(1L, 1000000000L))->capture_default_str();
  app.add_option("--threads", args->threads, "Threads for the contact forces")->check(CLI::Range(1, 256))->capture_default_str();
  app.add_option("--engine", args->engine, "bundled (default), or liggghts: both engines, side by side")
      ->check(CLI::IsMember({"bundled", "liggghts"}));
  app.add_option("--mpi", args->mpi, "--engine liggghts: MPI ranks for LIGGGHTS")->check(CLI::Range(1, 1024));
  app.add_option("--liggghts", args->liggghts, "--engine liggghts: the executable (default: liggghts on PATH)");
  app.callback([args] {
    if (args->engine == "liggghts") calib::find_liggghts(args->liggghts);  // fail before the bundled run
    refsolver::BenchSpec spec;
    spec.spheres = args->spheres;
    spec.steps = args->steps;
    const io::Deck deck = refsolver::bench_deck(spec);
    refsolver::Options options;
    options.threads = args->threads;
    options.record_trajectory = false;
    const refsolver::Summary s = refsolver::run(deck, options).summary;
    std::string text;
    text += fmt::format("Bench                {} spheres, box side {:.4g} m, {} steps of {:.3g} s, {} thread(s)\n",
                        s.spheres, refsolver::bench_box_side(spec.spheres), s.steps, s.time_step,
                        args->threads);
    text += fmt::format("Termination          {}: {}\n", refsolver::to_string(s.termination), s.message);
    text += fmt::format("Build time           {:.3f} s\n", s.build_time);
    text += fmt::format("Wall time            {:.3f} s\n", s.wall_time);
    text += fmt::format("Sphere-steps/s       {:.4g}\n", s.sphere_steps_per_second);
    text += fmt::format("Contacts/s           {:.4g} ({:.3g} contacts per step on average)\n",
                        s.contacts_per_second,
                        s.steps > 0 ? static_cast<double>(s.contacts_processed) / s.steps : 0.0);
    text += fmt::format("Neighbour rebuilds   {}\n", s.neighbour_rebuilds);
    text += fmt::format("Largest overlap      {:.3g} % of the radius\n", 100 * s.max_overlap_fraction);
    if (args->engine == "liggghts") {
      calib::LiggghtsRunOptions run;
      run.command = args->liggghts;
      run.mpi_ranks = args->mpi;
      refsolver::Options lo;
      lo.save_interval = deck.simulation.duration;  // two frames: the bench times stepping, not output
      const calib::LiggghtsRun r = calib::run_liggghts(deck, lo, run);
      const double rate = r.wall_time > 0 ? static_cast<double>(s.spheres) * r.steps / r.wall_time : 0.0;
      text += fmt::format("\nLIGGGHTS 3.8         the same deck exported, {} rank(s), {} steps\n", args->mpi, r.steps);
      text += fmt::format("Wall time            {:.3f} s (the whole process: start-up, insertion, stepping)\n", r.wall_time);
      text += fmt::format("Sphere-steps/s       {:.4g}\n", rate);
      text += fmt::format("Ratio                demcal / LIGGGHTS wall time {:.3f} (one run each, this session)\n",
                          r.wall_time > 0 ? (s.wall_time + s.build_time) / r.wall_time : 0.0);
    }
    print_result(text);
  });
}

}  // namespace demcal::cli
