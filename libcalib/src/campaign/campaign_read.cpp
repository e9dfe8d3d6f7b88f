// Campaign file reader (see campaign_file.hpp and docs/campaign-format.md).
//
// Shaped like the lab reader: tinyxml2 parses (malformed XML is one diagnostic), then one function
// per element reads its attributes through typed helpers that report what is wrong and return
// nothing, so reading goes on and every problem of the file is reported at once. What the file
// alone can settle is checked here: each method's required parts, attributes that belong to another
// method, references to earlier stages, sweep grids and the points a preset leaves them. What needs
// the deck or the lab (paths, dimensions, valid ranges, which measurement) is validate_campaign's.
#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "campaign/campaign_internal.hpp"
#include "demcal/io/xml_diagnostics.hpp"

namespace demcal::calib {
namespace {

using campaign_detail::join;
using campaign_detail::parse_quantity;
using campaign_detail::quote;
using io::Dimension;
using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

/// Attributes every stage takes, then those of each method. An attribute of another method is an
/// error, not a warning: `centre-points` on a sweep would otherwise be silently meaningless.
const std::vector<std::string> kCommonStageAttributes = {"name", "method", "repeats", "seed", "note",
                                                         "engine", "mpi"};
std::vector<std::string> method_attributes(StageMethod m) {
  switch (m) {
    case StageMethod::sweep: return {};
    case StageMethod::solve: return {"tolerance", "max-evaluations", "way-of"};
    case StageMethod::pick_closer: return {"rule"};
    case StageMethod::steepest_ascent: return {"response", "steps", "stop"};
    case StageMethod::box_behnken: return {"response", "centre-points", "model"};
    case StageMethod::ccd: return {"response", "centre-points", "model", "alpha"};
    case StageMethod::optimize: return {"surface", "solutions"};
    case StageMethod::validate: return {"tolerance", "max-repeats"};
  }
  return {};
}
const std::vector<std::string> kAllMethodAttributes = {
    "tolerance", "max-evaluations", "way-of", "rule", "response", "steps", "stop", "centre-points", "model",
    "alpha", "surface", "solutions", "max-repeats"};

/// Child elements each method takes (besides <set>, which every running method takes).
std::vector<std::string> method_children(StageMethod m) {
  switch (m) {
    case StageMethod::sweep:
    case StageMethod::pick_closer: return {"set", "parameter", "measurement", "fit"};
    case StageMethod::solve: return {"set", "parameter", "measurement"};
    case StageMethod::steepest_ascent:
    case StageMethod::box_behnken:
    case StageMethod::ccd: return {"set", "factor", "measurement"};
    case StageMethod::optimize: return {"set"};
    case StageMethod::validate: return {"set", "measurement"};
  }
  return {};
}

bool valid_stage_name(std::string_view n) {
  if (n.empty()) return false;
  return std::all_of(n.begin(), n.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_' || c == '.';
  });
}

std::vector<std::string> split_words(std::string_view s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\n' || c == ',' || c == '+') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

class CampaignReader {
 public:
  explicit CampaignReader(std::string file) : file_(std::move(file)) {}

  CampaignReadResult read(const std::string& text) {
    tinyxml2::XMLDocument doc;
    const XMLElement* root = xml_.parse(doc, text, "<campaign format=\"demcal-campaign\">");
    if (!root) return {std::nullopt, diag_};
    c_.file = file_;
    read_root(root);
    CampaignReadResult r;
    r.diagnostics = diag_;
    if (!diag_.has_errors()) r.campaign = std::move(c_);
    return r;
  }

 private:
  // ---- diagnostics, on the line of the attribute when there is one ----
  void error(const XMLElement* e, const char* attribute, std::string found, std::string expected) {
    xml_.error(e, attribute, std::move(found), std::move(expected));
  }
  void warning(const XMLElement* e, const char* attribute, std::string found, std::string expected) {
    xml_.warning(e, attribute, std::move(found), std::move(expected));
  }
  void check_attributes(const XMLElement* e, const std::vector<std::string>& known) {
    xml_.check_attributes(e, known);
  }

  // ---- typed attribute helpers: report and return nothing on a bad value ----
  std::optional<std::string> text(const XMLElement* e, const char* name, bool required) {
    return xml_.text(e, name, required);
  }
  std::optional<int> integer(const XMLElement* e, const char* name, int min_value) {
    const char* v = e->Attribute(name);
    if (!v) return std::nullopt;
    const std::string_view s(v);
    long long out = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    if (ec != std::errc() || end != s.data() + s.size() || out < min_value || out > 1000000000) {
      error(e, name, quote(s), "an integer >= " + std::to_string(min_value));
      return std::nullopt;
    }
    return static_cast<int>(out);
  }
  /// A quantity whose dimension is not known yet (a parameter value): any known unit, or none.
  std::optional<Quantity> quantity(const XMLElement* e, const char* name, bool required) {
    const char* v = e->Attribute(name);
    if (!v) {
      if (required) error(e, name, "", "a value (number and unit, e.g. '0.2 J/m2')");
      return std::nullopt;
    }
    std::string why;
    auto q = parse_quantity(v, "", &why);
    if (!q) error(e, name, quote(v), why);
    return q;
  }
  /// A value of a known dimension (bare number = SI).
  std::optional<double> scalar(const XMLElement* e, const char* name, Dimension d) {
    const char* v = e->Attribute(name);
    if (!v) return std::nullopt;
    io::ParsedValue p = io::parse_scalar(v, d);
    if (!p.value) error(e, name, quote(v), p.error);
    return p.value;
  }
  /// "0.5 deg" (absolute, the reading's dimension) or "2 %" (relative to the lab value).
  std::optional<Tolerance> tolerance(const XMLElement* e, const char* name, Dimension reading) {
    const char* v = e->Attribute(name);
    if (!v) return std::nullopt;
    const std::string unit = campaign_detail::unit_part(v);
    const bool relative = unit == "%";
    io::ParsedValue p = io::parse_scalar(v, relative ? Dimension::fraction : reading);
    if (!p.value || !(*p.value > 0)) {
      error(e, name, quote(v),
            "a tolerance > 0: " + campaign_detail::a_dimension(reading) + " (" +
                io::accepted_units(reading) + ") or a percentage of the lab value ('2 %')");
      return std::nullopt;
    }
    return Tolerance{*p.value, relative};
  }
  template <typename Enum>
  std::optional<Enum> choice(const XMLElement* e, const char* name,
                             const std::vector<std::pair<const char*, Enum>>& options) {
    const char* v = e->Attribute(name);
    if (!v) return std::nullopt;
    std::vector<std::string> names;
    for (const auto& [n, value] : options) {
      if (std::string_view(n) == v) return value;
      names.push_back(n);
    }
    error(e, name, quote(v), "one of " + join(names));
    return std::nullopt;
  }

  // ---- elements ----
  void read_root(const XMLElement* root) {
    if (std::string_view(root->Name()) != "campaign") {
      error(root, nullptr, "<" + std::string(root->Name()) + ">", "the root element <campaign>");
      return;
    }
    check_attributes(root, {"format", "version", "name"});
    const auto format = text(root, "format", true);
    if (format && *format != "demcal-campaign") error(root, "format", quote(*format), "'demcal-campaign'");
    const auto version = text(root, "version", true);
    if (version && *version != "1") error(root, "version", quote(*version), "'1'");
    c_.name = text(root, "name", false).value_or("");

    // Defaults first, wherever they are written: stages take their repeats and seed from them.
    const XMLElement* defaults = nullptr;
    for (const XMLElement* e = root->FirstChildElement("defaults"); e;
         e = e->NextSiblingElement("defaults")) {
      if (defaults) warning(e, nullptr, "a second <defaults> (ignored)", "at most one");
      else defaults = e;
    }
    if (defaults) read_defaults(defaults);

    const XMLElement* deck = nullptr;
    const XMLElement* lab = nullptr;
    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string_view n = e->Name();
      if (n == "deck" || n == "lab") {
        const XMLElement*& slot = n == "deck" ? deck : lab;
        if (slot) error(e, nullptr, "a second <" + std::string(n) + ">", "one <" + std::string(n) + ">");
        else slot = e;
      } else if (n == "preset") {
        read_preset(e);
      } else if (n == "stage") {
        read_stage(e);
      } else if (n != "defaults") {
        warning(e, nullptr, "an unknown element <" + std::string(n) + "> in <campaign> (ignored)",
                "<deck>, <lab>, <defaults>, <preset> or <stage>");
      }
    }
    read_href(root, deck, "deck", c_.deck_href, c_.deck_path, c_.deck_source);
    read_href(root, lab, "lab", c_.lab_href, c_.lab_path, c_.lab_source);
    if (c_.stages.empty() && !diag_.has_errors())
      error(root, nullptr, "a campaign without stages", "at least one <stage>");
    check_presets();
  }

  void read_href(const XMLElement* root, const XMLElement* e, const char* what, std::string& href,
                 std::string& path, io::SourceLine& source) {
    if (!e) {
      error(root, nullptr, std::string("no <") + what + ">",
            std::string("<") + what + " href=\"" + what + ".xml\"/> (relative to the campaign file)");
      return;
    }
    check_attributes(e, {"href"});
    source.line = e->GetLineNum();
    const auto h = text(e, "href", true);
    if (!h) return;
    if (h->empty()) {
      error(e, "href", "''", "a file name");
      return;
    }
    href = *h;
    const std::filesystem::path p(href);
    path = p.is_absolute() ? p.lexically_normal().string()
                           : (std::filesystem::path(file_).parent_path() / p).lexically_normal().string();
  }

  void read_defaults(const XMLElement* e) {
    check_attributes(e, {"repeats", "seed", "time-step-fraction", "engine", "mpi"});
    if (auto r = integer(e, "repeats", 1)) c_.defaults.repeats = *r;
    if (auto s = integer(e, "seed", 0)) c_.defaults.seed = static_cast<unsigned long>(*s);
    c_.defaults.time_step_fraction = time_step_fraction(e);
    c_.defaults.engine = engine(e).value_or("bundled");
    c_.defaults.mpi_ranks = mpi_ranks(e, c_.defaults.engine, "<defaults>").value_or(1);
  }

  /// engine="bundled" | "liggghts" (TestOptions::engine's names).
  std::optional<std::string> engine(const XMLElement* e) {
    return choice<std::string>(e, "engine", {{"bundled", "bundled"}, {"liggghts", "liggghts"}});
  }

  /// mpi="N" (ranks >= 1). Ranks are LIGGGHTS' alone: given where the engine is the bundled one,
  /// they would be silently meaningless, so that is an error (as an attribute of another method).
  std::optional<int> mpi_ranks(const XMLElement* e, const std::string& engine, const char* where) {
    const auto n = integer(e, "mpi", 1);
    if (n && engine != "liggghts") {
      error(e, "mpi", quote(e->Attribute("mpi")) + " for " + where + " on the " + engine + " engine",
            "engine=\"liggghts\" (on the stage or in <defaults>) with mpi, or no mpi: MPI ranks are LIGGGHTS' only");
      return std::nullopt;
    }
    return n;
  }

  std::optional<double> time_step_fraction(const XMLElement* e) {
    auto f = scalar(e, "time-step-fraction", Dimension::fraction);
    if (f && !(*f > 0 && *f <= 1)) {
      error(e, "time-step-fraction", quote(e->Attribute("time-step-fraction")),
            "a fraction of the Rayleigh time in (0, 100] %");
      return std::nullopt;
    }
    return f;
  }

  void read_preset(const XMLElement* e) {
    check_attributes(e, {"name", "repeats", "points", "centre-points", "solutions", "steps",
                         "time-step-fraction", "stages"});
    CampaignPreset p;
    p.source.line = e->GetLineNum();
    p.name = text(e, "name", true).value_or("");
    if (!p.name.empty() && c_.preset(p.name))
      error(e, "name", quote(p.name), "a preset name not used before");
    p.repeats = integer(e, "repeats", 1);
    p.points = integer(e, "points", 2);
    p.centre_points = integer(e, "centre-points", 1);
    p.solutions = integer(e, "solutions", 1);
    p.steps = integer(e, "steps", 2);
    p.time_step_fraction = time_step_fraction(e);
    if (const char* v = e->Attribute("stages")) {
      std::istringstream names(v);
      for (std::string n; names >> n;) p.stages.push_back(n);
      if (p.stages.empty()) error(e, "stages", quote(v), "stage names separated by spaces");
    }
    c_.presets.push_back(std::move(p));
    preset_elements_.push_back(e);
  }

  /// A preset must leave every sweep enough points for its fit; said on the preset's line.
  void check_presets() {
    for (std::size_t i = 0; i < c_.presets.size(); ++i) {
      const CampaignPreset& p = c_.presets[i];
      check_preset_stages(preset_elements_[i], p);
      if (!p.points) continue;
      for (const CampaignStage& s : c_.stages) {
        if (!s.parameter || s.parameter->values.empty()) continue;
        const int n = static_cast<int>(thin_values(s.parameter->values, *p.points).size());
        const int need = minimum_sweep_points(s.fit);
        if (n < need)
          error(preset_elements_[i], "points",
                quote(std::to_string(*p.points)) + ", which leaves stage " + quote(s.name) + " " +
                    std::to_string(n) + " points",
                "at least " + std::to_string(need) + " points (the fewest its fit can use)");
      }
    }
  }

  /// Every stage a preset names exists, and no stage it keeps refers to one it skips.
  void check_preset_stages(const XMLElement* e, const CampaignPreset& p) {
    if (p.stages.empty()) return;
    const auto kept = [&](const std::string& n) { return std::find(p.stages.begin(), p.stages.end(), n) != p.stages.end(); };
    for (const std::string& n : p.stages)
      if (!c_.stage(n)) error(e, "stages", quote(n), "the name of a stage of this campaign");
    for (const CampaignStage& s : c_.stages) {
      if (!kept(s.name)) continue;
      std::vector<std::string> refs;
      if (!s.surface_stage.empty()) refs.push_back(s.surface_stage);
      if (!s.way_of.empty()) refs.push_back(s.way_of);
      for (const StageFactor& f : s.factors)
        if (!f.from_stage.empty()) refs.push_back(f.from_stage);
      for (const std::string& r : refs)
        if (!kept(r))
          error(e, "stages", quote(s.name) + " without " + quote(r),
                "every stage that " + quote(s.name) + " builds on (add " + quote(r) + ")");
    }
  }

  void read_stage(const XMLElement* e) {
    CampaignStage s;
    s.source.line = e->GetLineNum();
    s.name = text(e, "name", true).value_or("");
    if (!s.name.empty() && !valid_stage_name(s.name))
      error(e, "name", quote(s.name), "a name of letters, digits, '-', '_' and '.'");
    else if (!s.name.empty() && c_.stage(s.name))
      error(e, "name", quote(s.name), "a stage name not used before");
    std::optional<StageMethod> method;
    if (auto m = text(e, "method", true)) {
      method = parse_stage_method(*m);
      if (!method)
        error(e, "method", quote(*m),
              "sweep, solve, pick-closer, steepest-ascent, box-behnken, ccd, optimize or validate");
    }
    s.repeats = integer(e, "repeats", 1).value_or(c_.defaults.repeats);
    s.seed = static_cast<unsigned long>(
        integer(e, "seed", 0).value_or(static_cast<int>(c_.defaults.seed)));
    s.note = text(e, "note", false).value_or("");
    s.engine = engine(e).value_or(c_.defaults.engine);
    // The defaults' ranks belong to the defaults' engine: a stage that says engine="bundled" in a
    // LIGGGHTS campaign runs without ranks, whatever <defaults mpi> says.
    s.mpi_ranks = mpi_ranks(e, s.engine, "a stage")
                      .value_or(s.engine == "liggghts" ? c_.defaults.mpi_ranks : 1);
    if (!method) {
      // Without a method neither the attributes nor the children it needs are known.
      c_.stages.push_back(std::move(s));
      return;
    }
    s.method = *method;
    check_stage_attributes(e, s.method);
    read_stage_children(e, s);
    if (s.method == StageMethod::solve) read_way_of(e, s);
    read_method_attributes(e, s);
    check_requirements(e, s);
    c_.stages.push_back(std::move(s));
  }

  void check_stage_attributes(const XMLElement* e, StageMethod m) {
    const auto own = method_attributes(m);
    std::vector<std::string> known = kCommonStageAttributes;
    known.insert(known.end(), own.begin(), own.end());
    for (const XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string n = a->Name();
      if (std::find(known.begin(), known.end(), n) != known.end()) continue;
      const bool other_method =
          std::find(kAllMethodAttributes.begin(), kAllMethodAttributes.end(), n) != kAllMethodAttributes.end();
      if (other_method)
        diag_.error(file_, a->GetLineNum(), "stage", n,
                    "an attribute " + std::string(stage_method_name(m)) + " stages do not take",
                    "one of " + join(known));
      else
        diag_.warning(file_, a->GetLineNum(), "stage", n, "an unknown attribute (ignored)",
                      "one of " + join(known));
    }
  }

  void read_stage_children(const XMLElement* e, CampaignStage& s) {
    const auto allowed = method_children(s.method);
    const XMLElement* fit = nullptr;
    const XMLElement* parameter = nullptr;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string n = c->Name();
      if (std::find(allowed.begin(), allowed.end(), n) == allowed.end()) {
        static const std::set<std::string> kStageChildren = {"set", "parameter", "measurement", "fit", "factor"};
        if (kStageChildren.count(n))
          error(c, nullptr, "<" + n + "> in a " + std::string(stage_method_name(s.method)) + " stage",
                "one of <" + join(allowed) + ">");
        else
          warning(c, nullptr, "an unknown element <" + n + "> in <stage> (ignored)",
                  "one of <" + join(allowed) + ">");
        continue;
      }
      if (n == "set") read_set(c, s);
      else if (n == "measurement") read_measurement(c, s);
      else if (n == "factor") read_factor(c, s);
      else if (n == "parameter" || n == "fit") {
        const XMLElement*& slot = n == "fit" ? fit : parameter;
        if (slot) error(c, nullptr, "a second <" + n + ">", "one <" + n + "> per stage");
        else slot = c;
      }
    }
    if (fit) read_fit(fit, s);  // before the parameter: the fit decides how many points it needs
    if (parameter) read_parameter(parameter, s);
  }

