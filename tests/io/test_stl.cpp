// STL reading and writing on small generated files: a unit cube in ASCII and binary, then broken
// variants (truncated, junk, empty, NaN, bad counts) whose diagnostics are checked.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "demcal/io/stl.hpp"

using namespace demcal::io;
namespace fs = std::filesystem;

namespace {

struct Tri {
  std::array<Vec3, 3> v;
};

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// The unit cube [0,1]³ as 12 triangles wound counter-clockwise seen from outside.
std::vector<Tri> cube() {
  std::vector<Tri> out;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      auto corner = [&](int a, int b) {
        Vec3 p{0, 0, 0};
        p[axis] = side;
        p[u] = a;
        p[w] = b;
        return p;
      };
      Vec3 outward{0, 0, 0};
      outward[axis] = side ? 1 : -1;
      for (Tri t : {Tri{{corner(0, 0), corner(1, 0), corner(1, 1)}}, Tri{{corner(0, 0), corner(1, 1), corner(0, 1)}}}) {
        if (dot(cross(sub(t.v[1], t.v[0]), sub(t.v[2], t.v[0])), outward) < 0) std::swap(t.v[1], t.v[2]);
        out.push_back(t);
      }
    }
  return out;
}

Vec3 winding_normal(const Tri& t) { return cross(sub(t.v[1], t.v[0]), sub(t.v[2], t.v[0])); }

std::string ascii(const std::vector<Tri>& tris, const std::vector<bool>& flip_normal = {}) {
  std::string s = "solid cube\n";
  for (std::size_t i = 0; i < tris.size(); ++i) {
    Vec3 n = winding_normal(tris[i]);
    if (i < flip_normal.size() && flip_normal[i]) n = {-n[0], -n[1], -n[2]};
    s += "  facet normal " + std::to_string(n[0]) + " " + std::to_string(n[1]) + " " + std::to_string(n[2]) + "\n";
    s += "    outer loop\n";
    for (const auto& v : tris[i].v)
      s += "      vertex " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid cube\n";
}

void put32(std::string& s, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) s += static_cast<char>((v >> (8 * k)) & 0xff);
}

std::string binary(const std::vector<Tri>& tris, const std::string& header = "test header") {
  std::string s = header;
  s.resize(80, ' ');
  put32(s, static_cast<std::uint32_t>(tris.size()));
  for (const auto& t : tris) {
    const Vec3 n = winding_normal(t);
    for (double x : n) put32(s, std::bit_cast<std::uint32_t>(static_cast<float>(x)));
    for (const auto& v : t.v)
      for (double x : v) put32(s, std::bit_cast<std::uint32_t>(static_cast<float>(x)));
    s += std::string(2, '\0');
  }
  return s;
}

struct TempDir {
  fs::path dir = fs::temp_directory_path() / ("demcal_stl_test_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(dir); }
  ~TempDir() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }
};

/// Signed volume enclosed by the mesh (divergence theorem): +1 for the outward-wound unit cube.
double volume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) v += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]])) / 6;
  return v;
}

bool mentions(const Diagnostics& d, const std::string& text) { return d.format().find(text) != std::string::npos; }

}  // namespace

TEST_CASE("stl: an ASCII cube welds to 8 vertices and keeps its winding", "[stl]") {
  TempDir tmp;
  const auto r = read_stl(tmp.write("cube.stl", ascii(cube())));
  REQUIRE(r.mesh);
  CHECK(r.diagnostics.items.empty());
  CHECK(r.mesh->triangles.size() == 12);
  CHECK(r.mesh->vertices.size() == 8);
  CHECK(volume(*r.mesh) == Approx(1.0).epsilon(1e-12));
  // First appearance order: the first triangle's vertices are 0, 1, 2.
  CHECK(r.mesh->triangles[0] == std::array<int, 3>{0, 1, 2});
  // Units: mm to m.
  const auto mm = read_stl(tmp.write("cube.stl", ascii(cube())), 1e-3);
  REQUIRE(mm.mesh);
  CHECK(volume(*mm.mesh) == Approx(1e-9).epsilon(1e-12));
}

TEST_CASE("stl: binary cubes, also with a header starting with 'solid'", "[stl]") {
  TempDir tmp;
  for (const std::string header : {"binary", "solid cube exported as binary"}) {
    const auto r = read_stl(tmp.write("cube.stl", binary(cube(), header)));
    REQUIRE(r.mesh);
    CHECK(r.diagnostics.items.empty());
    CHECK(r.mesh->triangles.size() == 12);
    CHECK(r.mesh->vertices.size() == 8);
    CHECK(volume(*r.mesh) == Approx(1.0).epsilon(1e-7));
  }
}

