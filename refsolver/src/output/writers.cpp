// particles.csv and ParaView writers (see output.hpp for the folder layout).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "demcal/io/atomic_file.hpp"
#include "demcal/refsolver/geometry/walls.hpp"
#include "demcal/refsolver/output.hpp"
#include "demcal/refsolver/solver.hpp"

namespace demcal::refsolver {

namespace fs = std::filesystem;

const char* particles_csv_header() { return "t,id,type,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz"; }

std::string particles_csv_rows(const Frame& frame, const std::vector<std::string>& type_names) {
  std::string out;
  for (const auto& b : frame.bodies)
    // fmt's "{}" prints the shortest text that reads back as the same double.
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                   frame.t, b.id, type_names.at(b.type), b.position[0], b.position[1],
                   b.position[2], b.orientation[0], b.orientation[1], b.orientation[2],
                   b.orientation[3], b.velocity[0], b.velocity[1], b.velocity[2],
                   b.angular_velocity[0], b.angular_velocity[1], b.angular_velocity[2]);
  return out;
}

namespace {
std::string vtp_open(std::size_t points, std::size_t polys) {
  return fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
      "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" "
      "NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
      points, polys);
}
const char* vtp_close() { return "</Piece>\n</PolyData>\n</VTKFile>\n"; }
}  // namespace

std::string spheres_vtp(const Frame& frame, const std::vector<BodyShape>& shapes,
                        const std::vector<std::string>& type_names) {
  std::string pts, rad, ids, types, vel;
  std::size_t n = 0;
  for (const auto& b : frame.bodies) {
    const BodyShape& sh = shapes.at(static_cast<std::size_t>(b.id));
    const Eigen::Quaterniond q(b.orientation[0], b.orientation[1], b.orientation[2],
                               b.orientation[3]);
    const Eigen::Vector3d x(b.position.data()), v(b.velocity.data()),
        w(b.angular_velocity.data());
    for (const auto& s : sh.spheres) {
      const Eigen::Vector3d r = q * Eigen::Vector3d(s.offset.data());
      const Eigen::Vector3d p = x + r, u = v + w.cross(r);
      fmt::format_to(std::back_inserter(pts), "{} {} {}\n", p.x(), p.y(), p.z());
      fmt::format_to(std::back_inserter(vel), "{} {} {}\n", u.x(), u.y(), u.z());
      fmt::format_to(std::back_inserter(rad), "{}\n", s.radius);
      fmt::format_to(std::back_inserter(ids), "{}\n", b.id);
      fmt::format_to(std::back_inserter(types), "{}\n", b.type);
      ++n;
    }
  }
  std::string out = vtp_open(n, 0);
  out += "<PointData Scalars=\"radius\">\n";
  out += "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n" + rad + "</DataArray>\n";
  out += "<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n" + ids + "</DataArray>\n";
  out += "<DataArray type=\"Int32\" Name=\"type\" format=\"ascii\">\n" + types + "</DataArray>\n";
  out += "<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n" +
         vel + "</DataArray>\n</PointData>\n";
  // The type names, so a reader can map the integer codes back.
  for (std::size_t k = 0; k < type_names.size(); ++k)
    out += fmt::format("<!-- type {} = {} -->\n", k, type_names[k]);
  out += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n" + pts +
         "</DataArray>\n</Points>\n";
  out += vtp_close();
  return out;
}

std::string geometry_vtp(const Walls& walls, double plane_extent, int cylinder_segments) {
  std::string pts, conn, offs, wall;
  std::size_t np = 0, nt = 0;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const io::TriangleMesh m = walls.surface(static_cast<int>(w), plane_extent, cylinder_segments);
    for (const auto& v : m.vertices) fmt::format_to(std::back_inserter(pts), "{} {} {}\n", v[0], v[1], v[2]);
    for (const auto& t : m.triangles) {
      fmt::format_to(std::back_inserter(conn), "{} {} {}\n", t[0] + np, t[1] + np, t[2] + np);
      ++nt;
      fmt::format_to(std::back_inserter(offs), "{}\n", 3 * nt);
      fmt::format_to(std::back_inserter(wall), "{}\n", w);
    }
    np += m.vertices.size();
  }
  std::string out = vtp_open(np, nt);
  out += "<CellData Scalars=\"wall\">\n<DataArray type=\"Int32\" Name=\"wall\" format=\"ascii\">\n" +
         wall + "</DataArray>\n</CellData>\n";
  out += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n" + pts +
         "</DataArray>\n</Points>\n";
  out += "<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n" + conn +
         "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n" + offs +
         "</DataArray>\n</Polys>\n";
  out += vtp_close();
  return out;
}