  void read_set(const XMLElement* e, CampaignStage& s) {
    check_attributes(e, {"path", "value"});
    ParameterSetting p;
    p.source.line = e->GetLineNum();
    p.path = text(e, "path", true).value_or("");
    if (auto v = quantity(e, "value", true)) p.value = *v;
    s.settings.push_back(std::move(p));
  }

  void read_measurement(const XMLElement* e, CampaignStage& s) {
    check_attributes(e, {"kind", "particle", "blend", "surface", "funnel", "tolerance"});
    MeasurementRef m;
    m.source.line = e->GetLineNum();
    const auto kind = text(e, "kind", true);
    std::optional<io::LabKind> k;
    if (kind) {
      k = io::parse_lab_kind(*kind);
      if (!k) error(e, "kind", quote(*kind), "sliding, rolling, drop or repose");
    }
    m.kind = k.value_or(io::LabKind::sliding);
    m.particle = text(e, "particle", false).value_or("");
    if (auto b = text(e, "blend", false)) {
      m.blend = split_words(*b);
      std::sort(m.blend.begin(), m.blend.end());
      if (m.blend.size() < 2)
        error(e, "blend", quote(*b), "two or more particle types, e.g. 'Chicken Peanut Scallion'");
      if (std::adjacent_find(m.blend.begin(), m.blend.end()) != m.blend.end())
        error(e, "blend", quote(*b), "each particle type once");
      if (k && *k != io::LabKind::repose) error(e, "blend", quote(*b), "a blend in repose tests only");
    }
    if (!m.particle.empty() && e->Attribute("blend"))
      error(e, "particle", quote(m.particle), "a particle or a blend, not both");
    if (m.particle.empty() && !e->Attribute("blend"))
      error(e, "particle", "", "a particle type (or, for a repose test, a blend)");
    m.surface = text(e, "surface", false).value_or("");
    m.funnel = text(e, "funnel", false).value_or("");
    if (k && *k != io::LabKind::repose && e->Attribute("funnel"))
      error(e, "funnel", quote(m.funnel), "no funnel (repose tests only)");
    if (k) m.tolerance = tolerance(e, "tolerance", campaign_detail::reading_dimension(*k));
    if (e->Attribute("tolerance") && s.method != StageMethod::validate)
      error(e, "tolerance", quote(e->Attribute("tolerance")), "a tolerance in validate stages only");
    s.measurements.push_back(std::move(m));
  }

