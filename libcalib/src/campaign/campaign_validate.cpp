// Campaign checks against its deck and lab data (see validate_campaign in campaign_file.hpp).
//
// Everything a run would otherwise discover hours in is checked here, each on the line of the
// element that names it: parameter paths (through the same resolver the runs use), the dimension
// of every value's unit, the valid range of every value a stage will set (by setting it on a
// scratch copy of the deck: one range table, param_path's), and which lab measurement each
// reference selects. One mistake gives one message: a reference whose particle is not in the deck
// is not also reported as missing from the lab.
#include <algorithm>
#include <cmath>
#include <set>

#include "campaign/campaign_internal.hpp"
#include "demcal/calib/param_path.hpp"

namespace demcal::calib {
namespace {

using campaign_detail::join;
using campaign_detail::quote;
using io::Dimension;

class CampaignValidator {
 public:
  CampaignValidator(const CampaignFile& c, const io::Deck& deck, const io::LabData& lab)
      : c_(c), deck_(deck), lab_(lab), scratch_(deck) {}

  io::Diagnostics run() {
    for (const CampaignStage& s : c_.stages) check_stage(s);
    return diag_;
  }

 private:
  void error(int line, const char* element, const char* attribute, std::string found, std::string expected) {
    diag_.error(c_.file, line, element, attribute, std::move(found), std::move(expected));
  }

  /// The dimension of `path`'s value, or nullopt (reported) when the deck has no such parameter.
  std::optional<Dimension> path_dimension(const std::string& path, int line, const char* element) {
    if (path.empty()) return std::nullopt;  // the reader reported the missing attribute
    try {
      return parameter_dimension(deck_, path);
    } catch (const ParameterPathError& e) {
      // The resolver's message is "unknown parameter 'P': WHY; the nearest of this deck's N ...";
      // keep WHY (the list is long, and list_parameters' relatives say more).
      std::string why = e.what();
      if (const auto a = why.find("': "); a != std::string::npos) why = why.substr(a + 3);
      if (const auto b = why.find("; the nearest of this deck's"); b != std::string::npos) why.resize(b);
      error(line, element, "path", quote(path), "a parameter of the deck (" + why + ")" + similar(path));
      return std::nullopt;
    }
  }

  /// ", e.g. A, B" with paths of the deck that share the first and last segment of `path`.
  std::string similar(const std::string& path) const {
    if (path.find(':') == std::string::npos) return "";
    const auto first = path.substr(0, path.find(':'));
    const auto last = path.substr(path.rfind(':') + 1);
    // Prefer relatives that keep the path's first name (Chicken in interaction:Chicken:Beef:...).
    const auto rest = path.substr(first.size() + 1);
    const auto name = ":" + rest.substr(0, rest.find(':')) + ":";
    std::vector<std::string> near, far;
    for (const auto& p : list_parameters(deck_)) {
      if (p.substr(0, p.find(':')) != first || p.substr(p.rfind(':') + 1) != last) continue;
      (p.find(name) != std::string::npos ? near : far).push_back(p);
    }
    near.insert(near.end(), far.begin(), far.end());
    if (near.size() > 3) near.resize(3);
    return near.empty() ? "" : "; e.g. " + join(near);
  }

  static std::string expected_for(const std::string& path, Dimension d) {
    if (d == Dimension::dimensionless) return "a number without unit, as " + path + " is dimensionless";
    return campaign_detail::a_dimension(d) + " (" + io::accepted_units(d) + ") for " + path;
  }

  /// The unit of a value must be of the parameter's dimension; then the value must be valid.
  bool check_value(const std::string& path, Dimension d, const Quantity& q, int line,
                   const char* element, const char* attribute) {
    if (!campaign_detail::unit_fits(q.unit_dimension, d)) {
      error(line, element, attribute,
            quote(q.text) + " (" + campaign_detail::a_dimension(*q.unit_dimension) + ")",
            expected_for(path, d));
      return false;
    }
    return check_range(path, q.value, quote(q.text), line, element, attribute);
  }

  /// Sets the value on a scratch deck: the resolver's own range check, whatever the parameter.
  bool check_range(const std::string& path, double v, const std::string& found, int line,
                   const char* element, const char* attribute) {
    try {
      set_parameter(scratch_, path, v);
      return true;
    } catch (const std::invalid_argument& e) {
      // set_parameter says "PATH = V: expected RANGE"; keep RANGE and name the path after it.
      std::string why = e.what();
      if (const auto at = why.find(": expected "); at != std::string::npos) why = why.substr(at + 11);
      error(line, element, attribute, found, why + " (" + path + ")");
      return false;
    }
  }

