// Contour plots of response surfaces: marching squares for the iso-lines, banded cell colours for
// the fill, labels on the lines, marked points and a colour bar, as one SVG document.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>

#include "campaign_report/report_internal.hpp"
#include "demcal/calib/svg_plot.hpp"

namespace demcal::calib::report_detail {
namespace {

void check_grid(const std::vector<double>& x, const std::vector<double>& y, const Eigen::MatrixXd& z) {
  if (x.size() < 2 || y.size() < 2) throw std::invalid_argument("contour grid: fewer than 2 samples on a side");
  if (z.rows() != static_cast<Eigen::Index>(x.size()) || z.cols() != static_cast<Eigen::Index>(y.size()))
    throw std::invalid_argument(fmt::format("contour grid: z is {}x{}, x and y have {} and {} samples", z.rows(),
                                            z.cols(), x.size(), y.size()));
}

/// Colour of band b of n (0 = lowest): a perceptually ordered ramp (viridis-like stops), so that
/// the order of the bands reads without a legend and survives greyscale printing.
std::string band_colour(int b, int n) {
  static const double stops[][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double t = n <= 1 ? 0.5 : static_cast<double>(b) / (n - 1);
  const double s = t * 4.0;
  const int i = std::min(3, static_cast<int>(s));
  const double f = s - i;
  int c[3];
  for (int k = 0; k < 3; ++k) c[k] = static_cast<int>(std::lround(stops[i][k] + f * (stops[i + 1][k] - stops[i][k])));
  return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]);
}

/// Band of a value: the number of levels at or below it (0 .. levels.size()).
int band_of(double v, const std::vector<double>& levels) {
  return static_cast<int>(std::upper_bound(levels.begin(), levels.end(), v) - levels.begin());
}

}  // namespace

std::vector<IsoSegment> marching_squares(const std::vector<double>& x, const std::vector<double>& y,
                                         const Eigen::MatrixXd& z, double level) {
  check_grid(x, y, z);
  std::vector<IsoSegment> out;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    for (std::size_t j = 0; j + 1 < y.size(); ++j) {
      const auto I = static_cast<Eigen::Index>(i), J = static_cast<Eigen::Index>(j);
      // Corners in cyclic order: 0 = (i, j), 1 = (i+1, j), 2 = (i+1, j+1), 3 = (i, j+1).
      const double v[4] = {z(I, J), z(I + 1, J), z(I + 1, J + 1), z(I, J + 1)};
      const double px[4] = {x[i], x[i + 1], x[i + 1], x[i]};
      const double py[4] = {y[j], y[j], y[j + 1], y[j + 1]};
      if (!std::all_of(v, v + 4, [](double w) { return std::isfinite(w); })) continue;
      bool above[4];
      for (int k = 0; k < 4; ++k) above[k] = v[k] > level;
      // Edge e joins corners e and e+1; it is crossed when their states differ. Each edge is
      // interpolated from its corner of lower grid index, so the two cells sharing an edge compute
      // bit-identical points and the segments join exactly.
      static const int from[4] = {0, 1, 3, 0}, to[4] = {1, 2, 2, 3};
      std::array<double, 2> cross[4];
      bool crossed[4];
      int count = 0;
      for (int e = 0; e < 4; ++e) {
        const int a = from[e], b = to[e];
        crossed[e] = above[a] != above[b];
        if (!crossed[e]) continue;
        const double t = (level - v[a]) / (v[b] - v[a]);
        cross[e] = {px[a] + t * (px[b] - px[a]), py[a] + t * (py[b] - py[a])};
        ++count;
      }
      if (count == 2) {
        int e0 = -1, e1 = -1;
        for (int e = 0; e < 4; ++e)
          if (crossed[e]) (e0 < 0 ? e0 : e1) = e;
        out.push_back({cross[e0], cross[e1]});
      } else if (count == 4) {
        // Saddle: when the centre is like corner 0, corners 0 and 2 connect through it and the
        // lines cut off corners 1 (edges 0, 1) and 3 (edges 2, 3); otherwise they cut off 0 and 2.
        const double centre = 0.25 * (v[0] + v[1] + v[2] + v[3]);
        if ((centre > level) == above[0]) {
          out.push_back({cross[0], cross[1]});
          out.push_back({cross[2], cross[3]});
        } else {
          out.push_back({cross[3], cross[0]});
          out.push_back({cross[1], cross[2]});
        }
      }
    }
  }
  return out;
}

