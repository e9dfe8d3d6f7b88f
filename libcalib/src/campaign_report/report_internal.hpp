// Internals of campaign_report_html (campaign.hpp): HTML helpers, the contour renderer and the
// section writers, shared by the files of this folder and by tests/calib/test_campaign_report.cpp.
//
// Conventions of the report: every text that comes from the campaign (names, paths, messages) goes
// through escape(); readings are shown in their display units (deg, mm), parameters as SI with the
// SI unit of their dimension; a relative error (a fraction) is shown as a percentage.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "demcal/calib/campaign.hpp"

namespace demcal::calib::report_detail {

// --- text and numbers (report_html.cpp) -------------------------------------------------------

/// `text` with & < > " replaced by their entities: safe as element content and inside a
/// double-quoted attribute.
std::string escape(std::string_view text);
/// 4 significant digits as RsmFit prints its tables ("0.0123", "1.5e-05", "0"); "-" when not finite.
std::string num(double v);
/// A fraction as a percentage with 2 decimals: 0.01072 -> "1.07 %"; "-" when not finite.
std::string percent(double fraction);
/// A p-value as Design-Expert prints it: "< 0.0001" or 4 decimals; "" for NaN.
std::string p_value(double p);

/// SI per display unit of a reading's dimension: pi/180 for an angle (deg), 1e-3 for a length (mm),
/// 1 otherwise.
double display_factor(io::Dimension d);
/// "deg", "mm", or the SI unit of any other dimension ("" for dimensionless).
std::string display_unit(io::Dimension d);
/// The dimension of a lab kind's reading: angle (sliding, repose) or length (rolling, drop).
io::Dimension reading_dimension(io::LabKind kind);
/// A reading in display units with its unit: 0.3249 rad -> "18.62 deg".
std::string reading(double si, io::Dimension d);
/// A measurement's mean, spread and standard error in display units:
/// "18.62 deg (SD 0.41, standard error 0.14; 9 of 10 repeats)";
/// "failed (0 of 10 repeats)" when no repeat succeeded.
std::string measurement_text(const Measurement& m);
/// A parameter value, SI with the SI unit of its dimension: "0.62 J/m2", "0.35".
std::string parameter_value(double si, io::Dimension d);
/// The dimension of a parameter path in `deck`; dimensionless when the path does not resolve
/// (a report must not throw on a parameter the deck has lost).
io::Dimension parameter_dimension_or_none(const io::Deck& deck, const std::string& path);

// --- HTML building blocks (report_html.cpp) -------------------------------------------------

/// A table of plain-text cells (escaped when written). Rows listed in `highlighted` get the
/// class "kept" (the best step, the kept candidate); rows in `failed` the class "failed".
struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> highlighted, failed;
  /// Columns (0-based) right-aligned as numbers.
  std::vector<int> numeric;
  std::string html() const;
};

/// An SVG document as an inline HTML element: the XML declaration and any DOCTYPE dropped.
std::string inline_svg(const std::string& svg_document);
/// <figure> holding the inline SVG and an escaped caption.
std::string figure(const std::string& svg_document, const std::string& caption);
/// A definition list of (term, value) pairs, both escaped.
std::string facts(const std::vector<std::pair<std::string, std::string>>& items);
/// The whole HTML5 document: doctype, UTF-8, title, the inline style sheet and `body_html`.
std::string page(const std::string& title, const std::string& body_html);

// --- contour plots (report_contour.cpp) -----------------------------------------------------

/// One piece of an iso-line, from a to b, in the grid's coordinates.
struct IsoSegment {
  std::array<double, 2> a{}, b{};
};

/// Marching squares: the iso-line z = level of a function sampled on a rectangular grid,
/// z(i, j) at (x[i], y[j]) (x and y increasing), as straight segments whose ends lie on the cell
/// edges, placed by linear interpolation between the two corners. A corner counts as above when
/// z > level. A saddle cell (diagonal corners alike) is resolved by the mean of its four corners.
/// Cells with a non-finite corner are skipped. Throws std::invalid_argument when the sizes differ
/// or a side has fewer than 2 samples.
std::vector<IsoSegment> marching_squares(const std::vector<double>& x, const std::vector<double>& y,
                                         const Eigen::MatrixXd& z, double level);

/// A filled contour plot: colour bands between levels, the iso-lines drawn and labelled, marked
/// points on top and a colour bar.
struct ContourPlot {
  std::string title, x_label, y_label, z_label;
  std::vector<double> x, y;  ///< grid, increasing
  Eigen::MatrixXd z;         ///< z(i, j) at (x[i], y[j])
  /// Iso-levels, increasing; empty = about 8 "nice" levels inside the range of z.
  std::vector<double> levels;
  std::vector<std::array<double, 2>> points;  ///< e.g. the design points (black circles)
  std::optional<std::array<double, 2>> marker;  ///< e.g. the optimum (a red cross)
  std::string points_label = "design points", marker_label = "optimum";
  int width = 560, height = 440;  ///< px

  /// The levels used: `levels`, or the automatic ones.
  std::vector<double> used_levels() const;
  /// The SVG document. Throws std::invalid_argument when the grid sizes differ.
  std::string svg() const;
};

// --- sections (report_stages.cpp, report_designs.cpp, report_results.cpp) ---------------------

/// The lab value of a measurement from any comparison row of the campaign with the same
/// reference (the result carries no lab data of its own); nullopt when none compared it.
const io::LabMeasurement* find_lab(const CampaignResult& result, const MeasurementRef& ref);

/// Sections of one stage's method (tables, plots), after the common stage header.
std::string sweep_html(const SweepResult& sweep);
std::string pick_closer_html(const StageOutcome& stage);
std::string compromise_html(const StageOutcome& stage);
std::string solve_html(const SolveResult& solve);
std::string steepest_ascent_html(const CampaignResult& result, const StageOutcome& stage);
std::string design_html(const CampaignResult& result, const StageOutcome& stage);
std::string optimize_html(const CampaignResult& result, const StageOutcome& stage);
/// Comparison rows as a table (lab, simulated, relative error, tolerance, pass/fail); with
/// `with_stage` a first column names the stage.
std::string comparisons_html(const std::vector<const ComparisonRow*>& rows, bool with_stage);
/// The repose pile profile of the first successful repeat (profile_r, profile_h) in mm with two
/// lines at the lab angle through the flanks at half the pile's height; "" when the measurement
/// has no profile.
std::string pile_profile_html(const Measurement& m, double lab_angle, const std::string& caption);
/// The index of the kept optimum candidate: best_run when set, else the candidate whose factor
/// values the stage set (nearest in coded units); nullopt when neither applies.
std::optional<int> kept_candidate(const CampaignResult& result, const StageOutcome& stage);
/// The outcome of the stage called `name`, or nullptr.
const StageOutcome* find_outcome(const CampaignResult& result, const std::string& name);

}  // namespace demcal::calib::report_detail
