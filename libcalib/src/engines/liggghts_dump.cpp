// Reading LIGGGHTS dumps (dump custom for single spheres, dump local of compute multisphere for
// bodies) into a refsolver::Trajectory: the header of liggghts_engine.hpp says what is read how.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "demcal/calib/liggghts_engine.hpp"

namespace demcal::calib {

namespace {

using Quat = std::array<double, 4>;

Quat qmul(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3], a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1], a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
std::array<double, 3> qrot(const Quat& q, const std::array<double, 3>& v) {
  const Quat p = qmul(qmul(q, {0, v[0], v[1], v[2]}), {q[0], -q[1], -q[2], -q[3]});
  return {p[1], p[2], p[3]};
}
Quat qnorm(const Quat& q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}

/// One dump block: its timestep and rows by column name.
struct Block {
  long step = 0;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    throw std::runtime_error(fmt::format("LIGGGHTS dump: no column '{}'", name));
  }
};

/// Blocks of a dump custom ("ITEM: ATOMS ...") or dump local ("ITEM: ENTRIES ...") file.
std::vector<Block> read_blocks(const std::string& path) {
  std::ifstream in(path);
  // The file name only: the run's folder is a fresh temporary one, and a reason that differs on
  // every run could not be grouped with its like in a campaign's failure records.
  const std::string name = std::filesystem::path(path).filename().string();
  if (!in) throw std::runtime_error(fmt::format("LIGGGHTS dump {} is missing (did the run fail?)", name));
  std::vector<Block> blocks;
  std::string line;
  long count = 0;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      blocks.emplace_back();
      if (!std::getline(in, line)) break;
      blocks.back().step = std::stol(line);
    } else if (line.rfind("ITEM: NUMBER OF", 0) == 0) {
      if (!std::getline(in, line)) break;
      count = std::stol(line);
    } else if (line.rfind("ITEM: ATOMS", 0) == 0 || line.rfind("ITEM: ENTRIES", 0) == 0) {
      if (blocks.empty()) throw std::runtime_error(fmt::format("LIGGGHTS dump {}: rows before a TIMESTEP", path));
      std::istringstream hs(line.substr(line.find(':') + 1));
      std::string c;
      hs >> c;  // "ATOMS" / "ENTRIES"
      while (hs >> c) blocks.back().columns.push_back(c);
      for (long i = 0; i < count; ++i) {
        if (!std::getline(in, line))
          throw std::runtime_error(fmt::format("LIGGGHTS dump {} is truncated at step {}", path, blocks.back().step));
        std::istringstream rs(line);
        std::vector<double> row;
        double v;
        while (rs >> v) row.push_back(v);
        if (row.size() != blocks.back().columns.size())
          throw std::runtime_error(fmt::format("LIGGGHTS dump {}: a row of {} values for {} columns", path,
                                               row.size(), blocks.back().columns.size()));
        blocks.back().rows.push_back(std::move(row));
      }
    }
  }
  return blocks;
}

}  // namespace

