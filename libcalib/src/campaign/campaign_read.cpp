// Campaign file reader (see campaign_file.hpp and docs/campaign-format.md).
//
// Shaped like the lab reader: tinyxml2 parses (malformed XML is one diagnostic), then one function
// per element reads its attributes through typed helpers that report what is wrong and return
// nothing, so reading goes on and every problem of the file is reported at once. What the file
// alone can settle is checked here: each method's required parts, attributes that belong to another
// method, references to earlier stages, sweep grids and the points a preset leaves them. What needs
// the deck or the lab (paths, dimensions, valid ranges, which measurement) is validate_campaign's.
//
// The reader is one class, CampaignReader (campaign_reader.hpp, with its typed attribute helpers).
// This file reads the campaign level (the root element, the deck and lab files, the defaults, the
// presets) and holds the entry points; campaign_read_stage.cpp reads the stages.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "campaign/campaign_reader.hpp"
#include "demcal/io/atomic_file.hpp"

namespace demcal::calib {
namespace campaign_detail {

void CampaignReader::read_root(const XMLElement* root) {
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

void CampaignReader::read_href(const XMLElement* root, const XMLElement* e, const char* what, std::string& href,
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

void CampaignReader::read_defaults(const XMLElement* e) {
  check_attributes(e, {"repeats", "seed", "time-step-fraction", "engine", "mpi"});
  if (auto r = integer(e, "repeats", 1)) c_.defaults.repeats = *r;
  if (auto s = integer(e, "seed", 0)) c_.defaults.seed = static_cast<unsigned long>(*s);
  c_.defaults.time_step_fraction = time_step_fraction(e);
  c_.defaults.engine = engine(e).value_or("bundled");
  c_.defaults.mpi_ranks = mpi_ranks(e, c_.defaults.engine, "<defaults>").value_or(1);
}

/// engine="bundled" | "liggghts" (TestOptions::engine's names).
std::optional<std::string> CampaignReader::engine(const XMLElement* e) {
  return choice<std::string>(e, "engine", {{"bundled", "bundled"}, {"liggghts", "liggghts"}});
}

/// mpi="N" (ranks >= 1). Ranks are LIGGGHTS' alone: given where the engine is the bundled one,
/// they would be silently meaningless, so that is an error (as an attribute of another method).
std::optional<int> CampaignReader::mpi_ranks(const XMLElement* e, const std::string& engine, const char* where) {
  const auto n = integer(e, "mpi", 1);
  if (n && engine != "liggghts") {
    error(e, "mpi", quote(e->Attribute("mpi")) + " for " + where + " on the " + engine + " engine",
          "engine=\"liggghts\" (on the stage or in <defaults>) with mpi, or no mpi: MPI ranks are LIGGGHTS' only");
    return std::nullopt;
  }
  return n;
}

std::optional<double> CampaignReader::time_step_fraction(const XMLElement* e) {
  auto f = scalar(e, "time-step-fraction", Dimension::fraction);
  // Below 1 % a run takes over 20 times the steps of EDEM's usual 20 % and looks hung (a
  // convergence study goes to 5 or 10 %); above 100 % a step outruns the Rayleigh wave.
  if (f && !(*f >= 0.01 && *f <= 1)) {
    error(e, "time-step-fraction", quote(e->Attribute("time-step-fraction")),
          "a fraction of the Rayleigh time from 1 % to 100 % (EDEM's usual 20 %)");
    return std::nullopt;
  }
  return f;
}

void CampaignReader::read_preset(const XMLElement* e) {
  check_attributes(e, {"name", "repeats", "points", "centre-points", "solutions", "steps",
                       "time-step-fraction", "stages"});
  CampaignPreset p;
  p.source.line = e->GetLineNum();
  p.name = text(e, "name", true).value_or("");
  if (p.name.empty() && e->Attribute("name"))
    error(e, "name", "an empty name", "a name for --preset, e.g. 'quick'");
  else if (!p.name.empty() && c_.preset(p.name))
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
void CampaignReader::check_presets() {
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
void CampaignReader::check_preset_stages(const XMLElement* e, const CampaignPreset& p) {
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
    std::sort(refs.begin(), refs.end());  // three factors from one ascent: one message
    refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
    for (const std::string& r : refs)
      if (!kept(r))
        error(e, "stages", quote(s.name) + " without " + quote(r),
              "every stage that " + quote(s.name) + " builds on (add " + quote(r) + ")");
  }
}

}  // namespace campaign_detail

CampaignReadResult read_campaign_string(const std::string& text, const std::string& file_name) {
  return campaign_detail::CampaignReader(file_name).read(text);
}

CampaignReadResult read_campaign(const std::string& path) {
  std::string text;
  try {
    text = io::read_file(path);  // a folder or a missing file: "cannot read 'x': Is a directory"
  } catch (const std::exception& ex) {
    CampaignReadResult r;
    r.diagnostics.error(path, 0, "file", "", ex.what(), "a readable campaign file");
    return r;
  }
  return read_campaign_string(text, path);
}

}  // namespace demcal::calib
