// Finished simulations kept on disk, so that long work never loses what it finished.
//
// A calibration campaign runs hundreds of simulations. Each repeat of a virtual test is a pure
// function of (deck, test spec, seed): the engine is deterministic on one thread. So a repeat is
// stored under a key made from exactly those inputs, and a run that finds the key does not
// simulate again; killing a campaign and running it again gives the same results as an
// uninterrupted run.
//
//   auto cache = std::make_shared<calib::DirectoryRepeatCache>("out/simulations");
//   calib::TestOptions options;
//   options.cache = cache;
//   calib::run_virtual_test(deck, spec, options);   // the second call simulates nothing
//   calib::run_virtual_test(deck, spec, options);
//
// Stored values round-trip exactly (shortest decimal text that reads back the same double).
#pragma once

#include <mutex>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "demcal/calib/virtual_test.hpp"

namespace demcal::calib {

/// Storage of finished repeats by key. Implementations must be safe to call from several threads.
class RepeatCache {
 public:
  virtual ~RepeatCache() = default;
  /// The stored repeat, or nullopt.
  virtual std::optional<RepeatResult> find(const std::string& key) = 0;
  /// Store a finished repeat (successful or failed: a failure is as deterministic as a success).
  virtual void store(const std::string& key, const RepeatResult& result) = 0;
  /// Number of find() calls answered from storage since construction.
  int hits() const { return hits_; }

 protected:
  int hits_ = 0;
};

/// The key of one repeat: a 64-bit FNV-1a hash (16 hex digits) of the deck as normalised XML, the
/// spec (kind, particle or blend, surface, set-up values) and the seed, with a format version so
/// that a change of engine or rig invalidates old entries.
std::string repeat_key(const io::Deck& deck, const TestSpec& spec, unsigned long seed);

/// The key of one repeat on an engine (TestOptions::engine, mpi_ranks). "bundled" gives exactly
/// repeat_key(deck, spec, seed), so stores written before there was a second engine still answer;
/// any other engine hashes the same text plus the engine's name and the MPI ranks, so a LIGGGHTS
/// repeat is never answered by a bundled one, nor a 2-rank run by a 1-rank one (the domain
/// decomposition changes the order of force sums, hence the rounding and any chaotic outcome).
/// The executable is not part of the key: the same engine at another path is the same engine.
std::string repeat_key(const io::Deck& deck, const TestSpec& spec, unsigned long seed,
                       const std::string& engine, int mpi_ranks);

/// The deck as far as a test's scene can feel it: the materials of the tested particle type (or
/// the blend's), of the surface and of its board's pieces, every equipment material (a ramp, a
/// funnel, a plate the rigs may choose), the particle types of those materials, and the
/// interactions and model pair rows among them; physics and simulation settings whole; no
/// geometry, particles, factories or name, which every rig replaces with its own. A superset of
/// what a rig uses: nothing outside it enters the scene (the time step comes from the particle
/// types in the scene too), so its results do not depend on it.
io::Deck deck_in_play(const io::Deck& deck, const TestSpec& spec);

/// The key a repeat is stored under: on the bundled engine, repeat_key's text with the deck
/// reduced to deck_in_play plus a marker, so that a stage that changes another pair (the chicken's
/// friction on the scallion) finds the peanut's piles of an earlier stage instead of running them
/// again; a LIGGGHTS repeat keeps repeat_key(deck, spec, seed, engine, ranks), since an exported
/// scene carries every material. run_virtual_tests looks a repeat up under this key, then under
/// RepeatKeys::earlier's (stores written before), and stores it under this key.
std::string scene_repeat_key(const io::Deck& deck, const TestSpec& spec, unsigned long seed,
                             const std::string& engine, int mpi_ranks);

/// scene_repeat_key and repeat_key for every seed of one case: the deck's text, the costly part of
/// a key, is written once (the earlier keys' only when asked for, as a store's fallback).
class RepeatKeys {
 public:
  /// `deck` must outlive this object.
  RepeatKeys(const io::Deck& deck, const TestSpec& spec, std::string engine, int mpi_ranks);
  std::string scene(unsigned long seed) const;  ///< scene_repeat_key(deck, spec, seed, engine, ranks)
  std::string whole(unsigned long seed) const;  ///< repeat_key(deck, spec, seed, engine, ranks)
  /// The keys stores written before scene() was this key hold the repeat under, in the order to
  /// look them up after it: the key of the deck reduced to its materials in play with its
  /// geometry, particles and name kept (written from 366dd50 to 8622b37), then whole(). None on
  /// LIGGGHTS, whose scene key is whole().
  std::vector<std::string> earlier(unsigned long seed) const;

 private:
  const io::Deck* deck_;
  TestSpec spec_;
  std::string engine_;
  int mpi_ranks_;
  std::string scene_deck_text_;
  bool tops_ = false;  // a symmetric top in the bundled scene (the key's rotation line)
  mutable std::string materials_deck_text_;
  mutable std::string whole_deck_text_;
};

/// One JSON file per repeat in a directory (created when missing), written atomically (temp file +
/// rename), so a kill at any moment leaves either the whole entry or none. An unreadable entry
/// (e.g. from another version) counts as missing and is simulated again.
class DirectoryRepeatCache : public RepeatCache {
 public:
  explicit DirectoryRepeatCache(std::string directory);
  std::optional<RepeatResult> find(const std::string& key) override;
  void store(const std::string& key, const RepeatResult& result) override;
  const std::string& directory() const { return directory_; }
  /// Also answer from `directory`, another run's store, read only: looked up after this store's
  /// own entries and the fallbacks added before it. An entry found there is copied here, so that
  /// this store alone answers the next time (a run that reused another's resumes without it).
  /// Call before the store is shared between threads. Throws std::invalid_argument when
  /// `directory` is not a folder.
  void add_fallback(std::string directory);
  /// Entries found in a fallback that could not be copied here (a full disk, say), each once and
  /// none that a later ask copied: still hits, but a run without that fallback would simulate
  /// them again. What the first failed copy failed on.
  int failed_copies() const;
  std::string failed_copy_reason() const;
  /// Removes what a write interrupted by a kill or Ctrl-C left in the directory: the temporary
  /// files of io::write_file_atomic for an entry, `.KEY.json.tmp-XXXXXX` (KEY 16 hex digits,
  /// XXXXXX mkstemp's six letters or digits), and nothing else: no other file, nothing in a
  /// subfolder. Returns how many were removed. Only for a caller that knows no other process
  /// writes here (a campaign run holds its folder's lock): another writer's file in flight has the
  /// same name.
  int remove_stale_temp_files();
  /// What the distinct repeats this store has answered or kept since construction cost to
  /// simulate, s: each repeat's own run time (RepeatResult::wall_time; a stored one's from when it
  /// ran), each key once however often it is asked for. A run that finds everything in the store
  /// reports what its simulations cost when they ran.
  double distinct_seconds() const;

 private:
  /// Counts a key's time the first time it is seen. Caller holds mutex_.
  void count_once(const std::string& key, double wall_time);
  std::string directory_;
  std::vector<std::string> fallbacks_;
  std::unordered_set<std::string> failed_copies_;
  std::string failed_copy_reason_;
  mutable std::mutex mutex_;
  std::unordered_set<std::string> seen_;
  /// Nanoseconds, an integer: the sum is the same in whatever order threads add to it.
  long long seen_nanoseconds_ = 0;
};

/// JSON text of a repeat and back (the cache's entry format); from_json throws std::runtime_error
/// on malformed text.
std::string repeat_to_json(const RepeatResult& r);
RepeatResult repeat_from_json(const std::string& text);

}  // namespace demcal::calib
