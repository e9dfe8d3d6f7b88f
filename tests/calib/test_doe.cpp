// Designs against their defining properties, computed here independently of the builder.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/Dense>

#include "demcal/calib/doe.hpp"

using namespace demcal::calib;

namespace {

std::vector<Factor> factors(int k) {
  std::vector<Factor> f;
  for (int j = 0; j < k; ++j) f.push_back({"X" + std::to_string(j + 1), 0.0, 2.0 * (j + 1), ""});
  return f;
}

DesignOptions options(DesignKind kind, int centres = 0) {
  DesignOptions o;
  o.kind = kind;
  o.centre_points = centres;
  return o;
}

std::multiset<std::vector<int>> point_set(const Eigen::MatrixXd& m) {
  std::multiset<std::vector<int>> s;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::vector<int> p;
    for (Eigen::Index j = 0; j < m.cols(); ++j) p.push_back(static_cast<int>(std::lround(m(i, j))));
    s.insert(p);
  }
  return s;
}

/// Rank of the full second-order model matrix over the design's coded points.
Eigen::Index quadratic_rank(const Eigen::MatrixXd& z) {
  const Eigen::Index k = z.cols();
  Eigen::MatrixXd x(z.rows(), 1 + 2 * k + k * (k - 1) / 2);
  for (Eigen::Index i = 0; i < z.rows(); ++i) {
    Eigen::Index c = 0;
    x(i, c++) = 1;
    for (Eigen::Index a = 0; a < k; ++a) x(i, c++) = z(i, a), x(i, c++) = z(i, a) * z(i, a);
    for (Eigen::Index a = 0; a < k; ++a)
      for (Eigen::Index b = a + 1; b < k; ++b) x(i, c++) = z(i, a) * z(i, b);
  }
  return Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(x).rank();
}

}  // namespace

TEST_CASE("the default design options are valid", "[doe]") {
  std::string error;
  CHECK(DesignOptions{}.IsValid(&error));
  DesignOptions o;
  o.levels = 4;
  CHECK_FALSE(o.IsValid(&error));
  CHECK(error.find("levels") != std::string::npos);
}

TEST_CASE("Box-Behnken for 3 factors is the 12 edge midpoints plus the centre points", "[doe]") {
  const Design d = make_design(factors(3), options(DesignKind::box_behnken, 5));
  REQUIRE(d.runs() == 17);
  // The 12 midpoints of the cube's edges: exactly one coordinate 0, the other two +-1.
  std::multiset<std::vector<int>> expected;
  for (int zero = 0; zero < 3; ++zero)
    for (const int a : {-1, 1})
      for (const int b : {-1, 1}) {
        std::vector<int> p(3);
        p[zero] = 0;
        p[(zero + 1) % 3] = a;
        p[(zero + 2) % 3] = b;
        expected.insert(p);
      }
  for (int c = 0; c < 5; ++c) expected.insert({0, 0, 0});
  CHECK(point_set(d.coded) == expected);
  CHECK(std::count(d.point_type.begin(), d.point_type.end(), "centre") == 5);
  // The paper's Table 6 coding: X1 0.4..0.8, so coded -1, 0, +1 are 0.4, 0.6, 0.8 in actual units.
  std::vector<Factor> paper = {{"X1", 0.4, 0.8, "J/m2"}, {"X2", 0.9, 1.5, "J/m2"}, {"X3", 0.6, 1.4, "J/m2"}};
  const Design p = make_design(paper, options(DesignKind::box_behnken, 5));
  for (int i = 0; i < p.runs(); ++i) {
    CHECK(p.actual(i, 0) == Approx(0.6 + 0.2 * p.coded(i, 0)));
    CHECK(p.actual(i, 2) == Approx(1.0 + 0.4 * p.coded(i, 2)));
  }
}