namespace {
double auto_plane_extent(const Frame& f) {
  if (f.bodies.empty()) return 0.1;
  Eigen::Vector3d lo(f.bodies[0].position.data()), hi = lo;
  for (const auto& b : f.bodies) {
    lo = lo.cwiseMin(Eigen::Vector3d(b.position.data()));
    hi = hi.cwiseMax(Eigen::Vector3d(b.position.data()));
  }
  return std::max(0.1, 2.0 * (hi - lo).maxCoeff());
}

std::string vtk_name(const char* what, std::size_t k) {
  return fmt::format("vtk/{}_{:06d}.vtp", what, k);
}

std::string pvd(const std::vector<double>& times) {
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (std::size_t k = 0; k < times.size(); ++k) {
    out += fmt::format("<DataSet timestep=\"{}\" part=\"0\" file=\"{}\"/>\n", times[k],
                       vtk_name("spheres", k));
    out += fmt::format("<DataSet timestep=\"{}\" part=\"1\" file=\"{}\"/>\n", times[k],
                       vtk_name("geometry", k));
  }
  return out + "</Collection>\n</VTKFile>\n";
}
}  // namespace

void write_simulation_output(const Trajectory& trajectory, const io::Deck& deck,
                             const std::string& directory, const OutputOptions& options) {
  fs::create_directories(fs::path(directory) / "vtk");
  if (options.csv) {
    std::string csv = std::string(particles_csv_header()) + "\n";
    for (const auto& f : trajectory.frames) csv += particles_csv_rows(f, trajectory.type_names);
    io::write_file_atomic((fs::path(directory) / "particles.csv").string(), csv);
  }
  if (!options.vtk) return;
  Walls walls = Walls::build(deck);
  const double extent = options.plane_extent > 0
                            ? options.plane_extent
                            : (trajectory.frames.empty() ? 0.1
                                                         : auto_plane_extent(trajectory.frames[0]));
  std::vector<double> times;
  for (std::size_t k = 0; k < trajectory.frames.size(); ++k) {
    const Frame& f = trajectory.frames[k];
    walls.set_time(f.t);
    io::write_file_atomic((fs::path(directory) / vtk_name("spheres", k)).string(),
                          spheres_vtp(f, trajectory.shapes, trajectory.type_names));
    io::write_file_atomic((fs::path(directory) / vtk_name("geometry", k)).string(),
                          geometry_vtp(walls, extent, options.cylinder_segments));
    times.push_back(f.t);
  }
  io::write_file_atomic((fs::path(directory) / "simulation.pvd").string(), pvd(times));
}

OutputObserver::OutputObserver(std::string directory, OutputOptions options)
    : dir_(std::move(directory)), options_(options) {}

OutputObserver::~OutputObserver() {
  if (csv_) {  // a run that threw: drop the partial file rather than leave half a CSV
    std::fclose(csv_);
    std::error_code ec;
    fs::remove(fs::path(dir_) / "particles.csv.partial", ec);
  }
}

void OutputObserver::on_start(const System& system) {
  fs::create_directories(fs::path(dir_) / "vtk");
  type_names_ = system.type_names();
  shapes_ = system.shapes();
  times_.clear();
  plane_extent_ = options_.plane_extent > 0 ? options_.plane_extent : auto_plane_extent(system.frame());
  if (options_.csv) {
    const std::string tmp = (fs::path(dir_) / "particles.csv.partial").string();
    csv_ = std::fopen(tmp.c_str(), "wb");
    if (!csv_) throw std::runtime_error("cannot write " + tmp);
    std::fprintf(csv_, "%s\n", particles_csv_header());
  }
}

void OutputObserver::on_sample(double /*t*/, const System& system) {
  const Frame f = system.frame();
  if (csv_) {
    const std::string rows = particles_csv_rows(f, type_names_);
    if (std::fwrite(rows.data(), 1, rows.size(), csv_) != rows.size())
      throw std::runtime_error("cannot write " + dir_ + "/particles.csv.partial");
  }
  if (options_.vtk) {
    const std::size_t k = times_.size();
    io::write_file_atomic((fs::path(dir_) / vtk_name("spheres", k)).string(),
                          spheres_vtp(f, shapes_, type_names_));
    io::write_file_atomic((fs::path(dir_) / vtk_name("geometry", k)).string(),
                          geometry_vtp(system.walls(), plane_extent_, options_.cylinder_segments));
  }
  times_.push_back(f.t);
}

void OutputObserver::on_finish(const System& /*system*/, const Summary& /*summary*/) {
  if (csv_) {
    const bool ok = std::fflush(csv_) == 0;
    std::fclose(csv_);
    csv_ = nullptr;
    const fs::path tmp = fs::path(dir_) / "particles.csv.partial";
    if (!ok) throw std::runtime_error("cannot write " + tmp.string());
    fs::rename(tmp, fs::path(dir_) / "particles.csv");
  }
  if (options_.vtk) io::write_file_atomic((fs::path(dir_) / "simulation.pvd").string(), pvd(times_));
}

}  // namespace demcal::refsolver
