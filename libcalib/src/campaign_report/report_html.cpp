// Text, number and HTML helpers of the campaign report: escaping, display units, tables, figures
// and the page with its inline style sheet (no external file, no script: it opens offline).
#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "campaign_report/report_internal.hpp"
#include "demcal/calib/param_path.hpp"
#include "demcal/calib/svg_plot.hpp"

namespace demcal::calib::report_detail {

std::string escape(std::string_view text) { return xml_escape(text); }

std::string num(double v) {
  if (!std::isfinite(v)) return "-";
  if (v == 0) return "0";
  return fmt::format("{:.4g}", v);
}

std::string percent(double fraction) {
  return std::isfinite(fraction) ? fmt::format("{:.2f} %", 100.0 * fraction) : "-";
}

std::string p_value(double p) {
  if (std::isnan(p)) return "";
  return p < 1e-4 ? "< 0.0001" : fmt::format("{:.4f}", p);
}

double display_factor(io::Dimension d) {
  if (d == io::Dimension::angle) return M_PI / 180.0;
  if (d == io::Dimension::length) return 1e-3;
  return 1.0;
}

std::string display_unit(io::Dimension d) {
  if (d == io::Dimension::angle) return "deg";
  if (d == io::Dimension::length) return "mm";
  return std::string(io::si_unit(d));
}

io::Dimension reading_dimension(io::LabKind kind) {
  return kind == io::LabKind::sliding || kind == io::LabKind::repose ? io::Dimension::angle : io::Dimension::length;
}

std::string reading(double si, io::Dimension d) {
  const std::string unit = display_unit(d);
  return num(si / display_factor(d)) + (unit.empty() ? "" : " " + unit);
}

std::string measurement_text(const Measurement& m) {
  const int total = m.repeats_ok + m.repeats_failed;
  if (m.repeats_ok == 0 || !std::isfinite(m.value)) return fmt::format("failed (0 of {} repeats)", total);
  const double f = display_factor(m.dimension);
  const std::string unit = display_unit(m.dimension);
  // The standard error next to the spread: a validation's agreement means something only when
  // it is well below the tolerance (a rolling piece scatters by a third of its mean).
  return fmt::format("{}{} (SD {}, standard error {}; {} of {} repeats)", num(m.value / f),
                     unit.empty() ? "" : " " + unit, num(m.std_dev / f), num(m.std_error / f), m.repeats_ok, total);
}

std::string parameter_value(double si, io::Dimension d) {
  const std::string_view unit = io::si_unit(d);
  return unit.empty() ? num(si) : fmt::format("{} {}", num(si), unit);
}

io::Dimension parameter_dimension_or_none(const io::Deck& deck, const std::string& path) {
  try {
    return parameter_dimension(deck, path);
  } catch (const std::exception&) {
    return io::Dimension::dimensionless;
  }
}

std::string Table::html() const {
  std::string o = "<table>\n";
  if (!caption.empty()) o += "<caption>" + escape(caption) + "</caption>\n";
  const auto is_numeric = [&](int c) { return std::find(numeric.begin(), numeric.end(), c) != numeric.end(); };
  o += "<thead><tr>";
  for (const auto& h : header) o += "<th>" + escape(h) + "</th>";
  o += "</tr></thead>\n<tbody>\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int ri = static_cast<int>(r);
    const bool kept = std::find(highlighted.begin(), highlighted.end(), ri) != highlighted.end();
    const bool bad = std::find(failed.begin(), failed.end(), ri) != failed.end();
    o += kept ? "<tr class=\"kept\">" : bad ? "<tr class=\"failed\">" : "<tr>";
    for (std::size_t c = 0; c < rows[r].size(); ++c)
      o += (is_numeric(static_cast<int>(c)) ? "<td class=\"num\">" : "<td>") + escape(rows[r][c]) + "</td>";
    o += "</tr>\n";
  }
  return o + "</tbody>\n</table>\n";
}

std::string inline_svg(const std::string& svg_document) {
  // HTML5 embeds <svg> directly; an XML declaration or DOCTYPE inside the body is invalid there.
  const std::size_t start = svg_document.find("<svg");
  if (start == std::string::npos) return "";
  std::string s = svg_document.substr(start);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s + "\n";
}

std::string figure(const std::string& svg_document, const std::string& caption) {
  return "<figure>\n" + inline_svg(svg_document) + "<figcaption>" + escape(caption) + "</figcaption>\n</figure>\n";
}

std::string facts(const std::vector<std::pair<std::string, std::string>>& items) {
  std::string o = "<dl class=\"facts\">\n";
  for (const auto& [k, v] : items) o += "<dt>" + escape(k) + "</dt><dd>" + escape(v) + "</dd>\n";
  return o + "</dl>\n";
}

std::string page(const std::string& title, const std::string& body_html) {
  // Print-friendly and readable without any external resource; colours match calib::Plot's palette.
  static const char* const style = R"(
body { font-family: "DejaVu Sans", Arial, sans-serif; margin: 2em auto; max-width: 1100px; color: #222;
       line-height: 1.4; padding: 0 1em; }
h1 { border-bottom: 2px solid #0072B2; padding-bottom: 0.2em; }
h2 { margin-top: 2em; border-bottom: 1px solid #ccc; }
h3 { margin-top: 1.4em; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.9em; }
caption { caption-side: top; text-align: left; font-weight: bold; padding-bottom: 0.3em; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; vertical-align: top; }
th { background: #eef3f8; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.kept td { background: #e3f4e1; font-weight: bold; }
tr.failed td { background: #fbe3e0; }
.status { display: inline-block; padding: 0.05em 0.6em; border-radius: 0.3em; font-weight: bold; color: white; }
.status.ok { background: #009E73; }
.status.failed { background: #D55E00; }
dl.facts { display: grid; grid-template-columns: max-content auto; gap: 0.15em 1em; }
dl.facts dt { font-weight: bold; }
dl.facts dd { margin: 0; }
code, .equation { font-family: "DejaVu Sans Mono", monospace; font-size: 0.9em; }
.equation { background: #f6f6f6; padding: 0.4em 0.6em; overflow-x: auto; white-space: pre-wrap; }
figure { margin: 1em 0; }
figcaption { font-size: 0.85em; color: #555; }
svg { max-width: 100%; height: auto; }
nav ol { columns: 2; }
.message { font-style: italic; }
)";
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape(title) +
         "</title>\n<style>" + style + "</style>\n</head>\n<body>\n" + body_html + "</body>\n</html>\n";
}

}  // namespace demcal::calib::report_detail
