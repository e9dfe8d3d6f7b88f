// isotonic_regression: the weighted least-squares monotone sequence (pool adjacent violators).
//
// Scan left to right keeping blocks of pooled values; a new value that breaks the order merges
// with the block before it, and the merged block with the one before that while the order stays
// broken. Each block's value is the weighted mean of its members, which is the constrained
// least-squares solution (Barlow et al. 1972); O(n).
#include <stdexcept>

#include "demcal/calib/fit.hpp"

namespace demcal::calib {

std::vector<double> isotonic_regression(const std::vector<double>& y, const std::vector<double>& w, bool increasing) {
  if (y.size() != w.size()) throw FitError("isotonic regression: values and weights differ in number");
  for (double wi : w)
    if (!(wi > 0)) throw FitError("isotonic regression: every weight must be positive");
  struct Block {
    double mean, weight;
    std::size_t count;
  };
  const double sign = increasing ? 1.0 : -1.0;  // a falling sequence is a rising one negated
  std::vector<Block> blocks;
  for (std::size_t i = 0; i < y.size(); ++i) {
    blocks.push_back({sign * y[i], w[i], 1});
    while (blocks.size() > 1 && blocks[blocks.size() - 2].mean > blocks.back().mean) {
      const Block b = blocks.back();
      blocks.pop_back();
      Block& a = blocks.back();
      a.mean = (a.mean * a.weight + b.mean * b.weight) / (a.weight + b.weight);
      a.weight += b.weight;
      a.count += b.count;
    }
  }
  std::vector<double> out;
  out.reserve(y.size());
  for (const Block& b : blocks) out.insert(out.end(), b.count, sign * b.mean);
  return out;
}

}  // namespace demcal::calib