  void read_fit(const XMLElement* e, CampaignStage& s) {
    check_attributes(e, {"model", "x", "loss", "points", "trend"});
    if (auto m = text(e, "model", false); m && *m != "auto") {
      s.fit.model = curve_model_from_string(*m);
      if (!s.fit.model)
        error(e, "model", quote(*m), "auto, linear, quadratic, cubic, exponential, power or logistic");
    }
    using X = FitSpec::Abscissa;
    s.fit.x = choice<X>(e, "x", {{"measurement", X::measurement}, {"parameter", X::parameter}})
                  .value_or(X::measurement);
    using L = FitOptions::Loss;
    s.fit.loss = choice<L>(e, "loss", {{"none", L::none}, {"huber", L::huber}, {"cauchy", L::cauchy}})
                     .value_or(L::none);
    s.fit.complete_points = choice<bool>(e, "points", {{"all", false}, {"complete", true}}).value_or(false);
    using T = SweepOptions::Trend;
    s.fit.trend = choice<T>(e, "trend", {{"none", T::none}, {"rising", T::rising}, {"falling", T::falling}})
                      .value_or(T::none);
    if (s.fit.trend != T::none && s.fit.x != X::parameter)
      error(e, "trend", quote(e->Attribute("trend")), "a trend with x=\"parameter\" only (the response curve)");
  }

