#include "geometry/mesh_index.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>

#include "geometry/triangle.hpp"

namespace demcal::refsolver::geometry {
namespace {

int find(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}
void unite(std::vector<int>& parent, int i, int j) {
  i = find(parent, i);
  j = find(parent, j);
  if (i != j) parent[std::max(i, j)] = std::min(i, j);  // the lower index is the root: deterministic
}

}  // namespace

MeshIndex::MeshIndex(const io::TriangleMesh& mesh, double seam_angle) : cos_seam_(std::cos(seam_angle)) {
  const int nv = static_cast<int>(mesh.vertices.size());
  for (const auto& v : mesh.vertices)
    for (double x : v)
      if (!std::isfinite(x)) throw std::invalid_argument("mesh has a non-finite vertex coordinate");
  for (const auto& t : mesh.triangles)
    for (int i : t)
      if (i < 0 || i >= nv) throw std::invalid_argument("mesh triangle has a vertex index out of range");
  if (mesh.triangles.empty()) return;

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for (const auto& v : mesh.vertices) {
    const Eigen::Vector3d p(v[0], v[1], v[2]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diag = (hi - lo).norm();
  if (!(diag > 0.0)) return;  // all vertices in one point: no surface

  // Weld: vertices whose coordinates round to the same multiple of tol are one vertex. New ids are
  // given in the order of each group's first original vertex, so a welded input keeps its ids.
  const double tol = 1e-9 * diag;
  std::vector<std::array<long long, 3>> q(nv);
  for (int i = 0; i < nv; ++i)
    for (int a = 0; a < 3; ++a) q[i][a] = std::llround((mesh.vertices[i][a] - lo[a]) / tol);
  std::vector<int> order(nv);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return q[x] < q[y]; });
  std::vector<int> rep(nv);  // original index -> lowest original index of its group
  for (int k = 0; k < nv;) {
    int e = k;
    while (e < nv && q[order[e]] == q[order[k]]) ++e;
    for (int m = k; m < e; ++m) rep[order[m]] = order[k];  // stable sort: order[k] is the lowest
    k = e;
  }
  std::vector<int> new_id(nv, -1);
  for (int i = 0; i < nv; ++i) {
    if (rep[i] != i) continue;
    new_id[i] = static_cast<int>(verts_.size());
    verts_.emplace_back(mesh.vertices[i][0], mesh.vertices[i][1], mesh.vertices[i][2]);
  }
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> w{new_id[rep[t[0]]], new_id[rep[t[1]]], new_id[rep[t[2]]]};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    const Eigen::Vector3d n = (verts_[w[1]] - verts_[w[0]]).cross(verts_[w[2]] - verts_[w[0]]);
    if (!(n.norm() > 1e-14 * diag * diag)) continue;  // degenerate (sliver of zero area)
    tris_.push_back(w);
    face_normal_.push_back(n.normalized());
  }
  const int nt = static_cast<int>(tris_.size());
  if (nt == 0) return;