  void check_stage(const CampaignStage& s) {
    for (const auto& set : s.settings)
      if (auto d = path_dimension(set.path, set.source.line, "set"))
        check_value(set.path, *d, set.value, set.source.line, "set", "value");
    if (s.parameter) check_parameter(s, *s.parameter);
    for (const auto& f : s.factors) check_factor(s, f);
    for (const auto& m : s.measurements) check_measurement(s, m);
    if (s.method == StageMethod::pick_closer || s.method == StageMethod::compromise) check_distinct(s);
  }

  /// Two measurements of a pick-closer or compromise written differently ("rolling Peanut" and
  /// "rolling Peanut on Peanut") can select one lab measurement, which the stage would then weigh
  /// against itself. Said once, on the second one's line.
  void check_distinct(const CampaignStage& s) {
    std::vector<const io::LabMeasurement*> seen;
    for (const auto& m : s.measurements) {
      const auto matches = match_lab_measurements(lab_, m);
      if (matches.size() != 1) return;  // said by check_measurement
      for (std::size_t k = 0; k < seen.size(); ++k)
        if (seen[k] == matches.front()) {
          error(m.source.line, "measurement", "", "the lab measurement of line " + std::to_string(seen[k]->source.line) +
                                                  " of " + c_.lab_href + " again (as " + m.text() + ")",
                "different lab measurements: a " + std::string(stage_method_name(s.method)) +
                    " stage weighs its tests against each other");
          return;
        }
      seen.push_back(matches.front());
    }
  }

  void check_parameter(const CampaignStage& s, const StageParameter& p) {
    const auto d = path_dimension(p.path, p.source.line, "parameter");
    if (!d) return;
    if (s.method == StageMethod::solve) {
      if (p.min) check_value(p.path, *d, *p.min, p.source.line, "parameter", "min");
      if (p.max) check_value(p.path, *d, *p.max, p.source.line, "parameter", "max");
      return;
    }
    if (!campaign_detail::unit_fits(p.unit_dimension, *d)) {
      error(p.source.line, "parameter", "values",
            quote(p.values_text) + " (" + campaign_detail::a_dimension(*p.unit_dimension) + ")",
            expected_for(p.path, *d));
      return;
    }
    for (double v : p.values)  // a grid is monotonic: the first bad value is an end
      if (!check_range(p.path, v, quote(p.values_text) + " (value " + io::format_number(v) + ")",
                       p.source.line, "parameter", "values"))
        return;
  }

  void check_factor(const CampaignStage& s, const StageFactor& f) {
    const auto d = path_dimension(f.path, f.source.line, "factor");
    if (!d) return;
    if (s.method == StageMethod::steepest_ascent) {
      if (!f.start || !f.step) return;
      if (!check_value(f.path, *d, *f.start, f.source.line, "factor", "start")) return;
      if (!campaign_detail::unit_fits(f.step->unit_dimension, *d)) {
        check_value(f.path, *d, *f.step, f.source.line, "factor", "step");  // reports the unit
        return;
      }
      // Every point of the path must be a valid value: the last step is start + (steps - 1) step.
      const double last = f.start->value + (s.steps - 1) * f.step->value;
      check_range(f.path, last,
                  quote(f.step->text) + " (step " + std::to_string(s.steps) + " of the path sets " +
                      io::format_number(last) + ")",
                  f.source.line, "factor", "step");
      return;
    }
    if (!f.low || !f.high) return;  // `from`: the ascent's path was checked
    if (!check_value(f.path, *d, *f.low, f.source.line, "factor", "low")) return;
    if (!check_value(f.path, *d, *f.high, f.source.line, "factor", "high")) return;
    if (s.method != StageMethod::ccd || s.alpha != CcdAlpha::rotatable) return;
    // A rotatable CCD's axial points lie alpha = (2^k)^(1/4) half-ranges from the centre, beyond
    // low and high: they must be valid values too (a friction range starting at 0 is not).
    const int k = static_cast<int>(s.factors.size());
    const double alpha = std::pow(std::pow(2.0, k), 0.25);
    const double centre = (f.low->value + f.high->value) / 2, half = (f.high->value - f.low->value) / 2;
    for (double v : {centre - alpha * half, centre + alpha * half})
      if (!check_range(f.path, v, "an axial point at " + io::format_number(v) + " (alpha " +
                                      io::format_number(alpha) + ")",
                       f.source.line, "factor", v < centre ? "low" : "high"))
        return;
  }

