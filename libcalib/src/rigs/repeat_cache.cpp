// Finished repeats on disk: one JSON file per key, written atomically.
#include "demcal/calib/repeat_cache.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "demcal/io/atomic_file.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/mass_properties.hpp"
#include "json_number.hpp"

namespace demcal::calib {

namespace {

// Bump when the engine or a rig changes what a repeat returns: old entries then miss.
constexpr const char* kKeyVersion = "demcal-repeat-v2";

std::uint64_t fnv1a(std::string_view text, std::uint64_t h = 1469598103934665603ULL) {
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

/// The deck's part of a key's text: the costly part (the deck written as XML), the same for every
/// seed of a case.
std::string deck_text(const io::Deck& deck) { return std::string(kKeyVersion) + '\n' + io::write_deck_string(deck); }

/// The text a bundled repeat's key hashes after deck_text (spec, seed; `deck` decides the board
/// lines). Any change here changes every stored key: bump kKeyVersion instead when a result must
/// be recomputed.
std::string spec_text(const io::Deck& deck, const TestSpec& spec, unsigned long seed, bool tops) {
  std::string text;
  text += fmt::format("\nkind={}\nparticle={}\nsurface={}\nfunnel={}\nseed={}\n", spec.kind, spec.particle, spec.surface,
                      spec.funnel, seed);
  for (const auto& b : spec.blend) text += fmt::format("blend={}:{:.17g}\n", b.type, b.mass_fraction);
  for (const auto& [name, v] : spec.setup) text += fmt::format("setup={}={:.17g}\n", name, v);
  // A bulk surface is a cluster board, laid since this line by rig_util::lab_board_options (pieces
  // lying flat at the volume-equivalent pitch): results on the earlier boards must miss, while
  // everything on plates keeps its key (and a finished campaign its PMMA runs).
  for (const auto& m : deck.materials)
    if (m.name == spec.surface && m.type != io::MaterialType::equipment) text += "board=lab-flat-equivalent-pitch\n";
  // A sliding rig's cluster board reaches one piece radius past the piece since this line (three
  // before; the same pose and board seed): slides stored on the larger boards must miss.
  if (spec.kind == "sliding")
    for (const auto& m : deck.materials)
      if (m.name == spec.surface && m.type != io::MaterialType::equipment) text += "sliding=board-2-reach\n";
  // A sliding board stays put and gravity turns since this line (the board turned before, and the
  // standard rolling law held pieces back from turning with it): every stored slide must miss.
  if (spec.kind == "sliding") text += "sliding=gravity-turns\n";
  // A pile stops since this line once its pieces on the plate are at rest, leaving out those the
  // funnel carries (repose.cpp): piles stored before must miss.
  if (spec.kind == "repose") text += "repose=stop-without-carried-pieces\n";
  // Piles are seen from 16 directions by default since this line (4 before): the angle of a stored
  // pile was averaged over fewer views, so it must miss.
  if (spec.kind == "repose" && !spec.setup.count("view_count")) text += "repose=views-16\n";
  // A plug that drips ends 1 s after it cleared the resting pile since this line (at the cap before).
  if (spec.kind == "repose") text += "repose=plug-stop-1s\n";
  // A pile with more than half the fill still in the funnel fails since this line (it was measured).
  if (spec.kind == "repose") text += "repose=plug-half-fails\n";
  // A drop board with askew pieces is laid afresh for each repeat since this line (drop.cpp; one
  // board served every drop before): those drops must miss, flat boards keep their keys.
  if (spec.kind == "drop" && spec.setup.count("board_random_share") && spec.setup.at("board_random_share") > 0.0)
    text += "drop=askew-board-per-repeat\n";
  // A symmetric top (two equal principal moments: the peanut, the scallion) turns by its exact
  // free rotation since this line (NO_SQUISH's splitting before), on the bundled engine: `tops`,
  // turns_a_symmetric_top. Scenes of spheres and of asymmetric pieces (the chicken's) keep their
  // keys.
  if (tops) text += "rotation=exact-symmetric-top\n";
  return text;
}

/// Whether a particle type is a symmetric top (io::symmetric_top_axis).
bool is_symmetric_top(const io::ParticleType& t, double density) {
  try {
    return io::symmetric_top_axis(io::effective_mass_properties(t, density).principal_inertia) >= 0;
  } catch (const std::invalid_argument&) {
    return false;  // a template without mass properties: no scene of it runs, whatever its key
  }
}

/// Whether a piece that moves in the scene, the tested type or a blend's, is a symmetric top,
/// which the bundled engine turns by its exact rotation. A cluster board's pieces are fixed: they
/// never turn, so a chicken on a peanut board keeps its results and its key.
bool turns_a_symmetric_top(const io::Deck& deck, const TestSpec& spec) {
  std::vector<std::string> moving = {spec.particle};
  for (const BlendComponent& b : spec.blend) moving.push_back(b.type);
  for (const io::ParticleType& t : deck.particle_types)
    if (std::find(moving.begin(), moving.end(), t.name) != moving.end())
      for (const io::Material& m : deck.materials)
        if (m.name == t.material && is_symmetric_top(t, m.density)) return true;
  return false;
}

std::string key_text(const io::Deck& deck, const TestSpec& spec, unsigned long seed, bool tops) {
  return deck_text(deck) + spec_text(deck, spec, seed, tops);
}

/// The hash as a key: 16 hex digits.
std::string hex(std::uint64_t h) { return fmt::format("{:016x}", h); }

// The scene keys' markers: in-play-2 since its deck left out the geometry, particles, factories
// and name that no rig's scene has; "in-play" (the reduction to the materials in play alone) is
// looked up after it, so that a store written between the two still answers.
constexpr const char* kInPlay = "deck=in-play-2\n";
constexpr const char* kInPlayMaterials = "deck=in-play\n";
constexpr const char* kEngineLine = "engine={}\nmpi_ranks={}\n";

}  // namespace

std::string repeat_key(const io::Deck& deck, const TestSpec& spec, unsigned long seed) {
  return hex(fnv1a(key_text(deck, spec, seed, turns_a_symmetric_top(deck, spec))));
}

std::string repeat_key(const io::Deck& deck, const TestSpec& spec, unsigned long seed, const std::string& engine,
                       int mpi_ranks) {
  if (engine == "bundled") return repeat_key(deck, spec, seed);
  // Appended after the bundled text, so the bundled keys stay what they were.
  return hex(fnv1a(key_text(deck, spec, seed, false) + fmt::format(kEngineLine, engine, mpi_ranks)));
}

namespace {

/// deck_in_play as it was before in-play-2: the materials in play and what hangs on them, the
/// rest of the deck whole.
io::Deck materials_in_play(const io::Deck& deck, const TestSpec& spec) {
  std::set<std::string> materials = {spec.surface, spec.funnel};
  const auto material_of = [&](const std::string& type) {
    for (const io::ParticleType& t : deck.particle_types)
      if (t.name == type) materials.insert(t.material);
  };
  material_of(spec.particle);
  for (const BlendComponent& b : spec.blend) material_of(b.type);
  for (const io::Material& m : deck.materials)
    if (m.type == io::MaterialType::equipment) materials.insert(m.name);
  const auto kept = [&](const std::string& name) { return materials.count(name) > 0; };
  io::Deck out = deck;
  std::erase_if(out.materials, [&](const io::Material& m) { return !kept(m.name); });
  std::erase_if(out.particle_types, [&](const io::ParticleType& t) { return !kept(t.material); });
  std::erase_if(out.interactions, [&](const io::Interaction& i) { return !kept(i.a) || !kept(i.b); });
  for (io::PhysicsChain* chain : {&out.physics.particle_particle, &out.physics.particle_geometry})
    for (io::Model& m : chain->models)
      std::erase_if(m.pairs, [&](const io::ModelPair& p) { return !kept(p.a) || !kept(p.b); });
  return out;
}

}  // namespace

io::Deck deck_in_play(const io::Deck& deck, const TestSpec& spec) {
  io::Deck out = materials_in_play(deck, spec);
  // What every rig's scene discards (scene_deck): a mesh's path, which a calibrated deck writes
  // relative to its own folder, must not make its repeats miss.
  out.name.clear();
  out.geometries.clear();
  out.particles.clear();
  out.factories.clear();
  return out;
}

std::string scene_repeat_key(const io::Deck& deck, const TestSpec& spec, unsigned long seed,
                             const std::string& engine, int mpi_ranks) {
  return RepeatKeys(deck, spec, engine, mpi_ranks).scene(seed);
}

RepeatKeys::RepeatKeys(const io::Deck& deck, const TestSpec& spec, std::string engine, int mpi_ranks)
    : deck_(&deck), spec_(spec), engine_(std::move(engine)), mpi_ranks_(mpi_ranks) {
  if (engine_ == "bundled") {
    scene_deck_text_ = deck_text(deck_in_play(deck, spec));
    tops_ = turns_a_symmetric_top(deck, spec);
  }
}

std::string RepeatKeys::scene(unsigned long seed) const {
  if (engine_ != "bundled") return whole(seed);
  return hex(fnv1a(scene_deck_text_ + spec_text(*deck_, spec_, seed, tops_) + kInPlay));
}

std::vector<std::string> RepeatKeys::earlier(unsigned long seed) const {
  if (engine_ != "bundled") return {};
  if (materials_deck_text_.empty()) materials_deck_text_ = deck_text(materials_in_play(*deck_, spec_));
  return {hex(fnv1a(materials_deck_text_ + spec_text(*deck_, spec_, seed, tops_) + kInPlayMaterials)), whole(seed)};
}

std::string RepeatKeys::whole(unsigned long seed) const {
  if (whole_deck_text_.empty()) whole_deck_text_ = deck_text(*deck_);
  const std::string text = whole_deck_text_ + spec_text(*deck_, spec_, seed, tops_);
  return hex(fnv1a(engine_ == "bundled" ? text : text + fmt::format(kEngineLine, engine_, mpi_ranks_)));
}

std::string repeat_to_json(const RepeatResult& r) {
  nlohmann::ordered_json j;
  j["seed"] = r.seed;
  j["ok"] = r.ok;
  j["failure"] = r.failure;
  j["value"] = finite_or_null(r.result.value);
  j["extras"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : r.result.extras) j["extras"][k] = finite_or_null(v);
  j["series"] = nlohmann::ordered_json::object();
  for (const auto& [k, values] : r.result.series) {
    auto& a = j["series"][k] = nlohmann::ordered_json::array();
    for (const double v : values) a.push_back(finite_or_null(v));
  }
  j["wall_time"] = r.wall_time;
  j["simulated_time"] = r.simulated_time;
  j["steps"] = r.steps;
  return j.dump() + "\n";
}

RepeatResult repeat_from_json(const std::string& text) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    RepeatResult r;
    r.seed = j.at("seed").get<unsigned long>();
    r.ok = j.at("ok").get<bool>();
    r.failure = j.at("failure").get<std::string>();
    r.result.value = number_or_nan(j.at("value"));
    for (const auto& [k, v] : j.at("extras").items()) r.result.extras[k] = number_or_nan(v);
    for (const auto& [k, values] : j.at("series").items()) {
      auto& out = r.result.series[k];
      for (const auto& v : values) out.push_back(number_or_nan(v));
    }
    r.wall_time = j.at("wall_time").get<double>();
    r.simulated_time = j.at("simulated_time").get<double>();
    r.steps = j.at("steps").get<long>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("malformed repeat entry: ") + e.what());
  }
}