TEST_CASE("Box-Behnken for 4 to 7 factors: sizes, sphere, balance, estimable second-order model", "[doe]") {
  for (const auto& [k, runs, radius2] : std::vector<std::tuple<int, int, int>>{{4, 24, 2}, {5, 40, 2}, {6, 48, 3}, {7, 56, 3}}) {
    INFO("k = " << k);
    const Design d = make_design(factors(k), options(DesignKind::box_behnken, 3));
    REQUIRE(d.runs() == runs + 3);
    const Eigen::MatrixXd e = d.coded.topRows(runs);
    // Every non-centre point on the sphere of radius sqrt(2) (pairs) or sqrt(3) (blocks of three).
    CHECK((e.rowwise().squaredNorm().array() - radius2).abs().maxCoeff() < 1e-12);
    CHECK(point_set(e).size() == static_cast<std::size_t>(runs));
    std::set<std::vector<int>> distinct;
    for (const auto& p : point_set(e)) distinct.insert(p);
    CHECK(distinct.size() == static_cast<std::size_t>(runs));
    // Balanced and orthogonal columns; every factor at +-1 equally often.
    const Eigen::MatrixXd g = e.transpose() * e;
    CHECK((g - g.diagonal().asDiagonal().toDenseMatrix()).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((g.diagonal().array() - g(0, 0)).abs().maxCoeff() < 1e-12);
    CHECK(e.colwise().sum().cwiseAbs().maxCoeff() < 1e-12);
    CHECK(quadratic_rank(d.coded) == 1 + 2 * k + k * (k - 1) / 2);
    if (k == 7) {
      // The Fano plane: each pair of factors is varied together in exactly one block of 8 runs.
      for (int a = 0; a < k; ++a)
        for (int b = a + 1; b < k; ++b) {
          int together = 0;
          for (int i = 0; i < runs; ++i) together += e(i, a) != 0 && e(i, b) != 0;
          CHECK(together == 8);
        }
    }
  }
  CHECK_THROWS_AS(make_design(factors(2), options(DesignKind::box_behnken)), DesignError);
  CHECK_THROWS_AS(make_design(factors(8), options(DesignKind::box_behnken)), DesignError);
}

TEST_CASE("central composite: rotatable alpha = (2^k)^(1/4) satisfies the moment condition", "[doe]") {
  for (int k = 2; k <= 5; ++k) {
    INFO("k = " << k);
    const Design d = make_design(factors(k), options(DesignKind::central_composite, 6));
    const double F = std::pow(2.0, k);
    CHECK(d.alpha == Approx(std::pow(F, 0.25)).epsilon(1e-14));
    REQUIRE(d.runs() == static_cast<int>(F) + 2 * k + 6);
    // Rotatability of a second-order design: sum x_i^4 = 3 sum x_i^2 x_j^2 (Box and Hunter 1957).
    const Eigen::ArrayXd x1 = d.coded.col(0).array(), x2 = d.coded.col(1).array();
    CHECK(x1.pow(4).sum() == Approx(3 * (x1.square() * x2.square()).sum()).epsilon(1e-12));
    CHECK(quadratic_rank(d.coded) == 1 + 2 * k + k * (k - 1) / 2);
  }
  DesignOptions face = options(DesignKind::central_composite, 2);
  face.alpha_kind = DesignOptions::Alpha::face_centred;
  const Design f = make_design(factors(3), face);
  CHECK(f.alpha == 1.0);
  CHECK(f.coded.cwiseAbs().maxCoeff() == 1.0);
  CHECK(std::count(f.point_type.begin(), f.point_type.end(), "axial") == 6);
  DesignOptions in = options(DesignKind::central_composite, 1);
  in.inscribed = true;
  const Design i = make_design(factors(3), in);
  CHECK(i.coded.cwiseAbs().maxCoeff() == Approx(1.0));
  CHECK(i.actual.col(0).maxCoeff() == Approx(2.0));  // the axial point at the range's end
}

TEST_CASE("Plackett-Burman columns are balanced and mutually orthogonal", "[doe]") {
  for (const int n : {8, 12, 16, 20, 24}) {
    INFO("runs = " << n);
    DesignOptions o = options(DesignKind::plackett_burman);
    o.runs = n;
    const Design d = make_design(factors(n - 1), o);
    REQUIRE(d.runs() == n);
    CHECK(d.coded.cwiseAbs().minCoeff() == 1.0);
    const Eigen::MatrixXd g = d.coded.transpose() * d.coded;
    CHECK((g - n * Eigen::MatrixXd::Identity(n - 1, n - 1)).cwiseAbs().maxCoeff() == 0.0);
    CHECK(d.coded.colwise().sum().cwiseAbs().maxCoeff() == 0.0);
  }
  // Default size: the smallest multiple of 4 above the factor count.
  CHECK(make_design(factors(7), options(DesignKind::plackett_burman)).runs() == 8);
  CHECK(make_design(factors(8), options(DesignKind::plackett_burman)).runs() == 12);
  CHECK(make_design(factors(11), options(DesignKind::plackett_burman)).runs() == 12);
}

TEST_CASE("fractional factorials follow their generators", "[doe]") {
  const Design d = make_design(factors(4), options(DesignKind::fractional_factorial));
  REQUIRE(d.runs() == 8);
  for (int i = 0; i < 8; ++i) CHECK(d.coded(i, 3) == d.coded(i, 0) * d.coded(i, 1) * d.coded(i, 2));
  CHECK((d.coded.transpose() * d.coded - 8 * Eigen::MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff() == 0.0);
  DesignOptions o = options(DesignKind::fractional_factorial);
  o.generators = {"E=ABC", "F=-BCD"};
  const Design q = make_design(factors(6), o);
  REQUIRE(q.runs() == 16);
  for (int i = 0; i < 16; ++i) {
    CHECK(q.coded(i, 4) == q.coded(i, 0) * q.coded(i, 1) * q.coded(i, 2));
    CHECK(q.coded(i, 5) == -q.coded(i, 1) * q.coded(i, 2) * q.coded(i, 3));
  }
  o.generators = {"E=ABX", "F=BCD"};
  CHECK_THROWS_AS(make_design(factors(6), o), DesignError);
  o.generators = {"D=ABC"};
  CHECK_THROWS_AS(make_design(factors(6), o), DesignError);
}

TEST_CASE("full factorials: every combination once, first factor fastest", "[doe]") {
  DesignOptions o = options(DesignKind::full_factorial, 1);
  o.levels = 3;
  const Design d = make_design(factors(2), o);
  REQUIRE(d.runs() == 10);
  std::set<std::vector<int>> s;
  for (const auto& p : point_set(d.coded.topRows(9))) s.insert(p);
  CHECK(s.size() == 9);
  CHECK(d.coded(0, 0) == -1);
  CHECK(d.coded(1, 0) == 0);
  CHECK(d.coded(1, 1) == -1);
  const Design two = make_design(factors(3), options(DesignKind::full_factorial));
  CHECK(two.runs() == 8);
}

TEST_CASE("latin hypercube: one point per stratum per factor, repeatable by seed", "[doe]") {
  DesignOptions o = options(DesignKind::latin_hypercube);
  o.runs = 13;
  o.seed = 42;
  const Design d = make_design(factors(4), o);
  REQUIRE(d.runs() == 13);
  for (int j = 0; j < 4; ++j) {
    std::vector<int> hits(13, 0);
    for (int i = 0; i < 13; ++i) {
      const double u = (d.coded(i, j) + 1) / 2 * 13;  // stratum index in [0, 13)
      REQUIRE(u >= 0);
      REQUIRE(u < 13);
      ++hits[static_cast<int>(std::floor(u))];
    }
    CHECK(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; }));
  }
  CHECK(make_design(factors(4), o).coded == d.coded);
  o.seed = 43;
  CHECK(make_design(factors(4), o).coded != d.coded);
  // Maximin: the kept hypercube's closest pair is no closer than a single random draw's.
  auto gap = [](const Eigen::MatrixXd& m) {
    double g = INFINITY;
    for (Eigen::Index a = 0; a < m.rows(); ++a)
      for (Eigen::Index b = a + 1; b < m.rows(); ++b) g = std::min(g, (m.row(a) - m.row(b)).squaredNorm());
    return g;
  };
  DesignOptions one = o;
  one.lhs_candidates = 1;
  double single = 0;
  for (std::uint64_t s = 1; s <= 20; ++s) one.seed = s, single += gap(make_design(factors(4), one).coded) / 20;
  o.lhs_candidates = 50;
  CHECK(gap(make_design(factors(4), o).coded) > single);
}

