// Campaign helpers: names, lookups, measurement selection, presets, loading with deck and lab.
#include "demcal/calib/campaign_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <tuple>
#include <stdexcept>
#include <string_view>

#include "campaign/campaign_internal.hpp"
#include "demcal/io/deck_xml.hpp"

namespace demcal::calib {

namespace campaign_detail {

std::string quote(std::string_view s) { return io::quote_found(s); }

std::string join(const std::vector<std::string>& names) { return io::join_names(names); }

std::string a_dimension(io::Dimension d) {
  const std::string name(io::dimension_name(d));
  const bool vowel = !name.empty() && std::string_view("aeiou").find(name[0]) != std::string_view::npos;
  return (vowel ? "an " : "a ") + name;
}

std::optional<io::Dimension> dimension_of_unit(std::string_view unit) {
  using D = io::Dimension;
  for (D d : {D::fraction, D::length, D::time, D::mass, D::pressure, D::density, D::angle, D::velocity,
              D::angular_velocity, D::force, D::surface_energy, D::energy_density, D::acceleration,
              D::energy, D::inertia})
    if (io::unit_factor(unit, d)) return d;
  return std::nullopt;
}

namespace {
std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\n')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\n')) s.remove_suffix(1);
  return s;
}
/// Length of the leading number of s (0 when s does not start with one).
std::size_t number_length(std::string_view s) {
  double v = 0;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() ? static_cast<std::size_t>(end - s.data()) : 0;
}
}  // namespace

std::string unit_part(std::string_view text) {
  const std::string_view t = trim(text);
  return std::string(trim(t.substr(number_length(t))));
}

std::optional<Quantity> parse_quantity(std::string_view text, std::string_view default_unit,
                                       std::string* error) {
  const std::string_view t = trim(text);
  std::string unit = unit_part(t);
  if (number_length(t) == 0) {
    *error = "a number with an optional unit, e.g. '0.2 J/m2'";
    return std::nullopt;
  }
  std::string full(t);
  if (unit.empty() && !default_unit.empty()) {
    unit = std::string(default_unit);
    full += " " + unit;
  }
  Quantity q;
  q.text = std::string(t);
  io::Dimension d = io::Dimension::dimensionless;
  if (!unit.empty()) {
    const auto ud = dimension_of_unit(unit);
    if (!ud) {
      *error = "a known unit (unit '" + unit + "' is unknown)";
      return std::nullopt;
    }
    d = *ud;
    q.unit_dimension = d;
  }
  const io::ParsedValue p = io::parse_scalar(full, d);
  if (!p.value) {
    *error = p.error;
    return std::nullopt;
  }
  q.value = *p.value;
  return q;
}

io::Dimension reading_dimension(io::LabKind kind) {
  return kind == io::LabKind::sliding || kind == io::LabKind::repose ? io::Dimension::angle
                                                                     : io::Dimension::length;
}

bool unit_fits(const std::optional<io::Dimension>& unit, io::Dimension d) { return !unit || *unit == d; }

}  // namespace campaign_detail

namespace {
constexpr std::pair<StageMethod, std::string_view> kMethodNames[] = {
    {StageMethod::sweep, "sweep"},
    {StageMethod::solve, "solve"},
    {StageMethod::pick_closer, "pick-closer"},
    {StageMethod::compromise, "compromise"},
    {StageMethod::steepest_ascent, "steepest-ascent"},
    {StageMethod::box_behnken, "box-behnken"},
    {StageMethod::ccd, "ccd"},
    {StageMethod::optimize, "optimize"},
    {StageMethod::validate, "validate"},
};
}  // namespace

std::string_view stage_method_name(StageMethod m) {
  for (const auto& [method, name] : kMethodNames)
    if (method == m) return name;
  return "sweep";
}

std::optional<StageMethod> parse_stage_method(std::string_view name) {
  for (const auto& [method, n] : kMethodNames)
    if (n == name) return method;
  return std::nullopt;
}

std::string MeasurementRef::text() const {
  std::string s(io::lab_kind_name(kind));
  s += " ";
  if (blend.empty()) {
    s += particle;
  } else {
    for (std::size_t i = 0; i < blend.size(); ++i) s += (i ? "+" : "") + blend[i];
  }
  if (!surface.empty()) s += " on " + surface;
  if (!funnel.empty()) s += " (funnel " + funnel + ")";
  return s;
}

const CampaignStage* CampaignFile::stage(const std::string& n) const {
  for (const auto& s : stages)
    if (s.name == n) return &s;
  return nullptr;
}

const CampaignPreset* CampaignFile::preset(const std::string& n) const {
  for (const auto& p : presets)
    if (p.name == n) return &p;
  return nullptr;
}

std::vector<const io::LabMeasurement*> match_lab_measurements(const io::LabData& lab,
                                                              const MeasurementRef& ref) {
  std::vector<const io::LabMeasurement*> out;
  for (const auto& m : lab.measurements) {
    if (m.kind != ref.kind) continue;
    if (!ref.surface.empty() && m.surface != ref.surface) continue;
    if (!ref.funnel.empty() && m.funnel != ref.funnel) continue;
    if (ref.blend.empty()) {
      if (!m.blend.empty() || m.particle != ref.particle) continue;
    } else {
      std::vector<std::string> types;
      for (const auto& c : m.blend) types.push_back(c.type);
      std::sort(types.begin(), types.end());
      if (types != ref.blend) continue;
    }
    out.push_back(&m);
  }
  return out;
}