  void read_parameter(const XMLElement* e, CampaignStage& s) {
    const bool solve = s.method == StageMethod::solve;
    check_attributes(e, solve ? std::vector<std::string>{"path", "min", "max"}
                              : std::vector<std::string>{"path", "values"});
    StageParameter p;
    p.source.line = e->GetLineNum();
    p.path = text(e, "path", true).value_or("");
    if (solve) {
      p.min = quantity(e, "min", true);
      p.max = quantity(e, "max", true);
      if (p.min && p.max) check_order(e, "max", *p.min, *p.max, "min");
    } else if (auto v = text(e, "values", true)) {
      p.values_text = *v;
      read_grid(e, *v, s.fit, p);
    }
    s.parameter = std::move(p);
  }

  /// FROM:TO:STEP, a unit after STEP applying to all three (or each part with its own unit).
  void read_grid(const XMLElement* e, const std::string& v, const FitSpec& fit, StageParameter& p) {
    const std::string expected = "FROM:TO:STEP with FROM < TO and STEP > 0 dividing TO - FROM, e.g. '0.1:0.5:0.05'";
    std::vector<std::string> parts;
    std::stringstream ss(v);
    for (std::string part; std::getline(ss, part, ':');) parts.push_back(part);
    if (parts.size() != 3) {
      error(e, "values", quote(v), expected);
      return;
    }
    const std::string unit = campaign_detail::unit_part(parts[2]);
    std::optional<Quantity> q[3];
    for (int i = 0; i < 3; ++i) {
      std::string why;
      q[i] = parse_quantity(parts[i], unit, &why);
      if (!q[i]) {
        error(e, "values", quote(v), why);
        return;
      }
    }
    if (q[0]->unit_dimension != q[2]->unit_dimension || q[1]->unit_dimension != q[2]->unit_dimension) {
      error(e, "values", quote(v), "FROM, TO and STEP in units of one dimension");
      return;
    }
    const double from = q[0]->value, to = q[1]->value, step = q[2]->value;
    const double n = (to - from) / step;
    if (!(step > 0) || !(to > from) || std::fabs(n - std::round(n)) > 1e-6 * std::max(1.0, n)) {
      error(e, "values", quote(v), expected);
      return;
    }
    const int count = static_cast<int>(std::round(n)) + 1;
    const int need = minimum_sweep_points(fit);
    if (count < need) {
      error(e, "values", quote(v) + " (" + std::to_string(count) + " points)",
            "at least " + std::to_string(need) + " points for the fit");
      return;
    }
    if (count > 1000) {
      error(e, "values", quote(v) + " (" + std::to_string(count) + " points)", "at most 1000 points");
      return;
    }
    // Each value from FROM and the index, not by repeated addition: 0.1 + 8 x 0.05 is exactly
    // the nearest double to 0.5 only when computed in one step, and TO is written exactly.
    for (int i = 0; i < count; ++i) p.values.push_back(i + 1 == count ? to : from + i * step);
    p.unit_dimension = q[2]->unit_dimension;
  }