TEST_CASE("replicates, centre points and randomised run order keep the point set", "[doe]") {
  DesignOptions o = options(DesignKind::full_factorial, 3);
  o.replicates = 2;
  const Design plain = make_design(factors(2), o);
  CHECK(plain.runs() == 11);
  o.randomize = true;
  o.seed = 7;
  const Design shuffled = make_design(factors(2), o);
  CHECK(point_set(shuffled.coded) == point_set(plain.coded));
  CHECK(shuffled.standard_order != plain.standard_order);
  std::vector<int> sorted = shuffled.standard_order;
  std::sort(sorted.begin(), sorted.end());
  CHECK(sorted == plain.standard_order);
  for (int i = 0; i < shuffled.runs(); ++i)
    CHECK((shuffled.coded.row(i) - plain.coded.row(shuffled.standard_order[i] - 1)).norm() == 0.0);
}

TEST_CASE("steepest ascent follows the gradient in coded units; manual stepping as in the paper", "[doe]") {
  const auto f = factors(3);
  const Eigen::Vector3d b(0.5, -2.0, 1.0);
  const Design d = steepest_path(f, b, 0.5, 4);
  REQUIRE(d.runs() == 5);
  CHECK(d.coded.row(0).norm() == 0.0);
  for (int i = 1; i <= 4; ++i) {
    CHECK(d.coded(i, 1) == Approx(-0.5 * i));  // the leading factor moves one step per run
    const Eigen::Vector3d v = d.coded.row(i).transpose();
    CHECK(v.normalized().dot(b.normalized()) == Approx(1.0));
  }
  const Design down = steepest_path(f, b, 0.5, 4, false);
  CHECK((down.coded + d.coded).norm() == 0.0);
  CHECK(d.actual(2, 1) == Approx(f[1].to_actual(-1.0)));
  CHECK_THROWS_AS(steepest_path(f, Eigen::Vector3d::Zero(), 1.0, 3), DesignError);
  // Table 5's first three rows: X1 from 0.2 by 0.2, X2 from 0.6 by 0.3, X3 from 0.2 by 0.2 (J/m2).
  std::vector<Factor> paper = {{"X1", 0.4, 0.8, "J/m2"}, {"X2", 0.9, 1.5, "J/m2"}, {"X3", 0.6, 1.4, "J/m2"}};
  const Design s = stepping_path(paper, Eigen::Vector3d(0.2, 0.6, 0.2), Eigen::Vector3d(0.2, 0.3, 0.2), 3);
  CHECK(s.actual(2, 0) == Approx(0.6));
  CHECK(s.actual(2, 1) == Approx(1.2));
  CHECK(s.actual(2, 2) == Approx(0.6));
  CHECK(s.coded(2, 0) == Approx(0.0).margin(1e-12));
  CHECK(s.coded(0, 1) == Approx(-2.0));  // 0.6 J/m2 on 0.9..1.5
}

TEST_CASE("Design::csv has the ranges, coded and actual columns", "[doe]") {
  std::vector<Factor> f = {{"X1", 0.4, 0.8, "J/m2"}, {"X2", 0.9, 1.5, ""}};
  const Design d = make_design(f, options(DesignKind::full_factorial, 1));
  const std::string csv = d.csv();
  CHECK(csv.find("# factor X1: low 0.4, high 0.8 J/m2") != std::string::npos);
  CHECK(csv.find("run,std_order,type,X1 coded,X2 coded,X1 [J/m2],X2\n") != std::string::npos);
  CHECK(csv.find("\n1,1,factorial,-1,-1,0.4,0.9\n") != std::string::npos);
  CHECK(csv.find("\n5,5,centre,0,0,0.6,1.2\n") != std::string::npos);
  std::vector<Factor> bad = {{"X1", 1.0, 1.0, ""}};
  CHECK_THROWS_AS(make_design(bad, options(DesignKind::full_factorial)), DesignError);
}
