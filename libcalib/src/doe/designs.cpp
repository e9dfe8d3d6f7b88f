// make_design: factorial, fractional factorial, Plackett-Burman, Box-Behnken, central composite and
// latin hypercube run tables in coded units, then replicates, centre points, randomisation, actual units.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

#include <fmt/core.h>

#include "demcal/calib/doe.hpp"
#include "design_util.hpp"

namespace demcal::calib {
namespace {

using Rows = std::vector<std::vector<double>>;

/// levels^k combinations, first factor changing fastest (Yates' standard order).
Rows full_factorial(int k, int levels) {
  Rows rows;
  const int n = static_cast<int>(std::lround(std::pow(levels, k)));
  for (int i = 0; i < n; ++i) {
    std::vector<double> r(k);
    int code = i;
    for (int j = 0; j < k; ++j, code /= levels)
      r[j] = levels == 2 ? (code % 2 ? 1.0 : -1.0) : static_cast<double>(code % 3 - 1);
    rows.push_back(r);
  }
  return rows;
}

/// Minimum-aberration generators (Montgomery, Design and Analysis of Experiments, Table 8.14).
std::vector<std::string> default_generators(int k, int p) {
  static const std::vector<std::tuple<int, int, std::vector<std::string>>> table = {
      {3, 1, {"C=AB"}},
      {4, 1, {"D=ABC"}},
      {5, 1, {"E=ABCD"}},
      {5, 2, {"D=AB", "E=AC"}},
      {6, 1, {"F=ABCDE"}},
      {6, 2, {"E=ABC", "F=BCD"}},
      {6, 3, {"D=AB", "E=AC", "F=BC"}},
      {7, 1, {"G=ABCDEF"}},
      {7, 2, {"F=ABCD", "G=ABDE"}},
      {7, 3, {"E=ABC", "F=BCD", "G=ACD"}},
      {7, 4, {"D=AB", "E=AC", "F=BC", "G=ABC"}},
  };
  for (const auto& [tk, tp, g] : table)
    if (tk == k && tp == p) return g;
  throw DesignError(fmt::format("no standard 2^({}-{}) fraction is tabulated: give the generators explicitly", k, p));
}

/// 2^(k-p): a full two-level factorial in the first k-p factors, the others from the generators.
Rows fractional_factorial(int k, const DesignOptions& o) {
  const auto gens = o.generators.empty() ? default_generators(k, o.fraction) : o.generators;
  const int p = static_cast<int>(gens.size());
  const int base = k - p;
  if (base < 2) throw DesignError("a fractional factorial needs at least 2 base factors");
  Rows rows = full_factorial(base, 2);
  for (int g = 0; g < p; ++g) {
    std::string text = gens[g];
    text.erase(std::remove(text.begin(), text.end(), ' '), text.end());
    const auto eq = text.find('=');
    const int target = base + g;
    const char want = static_cast<char>('A' + target);
    if (eq != 1 || std::toupper(text[0]) != want)
      throw DesignError(fmt::format("generator '{}': expected '{}=...' (generated factors are the last ones)",
                                    gens[g], want));
    std::string word = text.substr(2);
    double sign = 1.0;
    if (!word.empty() && word[0] == '-') sign = -1.0, word.erase(0, 1);
    if (word.empty()) throw DesignError(fmt::format("generator '{}' has no word", gens[g]));
    std::set<int> letters;
    for (const char c : word) {
      const int j = std::toupper(c) - 'A';
      if (j < 0 || j >= base || !letters.insert(j).second)
        throw DesignError(fmt::format("generator '{}': '{}' is not one of the base factors A..{} (or repeats)",
                                      gens[g], c, static_cast<char>('A' + base - 1)));
    }
    for (auto& r : rows) {
      double v = sign;
      for (const int j : letters) v *= r[j];
      r.push_back(v);
    }
  }
  return rows;
}

/// Plackett and Burman (1946): N-1 cyclic shifts of a generating row, then a row of minus signs.
Rows plackett_burman(int k, int runs) {
  static const std::vector<std::pair<int, const char*>> generators = {
      {8, "+++-+--"},
      {12, "++-+++---+-"},
      {16, "++++-+-++--+---"},
      {20, "++--++++-+-+----++-"},
      {24, "+++++-+-++--++--+-+----"},
  };
  if (runs == 0) runs = 4 * (k / 4 + 1);
  const char* row = nullptr;
  for (const auto& [n, g] : generators)
    if (n == runs) row = g;
  if (!row || runs <= k)
    throw DesignError(fmt::format("Plackett-Burman: {} runs for {} factors; runs must be 8, 12, 16, 20 or 24 and "
                                  "more than the factors", runs, k));
  Rows rows;
  const int m = runs - 1;
  for (int i = 0; i < m; ++i) {
    std::vector<double> r(k);
    for (int j = 0; j < k; ++j) r[j] = row[(j - i + m) % m] == '+' ? 1.0 : -1.0;
    rows.push_back(r);
  }
  rows.emplace_back(k, -1.0);
  return rows;
}

/// Box and Behnken (1960): a 2^g factorial on each block of factors, the rest at 0. For 3 to 5
/// factors the blocks are all pairs; for 6 and 7 the authors' blocks of three (for 7 the Fano
/// plane: every pair of factors together exactly once).
Rows box_behnken(int k) {
  std::vector<std::vector<int>> blocks;
  if (k >= 3 && k <= 5) {
    for (int a = 0; a < k; ++a)
      for (int b = a + 1; b < k; ++b) blocks.push_back({a, b});
  } else if (k == 6) {
    blocks = {{0, 1, 3}, {1, 2, 4}, {2, 3, 5}, {0, 3, 4}, {1, 4, 5}, {0, 2, 5}};
  } else if (k == 7) {
    blocks = {{3, 4, 5}, {0, 5, 6}, {1, 4, 6}, {0, 1, 3}, {2, 3, 6}, {0, 2, 4}, {1, 2, 5}};
  } else {
    throw DesignError(fmt::format("Box-Behnken designs are defined for 3 to 7 factors, not {}", k));
  }
  Rows rows;
  for (const auto& block : blocks)
    for (const auto& signs : full_factorial(static_cast<int>(block.size()), 2)) {
      std::vector<double> r(k, 0.0);
      for (std::size_t i = 0; i < block.size(); ++i) r[block[i]] = signs[i];
      rows.push_back(r);
    }
  return rows;
}

/// Latin hypercube in coded units: stratum s of n covers [-1 + 2s/n, -1 + 2(s+1)/n]; one uniform
/// point per stratum per factor, strata matched by random permutations; maximin over candidates.
Rows latin_hypercube(int k, int n, int candidates, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Rows best;
  double best_gap = -1.0;
  for (int c = 0; c < candidates; ++c) {
    Rows rows(n, std::vector<double>(k));
    for (int j = 0; j < k; ++j) {
      std::vector<int> perm(n);
      std::iota(perm.begin(), perm.end(), 0);
      std::shuffle(perm.begin(), perm.end(), rng);
      for (int i = 0; i < n; ++i) rows[i][j] = -1.0 + 2.0 * (perm[i] + u(rng)) / n;
    }
    double gap = INFINITY;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        double d = 0;
        for (int j = 0; j < k; ++j) d += (rows[a][j] - rows[b][j]) * (rows[a][j] - rows[b][j]);
        gap = std::min(gap, d);
      }
    if (gap > best_gap) best_gap = gap, best = rows;
  }
  return best;
}

}  // namespace

