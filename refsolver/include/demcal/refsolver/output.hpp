// Writing a run: particles.csv (the deck format's trajectory contract) and ParaView files.
//
// Layout of an output folder:
//   particles.csv                   t,id,type,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz (SI, one row per
//                                   particle per saved time, shortest round-trip digits)
//   vtk/spheres_NNNNNN.vtp          per saved time: one point per sphere with radius, id, type and
//                                   the velocity of the sphere centre
//   vtk/geometry_NNNNNN.vtp         per saved time: the wall surfaces (Walls::surface), cell data
//                                   "wall" = geometry index
//   simulation.pvd                  ParaView index of both series (part 0 spheres, part 1 geometry)
// Every file is written atomically (io::write_file_atomic, or a temporary file renamed at the end
// for the streamed CSV), so a reader never sees half a file.
//
// Two ways: write_simulation_output() after run() from the Trajectory (needs the frames kept), or
// an OutputObserver passed to run() that writes each saved state as it comes (for long runs with
// Options::record_trajectory = false).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "demcal/io/deck.hpp"
#include "demcal/refsolver/observer.hpp"
#include "demcal/refsolver/trajectory.hpp"

namespace demcal::refsolver {

class Walls;

struct OutputOptions {
  /// Write particles.csv.
  bool csv = true;
  /// Write the ParaView files (vtk/ and simulation.pvd).
  bool vtk = true;
  /// Side of the square drawn for an infinite plane, m. 0 = twice the extent of the bodies at the
  /// first saved time (at least 0.1 m).
  double plane_extent = 0.0;
  /// Segments of a cylinder's drawing (>= 3).
  int cylinder_segments = 48;
};

/// The header line of particles.csv, without newline.
const char* particles_csv_header();
/// particles.csv rows of one frame (with a trailing newline each).
std::string particles_csv_rows(const Frame& frame, const std::vector<std::string>& type_names);
/// A VTK PolyData (.vtp, ASCII) of every sphere of a frame.
std::string spheres_vtp(const Frame& frame, const std::vector<BodyShape>& shapes,
                        const std::vector<std::string>& type_names);
/// A VTK PolyData (.vtp, ASCII) of all wall surfaces at the walls' current time.
std::string geometry_vtp(const Walls& walls, double plane_extent, int cylinder_segments);

/// Write a whole trajectory into `directory` (created if missing). The walls are rebuilt from the
/// deck and moved to each frame's time. Throws std::runtime_error when a file cannot be written.
void write_simulation_output(const Trajectory& trajectory, const io::Deck& deck,
                             const std::string& directory, const OutputOptions& options = {});

/// Streams every saved state of a run into `directory` (see the layout above).
class OutputObserver : public Observer {
 public:
  explicit OutputObserver(std::string directory, OutputOptions options = {});
  ~OutputObserver() override;
  void on_start(const System& system) override;
  void on_sample(double t, const System& system) override;
  void on_finish(const System& system, const Summary& summary) override;

 private:
  std::string dir_;
  OutputOptions options_;
  std::vector<std::string> type_names_;
  std::vector<BodyShape> shapes_;
  std::vector<double> times_;
  std::FILE* csv_ = nullptr;
  double plane_extent_ = 0.0;
};

}  // namespace demcal::refsolver