  void read_factor(const XMLElement* e, CampaignStage& s) {
    const bool ascent = s.method == StageMethod::steepest_ascent;
    check_attributes(e, ascent ? std::vector<std::string>{"path", "start", "step"}
                               : std::vector<std::string>{"path", "low", "high", "from"});
    StageFactor f;
    f.source.line = e->GetLineNum();
    f.path = text(e, "path", true).value_or("");
    for (const auto& other : s.factors)
      if (!f.path.empty() && other.path == f.path)
        error(e, "path", quote(f.path), "each factor once in a stage");
    if (ascent) {
      f.start = quantity(e, "start", true);
      f.step = quantity(e, "step", true);
      if (f.step && f.step->value == 0) error(e, "step", quote(f.step->text), "a step other than 0");
      if (f.start && f.step && f.start->unit_dimension && f.step->unit_dimension &&
          f.start->unit_dimension != f.step->unit_dimension)
        error(e, "step", quote(f.step->text), "a step in a unit of the start's dimension");
    } else if (e->Attribute("from")) {
      f.from_stage = *text(e, "from", true);
      if (e->Attribute("low") || e->Attribute("high"))
        error(e, "from", quote(f.from_stage), "either from or low and high, not both");
      const CampaignStage* src = c_.stage(f.from_stage);
      if (!src)
        error(e, "from", quote(f.from_stage), "the name of an earlier steepest-ascent stage");
      else if (src->method != StageMethod::steepest_ascent)
        error(e, "from", quote(f.from_stage) + " (a " + std::string(stage_method_name(src->method)) + " stage)",
              "the name of an earlier steepest-ascent stage");
      else if (std::none_of(src->factors.begin(), src->factors.end(),
                            [&](const StageFactor& g) { return g.path == f.path; }))
        error(e, "from", quote(f.from_stage), "a steepest-ascent stage with the factor " + quote(f.path));
    } else {
      f.low = quantity(e, "low", true);
      f.high = quantity(e, "high", true);
      if (f.low && f.high) check_order(e, "high", *f.low, *f.high, "low");
    }
    s.factors.push_back(std::move(f));
  }

