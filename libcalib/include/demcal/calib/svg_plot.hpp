// Small SVG x-y plots for reports: line and scatter series, reference lines, axes with "nice"
// ticks, axis labels, a title and a legend. No dependencies; the output is a standalone SVG 1.1
// file that browsers and rsvg-convert render.
//
//   Plot plot;
//   plot.title = "Scallion on PMMA";
//   plot.x_label = "sliding angle theta [deg]";
//   plot.y_label = "static friction mu";
//   plot.add_scatter("EDEM sweep", theta, mu);
//   plot.add_line("quadratic fit", xs, fitted);
//   plot.add_vertical_line(46.1, "lab angle");
//   plot.write("fit.svg");   // atomic: a reader never sees half a file
//
// Axis limits default to the data and reference lines, widened to the enclosing ticks. Points
// that are not finite are skipped (a line is broken there).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace demcal::calib {

/// About `target` evenly spaced tick positions with a step of 1, 2, 2.5 or 5 times a power of
/// ten, from the largest multiple of the step <= lo to the smallest >= hi. lo == hi is widened.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// The palette's k-th colour (Okabe-Ito, colour-blind safe; it cycles): what the k-th series without
/// a colour of its own is drawn in. For series that must share one colour (a curve and its points).
const char* plot_colour(std::size_t k);

/// Text safe inside XML/HTML text and attribute values (& < > " escaped).
std::string xml_escape(std::string_view text);

struct PlotSeries {
  enum class Kind { line, scatter };
  Kind kind = Kind::line;
  std::string label;           ///< legend text; empty = not listed in the legend
  std::vector<double> x, y;    ///< same length
  std::string color;           ///< any SVG colour ("#1f77b4", "black"); empty = next of the palette
  double width = 2.0;          ///< line width, px (line) or marker outline (scatter)
  double marker_radius = 3.5;  ///< px, scatter only
  bool dashed = false;         ///< line only
  bool hollow = false;         ///< scatter only: open circles
};

/// A horizontal (y = value) or vertical (x = value) line across the whole plot area.
struct PlotReferenceLine {
  bool horizontal = true;
  double value = 0;
  std::string label;  ///< written next to the line (and in the legend when not empty)
  std::string color = "#7f7f7f";
  bool dashed = true;
};

/// A shaded vertical band from x = from to x = to (e.g. a window where a residual is systematic).
struct PlotBand {
  double from = 0, to = 0;
  std::string label;              ///< written at the band's top (not in the legend)
  std::string color = "#ffd8a8";  ///< fill, drawn under the data
};

/// The comment every Plot::svg() carries on its second line: a campaign clears only the stale
/// plots it wrote from DIR/plots, never an SVG a user put there (is_demcal_plot).
inline constexpr const char* kPlotMarker = "<!-- demcal plot -->";
/// Whether an SVG document is a Plot::svg(): its first kPlotHeadBytes carry kPlotMarker, or open
/// as Plot::svg() did before it had the marker.
bool is_demcal_plot(std::string_view svg_text);
inline constexpr std::size_t kPlotHeadBytes = 512;

struct Plot {
  std::string title, x_label, y_label;
  int width = 760, height = 500;  ///< px
  std::vector<PlotSeries> series;
  std::vector<PlotReferenceLine> reference_lines;
  std::vector<PlotBand> bands;
  /// Axis limits; unset = from the data and reference lines, widened to the enclosing ticks.
  std::optional<double> x_min, x_max, y_min, y_max;
  /// Draw the legend, inside the axes in the corner that covers the fewest data points.
  bool legend = true;

  PlotSeries& add_line(std::string label, std::vector<double> x, std::vector<double> y);
  PlotSeries& add_scatter(std::string label, std::vector<double> x, std::vector<double> y);
  PlotReferenceLine& add_horizontal_line(double y, std::string label);
  PlotReferenceLine& add_vertical_line(double x, std::string label);

  /// The SVG document. Throws std::invalid_argument when a series' x and y differ in length.
  /// Its second line is kPlotMarker, before the <svg> element (so not in a report that embeds it).
  std::string svg() const;
  /// Write svg() to `path` atomically (io::write_file_atomic); throws std::runtime_error on failure.
  void write(const std::string& path) const;
};

}  // namespace demcal::calib