  // Patches: join the triangles of every edge whose normals, made consistent across the edge
  // (a consistently wound pair runs the shared edge in opposite directions), differ by < seam.
  struct EdgeUse {
    int lo, hi, tri;
    bool forward;
  };
  std::vector<EdgeUse> edges;
  edges.reserve(3 * nt);
  for (int t = 0; t < nt; ++t)
    for (int e = 0; e < 3; ++e) {
      const int a = tris_[t][e], b = tris_[t][(e + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), t, a < b});
    }
  std::sort(edges.begin(), edges.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.tri < y.tri;
  });
  std::vector<int> parent(nt);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t k = 0; k < edges.size();) {
    std::size_t e = k;
    while (e < edges.size() && edges[e].lo == edges[k].lo && edges[e].hi == edges[k].hi) ++e;
    for (std::size_t i = k; i < e; ++i)
      for (std::size_t j = i + 1; j < e; ++j) {
        const double sign = edges[i].forward != edges[j].forward ? 1.0 : -1.0;
        if (sign * face_normal_[edges[i].tri].dot(face_normal_[edges[j].tri]) >= cos_seam_)
          unite(parent, edges[i].tri, edges[j].tri);
      }
    k = e;
  }
  patch_.assign(nt, 0);
  std::vector<std::uint32_t> label(nt, UINT32_MAX);
  for (int t = 0; t < nt; ++t) {
    const int root = find(parent, t);
    if (label[root] == UINT32_MAX) label[root] = patch_count_++;
    patch_[t] = label[root];
  }

  // Grid. Cells about the square root of a mean triangle's area: long slivers (a funnel's cone
  // facets) then cross a few cells each instead of filling coarse cells. A triangle is listed in
  // a cell of its bounding box only if it passes within the cell's half-diagonal of the cell's
  // centre (a conservative triangle-cell overlap test).
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(1e-6 * diag);
  lo_ = lo - pad;
  hi_ = hi + pad;
  double mean_area = 0.0;
  for (const auto& t : tris_)
    mean_area += 0.5 * (verts_[t[1]] - verts_[t[0]]).cross(verts_[t[2]] - verts_[t[0]]).norm();
  mean_area /= nt;
  const double h = std::clamp(std::sqrt(mean_area), diag / 128.0, diag / 2.0);
  for (int a = 0; a < 3; ++a) {
    const double ext = hi_[a] - lo_[a];
    dims_[a] = std::clamp(static_cast<int>(std::ceil(ext / h)), 1, 128);
    cell_[a] = ext / dims_[a];
  }
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<int>(std::floor((p[a] - lo_[a]) / cell_[a])), 0, dims_[a] - 1);
    return c;
  };
  const double half_diag2 = 0.25 * cell_.squaredNorm() * (1.0 + 1e-9);
  const std::size_t ncells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  cell_start_.assign(ncells + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {  // pass 0 counts, pass 1 fills
    std::vector<int> fill;
    if (pass == 1) {
      for (std::size_t i = 0; i < ncells; ++i) cell_start_[i + 1] += cell_start_[i];
      cell_items_.resize(cell_start_[ncells]);
      fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    }
    for (int t = 0; t < nt; ++t) {
      const auto& v = tris_[t];
      const auto tl = cell_of(verts_[v[0]].cwiseMin(verts_[v[1]]).cwiseMin(verts_[v[2]]));
      const auto th = cell_of(verts_[v[0]].cwiseMax(verts_[v[1]]).cwiseMax(verts_[v[2]]));
      for (int i = tl[0]; i <= th[0]; ++i)
        for (int j = tl[1]; j <= th[1]; ++j)
          for (int k = tl[2]; k <= th[2]; ++k) {
            const Eigen::Vector3d centre = lo_ + Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5).cwiseProduct(cell_);
            const Eigen::Vector3d q = closest_on_triangle(centre, verts_[v[0]], verts_[v[1]], verts_[v[2]]).point;
            if ((q - centre).squaredNorm() > half_diag2) continue;
            const std::size_t cell = (static_cast<std::size_t>(i) * dims_[1] + j) * dims_[2] + k;
            if (pass == 0)
              ++cell_start_[cell + 1];
            else
              cell_items_[fill[cell]++] = t;
          }
    }
  }
}

bool MeshIndex::contains(int t, int v) const {
  return tris_[t][0] == v || tris_[t][1] == v || tris_[t][2] == v;
}

bool MeshIndex::shares_vertex(int t, int u) const {
  return contains(u, tris_[t][0]) || contains(u, tris_[t][1]) || contains(u, tris_[t][2]);
}

bool MeshIndex::in_bounds(const Eigen::Vector3d& c, double range) const {
  const Eigen::Vector3d qlo = c.array() - range, qhi = c.array() + range;
  for (int a = 0; a < 3; ++a)
    if (qhi[a] < lo_[a] || qlo[a] > hi_[a]) return false;
  return true;
}

