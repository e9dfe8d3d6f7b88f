// CampaignReader, the campaign file reader's class (campaign_read.cpp describes its shape), shared
// by its pieces campaign_read*.cpp (not installed).
#pragma once

#include <tinyxml2.h>

#include <charconv>

#include "campaign/campaign_internal.hpp"
#include "xml_diagnostics.hpp"

namespace demcal::calib::campaign_detail {

using io::Dimension;
using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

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
  static constexpr long long kMaxInteger = 1000000000;  // repeats, seeds, counts: far beyond use
  std::optional<std::string> text(const XMLElement* e, const char* name, bool required) {
    return xml_.text(e, name, required);
  }
  std::optional<int> integer(const XMLElement* e, const char* name, int min_value) {
    const char* v = e->Attribute(name);
    if (!v) return std::nullopt;
    const std::string_view s(v);
    long long out = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    if (ec != std::errc() || end != s.data() + s.size() || out < min_value) {
      error(e, name, quote(s), "an integer >= " + std::to_string(min_value));
      return std::nullopt;
    }
    if (out > kMaxInteger) {
      error(e, name, quote(s),
            "an integer from " + std::to_string(min_value) + " to " + std::to_string(kMaxInteger));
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
  // the campaign: root, deck and lab, defaults, presets (campaign_read.cpp)
  void read_root(const XMLElement* root);
  void read_href(const XMLElement* root, const XMLElement* e, const char* what, std::string& href,
                 std::string& path, io::SourceLine& source);
  void read_defaults(const XMLElement* e);
  std::optional<std::string> engine(const XMLElement* e);
  std::optional<int> mpi_ranks(const XMLElement* e, const std::string& engine, const char* where);
  std::optional<double> time_step_fraction(const XMLElement* e);
  void read_preset(const XMLElement* e);
  void check_presets();
  void check_preset_stages(const XMLElement* e, const CampaignPreset& p);
  // a stage: its attributes, children and what its method needs (campaign_read_stage.cpp)
  void read_stage(const XMLElement* e);
  void check_stage_attributes(const XMLElement* e, StageMethod m);
  void read_stage_children(const XMLElement* e, CampaignStage& s);
  void read_set(const XMLElement* e, CampaignStage& s);
  void read_measurement(const XMLElement* e, CampaignStage& s);
  void read_fit(const XMLElement* e, CampaignStage& s);
  void read_parameter(const XMLElement* e, CampaignStage& s);
  void check_method_attributes(const XMLElement* e, const std::vector<std::string>& known,
                               const std::vector<std::string>& others, const std::string& refusal);
  void check_child_attributes(const XMLElement* e, const std::vector<std::string>& own,
                              const std::vector<std::string>& others, const CampaignStage& s);
  void check_settings(const XMLElement* e, const CampaignStage& s);
  void read_grid(const XMLElement* e, const std::string& v, const FitSpec& fit, StageParameter& p);
  void read_factor(const XMLElement* e, CampaignStage& s);
  void check_order(const XMLElement* e, const char* hi_name, const Quantity& lo, const Quantity& hi,
                   const char* lo_name);
  void read_method_attributes(const XMLElement* e, CampaignStage& s);
  void read_readings_tolerance(const XMLElement* e, CampaignStage& s, Dimension reading);
  void warn_repeats_without_tolerance(const XMLElement* e, const CampaignStage& s);
  void read_response(const XMLElement* e, CampaignStage& s);
  void read_alpha(const XMLElement* e, CampaignStage& s);
  void read_way_of(const XMLElement* e, CampaignStage& s);
  void read_surface(const XMLElement* e, CampaignStage& s);
  void check_requirements(const XMLElement* e, const CampaignStage& s);

  std::string file_;
  io::Diagnostics diag_;
  io::XmlDiagnostics xml_{file_, diag_};
  CampaignFile c_;
  std::vector<const XMLElement*> preset_elements_;
  // The stage being read has a measurement of an unknown kind (already reported): the checks that
  // depend on the kind (the tolerance's dimension) are skipped, so one mistake gives one message.
  bool unknown_kind_ = false;
};

}  // namespace demcal::calib::campaign_detail
