// A diagnosis as text, as JSON (experiment-format.md's keys first) and as a self-contained HTML
// report with the recording against both fits and the residuals with the located windows shaded.
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "demcal/calib/diagnose.hpp"
#include "demcal/calib/svg_plot.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/deck_xml.hpp"
#include "json_number.hpp"

namespace demcal::calib {
namespace {

using nlohmann::ordered_json;

ordered_json params_json(const std::vector<FittedParameter>& ps) {
  ordered_json a = ordered_json::array();
  for (const auto& p : ps)
    a.push_back({{"name", p.name}, {"value", finite_or_null(p.value)}, {"std_error", finite_or_null(p.std_error)},
                 {"unit", p.unit}});
  return a;
}

std::string param_lines(const std::vector<FittedParameter>& ps) {
  std::string s;
  for (const auto& p : ps)
    s += fmt::format("    {} = {:.5g} +- {:.2g}{}\n", p.name, p.value, p.std_error, p.unit.empty() ? "" : " " + p.unit);
  return s;
}

std::string unit_suffix(const std::string& u) { return u == "fraction" ? "" : " " + u; }

std::string html_params(const std::vector<FittedParameter>& ps) {
  std::string s = "<table><tr><th>parameter</th><th>value</th><th>std error</th><th>unit</th></tr>\n";
  for (const auto& p : ps)
    s += fmt::format("<tr><td>{}</td><td>{:.5g}</td><td>{:.2g}</td><td>{}</td></tr>\n", xml_escape(p.name), p.value,
                     p.std_error, xml_escape(p.unit));
  return s + "</table>\n";
}

/// An SVG without its XML declaration, for inlining in HTML.
std::string inline_svg(const Plot& p) {
  std::string s = p.svg();
  const auto k = s.find("<svg");
  return k == std::string::npos ? s : s.substr(k);
}

}  // namespace

std::string Diagnosis::text() const {
  std::string s = fmt::format("Diagnosis of '{}' ({}): {}", experiment, kind, verdict);
  s += effect == "none" ? "\n" : fmt::format(", effect: {}\n", effect);
  s += fmt::format("  noise {:.4g}{}; RMS base {:.4g}{}, extended {:.4g}{}; AIC base {:.1f}, extended {:.1f}\n", noise,
                   unit_suffix(unit), rms_base, unit_suffix(unit), rms_extended, unit_suffix(unit), aic_base, aic_extended);
  if (independent_points > 0)
    s += fmt::format("  one pile scatters by {:.4g}{} about the mean of the simulated piles; the profile counts as {:.1f} "
                     "independent points\n", pile_scatter, unit_suffix(unit), independent_points);
  if (effect != "none" && effect != "unknown")
    s += fmt::format("  F = {:.4g}, p = {:.3g} (extra sum of squares against the base fit)\n", lr_statistic, lr_p_value);
  s += "  base fit:\n" + param_lines(parameters_base);
  if (effect != "none" && effect != "unknown") s += "  with the effect:\n" + param_lines(parameters_extended);
  s += located.empty() ? "  located: no window where the base residual is systematic\n" : "  located (base residual systematic):\n";
  for (const auto& w : located)
    s += fmt::format("    {:.4g} to {:.4g} {}: {} ({} points, mean z {:+.2f}, p {:.2g})\n", w.from, w.to, w.unit, w.what,
                     w.points, w.mean_z, w.p_value);
  s += "  candidates (strongest first):\n";
  for (const auto& c : candidates) {
    if (!c.failure.empty()) {
      s += fmt::format("    {:<32} failed: {}\n", c.effect, c.failure);
      continue;
    }
    s += fmt::format("    {:<32} F {:>10.4g}  p {:>9.3g}  RMS {:.4g}{}{}\n", c.effect, c.statistic, c.p_value, c.rms,
                     unit_suffix(unit), c.significant ? "  significant" : "");
  }
  if (held_out.done)
    s += fmt::format("  held-out check, {}: RMS base {:.4g}{}, extended {:.4g}{}\n", held_out.what, held_out.rms_base,
                     unit_suffix(unit), held_out.rms_extended, unit_suffix(unit));
  else if (!held_out.what.empty())
    s += "  held-out check " + held_out.what + "\n";
  if (!deck_path.empty()) s += "  deck: " + deck_path + "\n";
  s += fmt::format("  {} simulations, {:.1f} s\n", simulations, wall_time);
  return s;
}

std::string Diagnosis::json() const {
  ordered_json j;
  j["experiment"] = experiment;
  j["kind"] = kind;
  j["verdict"] = verdict;
  j["effect"] = effect;
  ordered_json loc = ordered_json::array();
  for (const auto& w : located)
    loc.push_back({{"from", w.from}, {"to", w.to}, {"unit", w.unit}, {"what", w.what}, {"points", w.points},
                   {"mean_z", finite_or_null(w.mean_z)}, {"p_value", finite_or_null(w.p_value)}});
  j["located"] = loc;
  ordered_json cand = ordered_json::array();
  for (const auto& c : candidates) {
    ordered_json e{{"effect", c.effect}, {"statistic", finite_or_null(c.statistic)}, {"p_value", finite_or_null(c.p_value)},
                   {"significant", c.significant}, {"rms", finite_or_null(c.rms)}, {"aic", finite_or_null(c.aic)},
                   {"parameters", params_json(c.parameters)}};
    if (!c.failure.empty()) e["failure"] = c.failure;
    cand.push_back(e);
  }
  j["candidates"] = cand;
  j["rms_base"] = finite_or_null(rms_base);
  j["rms_extended"] = finite_or_null(rms_extended);
  j["noise"] = finite_or_null(noise);
  j["unit"] = unit;
  j["parameters"] = {{"base", params_json(parameters_base)}, {"extended", params_json(parameters_extended)}};
  j["aic_base"] = finite_or_null(aic_base);
  j["aic_extended"] = finite_or_null(aic_extended);
  j["deck"] = deck_path;
  j["lr_statistic"] = finite_or_null(lr_statistic);
  j["lr_p_value"] = finite_or_null(lr_p_value);
  j["chi2_base"] = finite_or_null(chi2_base);
  j["noise_p_value"] = finite_or_null(noise_p_value);
  if (independent_points > 0) {
    j["pile_scatter"] = finite_or_null(pile_scatter);
    j["independent_points"] = finite_or_null(independent_points);
  }
  j["held_out"] = {{"done", held_out.done},
                   {"what", held_out.what},
                   {"fit_points", held_out.fit_points},
                   {"predicted_points", held_out.predicted_points},
                   {"rms_base", finite_or_null(held_out.rms_base)},
                   {"rms_extended", finite_or_null(held_out.rms_extended)}};
  ordered_json se;
  se["x"] = {{"name", series.x_name}, {"unit", series.x_unit}};
  se["y"] = {{"name", series.y_name}, {"unit", series.y_unit}};
  auto arr = [](const std::vector<double>& v) {
    ordered_json a = ordered_json::array();
    for (double x : v) a.push_back(finite_or_null(x));
    return a;
  };
  se["x_values"] = arr(series.x);
  se["observed"] = arr(series.observed);
  se["base"] = arr(series.base);
  se["extended"] = arr(series.extended);
  j["series"] = se;
  j["simulations"] = simulations;
  j["wall_time"] = wall_time;
  return j.dump(2) + "\n";
}

void write_diagnosis(Diagnosis& d, const io::Experiment& experiment, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create the folder '{}': {}", dir, ec.message()));
  const std::string deck_path = (std::filesystem::path(dir) / "deck-diagnosed.xml").string();
  io::write_deck(d.deck, deck_path);
  d.deck_path = deck_path;
  io::write_file_atomic((std::filesystem::path(dir) / "diagnosis.json").string(), d.json());

  const DiagnosisSeries& s = d.series;
  const bool named = d.effect != "none" && d.effect != "unknown";
  const std::string xl = fmt::format("{} [{}]", s.x_name, s.x_unit), yl = fmt::format("{} [{}]", s.y_name, s.y_unit);
  Plot fitp;
  fitp.title = "Recording and simulations";
  fitp.x_label = xl;
  fitp.y_label = yl;
  auto& rec = fitp.add_scatter("recording", s.x, s.observed);
  rec.marker_radius = 2.0;
  rec.hollow = true;
  rec.color = "#444444";
  const bool series_kind = d.kind != "drop-series";
  auto add = [&](Plot& p, const std::string& label, const std::vector<double>& y, const std::string& colour, bool dashed) {
    PlotSeries& ps = series_kind ? p.add_line(label, s.x, y) : p.add_scatter(label, s.x, y);
    ps.color = colour;
    ps.dashed = dashed;
  };
  add(fitp, "base model, fitted", s.base, "#1f77b4", false);
  if (named) add(fitp, "with " + d.effect + ", fitted", s.extended, "#d62728", true);

  Plot resp;
  resp.title = "Standardised residuals (simulated - recorded) / noise";
  resp.x_label = xl;
  resp.y_label = "z";
  for (const auto& w : d.located) resp.bands.push_back({w.from, w.to, w.what});  // svg() draws at least 1 px
  auto& zb = resp.add_scatter("base model", s.x, s.z_base);
  zb.marker_radius = 2.0;
  zb.color = "#1f77b4";
  if (named) {
    auto& ze = resp.add_scatter("with " + d.effect, s.x, s.z_extended);
    ze.marker_radius = 2.0;
    ze.color = "#d62728";
  }
  resp.add_horizontal_line(2, "");
  resp.add_horizontal_line(-2, "");

  std::string h = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>demcal diagnosis: " + xml_escape(d.experiment) +
                  "</title>\n<style>body{font-family:DejaVu Sans,Arial,sans-serif;max-width:980px;margin:2em auto;color:#222}"
                  "table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
                  "th{background:#f2f2f2}.verdict{font-size:1.3em;font-weight:bold}</style></head><body>\n";
  h += "<h1>Diagnosis: " + xml_escape(d.experiment) + "</h1>\n";
  h += fmt::format("<p>Experiment file: {} ({} test, {} points).</p>\n", xml_escape(experiment.file.string()), xml_escape(d.kind),
                   s.x.size());
  h += fmt::format("<p class=\"verdict\">{}{}</p>\n", xml_escape(d.verdict),
                   d.effect == "none" ? "" : ": " + xml_escape(d.effect));
  h += "<table><tr><th></th><th>base model</th><th>with the effect</th></tr>\n";
  h += fmt::format("<tr><td>RMS residual ({})</td><td>{:.4g}</td><td>{:.4g}</td></tr>\n", xml_escape(d.unit), d.rms_base,
                   d.rms_extended);
  h += fmt::format("<tr><td>AIC (chi&#178; + 2k)</td><td>{:.1f}</td><td>{:.1f}</td></tr>\n", d.aic_base, d.aic_extended);
  if (d.independent_points > 0)
    h += fmt::format("<tr><td>one pile's scatter about the simulated mean ({}); independent points</td><td colspan=\"2\">{:.4g}; "
                     "{:.1f}</td></tr>\n", xml_escape(d.unit), d.pile_scatter, d.independent_points);
  if (d.held_out.done)
    h += fmt::format("<tr><td>held-out RMS ({})</td><td>{:.4g}</td><td>{:.4g}</td></tr>\n", xml_escape(d.held_out.what),
                     d.held_out.rms_base, d.held_out.rms_extended);
  h += fmt::format("</table>\n<p>Noise as stated: {:.4g} {}. F = {:.4g}, p = {:.3g}. {} simulations, {:.1f} s.</p>\n", d.noise,
                   xml_escape(d.unit), d.lr_statistic, d.lr_p_value, d.simulations, d.wall_time);
  h += inline_svg(fitp) + "\n" + inline_svg(resp) + "\n";
  h += "<h2>Where the base model's residual is systematic</h2>\n";
  if (d.located.empty()) h += "<p>Nowhere: every phase's residual passes the mean and runs tests.</p>\n";
  else {
    h += "<table><tr><th>from</th><th>to</th><th>unit</th><th>phase</th><th>points</th><th>mean z</th><th>p</th></tr>\n";
    for (const auto& w : d.located)
      h += fmt::format("<tr><td>{:.4g}</td><td>{:.4g}</td><td>{}</td><td>{}</td><td>{}</td><td>{:+.2f}</td><td>{:.2g}</td></tr>\n",
                       w.from, w.to, w.unit, xml_escape(w.what), w.points, w.mean_z, w.p_value);
    h += "</table>\n";
  }
  h += "<h2>Candidates, strongest first</h2>\n<table><tr><th>effect</th><th>F</th><th>p</th><th>RMS</th><th>AIC</th><th>fitted</th></tr>\n";
  for (const auto& c : d.candidates) {
    std::string fit;
    for (const auto& p : c.parameters) fit += fmt::format("{} = {:.4g} &#177; {:.2g}<br>", xml_escape(p.name), p.value, p.std_error);
    if (!c.failure.empty()) fit = "failed: " + xml_escape(c.failure);
    h += fmt::format("<tr><td>{}{}</td><td>{:.4g}</td><td>{:.3g}</td><td>{:.4g}</td><td>{:.1f}</td><td>{}</td></tr>\n",
                     xml_escape(c.effect), c.significant ? " (significant)" : "", c.statistic, c.p_value, c.rms, c.aic, fit);
  }
  h += "</table>\n<h2>Fitted parameters</h2>\n<h3>Base model</h3>\n" + html_params(d.parameters_base);
  if (named) h += "<h3>With " + xml_escape(d.effect) + "</h3>\n" + html_params(d.parameters_extended);
  h += "<p>Deck with the result: " + xml_escape(deck_path) + "</p>\n</body></html>\n";
  io::write_file_atomic((std::filesystem::path(dir) / "report.html").string(), h);
}

}  // namespace demcal::calib
