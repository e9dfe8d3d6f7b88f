// The campaign reader's stages: each method's attributes and child elements (set, parameter and its
// sweep grid, measurement, fit, factor), references to earlier stages, and what each method needs.
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "campaign/campaign_reader.hpp"
#include "demcal/calib/param_path.hpp"

namespace demcal::calib::campaign_detail {
namespace {

/// Attributes every stage takes, then those of each method. An attribute of another method is an
/// error, not a warning: `centre-points` on a sweep would otherwise be silently meaningless.
const std::vector<std::string> kCommonStageAttributes = {"name", "method", "repeats", "seed", "note",
                                                         "engine", "mpi"};
std::vector<std::string> method_attributes(StageMethod m) {
  switch (m) {
    case StageMethod::sweep: return {};
    case StageMethod::solve: return {"tolerance", "max-evaluations", "way-of"};
    case StageMethod::pick_closer: return {"rule"};
    case StageMethod::compromise: return {"tolerance"};
    case StageMethod::steepest_ascent: return {"response", "steps", "stop"};
    case StageMethod::box_behnken: return {"response", "centre-points", "model"};
    case StageMethod::ccd: return {"response", "centre-points", "model", "alpha"};
    case StageMethod::optimize: return {"surface", "solutions", "keep"};
    case StageMethod::validate: return {"tolerance", "max-repeats"};
  }
  return {};
}
const std::vector<std::string> kAllMethodAttributes = {
    "tolerance", "max-evaluations", "way-of", "rule", "response", "steps", "stop", "centre-points", "model",
    "alpha", "surface", "solutions", "keep", "max-repeats"};

/// Child elements each method takes (besides <set>, which every running method takes).
std::vector<std::string> method_children(StageMethod m) {
  switch (m) {
    case StageMethod::sweep:
    case StageMethod::pick_closer:
    case StageMethod::compromise: return {"set", "parameter", "measurement", "fit"};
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

}  // namespace

void CampaignReader::read_stage(const XMLElement* e) {
  CampaignStage s;
  s.source.line = e->GetLineNum();
  unknown_kind_ = false;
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
            "sweep, solve, pick-closer, compromise, steepest-ascent, box-behnken, ccd, optimize or validate");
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

void CampaignReader::check_stage_attributes(const XMLElement* e, StageMethod m) {
  const auto own = method_attributes(m);
  std::vector<std::string> known = kCommonStageAttributes;
  known.insert(known.end(), own.begin(), own.end());
  check_method_attributes(e, known, kAllMethodAttributes, std::string(stage_method_name(m)) + " stages do not take");
}

void CampaignReader::read_stage_children(const XMLElement* e, CampaignStage& s) {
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
  check_settings(e, s);
}

/// A <set> of what the stage itself calibrates would be overwritten by every value it tries.
void CampaignReader::check_settings(const XMLElement* e, const CampaignStage& s) {
  std::vector<std::string> varied;
  if (s.parameter && !s.parameter->path.empty()) varied.push_back(s.parameter->path);
  for (const StageFactor& f : s.factors)
    if (!f.path.empty()) varied.push_back(f.path);
  for (const XMLElement* set = e->FirstChildElement("set"); set; set = set->NextSiblingElement("set")) {
    const char* path = set->Attribute("path");
    for (const std::string& v : varied)
      if (path && same_parameter(path, v)) {
        error(set, "path", quote(path) + ", which the stage calibrates",
              "a <set> of another parameter (the stage sets this one to each value it tries)");
        break;
      }
  }
}

/// The attributes of `e`: `known` ones; another method's (`others`: an error, "an attribute
/// `refusal`", since it would mean nothing here, e.g. centre-points on a sweep or min and max on a
/// sweep's parameter); else unknown (a warning, as anywhere: another tool's file may carry more).
void CampaignReader::check_method_attributes(const XMLElement* e, const std::vector<std::string>& known,
                                             const std::vector<std::string>& others, const std::string& refusal) {
  for (const XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    const std::string n = a->Name();
    if (std::find(known.begin(), known.end(), n) != known.end()) continue;
    if (std::find(others.begin(), others.end(), n) != others.end())
      diag_.error(file_, a->GetLineNum(), e->Name(), n, "an attribute " + refusal, "one of " + join(known));
    else
      diag_.warning(file_, a->GetLineNum(), e->Name(), n, "an unknown attribute (ignored)", "one of " + join(known));
  }
}

/// The attributes of a <parameter> or <factor>: its own, or another method's (an error).
void CampaignReader::check_child_attributes(const XMLElement* e, const std::vector<std::string>& own,
                                            const std::vector<std::string>& others, const CampaignStage& s) {
  check_method_attributes(e, own, others,
                          "the <" + std::string(e->Name()) + "> of a " + std::string(stage_method_name(s.method)) +
                              " stage does not take");
}

void CampaignReader::read_set(const XMLElement* e, CampaignStage& s) {
  check_attributes(e, {"path", "value"});
  ParameterSetting p;
  p.source.line = e->GetLineNum();
  p.path = text(e, "path", true).value_or("");
  if (auto v = quantity(e, "value", true)) p.value = *v;
  s.settings.push_back(std::move(p));
}

void CampaignReader::read_measurement(const XMLElement* e, CampaignStage& s) {
  check_attributes(e, {"kind", "particle", "blend", "surface", "funnel", "tolerance", "repeats", "max-repeats"});
  MeasurementRef m;
  m.source.line = e->GetLineNum();
  const auto kind = text(e, "kind", true);
  std::optional<io::LabKind> k;
  if (kind) {
    k = io::parse_lab_kind(*kind);
    if (!k) error(e, "kind", quote(*kind), "sliding, rolling, drop or repose");
  }
  if (!k) unknown_kind_ = true;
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
  const bool weighs = s.method == StageMethod::validate || s.method == StageMethod::compromise;
  if (e->Attribute("tolerance") && !weighs)
    error(e, "tolerance", quote(e->Attribute("tolerance")), "a tolerance in validate and compromise stages only");
  const XMLElement* stage = e->Parent() ? e->Parent()->ToElement() : nullptr;
  if (s.method == StageMethod::compromise && !e->Attribute("tolerance") && !(stage && stage->Attribute("tolerance")))
    error(e, "tolerance", "a test without a tolerance",
          "a tolerance on the <measurement> or on its stage (a compromise counts each test's miss in it)");
  if (e->Attribute("repeats")) {
    if (s.method != StageMethod::compromise)
      error(e, "repeats", quote(e->Attribute("repeats")),
            "repeats of a measurement in compromise stages only (elsewhere the stage's repeats)");
    else
      m.repeats = integer(e, "repeats", 1);
  }
  if (e->Attribute("max-repeats")) {
    // The stage's repeats are read before its measurements (read_stage), so the floor is known.
    if (s.method != StageMethod::validate)
      error(e, "max-repeats", quote(e->Attribute("max-repeats")), "max-repeats of a measurement in validate stages only");
    else if ((m.max_repeats = integer(e, "max-repeats", 1)) && *m.max_repeats < s.repeats)
      error(e, "max-repeats", quote(e->Attribute("max-repeats")),
            "at least the stage's repeats (" + std::to_string(s.repeats) + ")");
  }
  s.measurements.push_back(std::move(m));
}

void CampaignReader::read_fit(const XMLElement* e, CampaignStage& s) {
  check_attributes(e, {"model", "x", "loss", "points", "trend"});
  if (auto m = text(e, "model", false); m && *m != "auto") {
    s.fit.model = curve_model_from_string(*m);
    if (!s.fit.model)
      error(e, "model", quote(*m), "auto, linear, quadratic, cubic, exponential, power or logistic");
  }
  using X = FitSpec::Abscissa;
  // A compromise weighs each test's miss at one value of the parameter: response curves only.
  const bool compromise = s.method == StageMethod::compromise;
  s.fit.x = choice<X>(e, "x", {{"measurement", X::measurement}, {"parameter", X::parameter}})
                .value_or(compromise ? X::parameter : X::measurement);
  if (compromise && s.fit.x != X::parameter)
    error(e, "x", quote(e->Attribute("x")),
          "x=\"parameter\" in a compromise stage (it weighs each test's reading at one parameter value)");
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

void CampaignReader::read_parameter(const XMLElement* e, CampaignStage& s) {
  const bool solve = s.method == StageMethod::solve;
  const std::vector<std::string> range = {"path", "min", "max"}, grid = {"path", "values"};
  check_child_attributes(e, solve ? range : grid, solve ? grid : range, s);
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
void CampaignReader::read_grid(const XMLElement* e, const std::string& v, const FitSpec& fit, StageParameter& p) {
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
  if (n > 1e9) {  // before the count becomes an int (0:1e10:1 does not fit one)
    error(e, "values", quote(v) + fmt::format(" ({:.3g} points)", n + 1), "at most 1000 points");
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

void CampaignReader::read_factor(const XMLElement* e, CampaignStage& s) {
  const bool ascent = s.method == StageMethod::steepest_ascent;
  const std::vector<std::string> path = {"path", "start", "step"}, box = {"path", "low", "high", "from"};
  check_child_attributes(e, ascent ? path : box, ascent ? box : path, s);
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

void CampaignReader::check_order(const XMLElement* e, const char* hi_name, const Quantity& lo, const Quantity& hi,
                                 const char* lo_name) {
  if (lo.unit_dimension && hi.unit_dimension && lo.unit_dimension != hi.unit_dimension)
    error(e, hi_name, quote(hi.text), std::string("a unit of the ") + lo_name + "'s dimension");
  else if (!(hi.value > lo.value))
    error(e, hi_name, quote(hi.text), std::string("a value above ") + lo_name + " " + quote(lo.text));
}

void CampaignReader::read_method_attributes(const XMLElement* e, CampaignStage& s) {
  // The first reading's dimension, which an absolute tolerance takes; unknown when a
  // measurement's kind is (reported once, by read_measurement).
  const std::optional<Dimension> reading =
      s.measurements.empty() || unknown_kind_
          ? std::nullopt
          : std::optional(campaign_detail::reading_dimension(s.measurements.front().kind));
  switch (s.method) {
    case StageMethod::solve:
      if (reading) s.tolerance = tolerance(e, "tolerance", *reading);
      if (!e->Attribute("tolerance")) s.tolerance = Tolerance{0.01, true};  // solve.hpp's default
      s.max_evaluations = integer(e, "max-evaluations", 3).value_or(s.max_evaluations);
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
      s.keep = choice<OptimumKeep>(e, "keep", {{"consistent", OptimumKeep::consistent}, {"closest", OptimumKeep::closest}})
                   .value_or(OptimumKeep::consistent);
      break;
    case StageMethod::compromise:
      if (reading) read_readings_tolerance(e, s, *reading);
      break;
    case StageMethod::validate:
      s.max_repeats = integer(e, "max-repeats", 1).value_or(0);
      if (s.max_repeats > 0 && s.max_repeats < s.repeats)
        error(e, "max-repeats", quote(e->Attribute("max-repeats")),
              "at least the stage's repeats (" + std::to_string(s.repeats) + ")");
      if (reading) read_readings_tolerance(e, s, *reading);
      warn_repeats_without_tolerance(e, s);
      break;
    case StageMethod::sweep: break;
  }
}

/// max-repeats only re-runs rows left undecided by a tolerance: without one (on the measurement or
/// its stage) nothing is undecided, so the cap can never act; nor can the stage's where every row
/// with a tolerance has its own cap. Said, not refused: it does no harm.
void CampaignReader::warn_repeats_without_tolerance(const XMLElement* e, const CampaignStage& s) {
  // By the attributes, not the values read: a malformed tolerance or max-repeats has had its error.
  if (e->Attribute("tolerance")) return;
  const auto refused = [&](const std::optional<int>& cap) { return !cap || *cap < s.repeats; };
  std::size_t i = 0;
  bool stage_cap_serves = false;  // a row with a tolerance and no cap of its own uses the stage's
  for (const XMLElement* m = e->FirstChildElement("measurement"); m && i < s.measurements.size();
       m = m->NextSiblingElement("measurement"), ++i) {
    const bool tolerance = m->Attribute("tolerance") != nullptr;
    const bool own_cap = m->Attribute("max-repeats") != nullptr;
    stage_cap_serves = stage_cap_serves || (tolerance && !own_cap);
    if (own_cap && !tolerance && !refused(s.measurements[i].max_repeats))
      warning(m, "max-repeats", quote(m->Attribute("max-repeats")) + " on a test without a tolerance (never used)",
              "a tolerance on the <measurement> or on its stage, which leaves a row undecided");
  }
  if (s.max_repeats >= s.repeats && s.max_repeats > 0 && !stage_cap_serves)
    warning(e, "max-repeats",
            quote(e->Attribute("max-repeats")) + " where no test has a tolerance and no cap of its own (never used)",
            "a tolerance on the stage, or on a <measurement> without its own max-repeats");
}

/// A validate or compromise stage's tolerance, which serves the measurements without their own:
/// absolute in the first such reading's dimension (the first reading's when every measurement has
/// its own), which every such reading must then share, or relative ('5 %'). Mixed dimensions are
/// said before the value is read against the first one, whose advice ("a length") would be wrong
/// for the others.
void CampaignReader::read_readings_tolerance(const XMLElement* e, CampaignStage& s, Dimension reading) {
  std::vector<Dimension> served;
  for (const auto& m : s.measurements)
    if (!m.tolerance) served.push_back(campaign_detail::reading_dimension(m.kind));
  if (!served.empty()) reading = served.front();
  if (const char* t = e->Attribute("tolerance"); t && campaign_detail::unit_part(t) != "%")
    for (const Dimension d : served)
      if (d != reading) {
        error(e, "tolerance", quote(t), "a relative tolerance ('5 %') for readings of different dimensions");
        return;
      }
  s.tolerance = tolerance(e, "tolerance", reading);
}

void CampaignReader::read_response(const XMLElement* e, CampaignStage& s) {
  s.response = choice<Response>(e, "response", {{"relative-error", Response::relative_error},
                                                {"value", Response::value}})
                   .value_or(Response::relative_error);
}

void CampaignReader::read_alpha(const XMLElement* e, CampaignStage& s) {
  s.alpha = choice<CcdAlpha>(e, "alpha", {{"rotatable", CcdAlpha::rotatable},
                                          {"face", CcdAlpha::face_centred},
                                          {"inscribed", CcdAlpha::inscribed}})
                .value_or(CcdAlpha::rotatable);
}

/// way-of: the solve takes the measurements of an earlier pick-closer stage (both, in its order;
/// the run uses the one that stage kept), so it has none of its own.
void CampaignReader::read_way_of(const XMLElement* e, CampaignStage& s) {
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

void CampaignReader::read_surface(const XMLElement* e, CampaignStage& s) {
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
void CampaignReader::check_requirements(const XMLElement* e, const CampaignStage& s) {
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
      if (n == 2 && s.measurements[0].text() == s.measurements[1].text())
        error(e, nullptr, "the same measurement twice", "two different measurements");
      break;
    case StageMethod::compromise:
      need(s.parameter.has_value(), "a compromise stage without <parameter>", "one <parameter>");
      need(n >= 2, "a compromise stage with " + std::to_string(n) + " <measurement>",
           "two or more <measurement>, the tests the parameter moves (e.g. a roll and a pile)");
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < i; ++j)
          if (s.measurements[i].text() == s.measurements[j].text()) {
            error(e, nullptr, "the measurement " + s.measurements[i].text() + " twice", "different measurements");
            i = n;
            break;
          }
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

}  // namespace demcal::calib::campaign_detail
