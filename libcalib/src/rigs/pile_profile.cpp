// Side silhouette and angle of repose of a pile of spheres (see pile_profile.hpp).
#include "demcal/calib/pile_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace demcal::calib {
namespace {

constexpr double kPi = 3.14159265358979323846;

void check_options(const PileProfileOptions& o) {
  auto bad = [](const std::string& what) {
    throw std::invalid_argument("pile profile: " + what);
  };
  if (o.view_count < 1) bad("view_count must be >= 1");
  if (!(o.bin_width >= 0.0) || !std::isfinite(o.bin_width)) bad("bin_width must be >= 0");
  if (!(o.band_low >= 0.0 && o.band_low < o.band_high && o.band_high <= 1.0))
    bad("the band needs 0 <= band_low < band_high <= 1");
  if (!(o.connect_gap >= 0.0) || !std::isfinite(o.connect_gap)) bad("connect_gap must be >= 0");
  if (o.min_points < 2) bad("min_points must be >= 2");
}

// Union-find with path halving; the root of a set is its smallest index, so the result does not
// depend on the order pairs are met in.
struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// The spheres of the largest connected cluster that rests on the plate (a sphere within the
// connecting gap of base_z), or of the largest cluster when none does (ties: the one holding the
// lowest index): grains still stuck in a lifted funnel are no pile. Pairs are
// found on a uniform grid whose cells are as large as the widest possible connecting distance, so
// only the 27 cells around a sphere can hold its partners.
std::vector<PileSphere> largest_cluster(const std::vector<PileSphere>& s, double connect_gap,
                                        double base_z) {
  const int n = static_cast<int>(s.size());
  double r_max = 0.0;
  for (const auto& p : s) r_max = std::max(r_max, p.radius);
  const double cell = std::max(2.0 * r_max * (1.0 + connect_gap), 1e-12);
  auto key = [](long i, long j, long k) {
    // 21 bits per axis: cells of a few mm cover kilometres, far beyond any scene.
    return ((i & 0x1FFFFF) << 42) | ((j & 0x1FFFFF) << 21) | (k & 0x1FFFFF);
  };
  std::unordered_map<long, std::vector<int>> grid;
  std::vector<std::array<long, 3>> cells(n);
  for (int a = 0; a < n; ++a) {
    for (int d = 0; d < 3; ++d) cells[a][d] = static_cast<long>(std::floor(s[a].centre[d] / cell));
    grid[key(cells[a][0], cells[a][1], cells[a][2])].push_back(a);
  }
  DisjointSets sets(n);
  for (int a = 0; a < n; ++a) {
    for (long di = -1; di <= 1; ++di)
      for (long dj = -1; dj <= 1; ++dj)
        for (long dk = -1; dk <= 1; ++dk) {
          auto it = grid.find(key(cells[a][0] + di, cells[a][1] + dj, cells[a][2] + dk));
          if (it == grid.end()) continue;
          for (int b : it->second) {
            if (b <= a) continue;
            double d2 = 0.0;
            for (int d = 0; d < 3; ++d) d2 += std::pow(s[a].centre[d] - s[b].centre[d], 2);
            const double reach = s[a].radius + s[b].radius +
                                 connect_gap * std::min(s[a].radius, s[b].radius);
            if (d2 < reach * reach) sets.unite(a, b);
          }
        }
  }
  std::vector<int> size(n, 0);
  std::vector<char> on_plate(n, 0);
  for (int a = 0; a < n; ++a) {
    const int root = sets.find(a);
    ++size[root];
    if (s[a].centre[2] - s[a].radius <= base_z + connect_gap * s[a].radius) on_plate[root] = 1;
  }
  const bool any_on_plate = std::find(on_plate.begin(), on_plate.end(), 1) != on_plate.end();
  int best = -1;
  for (int a = 0; a < n; ++a) {
    if (size[a] == 0 || (any_on_plate && !on_plate[a])) continue;  // not a root / not on the plate
    if (best < 0 || size[a] > size[best]) best = a;
  }
  std::vector<PileSphere> out;
  out.reserve(size[best]);
  for (int a = 0; a < n; ++a)
    if (sets.find(a) == best) out.push_back(s[a]);
  return out;
}

// Least-squares line h = intercept + slope r through the points (at least 2).
PileFlank fit_flank(const std::vector<double>& r, const std::vector<double>& h) {
  const int n = static_cast<int>(r.size());
  const double mr = std::accumulate(r.begin(), r.end(), 0.0) / n;
  const double mh = std::accumulate(h.begin(), h.end(), 0.0) / n;
  double srr = 0.0, srh = 0.0;
  for (int i = 0; i < n; ++i) {
    srr += (r[i] - mr) * (r[i] - mr);
    srh += (r[i] - mr) * (h[i] - mh);
  }
  PileFlank f;
  f.points = n;
  f.slope = srh / srr;
  f.intercept = mh - f.slope * mr;
  f.angle = std::atan(std::abs(f.slope));
  double ss = 0.0;
  for (int i = 0; i < n; ++i) ss += std::pow(h[i] - f.intercept - f.slope * r[i], 2);
  f.rms = std::sqrt(ss / n);
  return f;
}

struct Silhouette {
  long first_bin = 0;      // bin index of h[0]; bin k is centred at r = k * width
  std::vector<double> h;   // height above the plate, 0 where the plate shows
};

// Highest point of any disc at each bin centre: a disc (r_c, z_c, R) reaches z_c + sqrt(R^2 - d^2)
// at horizontal distance d < R from its centre.
Silhouette silhouette(const std::vector<PileSphere>& s, const PileProfileOptions& o,
                      double azimuth, double width) {
  const double ex = std::cos(azimuth), ey = std::sin(azimuth);
  std::vector<double> rc(s.size());
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < s.size(); ++i) {
    rc[i] = (s[i].centre[0] - o.axis_point[0]) * ex + (s[i].centre[1] - o.axis_point[1]) * ey;
    lo = std::min(lo, rc[i] - s[i].radius);
    hi = std::max(hi, rc[i] + s[i].radius);
  }
  Silhouette out;
  out.first_bin = static_cast<long>(std::floor(lo / width));
  const long last = static_cast<long>(std::ceil(hi / width));
  out.h.assign(static_cast<std::size_t>(last - out.first_bin + 1), 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double R = s[i].radius;
    const long k0 = static_cast<long>(std::ceil((rc[i] - R) / width));
    const long k1 = static_cast<long>(std::floor((rc[i] + R) / width));
    for (long k = k0; k <= k1; ++k) {
      const double d = k * width - rc[i];
      const double top = s[i].centre[2] + std::sqrt(std::max(0.0, R * R - d * d)) - o.base_z;
      double& slot = out.h[static_cast<std::size_t>(k - out.first_bin)];
      slot = std::max(slot, top);
    }
  }
  return out;
}