bool MeshIndex::gather(const Eigen::Vector3d& c, double range, std::vector<int>& candidates) const {
  if (!in_bounds(c, range)) return false;
  const Eigen::Vector3d qlo = c.array() - range, qhi = c.array() + range;
  std::array<int, 3> clo{}, chi{};
  for (int a = 0; a < 3; ++a) {
    clo[a] = std::clamp(static_cast<int>(std::floor((qlo[a] - lo_[a]) / cell_[a])), 0, dims_[a] - 1);
    chi[a] = std::clamp(static_cast<int>(std::floor((qhi[a] - lo_[a]) / cell_[a])), 0, dims_[a] - 1);
  }
  // Candidates from every cell of the query box, each once. A triangle crossing several cells is
  // listed in each; a per-thread stamp per triangle (the query's number) skips the repeats, which
  // costs less than sorting the list (the sort was a fifth of a funnel query). The order of the
  // candidates does not matter: query() sorts the hits by feature and triangle.
  thread_local std::vector<std::uint64_t> stamp;
  thread_local std::uint64_t query_number = 0;
  // Numbers only grow, so stamps left by another mesh's queries never match this query's.
  if (stamp.size() < tris_.size()) stamp.resize(tris_.size(), 0);
  ++query_number;
  for (int i = clo[0]; i <= chi[0]; ++i)
    for (int j = clo[1]; j <= chi[1]; ++j)
      for (int k = clo[2]; k <= chi[2]; ++k) {
        const std::size_t cell = (static_cast<std::size_t>(i) * dims_[1] + j) * dims_[2] + k;
        for (int c = cell_start_[cell]; c < cell_start_[cell + 1]; ++c) {
          const int t = cell_items_[c];
          if (stamp[t] == query_number) continue;
          stamp[t] = query_number;
          candidates.push_back(t);
        }
      }
  return true;
}

void MeshIndex::candidates(const Eigen::Vector3d& c, double range, std::vector<int>& out) const {
  if (tris_.empty()) return;
  thread_local std::vector<int> listed;
  listed.clear();
  if (!gather(c, range, listed)) return;
  // The first two tests of collect(), which every triangle it keeps passes.
  const double range2 = range * range;
  for (const int t : listed) {
    const auto& v = tris_[t];
    if (std::abs((c - verts_[v[0]]).dot(face_normal_[t])) >= range) continue;
    const TriangleClosest cp = closest_on_triangle(c, verts_[v[0]], verts_[v[1]], verts_[v[2]]);
    if ((c - cp.point).squaredNorm() < range2) out.push_back(t);
  }
}

void MeshIndex::collect(const Eigen::Vector3d& c, double range, const int* candidates, std::size_t n,
                        std::vector<Raw>& raw) const {
  const double range2 = range * range;
  for (std::size_t m = 0; m < n; ++m) {
    const int t = candidates[m];
    const auto& v = tris_[t];
    if (std::abs((c - verts_[v[0]]).dot(face_normal_[t])) >= range) continue;  // plane too far
    const TriangleClosest cp = closest_on_triangle(c, verts_[v[0]], verts_[v[1]], verts_[v[2]]);
    const Eigen::Vector3d diff = c - cp.point;
    const double d2 = diff.squaredNorm();
    if (!(d2 < range2)) continue;
    Raw h{};
    h.triangle = t;
    if (cp.region == TriangleRegion::face) {
      // Interior: the normal is the face's, exactly; (c - q) / |c - q| would lose digits when
      // the centre is very close to the face.
      const double signed_d = (c - verts_[v[0]]).dot(face_normal_[t]);
      h.normal = signed_d >= 0.0 ? face_normal_[t] : Eigen::Vector3d(-face_normal_[t]);
      h.distance = std::abs(signed_d);
      h.point = c - h.distance * h.normal;
    } else {
      h.point = cp.point;
      h.distance = std::sqrt(d2);
      // A centre on the surface has no direction to it: take the face normal.
      h.normal = h.distance > 0.0 ? Eigen::Vector3d(diff / h.distance) : face_normal_[t];
    }
    const auto edge = [&](int x, int y) { return Feature{1, std::min(v[x], v[y]), std::max(v[x], v[y])}; };
    switch (cp.region) {
      case TriangleRegion::face: h.feature = {0, t, -1}; break;
      case TriangleRegion::edge_ab: h.feature = edge(0, 1); break;
      case TriangleRegion::edge_bc: h.feature = edge(1, 2); break;
      case TriangleRegion::edge_ca: h.feature = edge(2, 0); break;
      case TriangleRegion::vertex_a: h.feature = {2, v[0], -1}; break;
      case TriangleRegion::vertex_b: h.feature = {2, v[1], -1}; break;
      case TriangleRegion::vertex_c: h.feature = {2, v[2], -1}; break;
    }
    h.alive = true;
    raw.push_back(h);
  }
}

void MeshIndex::query(const Eigen::Vector3d& c, double r, double range, std::vector<MeshContact>& out) const {
  if (tris_.empty()) return;
  // Per-thread scratch: no allocation once warmed up, and query() stays const and reentrant.
  thread_local std::vector<Raw> raw;
  thread_local std::vector<int> listed;
  raw.clear();
  listed.clear();
  if (!gather(c, range, listed)) return;
  collect(c, range, listed.data(), listed.size(), raw);
  finish(c, r, range, raw, out);
}

