// The wall time of every run of a campaign into one folder. A campaign of hours is run in parts
// (killed and resumed, a preset at a time); its last run's wall time is then minutes, the store
// answering what the earlier runs simulated. DIR/runs.json lists each run's start and wall time,
// rewritten as the run goes, so a killed run counts up to the last rewrite.
#pragma once

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "demcal/calib/campaign.hpp"

namespace demcal::calib::campaign_run {

/// The runs as runs.json and results.json write them: [{started, wall_time, jobs, preset, finished}].
nlohmann::ordered_json runs_json(const std::vector<CampaignRun>& runs);

class RunLedger {
 public:
  /// The ledger's file inside the output folder.
  static constexpr const char* kFileName = "runs.json";

  /// Takes the earlier runs from DIR/runs.json when `resume` (none when the file is missing, is
  /// not a ledger or names another campaign: a ledger only counts this campaign's runs), adds this
  /// run, started now, and rewrites the file every `interval` s from a thread of its own until
  /// finish() or destruction, whatever the stages are doing (one simulation may take an hour).
  /// `start`: when the run started (its wall times count from it).
  RunLedger(std::filesystem::path out_dir, const std::string& campaign, bool resume, int jobs,
            const std::string& preset, std::chrono::steady_clock::time_point start, double interval);
  /// Stops the rewrites; a run that did not finish (an error ends it) is written once more.
  ~RunLedger();
  RunLedger(const RunLedger&) = delete;
  RunLedger& operator=(const RunLedger&) = delete;

  /// Rewrites the file now (a stage ended).
  void write_now();
  /// This run is finished, after `wall_time` s: rewritten so, and no more after. Call it once every
  /// output is on disk, so that a ledger saying "finished" means the folder is complete.
  void finish(double wall_time);
  /// runs() as finish(wall_time) will write them, for the outputs written before it.
  std::vector<CampaignRun> runs_when_finished(double wall_time) const;

  /// Every run, earlier ones first, this one last (its wall time as of now).
  std::vector<CampaignRun> runs() const;
  /// What the first write that failed failed on ("" = none failed). A failed write is tried
  /// again at the next; the ledger is a record, not a result, so the run goes on.
  std::string write_error() const;

 private:
  double elapsed() const;                 ///< s since start_
  void write_locked(double wall_time);    ///< this run's wall time so far; caller holds mutex_
  std::filesystem::path file_;
  std::string campaign_;
  std::chrono::steady_clock::time_point start_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::vector<CampaignRun> runs_;
  std::string write_error_;
  std::thread heartbeat_;
};

}  // namespace demcal::calib::campaign_run