std::string to_string(DesignKind kind) {
  switch (kind) {
    case DesignKind::full_factorial: return "full-factorial";
    case DesignKind::fractional_factorial: return "fractional-factorial";
    case DesignKind::plackett_burman: return "plackett-burman";
    case DesignKind::box_behnken: return "box-behnken";
    case DesignKind::central_composite: return "central-composite";
    case DesignKind::latin_hypercube: return "latin-hypercube";
    case DesignKind::path: return "path";
  }
  return "unknown";
}

bool DesignOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string why) {
    if (error) *error = std::move(why);
    return false;
  };
  if (kind == DesignKind::path) return fail("paths are built by steepest_path or stepping_path, not make_design");
  // Caps far above any design's use, so a typo (a centre count of 100000000) is refused, not run.
  constexpr int kMaxRuns = 100000;
  if (centre_points < -1 || centre_points > kMaxRuns)
    return fail(fmt::format("centre points {}: expected 0 to {} (or -1 for the design's default)", centre_points, kMaxRuns));
  if (levels != 2 && levels != 3) return fail(fmt::format("levels = {}: expected 2 or 3", levels));
  if (fraction < 1) return fail(fmt::format("fraction = {}: expected >= 1", fraction));
  if (runs < 0 || runs > kMaxRuns) return fail(fmt::format("runs {}: expected 0 to {}", runs, kMaxRuns));
  if (lhs_candidates < 1) return fail(fmt::format("lhs_candidates = {}: expected >= 1", lhs_candidates));
  if (replicates < 1 || replicates > 1000) return fail(fmt::format("replicates {}: expected 1 to 1000", replicates));
  return true;
}