void MeshIndex::query(const Eigen::Vector3d& c, double r, double range, std::vector<MeshContact>& out,
                      const int* triangles, std::size_t count) const {
  // The same bounds test as the grid path, so both paths see the same triangles.
  if (tris_.empty() || count == 0 || !in_bounds(c, range)) return;
  thread_local std::vector<Raw> raw;
  raw.clear();
  collect(c, range, triangles, count, raw);
  finish(c, r, range, raw, out);
}

void MeshIndex::finish(const Eigen::Vector3d& c, double r, double range, std::vector<Raw>& raw,
                       std::vector<MeshContact>& out) const {
  if (raw.empty()) return;
  const std::size_t n = raw.size();

  // 1. One hit per feature: sort by feature, then triangle; later copies of a feature die.
  std::sort(raw.begin(), raw.end(), [](const Raw& x, const Raw& y) {
    return x.feature == y.feature ? x.triangle < y.triangle : x.feature < y.feature;
  });
  for (std::size_t i = 1; i < n; ++i)
    if (raw[i].feature == raw[i - 1].feature) raw[i].alive = false;

  // 2. Keep an edge or vertex hit only if it is a local minimum of the distance over the surface.
  // The distance to a point is convex over each triangle, so a point q of triangle T is a local
  // minimum over T exactly when no point of T is closer, i.e. when T's own closest distance is not
  // smaller. Every triangle containing q is within range, hence among the raw hits. The slack eps
  // keeps ties (a centre above a shared edge, seen as a face by one triangle and as the edge by the
  // other after rounding) for step 3 to merge, instead of depending on rounding.
  const double eps = 1e-10 * range;
  for (std::size_t i = 0; i < n; ++i) {
    Raw& h = raw[i];
    if (!h.alive || h.feature.kind == 0) continue;
    for (std::size_t j = 0; j < n && h.alive; ++j) {
      const Raw& o = raw[j];
      const bool touches = h.feature.kind == 1 ? contains(o.triangle, h.feature.a) && contains(o.triangle, h.feature.b)
                                               : contains(o.triangle, h.feature.a);
      if (touches && o.distance < h.distance - eps) h.alive = false;
    }
  }

  // 3. Merge hits of neighbouring triangles facing the centre within the seam angle.
  thread_local std::vector<int> parent;
  parent.resize(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!raw[i].alive) continue;
    for (std::size_t j = i + 1; j < n; ++j)
      if (raw[j].alive && shares_vertex(raw[i].triangle, raw[j].triangle) &&
          raw[i].normal.dot(raw[j].normal) >= cos_seam_)
        unite(parent, static_cast<int>(i), static_cast<int>(j));
  }
  for (std::size_t i = 0; i < n; ++i) raw[i].cluster = find(parent, static_cast<int>(i));

  const std::size_t first = out.size();
  for (std::size_t root = 0; root < n; ++root) {
    if (!raw[root].alive || raw[root].cluster != static_cast<int>(root)) continue;
    // Members are in feature order, so the first at the smallest distance is the representative.
    const Raw* best = nullptr;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = root; i < n; ++i) {
      const Raw& h = raw[i];
      if (!h.alive || h.cluster != static_cast<int>(root)) continue;
      if (!best || h.distance < best->distance) best = &h;
      sum += std::max(r - h.distance, 0.0) * h.normal;
    }
    MeshContact m{};
    m.distance = best->distance;
    m.normal = sum.norm() > 0.0 ? Eigen::Vector3d(sum.normalized()) : best->normal;
    m.point = c - m.distance * m.normal;
    m.patch = patch_[best->triangle];
    m.ordinal = static_cast<std::uint32_t>(best - raw.data());  // provisional: sort key below
    out.push_back(m);
  }
  // Deterministic order: by patch, then by the representative's feature (raw is feature-sorted,
  // so its position orders features); ordinals count repeated patches.
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), [](const MeshContact& x, const MeshContact& y) {
    return x.patch != y.patch ? x.patch < y.patch : x.ordinal < y.ordinal;
  });
  for (std::size_t i = first; i < out.size(); ++i)
    out[i].ordinal = (i > first && out[i].patch == out[i - 1].patch) ? out[i - 1].ordinal + 1 : 0;
}

}  // namespace demcal::refsolver::geometry
