// LIGGGHTS as a second engine: a deck written with io::export_liggghts, run by the `liggghts`
// executable (Debian package `liggghts`, LIGGGHTS-PUBLIC 3.8), its dumps read back into the same
// refsolver::Trajectory the bundled engine fills, so a rig's measure() sees no difference.
//
//   calib::LiggghtsRunOptions run;          // liggghts on PATH, one rank, a temporary folder
//   run.mpi_ranks = 2;                      // mpirun -np 2 liggghts -in main.in
//   calib::LiggghtsRun r = calib::run_liggghts(scene.deck, scene.options, run);
//   RepeatValue v = rig.measure(scene, r.trajectory);
//
// What the trajectory holds (docs/liggghts.md): every body that is not fixed, with the ids the
// bundled engine gives (explicit particles 0, 1, ... in deck order, then factory particles);
// frame times are step x time step; a multi-sphere body's state is fix multisphere's (centre of
// mass, velocity, angular velocity, orientation of the principal frame turned back to the
// template frame); a single sphere has no orientation in LIGGGHTS, so its orientation is
// integrated from the dumped angular velocities (trapezoidal, frame to frame: exact for a constant
// spin, otherwise an error of order |d omega| dt between frames). The first frame is left out when
// an inserted body is not there yet (LIGGGHTS inserts on the first step). Stop observers of
// RigScene do not run: the run goes to the scene's duration.
#pragma once

#include <stdexcept>
#include <string>

#include "demcal/io/deck.hpp"
#include "demcal/io/liggghts_export.hpp"
#include "demcal/refsolver/solver.hpp"
#include "demcal/refsolver/trajectory.hpp"

namespace demcal::calib {

struct LiggghtsRunOptions {
  /// LIGGGHTS executable: a path, or a name looked up on PATH. "" = "liggghts".
  std::string command;
  /// MPI ranks (>= 1); above 1 the run is `mpirun -np N` (with --oversubscribe, and
  /// --allow-run-as-root when run as root).
  int mpi_ranks = 1;
  /// Folder to run in; "" = a new temporary folder, removed after the run unless `keep`.
  std::string work_dir;
  bool keep = false;
  /// Export settings (duration, save interval and time step are taken from the run's Options
  /// when those are set there).
  io::LiggghtsExportOptions export_options;
  bool IsValid(std::string* error) const;
};

struct LiggghtsRun {
  refsolver::Trajectory trajectory;
  io::LiggghtsExport script;  ///< what was run (warnings, maps)
  double wall_time = 0.0;     ///< s, the liggghts process
  long steps = 0;
  std::string work_dir;       ///< where it ran (gone unless kept)
};

/// The executable `command` ("" = "liggghts") resolves to: itself when it contains a '/', else
/// the first match on PATH (folders skipped). Throws std::invalid_argument naming the Debian
/// package when not found, not executable or a folder (the command maps it to exit code 2).
std::string find_liggghts(const std::string& command = "");

/// A LIGGGHTS process ended by a signal (the out-of-memory killer, a kill, Ctrl-C), not by its own
/// error: the run says nothing about the scene, so a campaign does not keep it as a finished
/// repeat and simulates it again on resume. After Ctrl-C (SIGINT) run_liggghts raises SIGINT in the
/// calling process as well, since std::system ignores it there while the child runs.
struct LiggghtsInterrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The shell could not run the executable at all: exit code 127 (not found, such as a script whose
/// `#!` interpreter is missing) or 126 (found but not executable). Nothing ran, so the run says
/// nothing about the scene and no other run can succeed either: run_virtual_tests keeps no such
/// repeat in its store and throws this once after the batch, and a campaign stops. An
/// std::invalid_argument: the installation is bad input (exit code 2), as a missing one is.
struct LiggghtsNotRunnable : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Export `deck` with `options` (duration, save_interval, time_step override the deck's when > 0),
/// run it, read the dumps. Throws std::invalid_argument when LIGGGHTS is missing (find_liggghts)
/// or for invalid run options, LiggghtsNotRunnable when the shell could not run it,
/// std::runtime_error when it fails (with its exit code and the ERROR line of its log, or its last
/// lines on one line), LiggghtsInterrupted when a signal ended it.
LiggghtsRun run_liggghts(const io::Deck& deck, const refsolver::Options& options,
                         const LiggghtsRunOptions& run = {});

/// Read the dumps a run of `script` left in `directory` (the export's file names) into a
/// Trajectory of `deck`'s bodies. Throws std::runtime_error for a missing or malformed dump.
refsolver::Trajectory read_liggghts_dumps(const io::Deck& deck, const io::LiggghtsExport& script,
                                          const std::string& directory);

}  // namespace demcal::calib
