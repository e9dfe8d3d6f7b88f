// SVG rendering of demcal::calib::Plot. Layout: fixed margins for the title, tick labels and axis
// labels; data mapped linearly into the inner rectangle, clipped to it.
#include "demcal/calib/svg_plot.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "demcal/io/atomic_file.hpp"

namespace demcal::calib {
namespace {

// Colour-blind-safe palette (Okabe-Ito), in the order series are added.
const char* const palette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};
constexpr std::size_t palette_size = sizeof palette / sizeof palette[0];


double nice_step(double span, int target) {
  const double raw = span / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw * (1 - 1e-9)) return m * mag;
  return 10 * mag;
}

/// Tick label: as many decimals as the step needs, "{:g}" for very large or small numbers.
std::string tick_label(double v, double step) {
  if (std::abs(v) < 1e-9 * step) v = 0;  // avoid "-0" and 1e-17
  if ((std::abs(v) >= 1e6 || step < 1e-4) && v != 0) return fmt::format("{:.3g}", v);
  int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  if (std::abs(step / std::pow(10.0, -decimals) - std::round(step / std::pow(10.0, -decimals))) > 1e-6) ++decimals;
  return fmt::format("{:.{}f}", v, decimals);
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

const char* plot_colour(std::size_t k) { return palette[k % palette_size]; }

bool is_demcal_plot(std::string_view svg_text) {
  // The marker is on the second line, after the XML declaration's 38 characters.
  const std::string_view head = svg_text.substr(0, kPlotHeadBytes);
  if (head.find(kPlotMarker) != std::string_view::npos) return true;
  // Plot::svg() before the marker (demcal 34825e8 and earlier): the declaration, then the <svg>
  // element with its font, then the white page and the plot area's clip path, every time.
  return head.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" ", 0) == 0 &&
         head.find("font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"13\">\n"
                   "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<defs><clipPath id=\"plot-area\">") !=
             std::string_view::npos;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("nice_ticks needs finite limits");
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
    const double pad = lo != 0 ? 0.1 * std::abs(lo) : 1.0;
    lo -= pad;
    hi += pad;
  }
  const double step = nice_step(hi - lo, target);
  const double first = std::floor(lo / step + 1e-9) * step, last = std::ceil(hi / step - 1e-9) * step;
  std::vector<double> ticks;
  for (int i = 0; first + i * step <= last + 0.5 * step; ++i) ticks.push_back(first + i * step);
  return ticks;
}

PlotSeries& Plot::add_line(std::string label, std::vector<double> x, std::vector<double> y) {
  PlotSeries s;
  s.kind = PlotSeries::Kind::line;
  s.label = std::move(label);
  s.x = std::move(x);
  s.y = std::move(y);
  return series.emplace_back(std::move(s));
}

PlotSeries& Plot::add_scatter(std::string label, std::vector<double> x, std::vector<double> y) {
  PlotSeries& s = add_line(std::move(label), std::move(x), std::move(y));
  s.kind = PlotSeries::Kind::scatter;
  s.width = 1.2;
  return s;
}

PlotReferenceLine& Plot::add_horizontal_line(double y, std::string label) {
  return reference_lines.emplace_back(PlotReferenceLine{true, y, std::move(label)});
}

PlotReferenceLine& Plot::add_vertical_line(double x, std::string label) {
  return reference_lines.emplace_back(PlotReferenceLine{false, x, std::move(label)});
}

