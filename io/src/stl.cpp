// STL reading (ASCII and binary) into a welded mesh, and atomic binary writing.
//
// Binary STL: 80-byte header, little-endian uint32 facet count n, then n records of 50 bytes
// (normal, three vertices as 12 little-endian float32, and a uint16 attribute). ASCII STL:
//   solid [name]
//     facet normal nx ny nz
//       outer loop  vertex x y z  vertex x y z  vertex x y z  endloop
//     endfacet
//   endsolid [name]
// (several solids may follow one another; keywords are read case-insensitively).
//
// Safety: the whole file is read once (memory bounded by its size); a binary count is checked
// against the size before anything is allocated from it; every read is bounds-checked, so any bytes
// give diagnostics, never a crash. Errors are collected up to kMaxErrors per file.
#include "demcal/io/stl.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "demcal/io/atomic_file.hpp"

namespace demcal::io {
namespace {

constexpr int kMaxErrors = 20;

struct RawTriangle {
  std::array<Vec3, 3> v;
  Vec3 normal;  // as stored in the file (direction only matters)
  long where;   // ASCII: line of "facet"; binary: 1-based facet number
};

struct Reader {
  const std::string& path;
  Diagnostics& diag;
  std::vector<RawTriangle> tris;
  bool ascii = false;

  bool full() const { return static_cast<int>(diag.error_count()) >= kMaxErrors; }
  std::string at(long where) const {
    return ascii ? std::string() : "facet " + std::to_string(where) + ": ";
  }
};

// ---- binary -------------------------------------------------------------------------------------

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

void parse_binary(Reader& r, std::string_view bytes, std::uint32_t n) {
  const auto* base = reinterpret_cast<const unsigned char*>(bytes.data());
  r.tris.reserve(n);  // n was checked against the file size by the caller
  for (std::uint32_t i = 0; i < n && !r.full(); ++i) {
    const unsigned char* rec = base + 84 + 50 * static_cast<std::size_t>(i);
    double f[12];
    bool finite = true;
    for (int k = 0; k < 12; ++k) {
      f[k] = std::bit_cast<float>(le32(rec + 4 * k));
      finite = finite && (k < 3 || std::isfinite(f[k]));
    }
    if (!finite) {
      r.diag.error(r.path, 0, "facet", "", "facet " + std::to_string(i + 1) + ": a non-finite vertex coordinate",
                   "finite coordinates");
      continue;
    }
    RawTriangle t{{Vec3{f[3], f[4], f[5]}, Vec3{f[6], f[7], f[8]}, Vec3{f[9], f[10], f[11]}},
                  Vec3{f[0], f[1], f[2]}, static_cast<long>(i) + 1};
    for (double& c : t.normal)
      if (!std::isfinite(c)) c = 0.0;  // a garbage normal is ignored like a zero one
    r.tris.push_back(t);
  }
}

// ---- ASCII --------------------------------------------------------------------------------------

class Tokens {
 public:
  explicit Tokens(std::string_view s) : s_(s) {}
  /// Next whitespace-separated token; empty at the end of the file.
  std::string_view next() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < s_.size() && !space(s_[pos_])) ++pos_;
    tok_line_ = line_;
    return s_.substr(start, pos_ - start);
  }
  /// Skips to the end of the current line (the name after solid / endsolid).
  void skip_line() {
    while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
  }
  int line() const { return tok_line_; }

 private:
  static bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void skip_space() {
    while (pos_ < s_.size() && space(s_[pos_])) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  std::string_view s_;
  std::size_t pos_ = 0;
  int line_ = 1, tok_line_ = 1;
};

bool keyword(std::string_view tok, std::string_view kw) {
  if (tok.size() != kw.size()) return false;
  for (std::size_t i = 0; i < tok.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(tok[i])) != kw[i]) return false;
  return true;
}

/// Printable form of a token for messages (bounded, control bytes escaped).
std::string shown(std::string_view tok) {
  if (tok.empty()) return "end of file";
  std::string s = "'";
  for (std::size_t i = 0; i < tok.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(tok[i]);
    if (c >= 32 && c < 127) s += static_cast<char>(c);
    else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      s += buf;
    }
  }
  if (tok.size() > 40) s += "...";
  return s + "'";
}

