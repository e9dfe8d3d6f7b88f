// demcal bench [--spheres N] [--threads N] [--steps N]
#include <memory>
#include <string>

#include <fmt/core.h>

#include "command.hpp"
#include "common.hpp"
#include "demcal/refsolver/bench.hpp"
#include "demcal/refsolver/solver.hpp"

namespace demcal::cli {

void add_bench(CLI::App& app) {
  struct Args {
    long spheres = 4000;
    long steps = 20000;
    int threads = 1;
  };
  auto args = std::make_shared<Args>();
  app.description(
      "Time the reference solver on the benchmark scene (refsolver/bench.hpp; the same scene for LIGGGHTS\n"
      "is samples/bench/): N soft spheres of radius 3 mm on a jittered lattice in a square box, settling\n"
      "under gravity with Hertz-Mindlin, friction and rolling friction, time step 2e-5 s, no output.\n"
      "Prints sphere-steps per second, contacts per second and the wall time of the stepping loop.");
  app.add_option("--spheres", args->spheres, "Number of spheres N")->check(CLI::Range(1L, 100000000L));
  app.add_option("--steps", args->steps, "Number of time steps")->check(CLI::Range(1L, 1000000000L));
  app.add_option("--threads", args->threads, "Threads for the contact forces")->check(CLI::Range(1, 256));
  app.callback([args] {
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
    print_result(text);
  });
}

}  // namespace demcal::cli
