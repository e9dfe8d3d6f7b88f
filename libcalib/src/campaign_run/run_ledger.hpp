// The wall time of every run of a campaign into one folder. A campaign of hours is run in parts
// (killed and resumed, a preset at a time); its last run's wall time is then minutes, the store
// answering what the earlier runs simulated. DIR/runs.json lists each run's start and wall time,
// rewritten as the run goes, so a killed run counts up to the last rewrite.
#pragma once

#include <filesystem>
#include <mutex>
#include <vector>

#include "demcal/calib/campaign.hpp"

namespace demcal::calib::campaign_run {

class RunLedger {
 public:
  /// The ledger's file inside the output folder.
  static constexpr const char* kFileName = "runs.json";

  /// Takes the earlier runs from DIR/runs.json when `resume` (none when the file is missing, is
  /// not a ledger or names another campaign: a ledger only counts this campaign's runs), then
  /// adds this run, started now. Writes nothing yet.
  RunLedger(std::filesystem::path out_dir, const std::string& campaign, bool resume, int jobs,
            const std::string& preset);

  /// This run's wall time so far. Rewrites runs.json (atomically) when `finished` or when at
  /// least `interval` s have passed since the last rewrite; a write that fails is left for the
  /// next one (the ledger is a record, not a result).
  void update(double wall_time, bool finished, double interval = 30.0);

  /// Every run, earlier ones first, this one last.
  std::vector<CampaignRun> runs() const;

 private:
  void write();
  std::filesystem::path file_;
  std::string campaign_;
  mutable std::mutex mutex_;
  std::vector<CampaignRun> runs_;
  double written_at_ = -1.0;  ///< this run's wall time at the last rewrite; < 0 = never written
};

}  // namespace demcal::calib::campaign_run