struct ViewResult {
  PileView view;
  Silhouette sil;
  std::size_t summit = 0;
  double height = 0.0, band_low = 0.0, band_high = 0.0;
};

ViewResult measure_view(const std::vector<PileSphere>& s, const PileProfileOptions& o,
                        double azimuth, double width) {
  ViewResult v;
  v.view.azimuth = azimuth;
  v.sil = silhouette(s, o, azimuth, width);
  const auto& h = v.sil.h;
  v.summit = static_cast<std::size_t>(std::max_element(h.begin(), h.end()) - h.begin());
  v.height = h[v.summit];
  v.band_low = o.band_low * v.height;
  v.band_high = o.band_high * v.height;
  auto r_of = [&](std::size_t i) { return (v.sil.first_bin + static_cast<long>(i)) * width; };
  // Walk outwards from the summit to the foot, keeping the bins inside the band. Also note where
  // the profile crosses the band's edges (linear between bins), for a flank too steep for the bins.
  auto walk = [&](int step, PileFlank* flank) {
    const long n = static_cast<long>(h.size());
    std::vector<double> fr, fh;
    long i = static_cast<long>(v.summit);
    long last_walked = i;
    double r_high = r_of(v.summit);  // where h falls through band_high
    bool above_high = h[v.summit] > v.band_high;
    while (i >= 0 && i < n && h[i] >= v.band_low) {
      if (h[i] <= v.band_high) {
        if (above_high) {
          const long prev = i - step;
          r_high = r_of(prev) + (r_of(i) - r_of(prev)) * (h[prev] - v.band_high) / (h[prev] - h[i]);
          above_high = false;
        }
        fr.push_back(r_of(i));
        fh.push_back(h[i]);
      }
      last_walked = i;
      i += step;
    }
    const double h_next = i >= 0 && i < n ? h[i] : 0.0;  // past the profile's end: the plate
    if (static_cast<int>(fr.size()) >= o.min_points) {
      *flank = fit_flank(fr, fh);
    } else {
      // Steeper than the bins resolve (a cohesive plug keeping the outlet's shape): the line
      // through the band's two crossings.
      double r_low = r_of(last_walked) + (r_of(i) - r_of(last_walked)) *
                                             (h[last_walked] - v.band_low) / (h[last_walked] - h_next);
      if (above_high) r_high = r_of(last_walked);  // fell through both edges between two bins
      const double run = std::max(std::abs(r_low - r_high), 1e-3 * width);
      flank->slope = -step * (v.band_high - v.band_low) / run;
      flank->intercept = v.band_low - flank->slope * r_low;
      flank->angle = std::atan(std::abs(flank->slope));
      flank->points = static_cast<int>(fr.size());
      flank->fitted = false;
    }
    flank->foot = r_of(static_cast<std::size_t>(last_walked));
  };
  walk(-1, &v.view.left);
  walk(+1, &v.view.right);
  return v;
}