  void check_measurement(const CampaignStage& s, const MeasurementRef& m) {
    const int line = m.source.line;
    bool deck_ok = true;
    auto need_type = [&](const std::string& t, const char* attribute) {
      if (deck_.particle_type(t)) return;
      error(line, "measurement", attribute, quote(t), "a particle type of the deck");
      deck_ok = false;
    };
    auto need_material = [&](const std::string& n, const char* attribute) {
      if (n.empty() || deck_.material(n)) return;
      error(line, "measurement", attribute, quote(n), "a material of the deck");
      deck_ok = false;
    };
    if (!m.particle.empty()) need_type(m.particle, "particle");
    for (const auto& t : m.blend) need_type(t, "blend");
    need_material(m.surface, "surface");
    need_material(m.funnel, "funnel");
    if (!deck_ok) return;

    const auto matches = match_lab_measurements(lab_, m);
    if (matches.empty()) {
      std::vector<std::string> same_kind;
      for (const auto& lm : lab_.measurements)
        if (lm.kind == m.kind && same_kind.size() < 4) same_kind.push_back(describe(lm));
      error(line, "measurement", "", "no " + m.text() + " in " + c_.lab_href,
            same_kind.empty() ? "a measurement of the lab file"
                              : "a measurement of the lab file, e.g. " + join(same_kind));
      return;
    }
    if (matches.size() > 1) {
      std::vector<std::string> lines;
      for (const auto* lm : matches) lines.push_back(std::to_string(lm->source.line));
      error(line, "measurement", "",
            std::to_string(matches.size()) + " measurements " + m.text() + " in " + c_.lab_href +
                " (lines " + join(lines) + ")",
            "exactly one: add surface or funnel");
      return;
    }
    warn_unrelated(s, m, *matches.front());
  }

  static std::string describe(const io::LabMeasurement& lm) {
    MeasurementRef r;
    r.kind = lm.kind;
    r.particle = lm.particle;
    for (const auto& c : lm.blend) r.blend.push_back(c.type);
    std::sort(r.blend.begin(), r.blend.end());
    r.surface = lm.surface;
    return r.text();
  }

  /// A pair parameter whose materials the test does not bring together cannot move its reading:
  /// most likely a typo (interaction:Chicken:PMMA calibrated from a peanut test). A warning, as
  /// a deliberate indirect effect is possible.
  void warn_unrelated(const CampaignStage& s, const MeasurementRef& ref, const io::LabMeasurement& lm) {
    std::set<std::string> involved = {lm.surface};
    if (!lm.funnel.empty()) involved.insert(lm.funnel);
    auto add_type = [&](const std::string& t) {
      if (const auto* pt = deck_.particle_type(t)) involved.insert(pt->material);
    };
    if (!lm.particle.empty()) add_type(lm.particle);
    for (const auto& c : lm.blend) add_type(c.type);
    std::vector<std::pair<std::string, int>> paths;
    if (s.parameter) paths.push_back({s.parameter->path, s.parameter->source.line});
    for (const auto& f : s.factors) paths.push_back({f.path, f.source.line});
    for (const auto& [path, line] : paths) {
      ParameterPath p;
      try {
        parameter_dimension(deck_, path);
        p = parse_parameter_path(path);
      } catch (const ParameterPathError&) {
        continue;  // an unknown path was reported once, by path_dimension
      }
      if (p.kind != ParameterPath::Kind::interaction && p.kind != ParameterPath::Kind::model_pair) continue;
      if (involved.count(p.a) && involved.count(p.b)) continue;
      diag_.warning(c_.file, line, s.parameter && path == s.parameter->path ? "parameter" : "factor", "path",
                    quote(path) + ", a pair the test " + ref.text() + " does not bring into contact",
                    "a pair of " + join(std::vector<std::string>(involved.begin(), involved.end())));
    }
  }

  const CampaignFile& c_;
  const io::Deck& deck_;
  const io::LabData& lab_;
  io::Deck scratch_;  ///< range checks set values here, never on the caller's deck
  io::Diagnostics diag_;
};

}  // namespace

io::Diagnostics validate_campaign(const CampaignFile& campaign, const io::Deck& deck, const io::LabData& lab) {
  return CampaignValidator(campaign, deck, lab).run();
}

}  // namespace demcal::calib