std::vector<double> ContourPlot::used_levels() const {
  if (!levels.empty()) return levels;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Eigen::Index i = 0; i < z.size(); ++i)
    if (std::isfinite(z.data()[i])) {
      lo = std::min(lo, z.data()[i]);
      hi = std::max(hi, z.data()[i]);
    }
  if (!(lo < hi)) return {};
  std::vector<double> out;
  for (double t : nice_ticks(lo, hi, 8))
    if (t > lo && t < hi) out.push_back(t);
  return out;
}

std::string ContourPlot::svg() const {
  check_grid(x, y, z);
  const double left = 78, right = width - 120.0, top = 40, bottom = height - 56.0;
  const double x0 = x.front(), x1 = x.back(), y0 = y.front(), y1 = y.back();
  const auto px = [&](double v) { return left + (v - x0) / (x1 - x0) * (right - left); };
  const auto py = [&](double v) { return bottom - (v - y0) / (y1 - y0) * (bottom - top); };
  const std::vector<double> lv = used_levels();
  const int bands = static_cast<int>(lv.size()) + 1;

  std::string o = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n"
      "<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n",
      width, height);
  if (!title.empty())
    o += fmt::format("<text x=\"{:.1f}\" y=\"20\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">{}</text>\n",
                     0.5 * (left + right), escape(title));

  // Fill: each cell is split into sub x sub pieces whose band is that of the bilinear interpolant
  // at their centre, so the band edges follow the iso-lines to a third of a cell. Runs of equal band
  // along x become one rectangle, and all rectangles of a band one path, to keep the document small.
  const int sub = 3;
  std::vector<std::string> fill(static_cast<std::size_t>(bands));
  const auto value_at = [&](std::size_t i, std::size_t j, double u, double w) {
    const auto I = static_cast<Eigen::Index>(i), J = static_cast<Eigen::Index>(j);
    return (1 - u) * (1 - w) * z(I, J) + u * (1 - w) * z(I + 1, J) + u * w * z(I + 1, J + 1) + (1 - u) * w * z(I, J + 1);
  };
  for (std::size_t j = 0; j + 1 < y.size(); ++j) {
    for (int sj = 0; sj < sub; ++sj) {
      const double w = (sj + 0.5) / sub;
      const double ya = y[j] + (y[j + 1] - y[j]) * sj / sub, yb = y[j] + (y[j + 1] - y[j]) * (sj + 1) / sub;
      // The pieces of this strip, left to right: (x start, band).
      std::vector<std::pair<double, int>> pieces;
      for (std::size_t i = 0; i + 1 < x.size(); ++i)
        for (int si = 0; si < sub; ++si) {
          const double v = value_at(i, j, (si + 0.5) / sub, w);
          pieces.push_back({x[i] + (x[i + 1] - x[i]) * si / sub, std::isfinite(v) ? band_of(v, lv) : -1});
        }
      for (std::size_t a = 0; a < pieces.size();) {
        std::size_t b = a + 1;
        while (b < pieces.size() && pieces[b].second == pieces[a].second) ++b;
        const double xe = b < pieces.size() ? pieces[b].first : x.back();
        if (pieces[a].second >= 0)
          fill[static_cast<std::size_t>(pieces[a].second)] += fmt::format(
              "M{:.1f},{:.1f}H{:.1f}V{:.1f}H{:.1f}z", px(pieces[a].first), py(yb), px(xe), py(ya), px(pieces[a].first));
        a = b;
      }
    }
  }
  o += "<g shape-rendering=\"crispEdges\" stroke=\"none\">\n";
  for (int b = 0; b < bands; ++b)
    if (!fill[static_cast<std::size_t>(b)].empty())
      o += "<path fill=\"" + band_colour(b, bands) + "\" d=\"" + fill[static_cast<std::size_t>(b)] + "\"/>\n";
  o += "</g>\n";

  // Iso-lines, each labelled once at its segment farthest from the frame (least likely clipped).
  o += "<g stroke=\"#222\" stroke-width=\"0.9\" fill=\"none\">\n";
  std::string labels;
  for (const double level : lv) {
    const auto segs = marching_squares(x, y, z, level);
    if (segs.empty()) continue;
    std::string d;
    double best = -1;
    std::array<double, 2> at{};
    for (const auto& s : segs) {
      d += fmt::format("M{:.2f},{:.2f}L{:.2f},{:.2f}", px(s.a[0]), py(s.a[1]), px(s.b[0]), py(s.b[1]));
      const double mx = px(0.5 * (s.a[0] + s.b[0])), my = py(0.5 * (s.a[1] + s.b[1]));
      const double margin = std::min({mx - left, right - mx, my - top, bottom - my});
      if (margin > best) {
        best = margin;
        at = {mx, my};
      }
    }
    o += "<path d=\"" + d + "\"/>\n";
    labels += fmt::format(
        "<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" font-size=\"10\" stroke=\"white\" stroke-width=\"3\" "
        "paint-order=\"stroke\">{}</text>\n",
        at[0], at[1] + 3.5, escape(num(level)));
  }
  o += "</g>\n<g fill=\"#111\">\n" + labels + "</g>\n";

  // Points and marker, then the frame, ticks and axis labels.
  o += "<g fill=\"white\" stroke=\"black\" stroke-width=\"1.4\">\n";
  for (const auto& p : points) o += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"4\"/>\n", px(p[0]), py(p[1]));
  o += "</g>\n";
  if (marker) {
    const double mx = px((*marker)[0]), my = py((*marker)[1]);
    o += fmt::format("<path d=\"M{0:.2f},{1:.2f}L{2:.2f},{3:.2f}M{0:.2f},{3:.2f}L{2:.2f},{1:.2f}\" stroke=\"#D55E00\" "
                     "stroke-width=\"3\"/>\n",
                     mx - 6, my - 6, mx + 6, my + 6);
  }
  o += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" stroke=\"black\"/>\n",
                   left, top, right - left, bottom - top);
  o += "<g font-size=\"11\" fill=\"#333\">\n";
  for (double t : nice_ticks(x0, x1, 6)) {
    if (t < x0 - 1e-12 * std::abs(x1 - x0) || t > x1 + 1e-12 * std::abs(x1 - x0)) continue;
    o += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"black\"/>"
                     "<text x=\"{0:.2f}\" y=\"{3:.2f}\" text-anchor=\"middle\">{4}</text>\n",
                     px(t), bottom, bottom + 5, bottom + 18, escape(num(t)));
  }
  for (double t : nice_ticks(y0, y1, 6)) {
    if (t < y0 - 1e-12 * std::abs(y1 - y0) || t > y1 + 1e-12 * std::abs(y1 - y0)) continue;
    o += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"black\"/>"
                     "<text x=\"{3:.2f}\" y=\"{4:.2f}\" text-anchor=\"end\">{5}</text>\n",
                     left - 5, py(t), left, left - 8, py(t) + 4, escape(num(t)));
  }
  o += "</g>\n";
  o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">{}</text>\n", 0.5 * (left + right),
                   height - 22.0, escape(x_label));
  o += fmt::format("<text transform=\"translate(18,{:.2f}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
                   0.5 * (top + bottom), escape(y_label));

  // Colour bar: one box per band, level values at the boundaries; the legend of the symbols below.
  const double bx = right + 24, bw = 16, bh = (bottom - top - 40) / bands;
  o += fmt::format("<text x=\"{}\" y=\"{:.2f}\" font-size=\"11\" text-anchor=\"end\">{}</text>\n", width - 6, top - 8,
                   escape(z_label));
  for (int b = 0; b < bands; ++b) {
    const double by = top + (bands - 1 - b) * bh;
    o += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\" stroke=\"#555\" "
                     "stroke-width=\"0.5\"/>\n",
                     bx, by, bw, bh, band_colour(b, bands));
    if (b > 0)
      o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"10\">{}</text>\n", bx + bw + 4, by + bh + 3.5,
                       escape(num(lv[static_cast<std::size_t>(b - 1)])));
  }
  const double ly = bottom - 24;
  if (!points.empty())
    o += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"4\" fill=\"white\" stroke=\"black\" stroke-width=\"1.4\"/>"
                     "<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"10\">{}</text>\n",
                     bx + 4, ly, bx + 14, ly + 3.5, escape(points_label));
  if (marker)
    o += fmt::format("<path d=\"M{0:.2f},{1:.2f}L{2:.2f},{3:.2f}M{0:.2f},{3:.2f}L{2:.2f},{1:.2f}\" stroke=\"#D55E00\" "
                     "stroke-width=\"2.5\"/><text x=\"{4:.2f}\" y=\"{5:.2f}\" font-size=\"10\">{6}</text>\n",
                     bx, ly + 14, bx + 8, ly + 22, bx + 14, ly + 21.5, escape(marker_label));
  return o + "</svg>\n";
}

}  // namespace demcal::calib::report_detail