double median_radius(const std::vector<PileSphere>& s) {
  std::vector<double> r(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) r[i] = s[i].radius;
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  return r[r.size() / 2];
}

}  // namespace

PileProfile measure_pile_profile(const std::vector<PileSphere>& spheres,
                                 const PileProfileOptions& options) {
  check_options(options);
  if (spheres.empty()) throw std::invalid_argument("pile profile: no spheres");
  for (const auto& s : spheres)
    if (!(s.radius > 0.0) || !std::isfinite(s.centre[0] + s.centre[1] + s.centre[2]))
      throw std::invalid_argument("pile profile: a sphere has a non-positive radius or a non-finite centre");

  const std::vector<PileSphere> pile =
      options.drop_strays ? largest_cluster(spheres, options.connect_gap, options.base_z) : spheres;
  const double width = options.bin_width > 0.0 ? options.bin_width : 0.5 * median_radius(pile);

  PileProfile out;
  out.bin_width = width;
  out.spheres_used = static_cast<int>(pile.size());
  out.spheres_dropped = static_cast<int>(spheres.size() - pile.size());
  for (int k = 0; k < options.view_count; ++k) {
    const double azimuth = options.first_view + kPi * k / options.view_count;
    ViewResult v = measure_view(pile, options, azimuth, width);
    out.left_angle += v.view.left.angle / options.view_count;
    out.right_angle += v.view.right.angle / options.view_count;
    v.view.r.resize(v.sil.h.size());
    for (std::size_t i = 0; i < v.sil.h.size(); ++i) v.view.r[i] = (v.sil.first_bin + static_cast<long>(i)) * width;
    v.view.h = v.sil.h;
    if (k == 0) {
      out.height = v.height;
      out.band_low = v.band_low;
      out.band_high = v.band_high;
      out.summit_r = (v.sil.first_bin + static_cast<long>(v.summit)) * width;
      out.r = v.view.r;
      out.h = v.view.h;
    }
    out.views.push_back(v.view);
  }
  out.mean_angle = 0.5 * (out.left_angle + out.right_angle);
  return out;
}

std::vector<PileSphere> frame_spheres(const refsolver::Trajectory& trajectory,
                                      const refsolver::Frame& frame) {
  std::unordered_map<long, const refsolver::BodyShape*> by_id;
  for (const auto& shape : trajectory.shapes) by_id[shape.id] = &shape;
  std::vector<PileSphere> out;
  for (const auto& body : frame.bodies) {
    auto it = by_id.find(body.id);
    if (it == by_id.end())
      throw std::runtime_error("pile profile: body " + std::to_string(body.id) + " has no shape");
    const auto& q = body.orientation;  // w x y z, template -> world
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    for (const auto& sp : it->second->spheres) {
      const auto& v = sp.offset;
      // v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
      const double cx = y * v[2] - z * v[1], cy = z * v[0] - x * v[2], cz = x * v[1] - y * v[0];
      const double dx = y * cz - z * cy, dy = z * cx - x * cz, dz = x * cy - y * cx;
      PileSphere ps;
      ps.centre = {body.position[0] + v[0] + 2 * (w * cx + dx),
                   body.position[1] + v[1] + 2 * (w * cy + dy),
                   body.position[2] + v[2] + 2 * (w * cz + dz)};
      ps.radius = sp.radius;
      out.push_back(ps);
    }
  }
  return out;
}

}  // namespace demcal::calib