  void check_order(const XMLElement* e, const char* hi_name, const Quantity& lo, const Quantity& hi,
                   const char* lo_name) {
    if (lo.unit_dimension && hi.unit_dimension && lo.unit_dimension != hi.unit_dimension)
      error(e, hi_name, quote(hi.text), std::string("a unit of the ") + lo_name + "'s dimension");
    else if (!(hi.value > lo.value))
      error(e, hi_name, quote(hi.text), std::string("a value above ") + lo_name + " " + quote(lo.text));
  }

  void read_method_attributes(const XMLElement* e, CampaignStage& s) {
    const std::optional<io::LabKind> kind =
        s.measurements.empty() ? std::nullopt : std::optional(s.measurements.front().kind);
    switch (s.method) {
      case StageMethod::solve:
        if (kind) s.tolerance = tolerance(e, "tolerance", campaign_detail::reading_dimension(*kind));
        if (!e->Attribute("tolerance")) s.tolerance = Tolerance{0.01, true};  // solve.hpp's default
        s.max_evaluations = integer(e, "max-evaluations", 2).value_or(s.max_evaluations);
        break;
      case StageMethod::pick_closer:
        s.closer = choice<CloserRule>(e, "rule", {{"closed-form", CloserRule::closed_form},
                                                  {"cross-check", CloserRule::cross_check}})
                       .value_or(CloserRule::closed_form);
        if (s.closer == CloserRule::closed_form)
          for (const auto& m : s.measurements)
            if (m.kind == io::LabKind::rolling || m.kind == io::LabKind::repose) {
              error(e, e->Attribute("rule") ? "rule" : nullptr,
                    "the closed-form rule with a " + std::string(io::lab_kind_name(m.kind)) + " measurement",
                    "rule=\"cross-check\" (only sliding, mu = tan(angle), and drop, e = sqrt(h/H), have a closed form)");
              break;  // one message for the stage, however many measurements lack the form
            }
        break;
      case StageMethod::steepest_ascent:
        read_response(e, s);
        s.steps = integer(e, "steps", 2).value_or(s.steps);
        s.stop = choice<AscentStop>(e, "stop", {{"all", AscentStop::all}, {"first-rise", AscentStop::first_rise}})
                     .value_or(AscentStop::all);
        break;
      case StageMethod::box_behnken:
      case StageMethod::ccd:
        read_response(e, s);
        s.centre_points = integer(e, "centre-points", 1).value_or(s.method == StageMethod::ccd ? 6 : 5);
        s.model = choice<SurfaceModel>(e, "model", {{"linear", SurfaceModel::linear},
                                                    {"2fi", SurfaceModel::two_factor_interaction},
                                                    {"quadratic", SurfaceModel::quadratic}})
                      .value_or(SurfaceModel::quadratic);
        if (s.method == StageMethod::ccd) read_alpha(e, s);
        break;
      case StageMethod::optimize:
        read_surface(e, s);
        s.solutions = integer(e, "solutions", 1).value_or(s.solutions);
        break;
      case StageMethod::validate:
        s.max_repeats = integer(e, "max-repeats", 1).value_or(0);
        if (s.max_repeats > 0 && s.max_repeats < s.repeats)
          error(e, "max-repeats", quote(e->Attribute("max-repeats")),
                "at least the stage's repeats (" + std::to_string(s.repeats) + ")");
        if (kind) s.tolerance = tolerance(e, "tolerance", campaign_detail::reading_dimension(*kind));
        if (kind && s.tolerance && !s.tolerance->relative && s.measurements.size() > 1)
          for (const auto& m : s.measurements)
            if (campaign_detail::reading_dimension(m.kind) != campaign_detail::reading_dimension(*kind)) {
              error(e, "tolerance", quote(e->Attribute("tolerance")),
                    "a relative tolerance ('5 %') for readings of different dimensions");
              break;
            }
        break;
      case StageMethod::sweep: break;
    }
  }