const io::LabMeasurement* find_lab_measurement(const io::LabData& lab, const MeasurementRef& ref) {
  const auto all = match_lab_measurements(lab, ref);
  return all.size() == 1 ? all.front() : nullptr;
}

TestSpec test_spec(const io::LabMeasurement& m) {
  TestSpec spec;
  spec.kind = std::string(io::lab_kind_name(m.kind));
  spec.particle = m.particle;
  for (const auto& c : m.blend) spec.blend.push_back({c.type, c.fraction});
  spec.surface = m.surface;
  spec.funnel = m.funnel;
  spec.setup = m.setup;
  return spec;
}

std::vector<double> thin_values(const std::vector<double>& values, int points) {
  const int n = static_cast<int>(values.size());
  if (points < 2 || n <= points) return values;
  std::vector<double> out;
  for (int i = 0; i < points; ++i) {
    // Integer rounding of i (n - 1) / (points - 1): exact, so the ends are always kept.
    const long idx = (2L * i * (n - 1) + (points - 1)) / (2L * (points - 1));
    out.push_back(values[static_cast<std::size_t>(idx)]);
  }
  return out;
}

int minimum_sweep_points(const FitSpec& fit) {
  return fit.model ? parameter_count(*fit.model) + 1 : 5;
}

CampaignFile apply_preset(const CampaignFile& campaign, const std::string& name) {
  const CampaignPreset* p = campaign.preset(name);
  if (!p) {
    std::vector<std::string> names;
    for (const auto& q : campaign.presets) names.push_back(q.name);
    throw std::invalid_argument("unknown preset '" + name + "' in " + campaign.file + "; presets: " +
                                (names.empty() ? std::string("none") : campaign_detail::join(names)));
  }
  CampaignFile out = campaign;
  if (!p->stages.empty()) {
    std::vector<CampaignStage> kept;
    for (const auto& s : out.stages)
      if (std::find(p->stages.begin(), p->stages.end(), s.name) != p->stages.end()) kept.push_back(s);
    out.stages = std::move(kept);
  }
  auto cap = [](int& v, const std::optional<int>& limit) {
    if (limit) v = std::min(v, *limit);
  };
  for (auto& s : out.stages) {
    cap(s.repeats, p->repeats);
    for (MeasurementRef& m : s.measurements) {
      if (m.repeats) cap(*m.repeats, p->repeats);
      if (m.max_repeats) cap(*m.max_repeats, p->repeats);
    }
    if (s.max_repeats > 0) cap(s.max_repeats, p->repeats);  // a capped preset does not extend
    cap(s.centre_points, p->centre_points);
    cap(s.solutions, p->solutions);
    cap(s.steps, p->steps);
    if (p->points && s.parameter && !s.parameter->values.empty())
      s.parameter->values = thin_values(s.parameter->values, *p->points);
  }
  if (p->time_step_fraction) out.defaults.time_step_fraction = p->time_step_fraction;
  return out;
}

CampaignLoadResult load_campaign(const std::string& path, const std::string& deck_path) {
  CampaignLoadResult r;
  CampaignReadResult c = read_campaign(path);
  r.diagnostics.append(c.diagnostics);
  if (!c.campaign) return r;
  const bool deck_given = !deck_path.empty();
  if (deck_given) c.campaign->deck_href = c.campaign->deck_path = deck_path;
  // A missing file is said on the campaign's line that names it, not only as "cannot open"; a
  // deck given instead of the campaign's is not on any line, and read_deck names it.
  bool missing = false;
  for (const auto& [href, file, source, what] :
       {std::tuple{c.campaign->deck_href, c.campaign->deck_path, c.campaign->deck_source, "deck"},
        std::tuple{c.campaign->lab_href, c.campaign->lab_path, c.campaign->lab_source, "lab"}}) {
    if (std::filesystem::exists(file) || (deck_given && std::string_view(what) == "deck")) continue;
    r.diagnostics.error(path, source.line, what, "href", campaign_detail::quote(href) + " (" + file +
                        " does not exist)", std::string("the path of the ") + what +
                        " file, relative to the campaign file's folder");
    missing = true;
  }
  if (missing) return r;
  io::DeckReadResult d = io::read_deck(c.campaign->deck_path);
  r.diagnostics.append(d.diagnostics);
  io::LabReadResult l = io::read_lab(c.campaign->lab_path);
  r.diagnostics.append(l.diagnostics);
  if (!d.deck || !l.lab) return r;
  r.diagnostics.append(io::validate_lab_against_deck(*l.lab, *d.deck, c.campaign->lab_path));
  r.diagnostics.append(validate_campaign(*c.campaign, *d.deck, *l.lab));
  if (r.diagnostics.has_errors()) return r;
  r.campaign = std::move(c.campaign);
  r.deck = std::move(d.deck);
  r.lab = std::move(l.lab);
  return r;
}

}  // namespace demcal::calib