DirectoryRepeatCache::DirectoryRepeatCache(std::string directory) : directory_(std::move(directory)) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot create the directory: {}", directory_, ec.message()));
}

namespace {

/// `.KEY.json.tmp-XXXXXX`: io::write_file_atomic's temporary name ("." + leaf + ".tmp-" and
/// mkstemp's six characters) for an entry KEY.json, KEY as repeat_key writes it.
bool is_entry_temp_name(const std::string& name) {
  constexpr std::size_t kKey = 16, kSuffix = 6;
  const std::string middle = ".json.tmp-";
  if (name.size() != 1 + kKey + middle.size() + kSuffix || name[0] != '.') return false;
  for (std::size_t i = 1; i <= kKey; ++i)
    if (!std::isxdigit(static_cast<unsigned char>(name[i])) || std::isupper(static_cast<unsigned char>(name[i])))
      return false;
  if (name.compare(1 + kKey, middle.size(), middle) != 0) return false;
  for (std::size_t i = name.size() - kSuffix; i < name.size(); ++i)
    if (!std::isalnum(static_cast<unsigned char>(name[i]))) return false;
  return true;
}

}  // namespace

int DirectoryRepeatCache::remove_stale_temp_files() {
  namespace fs = std::filesystem;
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(directory_, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code e;
    if (!it->is_regular_file(e) || !is_entry_temp_name(it->path().filename().string())) continue;
    if (fs::remove(it->path(), e)) ++removed;
  }
  return removed;
}