  void read_response(const XMLElement* e, CampaignStage& s) {
    s.response = choice<Response>(e, "response", {{"relative-error", Response::relative_error},
                                                  {"value", Response::value}})
                     .value_or(Response::relative_error);
  }

  void read_alpha(const XMLElement* e, CampaignStage& s) {
    s.alpha = choice<CcdAlpha>(e, "alpha", {{"rotatable", CcdAlpha::rotatable},
                                            {"face", CcdAlpha::face_centred},
                                            {"inscribed", CcdAlpha::inscribed}})
                  .value_or(CcdAlpha::rotatable);
  }

  /// way-of: the solve takes the measurements of an earlier pick-closer stage (both, in its order;
  /// the run uses the one that stage kept), so it has none of its own.
  void read_way_of(const XMLElement* e, CampaignStage& s) {
    const auto name = text(e, "way-of", false);
    if (!name) return;
    s.way_of = *name;
    const CampaignStage* src = c_.stage(*name);
    if (!src || src->method != StageMethod::pick_closer) {
      error(e, "way-of",
            quote(*name) + (src ? " (a " + std::string(stage_method_name(src->method)) + " stage)" : ""),
            "the name of an earlier pick-closer stage");
      return;
    }
    if (!s.measurements.empty()) {
      error(e, "way-of", "a solve stage with way-of and its own <measurement>",
            "no <measurement>: the solve measures the way " + quote(*name) + " kept");
      return;
    }
    s.measurements = src->measurements;
  }