/// Returns false (after an error) on a structural problem: parsing stops there.
bool expect(Reader& r, Tokens& t, std::string_view kw) {
  const std::string_view tok = t.next();
  if (keyword(tok, kw)) return true;
  std::string quoted(1, '\'');  // built by appending: g++ 12 warns falsely (-Wrestrict) on "'" + s
  quoted.append(kw).push_back('\'');
  r.diag.error(r.path, t.line(), tok.empty() ? "stl" : "facet", "", shown(tok), quoted);
  return false;
}

/// Reads three coordinates; a bad number is an error, but parsing continues.
bool numbers(Reader& r, Tokens& t, Vec3& out, bool& ok) {
  for (double& x : out) {
    std::string_view tok = t.next();
    if (tok.empty()) {
      r.diag.error(r.path, t.line(), "stl", "", "end of file", "a coordinate");
      return false;
    }
    std::string_view num = tok;
    if (num.size() > 1 && num[0] == '+') num.remove_prefix(1);
    const auto res = std::from_chars(num.data(), num.data() + num.size(), x);
    if (res.ec != std::errc() || res.ptr != num.data() + num.size()) {
      r.diag.error(r.path, t.line(), "facet", "", shown(tok), "a number");
      ok = false;
    } else if (!std::isfinite(x)) {
      r.diag.error(r.path, t.line(), "facet", "", shown(tok), "a finite coordinate");
      ok = false;
    }
  }
  return true;
}

void parse_ascii(Reader& r, std::string_view text) {
  Tokens t(text);
  t.next();  // "solid", checked by the caller
  t.skip_line();
  while (!r.full()) {
    const std::string_view tok = t.next();
    if (tok.empty()) {
      r.diag.error(r.path, t.line(), "stl", "", "end of file (truncated)", "'endsolid'");
      return;
    }
    if (keyword(tok, "endsolid")) {
      t.skip_line();
      const std::string_view after = t.next();
      if (after.empty()) return;
      if (keyword(after, "solid")) {
        t.skip_line();
        continue;
      }
      r.diag.error(r.path, t.line(), "stl", "", shown(after), "end of file or another 'solid'");
      return;
    }
    if (!keyword(tok, "facet")) {
      r.diag.error(r.path, t.line(), "stl", "", shown(tok), "'facet' or 'endsolid'");
      return;
    }
    RawTriangle tri{};
    tri.where = t.line();
    bool ok = true;
    if (!expect(r, t, "normal") || !numbers(r, t, tri.normal, ok)) return;
    if (!expect(r, t, "outer") || !expect(r, t, "loop")) return;
    for (Vec3& v : tri.v)
      if (!expect(r, t, "vertex") || !numbers(r, t, v, ok)) return;
    if (!expect(r, t, "endloop") || !expect(r, t, "endfacet")) return;
    if (ok) r.tris.push_back(tri);
  }
}

bool starts_with_solid(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.size() - i >= 5 && keyword(s.substr(i, 5), "solid") &&
         (s.size() - i == 5 || std::isspace(static_cast<unsigned char>(s[i + 5])));
}