void DirectoryRepeatCache::add_fallback(std::string directory) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec))
    throw std::invalid_argument(fmt::format("{}: not a folder of finished simulations", directory));
  fallbacks_.push_back(std::move(directory));
}

std::optional<RepeatResult> DirectoryRepeatCache::find(const std::string& key) {
  const std::string leaf = key + ".json";
  const auto read = [&](const std::string& dir) -> std::optional<std::pair<std::string, RepeatResult>> {
    const std::filesystem::path file = std::filesystem::path(dir) / leaf;
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return std::nullopt;
    try {
      std::string text = io::read_file(file.string());
      RepeatResult r = repeat_from_json(text);
      return std::make_pair(std::move(text), std::move(r));
    } catch (const std::exception&) {
      return std::nullopt;  // damaged or foreign entry: simulate again and overwrite it
    }
  };
  auto found = read(directory_);
  for (std::size_t i = 0; !found && i < fallbacks_.size(); ++i)
    if ((found = read(fallbacks_[i]))) try {
        io::write_file_atomic((std::filesystem::path(directory_) / leaf).string(), found->first);
        const std::lock_guard<std::mutex> lock(mutex_);
        failed_copies_.erase(key);  // copied at a later ask: here now
      } catch (const std::exception& e) {
        // The copy only spares a later run the fallback: the repeat is found, and stays there.
        const std::lock_guard<std::mutex> lock(mutex_);
        if (failed_copy_reason_.empty()) failed_copy_reason_ = e.what();
        failed_copies_.insert(key);
      }
  if (!found) return std::nullopt;
  const std::lock_guard<std::mutex> lock(mutex_);
  ++hits_;
  count_once(key, found->second.wall_time);
  return std::move(found->second);
}

void DirectoryRepeatCache::store(const std::string& key, const RepeatResult& result) {
  const std::filesystem::path file = std::filesystem::path(directory_) / (key + ".json");
  io::write_file_atomic(file.string(), repeat_to_json(result));
  const std::lock_guard<std::mutex> lock(mutex_);
  count_once(key, result.wall_time);
}

void DirectoryRepeatCache::count_once(const std::string& key, double wall_time) {
  if (seen_.insert(key).second && std::isfinite(wall_time) && wall_time > 0)
    seen_nanoseconds_ += std::llround(wall_time * 1e9);
}

int DirectoryRepeatCache::failed_copies() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(failed_copies_.size());
}

std::string DirectoryRepeatCache::failed_copy_reason() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return failed_copy_reason_;
}

double DirectoryRepeatCache::distinct_seconds() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<double>(seen_nanoseconds_) * 1e-9;
}

}  // namespace demcal::calib