std::string Plot::svg() const {
  Range xr, yr;
  for (const auto& s : series) {
    if (s.x.size() != s.y.size())
      throw std::invalid_argument(fmt::format("plot series \"{}\" has {} x but {} y values", s.label, s.x.size(), s.y.size()));
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xr.add(s.x[i]);
        yr.add(s.y[i]);
      }
  }
  for (const auto& r : reference_lines) (r.horizontal ? yr : xr).add(r.value);
  if (!(xr.lo <= xr.hi)) xr = {0, 1};
  if (!(yr.lo <= yr.hi)) yr = {0, 1};
  const auto xt = nice_ticks(x_min.value_or(xr.lo), x_max.value_or(xr.hi));
  const auto yt = nice_ticks(y_min.value_or(yr.lo), y_max.value_or(yr.hi));
  const double x0 = x_min.value_or(xt.front()), x1 = x_max.value_or(xt.back());
  const double y0 = y_min.value_or(yt.front()), y1 = y_max.value_or(yt.back());
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;

  // Inner rectangle.
  const double left = 78, right = width - 24.0, top = title.empty() ? 24 : 48, bottom = height - 58.0;
  auto px = [&](double v) { return left + (v - x0) / (x1 - x0) * (right - left); };
  auto py = [&](double v) { return bottom - (v - y0) / (y1 - y0) * (bottom - top); };

  std::string o = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "{6}\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"13\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<defs><clipPath id=\"plot-area\"><rect x=\"{2:.2f}\" y=\"{3:.2f}\" width=\"{4:.2f}\" height=\"{5:.2f}\"/>"
      "</clipPath></defs>\n",
      width, height, left, top, right - left, bottom - top, kPlotMarker);
  if (!title.empty())
    o += fmt::format("<text x=\"{:.1f}\" y=\"28\" text-anchor=\"middle\" font-size=\"16\" font-weight=\"bold\">{}</text>\n",
                     0.5 * (left + right), xml_escape(title));

  // Grid, ticks and tick labels.
  o += "<g stroke=\"#e5e5e5\" stroke-width=\"1\">\n";
  for (double t : xt)
    if (t >= x0 - 1e-9 * xstep && t <= x1 + 1e-9 * xstep)
      o += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\"/>\n", px(t), top, bottom);
  for (double t : yt)
    if (t >= y0 - 1e-9 * ystep && t <= y1 + 1e-9 * ystep)
      o += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\"/>\n", left, py(t), right);
  o += "</g>\n<g font-size=\"12\" fill=\"#333\">\n";
  for (double t : xt)
    if (t >= x0 - 1e-9 * xstep && t <= x1 + 1e-9 * xstep)
      o += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"#333\"/>"
                       "<text x=\"{0:.2f}\" y=\"{3:.2f}\" text-anchor=\"middle\">{4}</text>\n",
                       px(t), bottom, bottom + 5, bottom + 19, tick_label(t, xstep));
  for (double t : yt)
    if (t >= y0 - 1e-9 * ystep && t <= y1 + 1e-9 * ystep)
      o += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"#333\"/>"
                       "<text x=\"{3:.2f}\" y=\"{4:.2f}\" text-anchor=\"end\">{5}</text>\n",
                       left - 5, py(t), left, left - 8, py(t) + 4, tick_label(t, ystep));
  o += "</g>\n";
  o += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" stroke=\"#333\"/>\n",
                   left, top, right - left, bottom - top);
  if (!x_label.empty())
    o += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", 0.5 * (left + right),
                     height - 16.0, xml_escape(x_label));
  if (!y_label.empty())
    o += fmt::format("<text x=\"18\" y=\"{0:.1f}\" text-anchor=\"middle\" transform=\"rotate(-90 18 {0:.1f})\">{1}</text>\n",
                     0.5 * (top + bottom), xml_escape(y_label));

  // Data, clipped to the axes.
  struct LegendRow {
    std::string label, color;
    bool line, dashed, hollow;
  };
  std::vector<LegendRow> legend_rows;
  o += "<g clip-path=\"url(#plot-area)\">\n";
  for (const auto& b : bands) {
    const double a = px(std::min(b.from, b.to)), c = px(std::max(b.from, b.to));
    o += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\" opacity=\"0.6\"/>\n",
                     a, top, std::max(1.0, c - a), bottom - top, b.color);
    if (!b.label.empty())
      o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"11\" fill=\"#8a4b08\">{}</text>\n", a + 3, top + 13,
                       xml_escape(b.label));
  }
  for (const auto& r : reference_lines) {
    const std::string dash = r.dashed ? " stroke-dasharray=\"6 4\"" : "";
    if (r.horizontal)
      o += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{2:.2f}\" y2=\"{1:.2f}\" stroke=\"{3}\" stroke-width=\"1.5\"{4}/>\n",
                       left, py(r.value), right, r.color, dash);
    else
      o += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"{3}\" stroke-width=\"1.5\"{4}/>\n",
                       px(r.value), top, bottom, r.color, dash);
    if (!r.label.empty()) {
      if (r.horizontal)
        o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"11\" fill=\"{}\">{}</text>\n", left + 6, py(r.value) - 4,
                         r.color, xml_escape(r.label));
      else
        o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"11\" fill=\"{}\">{}</text>\n", px(r.value) + 4, bottom - 6,
                         r.color, xml_escape(r.label));
      legend_rows.push_back({r.label, r.color, true, r.dashed, false});
    }
  }
  std::size_t next_colour = 0;
  for (const auto& s : series) {
    const std::string colour = s.color.empty() ? plot_colour(next_colour++) : s.color;
    if (s.kind == PlotSeries::Kind::line) {
      std::string path;
      bool pen_down = false;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          pen_down = false;
          continue;
        }
        path += fmt::format("{}{:.2f},{:.2f} ", pen_down ? "L" : "M", px(s.x[i]), py(s.y[i]));
        pen_down = true;
      }
      if (!path.empty())
        o += fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{:.2f}\"{}/>\n", path, colour, s.width,
                         s.dashed ? " stroke-dasharray=\"8 5\"" : "");
    } else {
      o += fmt::format("<g fill=\"{}\" stroke=\"{}\" stroke-width=\"{:.2f}\">\n", s.hollow ? "white" : colour, colour, s.width);
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          o += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\"/>\n", px(s.x[i]), py(s.y[i]), s.marker_radius);
      o += "</g>\n";
    }
    if (!s.label.empty())
      legend_rows.push_back({s.label, colour, s.kind == PlotSeries::Kind::line, s.dashed, s.hollow});
  }
  o += "</g>\n";

  if (legend && !legend_rows.empty()) {
    std::size_t longest = 0;
    for (const auto& r : legend_rows) longest = std::max(longest, r.label.size());
    const double w = 40 + 7.0 * static_cast<double>(longest), h = 8 + 18.0 * static_cast<double>(legend_rows.size());
    // The corner that hides the fewest data points (top right on ties, then top left, ...).
    double lx = right - w - 8, ly = top + 8;
    int fewest = -1;
    for (auto [cx, cy] : {std::pair{right - w - 8, top + 8}, {left + 8, top + 8}, {right - w - 8, bottom - h - 8},
                          {left + 8, bottom - h - 8}}) {
      int hidden = 0;
      for (const auto& sr : series)
        for (std::size_t i = 0; i < sr.x.size(); ++i) {
          const double u = px(sr.x[i]), v = py(sr.y[i]);
          hidden += u >= cx - 4 && u <= cx + w + 4 && v >= cy - 4 && v <= cy + h + 4;
        }
      if (fewest < 0 || hidden < fewest) {
        fewest = hidden;
        lx = cx;
        ly = cy;
      }
    }
    o += fmt::format("<g font-size=\"12\"><rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"white\" "
                     "fill-opacity=\"0.9\" stroke=\"#999\"/>\n",
                     lx, ly, w, h);
    for (std::size_t i = 0; i < legend_rows.size(); ++i) {
      const auto& r = legend_rows[i];
      const double cy = ly + 13 + 18.0 * static_cast<double>(i);
      if (r.line)
        o += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" stroke-width=\"2\"{}/>\n",
                         lx + 6, cy, lx + 28, cy, r.color, r.dashed ? " stroke-dasharray=\"6 3\"" : "");
      else
        o += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3.5\" fill=\"{}\" stroke=\"{}\"/>\n", lx + 17, cy,
                         r.hollow ? "white" : r.color, r.color);
      o += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\">{}</text>\n", lx + 34, cy + 4, xml_escape(r.label));
    }
    o += "</g>\n";
  }
  o += "</svg>\n";
  return o;
}

void Plot::write(const std::string& path) const { io::write_file_atomic(path, svg()); }

}  // namespace demcal::calib