// ---- welding ------------------------------------------------------------------------------------

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& k) const {
    std::uint64_t h = 1469598103934665603ULL;
    for (std::int64_t v : k) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ULL;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

/// Welds vertices within eps of an earlier one; returns the index of each input vertex.
class Welder {
 public:
  Welder(Vec3 lo, double eps) : lo_(lo), eps_(eps) {}
  int add(const Vec3& p) {
    const auto key = cell(p);
    if (int i = find_in(key, p); i >= 0) return i;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          if (int i = find_in({key[0] + dx, key[1] + dy, key[2] + dz}, p); i >= 0) return i;
        }
    const int id = static_cast<int>(points.size());
    points.push_back(p);
    cells_[key].push_back(id);
    return id;
  }
  std::vector<Vec3> points;

 private:
  std::array<std::int64_t, 3> cell(const Vec3& p) const {
    std::array<std::int64_t, 3> k;
    for (int i = 0; i < 3; ++i) k[i] = static_cast<std::int64_t>(std::floor((p[i] - lo_[i]) / eps_));
    return k;
  }
  int find_in(const std::array<std::int64_t, 3>& key, const Vec3& p) const {
    const auto it = cells_.find(key);
    if (it == cells_.end()) return -1;
    for (int i : it->second) {  // ascending, so the earliest match wins
      const Vec3& q = points[i];
      const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
      if (d2 <= eps_ * eps_) return i;
    }
    return -1;
  }
  Vec3 lo_;
  double eps_;
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, CellHash> cells_;
};

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Scales, welds, drops degenerate triangles (one warning) and compares stored normals with the
/// winding (one warning). Sets r's result mesh or an error.
std::optional<TriangleMesh> build_mesh(Reader& r, double to_si) {
  const std::string where_kind = r.ascii ? "line" : "facet";
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (auto& t : r.tris)
    for (auto& v : t.v)
      for (int k = 0; k < 3; ++k) {
        v[k] *= to_si;
        lo[k] = std::min(lo[k], v[k]);
        hi[k] = std::max(hi[k], v[k]);
      }
  const double size = std::sqrt(dot(sub(hi, lo), sub(hi, lo)));
  std::vector<std::array<int, 3>> idx;
  std::vector<std::size_t> kept;
  std::size_t degenerate = 0, flipped = 0;
  long first_degenerate = 0, first_flipped = 0;
  if (r.tris.empty() || !(size > 0.0) || !std::isfinite(size)) {
    degenerate = r.tris.size();
    if (!r.tris.empty()) first_degenerate = r.tris.front().where;
  } else {
    Welder w(lo, 1e-9 * size);
    for (std::size_t i = 0; i < r.tris.size(); ++i) {
      const RawTriangle& t = r.tris[i];
      const std::array<int, 3> ix{w.add(t.v[0]), w.add(t.v[1]), w.add(t.v[2])};
      const Vec3 e1 = sub(t.v[1], t.v[0]), e2 = sub(t.v[2], t.v[0]), e3 = sub(t.v[2], t.v[1]);
      const Vec3 n = cross(e1, e2);
      const double longest2 = std::max({dot(e1, e1), dot(e2, e2), dot(e3, e3)});
      // Zero area up to rounding (|e1 x e2| is ~1e-16 |e|² for collinear points), or repeated vertices.
      if (ix[0] == ix[1] || ix[1] == ix[2] || ix[0] == ix[2] || dot(n, n) <= 1e-28 * longest2 * longest2) {
        if (degenerate++ == 0) first_degenerate = t.where;
        continue;
      }
      if (dot(t.normal, t.normal) > 0.0 && dot(t.normal, n) < 0.0 && flipped++ == 0) first_flipped = t.where;
      idx.push_back(ix);
      kept.push_back(i);
    }
    // Renumber so vertices appear in the order the kept triangles first use them.
    std::vector<int> remap(w.points.size(), -1);
    TriangleMesh mesh;
    for (auto& tri : idx)
      for (int& v : tri) {
        if (remap[v] < 0) {
          remap[v] = static_cast<int>(mesh.vertices.size());
          mesh.vertices.push_back(w.points[v]);
        }
        v = remap[v];
      }
    mesh.triangles = std::move(idx);
    if (degenerate > 0)
      r.diag.warning(r.path, r.ascii ? static_cast<int>(first_degenerate) : 0, "facet", "",
                     std::to_string(degenerate) + " degenerate triangle(s) (zero area or repeated vertices; first at " +
                         where_kind + " " + std::to_string(first_degenerate) + "), dropped",
                     "triangles of positive area");
    if (flipped > 0)
      r.diag.warning(r.path, r.ascii ? static_cast<int>(first_flipped) : 0, "facet", "",
                     std::to_string(flipped) + " facet(s) whose stored normal opposes the vertex order (first at " +
                         where_kind + " " + std::to_string(first_flipped) + "); the vertex order is kept",
                     "normals agreeing with the counter-clockwise winding");
    if (!mesh.triangles.empty()) return mesh;
  }
  r.diag.error(r.path, 0, "stl", "",
               r.tris.empty() ? std::string("no triangles")
                              : std::to_string(degenerate) + " triangle(s), all degenerate",
               "at least one triangle of positive area");
  return std::nullopt;
}

}  // namespace