  void read_surface(const XMLElement* e, CampaignStage& s) {
    const auto name = text(e, "surface", true);
    if (!name) return;
    s.surface_stage = *name;
    const CampaignStage* src = c_.stage(*name);
    if (!src)
      error(e, "surface", quote(*name), "the name of an earlier box-behnken or ccd stage");
    else if (src->method != StageMethod::box_behnken && src->method != StageMethod::ccd)
      error(e, "surface", quote(*name) + " (a " + std::string(stage_method_name(src->method)) + " stage)",
            "the name of an earlier box-behnken or ccd stage");
  }

  /// What each method cannot run without, said on the stage's line.
  void check_requirements(const XMLElement* e, const CampaignStage& s) {
    const std::size_t n = s.measurements.size();
    auto need = [&](bool ok, std::string found, std::string expected) {
      if (!ok) error(e, nullptr, std::move(found), std::move(expected));
    };
    const std::string method(stage_method_name(s.method));
    switch (s.method) {
      case StageMethod::sweep:
      case StageMethod::solve:
        need(s.parameter.has_value(), "a " + method + " stage without <parameter>", "one <parameter>");
        if (!s.way_of.empty()) break;  // the pick-closer's two (read_way_of); an error there said why
        need(n == 1, "a " + method + " stage with " + std::to_string(n) + " <measurement>",
             s.method == StageMethod::solve ? "one <measurement>, or way-of=\"PICK-CLOSER STAGE\""
                                            : "one <measurement>");
        break;
      case StageMethod::pick_closer:
        need(s.parameter.has_value(), "a pick-closer stage without <parameter>", "one <parameter>");
        need(n == 2, "a pick-closer stage with " + std::to_string(n) + " <measurement>",
             "two <measurement>, the alternatives (e.g. A on a B board and B on an A board)");
        if (n == 2 && s.measurements[0] == s.measurements[1])
          error(e, nullptr, "the same measurement twice", "two different measurements");
        break;
      case StageMethod::steepest_ascent:
      case StageMethod::box_behnken:
      case StageMethod::ccd: {
        const std::size_t least = s.method == StageMethod::box_behnken ? 3 : s.method == StageMethod::ccd ? 2 : 1;
        need(s.factors.size() >= least,
             "a " + method + " stage with " + std::to_string(s.factors.size()) + " <factor>",
             "at least " + std::to_string(least) + " <factor>");
        need(n == 1, "a " + method + " stage with " + std::to_string(n) + " <measurement>", "one <measurement>");
        break;
      }
      case StageMethod::optimize: break;
      case StageMethod::validate:
        need(n >= 1, "a validate stage without <measurement>", "one or more <measurement>");
        break;
    }
  }

  std::string file_;
  io::Diagnostics diag_;
  io::XmlDiagnostics xml_{file_, diag_};
  CampaignFile c_;
  std::vector<const XMLElement*> preset_elements_;
};

}  // namespace

CampaignReadResult read_campaign_string(const std::string& text, const std::string& file_name) {
  return CampaignReader(file_name).read(text);
}

CampaignReadResult read_campaign(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    CampaignReadResult r;
    r.diagnostics.error(path, 0, "file", "", "a file that cannot be opened", "a readable campaign file");
    return r;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return read_campaign_string(ss.str(), path);
}

}  // namespace demcal::calib