Design make_design(const std::vector<Factor>& factors, const DesignOptions& o) {
  std::string error;
  if (!o.IsValid(&error)) throw DesignError(error);
  detail::check_factors(factors);
  const int k = static_cast<int>(factors.size());
  Rows rows;
  std::vector<std::string> types;
  std::mt19937_64 rng(o.seed);
  Design d;
  d.kind = o.kind;
  std::string what;
  switch (o.kind) {
    case DesignKind::full_factorial:
      rows = full_factorial(k, o.levels);
      types.assign(rows.size(), "factorial");
      what = fmt::format("{}-level full factorial", o.levels);
      break;
    case DesignKind::fractional_factorial: {
      rows = fractional_factorial(k, o);
      types.assign(rows.size(), "factorial");
      const int p = static_cast<int>(o.generators.empty() ? o.fraction : o.generators.size());
      what = fmt::format("2^({}-{}) fractional factorial", k, p);
      break;
    }
    case DesignKind::plackett_burman:
      rows = plackett_burman(k, o.runs);
      types.assign(rows.size(), "screening");
      what = "Plackett-Burman";
      break;
    case DesignKind::box_behnken:
      rows = box_behnken(k);
      types.assign(rows.size(), "edge");
      what = "Box-Behnken";
      break;
    case DesignKind::central_composite: {
      if (k < 2 || k > 8) throw DesignError(fmt::format("central composite designs here take 2 to 8 factors, not {}", k));
      rows = full_factorial(k, 2);
      types.assign(rows.size(), "factorial");
      d.alpha = o.alpha_kind == DesignOptions::Alpha::rotatable ? std::pow(static_cast<double>(rows.size()), 0.25) : 1.0;
      for (int j = 0; j < k; ++j)
        for (const double s : {-1.0, 1.0}) {
          std::vector<double> r(k, 0.0);
          r[j] = s * d.alpha;
          rows.push_back(r);
          types.push_back("axial");
        }
      if (o.inscribed)
        for (auto& r : rows)
          for (auto& v : r) v /= d.alpha;
      what = fmt::format("{}{} central composite (alpha = {:.4g})",
                         o.alpha_kind == DesignOptions::Alpha::rotatable ? "rotatable" : "face-centred",
                         o.inscribed ? " inscribed" : "", d.alpha);
      break;
    }
    case DesignKind::latin_hypercube: {
      const int n = o.runs ? o.runs : 10 * k;
      if (n < 2) throw DesignError("a latin hypercube needs at least 2 runs");
      rows = latin_hypercube(k, n, o.lhs_candidates, rng);
      types.assign(rows.size(), "lhs");
      what = "maximin latin hypercube";
      break;
    }
    case DesignKind::path: break;
  }
  const int base = static_cast<int>(rows.size());
  Rows all;
  std::vector<std::string> all_types;
  for (int r = 0; r < o.replicates; ++r) {
    all.insert(all.end(), rows.begin(), rows.end());
    all_types.insert(all_types.end(), types.begin(), types.end());
  }
  int centres = o.centre_points;
  if (centres < 0)
    centres = o.kind == DesignKind::box_behnken ? 5 : o.kind == DesignKind::central_composite ? 6 : 0;
  for (int c = 0; c < centres; ++c) {
    all.emplace_back(k, 0.0);
    all_types.push_back("centre");
  }
  std::vector<int> order(all.size());
  std::iota(order.begin(), order.end(), 0);
  if (o.randomize) std::shuffle(order.begin(), order.end(), rng);
  d.factors = factors;
  d.coded.resize(static_cast<Eigen::Index>(all.size()), k);
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (int j = 0; j < k; ++j) d.coded(static_cast<Eigen::Index>(i), j) = all[order[i]][j];
    d.standard_order.push_back(order[i] + 1);
    d.point_type.push_back(all_types[order[i]]);
  }
  d.actual = detail::to_actual(factors, d.coded);
  d.description = fmt::format("{}, {} factors, {} runs{}{}{}", what, k, base,
                              o.replicates > 1 ? fmt::format(" x {} replicates", o.replicates) : "",
                              centres ? fmt::format(" + {} centre points", centres) : "",
                              o.randomize ? fmt::format(", randomised (seed {})", o.seed) : "");
  return d;
}

}  // namespace demcal::calib