StlReadResult read_stl(const std::string& path, double to_si) {
  StlReadResult out;
  Diagnostics& diag = out.diagnostics;
  if (!(to_si > 0.0) || !std::isfinite(to_si)) {
    diag.error(path, 0, "stl", "unit", "a length factor of " + std::to_string(to_si), "a positive finite factor");
    return out;
  }
  std::string bytes;
  try {
    bytes = read_file(path);
  } catch (const std::exception& e) {
    diag.error(path, 0, "stl", "", e.what(), "a readable STL file");
    return out;
  }
  Reader r{path, diag, {}, false};
  const std::size_t size = bytes.size();
  if (size == 0) {
    diag.error(path, 1, "stl", "", "an empty file", "an ASCII or binary STL");
    return out;
  }
  const std::uint64_t n = size >= 84 ? le32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80) : 0;
  const std::uint64_t binary_size = 84 + 50 * n;
  if (size >= 84 && binary_size == size) {
    parse_binary(r, bytes, static_cast<std::uint32_t>(n));
  } else if (starts_with_solid(bytes) && std::memchr(bytes.data(), '\0', size) == nullptr) {
    r.ascii = true;
    parse_ascii(r, bytes);
  } else if (size >= 84) {
    diag.error(path, 0, "stl", "",
               std::to_string(size) + " bytes for a header count of " + std::to_string(n) + " facets" +
                   (size < binary_size ? " (truncated binary STL)" : " (extra bytes after the facets)"),
               "84 + 50 * count = " + std::to_string(binary_size) + " bytes, or an ASCII STL starting with 'solid'");
    return out;
  } else {
    diag.error(path, 0, "stl", "", std::to_string(size) + " bytes not starting with 'solid'",
               "an ASCII STL, or a binary STL of at least 84 bytes");
    return out;
  }
  if (diag.has_errors()) return out;
  out.mesh = build_mesh(r, to_si);
  return out;
}

void write_stl_binary(const TriangleMesh& mesh, const std::string& path, double from_si) {
  if (!(from_si > 0.0) || !std::isfinite(from_si))
    throw std::invalid_argument("write_stl_binary '" + path + "': the length factor must be positive and finite");
  if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("write_stl_binary '" + path + "': more triangles than binary STL can hold");
  std::string out(84 + 50 * mesh.triangles.size(), '\0');
  // A header that does not begin with "solid", so no reader mistakes the file for ASCII.
  const std::string header = "binary STL written by demcal";
  std::memset(out.data(), ' ', 80);
  std::memcpy(out.data(), header.data(), header.size());
  auto put32 = [&](std::size_t at, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out[at + k] = static_cast<char>((v >> (8 * k)) & 0xff);
  };
  auto put_float = [&](std::size_t at, double v) {
    const float f = static_cast<float>(v);
    if (!std::isfinite(f))
      throw std::invalid_argument("write_stl_binary '" + path + "': a coordinate does not fit a float");
    put32(at, std::bit_cast<std::uint32_t>(f));
  };
  put32(80, static_cast<std::uint32_t>(mesh.triangles.size()));
  const int nv = static_cast<int>(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& tri = mesh.triangles[i];
    for (int v : tri)
      if (v < 0 || v >= nv)
        throw std::invalid_argument("write_stl_binary '" + path + "': triangle " + std::to_string(i) +
                                    " has vertex index " + std::to_string(v) + " out of range");
    const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    Vec3 n = cross(sub(b, a), sub(c, a));
    const double len = std::sqrt(dot(n, n));
    for (double& x : n) x = len > 0.0 ? x / len : 0.0;
    const std::size_t rec = 84 + 50 * i;
    for (int k = 0; k < 3; ++k) put_float(rec + 4 * k, n[k]);
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) put_float(rec + 12 + 12 * j + 4 * k, mesh.vertices[tri[j]][k] * from_si);
    // The 2-byte attribute stays zero.
  }
  write_file_atomic(path, out);
}

}  // namespace demcal::io