TEST_CASE("stl: write_stl_binary round-trips, in a unit", "[stl]") {
  TempDir tmp;
  const auto a = read_stl(tmp.write("cube.stl", ascii(cube())), 1e-3);
  REQUIRE(a.mesh);
  const std::string out = (tmp.dir / "written.stl").string();
  write_stl_binary(*a.mesh, out, 1e3);  // write millimetres
  CHECK(fs::file_size(out) == 84 + 50 * 12);
  const auto b = read_stl(out, 1e-3);
  REQUIRE(b.mesh);
  CHECK(b.mesh->triangles == a.mesh->triangles);
  for (std::size_t i = 0; i < a.mesh->vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) CHECK(b.mesh->vertices[i][k] == Approx(a.mesh->vertices[i][k]).margin(1e-12));
  TriangleMesh bad = *a.mesh;
  bad.triangles[3][1] = 99;
  CHECK_THROWS_AS(write_stl_binary(bad, out), std::invalid_argument);
}

TEST_CASE("stl: near-duplicate vertices weld, distinct ones do not", "[stl]") {
  TempDir tmp;
  auto tris = cube();
  tris[5].v[0][0] += 1e-12;  // well below 1e-9 of the mesh size
  tris[7].v[1][2] -= 1e-12;
  const auto r = read_stl(tmp.write("c.stl", ascii(tris)));
  REQUIRE(r.mesh);
  CHECK(r.mesh->vertices.size() == 8);
  tris = cube();
  tris[5].v[0][0] += 1e-6;  // far above it: a ninth vertex
  const auto s = read_stl(tmp.write("c.stl", ascii(tris)));
  REQUIRE(s.mesh);
  CHECK(s.mesh->vertices.size() == 9);
}

TEST_CASE("stl: degenerate triangles are dropped with one warning", "[stl]") {
  TempDir tmp;
  auto tris = cube();
  tris.push_back({{Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0.5, 0, 0}}});  // collinear
  tris.push_back({{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 1, 0}}});    // repeated vertex
  const auto r = read_stl(tmp.write("c.stl", binary(tris)));
  REQUIRE(r.mesh);
  CHECK(r.mesh->triangles.size() == 12);
  CHECK(r.mesh->vertices.size() == 8);
  REQUIRE(r.diagnostics.items.size() == 1);
  CHECK(r.diagnostics.warning_count() == 1);
  CHECK(mentions(r.diagnostics, "2 degenerate triangle(s)"));
  CHECK(mentions(r.diagnostics, "facet 13"));
  // Only degenerate triangles: an error.
  const auto only = read_stl(tmp.write("d.stl", binary({tris[12], tris[13]})));
  CHECK_FALSE(only.mesh);
  CHECK(mentions(only.diagnostics, "all degenerate"));
}

TEST_CASE("stl: stored normals against the winding give one warning, winding kept", "[stl]") {
  TempDir tmp;
  std::vector<bool> flip(12, false);
  flip[2] = flip[4] = flip[9] = true;
  const auto r = read_stl(tmp.write("c.stl", ascii(cube(), flip)));
  REQUIRE(r.mesh);
  CHECK(volume(*r.mesh) == Approx(1.0));
  REQUIRE(r.diagnostics.items.size() == 1);
  CHECK(r.diagnostics.items[0].severity == Severity::warning);
  CHECK(mentions(r.diagnostics, "3 facet(s)"));
  CHECK(r.diagnostics.items[0].line == 2 + 7 * 2);  // the third facet's "facet" line
}

TEST_CASE("stl: unreadable, empty and junk files", "[stl]") {
  TempDir tmp;
  const std::string missing = (tmp.dir / "nope.stl").string();
  const auto a = read_stl(missing);
  CHECK_FALSE(a.mesh);
  CHECK(mentions(a.diagnostics, missing));
  CHECK(mentions(a.diagnostics, "No such file"));

  const auto e = read_stl(tmp.write("empty.stl", ""));
  CHECK_FALSE(e.mesh);
  CHECK(mentions(e.diagnostics, "empty"));

  const auto j = read_stl(tmp.write("junk.stl", "hello, world"));
  CHECK_FALSE(j.mesh);
  CHECK(mentions(j.diagnostics, "not starting with 'solid'"));

  const auto k = read_stl(tmp.write("junk.stl", "solid x\n facet normal 0 0 1\n banana\n"));
  CHECK_FALSE(k.mesh);
  CHECK(k.diagnostics.items.at(0).line == 3);
  CHECK(mentions(k.diagnostics, "found 'banana', expected 'outer'"));
}

