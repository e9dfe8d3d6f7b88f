// RunLedger: DIR/runs.json, every run of a campaign into one folder with its wall time.
#include "run_ledger.hpp"

#include <ctime>

#include <fmt/format.h>

#include "demcal/io/atomic_file.hpp"

namespace demcal::calib::campaign_run {

namespace {

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                     tm.tm_hour, tm.tm_min, tm.tm_sec);
}

/// The runs of an earlier ledger of `campaign`; none when it is unreadable or another campaign's.
std::vector<CampaignRun> read_runs(const std::filesystem::path& file, const std::string& campaign) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return {};
  std::vector<CampaignRun> runs;
  try {
    const nlohmann::json j = nlohmann::json::parse(io::read_file(file.string()));
    if (j.at("campaign").get<std::string>() != campaign) return {};
    for (const auto& r : j.at("runs")) {
      CampaignRun run;
      run.started = r.at("started").get<std::string>();
      run.wall_time = r.at("wall_time").get<double>();
      run.jobs = r.at("jobs").get<int>();
      run.preset = r.at("preset").get<std::string>();
      run.finished = r.at("finished").get<bool>();
      runs.push_back(std::move(run));
    }
  } catch (const std::exception&) {
    return {};  // not a ledger (a user's file, another version's): this run starts a new one
  }
  return runs;
}

}  // namespace

nlohmann::ordered_json runs_json(const std::vector<CampaignRun>& runs) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const CampaignRun& r : runs)
    a.push_back({{"started", r.started}, {"wall_time", r.wall_time}, {"jobs", r.jobs}, {"preset", r.preset},
                 {"finished", r.finished}});
  return a;
}

RunLedger::RunLedger(std::filesystem::path out_dir, const std::string& campaign, bool resume, int jobs,
                     const std::string& preset, std::chrono::steady_clock::time_point start, double interval)
    : file_(std::move(out_dir) / kFileName), campaign_(campaign), start_(start) {
  if (resume) runs_ = read_runs(file_, campaign_);
  CampaignRun now;
  now.started = utc_now();
  now.jobs = jobs;
  now.preset = preset;
  runs_.push_back(std::move(now));
  const auto period = std::chrono::duration<double>(interval);
  heartbeat_ = std::thread([this, period] {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, period, [this] { return stop_; })) write_locked(elapsed());
  });
}

RunLedger::~RunLedger() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const bool unfinished = !stop_;
    stop_ = true;
    if (unfinished) write_locked(elapsed());
  }
  wake_.notify_all();
  heartbeat_.join();
}

void RunLedger::write_now() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!stop_) write_locked(elapsed());
}

void RunLedger::finish(double wall_time) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) return;
    runs_.back().finished = true;
    write_locked(wall_time);  // the run's own figure, to the digit (results.json's wall_time)
    stop_ = true;
  }
  wake_.notify_all();
}

std::vector<CampaignRun> RunLedger::runs_when_finished(double wall_time) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<CampaignRun> r = runs_;
  r.back().finished = true;
  r.back().wall_time = wall_time;
  return r;
}

std::vector<CampaignRun> RunLedger::runs() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<CampaignRun> r = runs_;
  if (!stop_) r.back().wall_time = elapsed();
  return r;
}

std::string RunLedger::write_error() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return write_error_;
}

double RunLedger::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void RunLedger::write_locked(double wall_time) {
  runs_.back().wall_time = wall_time;
  nlohmann::ordered_json j;
  j["campaign"] = campaign_;
  j["runs"] = runs_json(runs_);
  try {
    io::write_file_atomic(file_.string(), j.dump(1) + "\n");
  } catch (const std::exception& e) {
    if (write_error_.empty()) write_error_ = e.what();  // tried again at the next write
  }
}

}  // namespace demcal::calib::campaign_run