refsolver::Trajectory read_liggghts_dumps(const io::Deck& deck, const io::LiggghtsExport& ex,
                                          const std::string& directory) {
  refsolver::Trajectory traj;
  for (const auto& t : deck.particle_types) traj.type_names.push_back(t.name);
  const std::vector<Block> atoms = read_blocks(directory + "/" + ex.atom_dump);
  std::vector<Block> bodies;
  if (!ex.body_dump.empty()) bodies = read_blocks(directory + "/" + ex.body_dump);

  // Who is who: explicit atoms and bodies by their LIGGGHTS ids, factory ones numbered on.
  struct Who {
    long id;
    int tmpl;
  };
  std::map<long, Who> atom_who, body_who;
  for (std::size_t k = 0; k < ex.explicit_atoms.size(); ++k)
    atom_who[static_cast<long>(k) + 1] = {ex.explicit_atoms[k][0], static_cast<int>(ex.explicit_atoms[k][1])};
  for (std::size_t k = 0; k < ex.explicit_bodies.size(); ++k)
    body_who[static_cast<long>(k) + 1] = {ex.explicit_bodies[k][0], static_cast<int>(ex.explicit_bodies[k][1])};
  std::set<long> new_atoms, new_bodies;
  std::map<long, int> atom_template, body_template;
  for (const Block& b : atoms) {
    if (b.rows.empty()) continue;
    const int ci = b.col("id"), ct = b.col("type"), cr = b.col("radius");
    for (const auto& r : b.rows) {
      const long id = std::lround(r[ci]);
      if (atom_who.count(id) || new_atoms.count(id)) continue;
      new_atoms.insert(id);
      int best = -1;  // factory sphere: the template of its material with the nearest radius
      for (std::size_t k = 0; k < ex.templates.size(); ++k) {
        const auto& t = ex.templates[k];
        if (t.multisphere || t.atom_type != std::lround(r[ct])) continue;
        if (best < 0 || std::abs(t.radius - r[cr]) < std::abs(ex.templates[best].radius - r[cr])) best = static_cast<int>(k);
      }
      if (best < 0) throw std::runtime_error(fmt::format("LIGGGHTS dump: atom {} matches no template", id));
      atom_template[id] = best;
    }
  }
  for (const Block& b : bodies) {
    if (b.rows.empty()) continue;
    const int ci = b.col("c_b_id"), ct = b.col("c_b_type");
    for (const auto& r : b.rows) {
      const long id = std::lround(r[ci]);
      if (body_who.count(id) || new_bodies.count(id)) continue;
      new_bodies.insert(id);
      int tmpl = -1;
      for (std::size_t k = 0; k < ex.templates.size(); ++k)
        if (ex.templates[k].multisphere && ex.templates[k].clump_type == std::lround(r[ct])) tmpl = static_cast<int>(k);
      if (tmpl < 0) throw std::runtime_error(fmt::format("LIGGGHTS dump: body {} has an unknown clump type", id));
      body_template[id] = tmpl;
    }
  }
  long next = ex.first_factory_id;
  for (long id : new_atoms) atom_who[id] = {next++, atom_template[id]};
  for (long id : new_bodies) body_who[id] = {next++, body_template[id]};

  // Shapes, id order.
  std::map<long, refsolver::BodyShape> shapes;
  auto add_shape = [&](const Who& w) {
    const io::LiggghtsTemplate& t = ex.templates[static_cast<std::size_t>(w.tmpl)];
    refsolver::BodyShape s;
    s.id = w.id;
    s.type = t.particle_type;
    s.scale = t.scale;
    s.mass = t.mass;
    for (const auto& sp : t.spheres) s.spheres.push_back({{sp[0], sp[1], sp[2]}, sp[3], sp[4]});
    shapes[w.id] = s;
  };
  for (const auto& [lid, w] : atom_who) add_shape(w);
  for (const auto& [lid, w] : body_who) add_shape(w);
  for (auto& [id, s] : shapes) traj.shapes.push_back(s);

  // Frames by timestep.
  std::map<long, refsolver::Frame> frames;
  std::map<long, Quat> spin;  // single spheres: integrated orientation, by demcal id
  std::map<long, std::pair<double, std::array<double, 3>>> last_omega;
  for (const auto& [lid, w] : atom_who)
    spin[w.id] = w.id < static_cast<long>(deck.particles.size()) ? deck.particles[static_cast<std::size_t>(w.id)].orientation
                                                                  : Quat{1, 0, 0, 0};
  for (const Block& b : atoms) {
    refsolver::Frame& f = frames[b.step];
    f.t = static_cast<double>(b.step) * ex.time_step;
    if (b.rows.empty()) continue;
    const int ci = b.col("id"), cx = b.col("x"), cv = b.col("vx"), cw = b.col("omegax");
    for (const auto& r : b.rows) {
      const auto it = atom_who.find(std::lround(r[ci]));
      if (it == atom_who.end()) continue;
      const Who& w = it->second;
      const io::LiggghtsTemplate& t = ex.templates[static_cast<std::size_t>(w.tmpl)];
      const std::array<double, 3> omega{r[cw], r[cw + 1], r[cw + 2]};
      Quat& q = spin[w.id];
      if (auto lo = last_omega.find(w.id); lo != last_omega.end()) {
        // Trapezoidal spin between frames: rotate by the mean angular velocity times dt.
        const double dt = f.t - lo->second.first;
        const std::array<double, 3> m{0.5 * (omega[0] + lo->second.second[0]), 0.5 * (omega[1] + lo->second.second[1]),
                                      0.5 * (omega[2] + lo->second.second[2])};
        const double a = std::hypot(m[0], m[1], m[2]) * dt;
        if (a > 0) {
          const double s = std::sin(0.5 * a) / (a / dt);
          q = qnorm(qmul({std::cos(0.5 * a), m[0] * s, m[1] * s, m[2] * s}, q));
        }
      }
      last_omega[w.id] = {f.t, omega};
      refsolver::BodySample s;
      s.id = w.id;
      s.type = t.particle_type;
      s.orientation = q;
      const auto off = qrot(q, {t.spheres[0][0], t.spheres[0][1], t.spheres[0][2]});
      s.position = {r[cx] - off[0], r[cx + 1] - off[1], r[cx + 2] - off[2]};
      s.velocity = {r[cv], r[cv + 1], r[cv + 2]};
      s.angular_velocity = omega;
      f.bodies.push_back(s);
    }
  }
  for (const Block& b : bodies) {
    refsolver::Frame& f = frames[b.step];
    f.t = static_cast<double>(b.step) * ex.time_step;
    if (b.rows.empty()) continue;
    const int ci = b.col("c_b_id"), cx = b.col("c_b_x[1]"), cv = b.col("c_b_v[1]"), cq = b.col("c_b_q[1]"),
              cw = b.col("c_b_w[1]");
    for (const auto& r : b.rows) {
      const auto it = body_who.find(std::lround(r[ci]));
      if (it == body_who.end()) continue;
      const Who& w = it->second;
      const io::LiggghtsTemplate& t = ex.templates[static_cast<std::size_t>(w.tmpl)];
      refsolver::BodySample s;
      s.id = w.id;
      s.type = t.particle_type;
      s.position = {r[cx], r[cx + 1], r[cx + 2]};
      s.velocity = {r[cv], r[cv + 1], r[cv + 2]};
      s.angular_velocity = {r[cw], r[cw + 1], r[cw + 2]};
      // Principal frame -> world, then back to the template frame.
      const Quat& pa = t.principal_axes;
      s.orientation = qnorm(qmul({r[cq], r[cq + 1], r[cq + 2], r[cq + 3]}, {pa[0], -pa[1], -pa[2], -pa[3]}));
      f.bodies.push_back(s);
    }
  }
  const std::size_t expected = ex.explicit_atoms.size() + ex.explicit_bodies.size();
  for (auto& [step, f] : frames) {
    std::sort(f.bodies.begin(), f.bodies.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
    // Inserted bodies appear on the first step: a leading frame without them is left out.
    if (traj.frames.empty() && f.bodies.size() < expected) continue;
    traj.frames.push_back(std::move(f));
  }
  return traj;
}

}  // namespace demcal::calib