TEST_CASE("stl: truncated files", "[stl]") {
  TempDir tmp;
  std::string b = binary(cube());
  b.resize(b.size() - 10);
  const auto r = read_stl(tmp.write("t.stl", b));
  CHECK_FALSE(r.mesh);
  CHECK(mentions(r.diagnostics, "truncated binary STL"));
  // A huge count in a small file is refused before anything is allocated.
  std::string h = binary(cube());
  h[80] = h[81] = h[82] = h[83] = '\xff';
  const auto big = read_stl(tmp.write("h.stl", h));
  CHECK_FALSE(big.mesh);
  CHECK(mentions(big.diagnostics, "4294967295 facets"));

  const std::string a = ascii(cube());
  const auto no_end = read_stl(tmp.write("a.stl", a.substr(0, a.rfind("endsolid"))));
  CHECK_FALSE(no_end.mesh);
  CHECK(mentions(no_end.diagnostics, "expected 'endsolid'"));
  std::string no_loop = a;
  no_loop.erase(no_loop.find("endloop"), 7);
  const auto nl = read_stl(tmp.write("a.stl", no_loop));
  CHECK_FALSE(nl.mesh);
  CHECK(nl.diagnostics.items.at(0).line == 8);
  CHECK(mentions(nl.diagnostics, "found 'endfacet', expected 'endloop'"));
}

TEST_CASE("stl: non-finite and unparsable coordinates", "[stl]") {
  TempDir tmp;
  std::string a = ascii(cube());
  const auto at = a.find("vertex ") + 7;
  a.replace(at, a.find(' ', at) - at, "nan");
  const auto n = read_stl(tmp.write("n.stl", a));
  CHECK_FALSE(n.mesh);
  CHECK(n.diagnostics.items.at(0).line == 4);
  CHECK(mentions(n.diagnostics, "found 'nan', expected a finite coordinate"));

  std::string p = ascii(cube());
  p.replace(p.rfind("vertex ") + 7, 1, "1.0.0x");
  const auto q = read_stl(tmp.write("p.stl", p));
  CHECK_FALSE(q.mesh);
  CHECK(mentions(q.diagnostics, "expected a number"));

  auto tris = cube();
  tris[4].v[2][1] = std::numeric_limits<double>::infinity();
  const auto b = read_stl(tmp.write("b.stl", binary(tris)));
  CHECK_FALSE(b.mesh);
  CHECK(mentions(b.diagnostics, "facet 5: a non-finite vertex coordinate"));
}

TEST_CASE("stl: random bytes and mutated files never crash", "[stl]") {
  TempDir tmp;
  std::mt19937_64 rng(2024);
  const std::string good[2] = {ascii(cube()), binary(cube(), "solid but binary")};
  int meshes = 0, failures = 0;
  for (int i = 0; i < 300; ++i) {
    std::string s;
    if (i % 3 == 0) {
      s.resize(rng() % 400);
      for (char& c : s) c = static_cast<char>(rng());
      if (i % 2 == 0) s.insert(0, "solid ");
    } else {
      s = good[i % 3 - 1];
      const int edits = 1 + static_cast<int>(rng() % 8);
      for (int k = 0; k < edits && !s.empty(); ++k) {
        const std::size_t at = rng() % s.size();
        switch (rng() % 3) {
          case 0: s[at] = static_cast<char>(rng()); break;
          case 1: s.erase(at, 1 + rng() % 20); break;
          default: s.insert(at, 1, static_cast<char>(rng())); break;
        }
      }
    }
    const auto r = read_stl(tmp.write("f.stl", s));
    // Either a mesh without errors, or errors and no mesh.
    CHECK(r.mesh.has_value() == !r.diagnostics.has_errors());
    if (r.mesh) {
      ++meshes;
      for (const auto& t : r.mesh->triangles)
        for (int v : t) CHECK((v >= 0 && v < static_cast<int>(r.mesh->vertices.size())));
    } else {
      ++failures;
    }
  }
  CHECK(meshes > 0);
  CHECK(failures > 0);
}
