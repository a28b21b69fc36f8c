// What the campaign's files share (campaign_runner.cc: the steps of RunCampaign;
// campaign_workers.cc: the worker processes; campaign_merge.cc: merging and the folder's files).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign/campaign_config.h"
#include "campaign/campaign_plan.h"
#include "campaign/campaign_results.h"
#include "campaign/campaign_runner.h"

namespace pmvs::campaign {

// printf into a string (messages; at most 1023 characters).
std::string Format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
// Sends a progress line to opt.progress, if any.
void Say(const CampaignOptions& opt, const std::string& line);
std::string ShardText(const Shard& s);  // "i/N"

// Throws InputError naming the file when it cannot be read or is not JSON.
nlohmann::json ReadJson(const std::string& path);

// The shard's runs and the folder's state, known before the first run.
struct Plan {
  std::string dir, results, meta;
  std::vector<RunSpec> all, mine, pending;
  std::vector<ResultRow> kept;  // results already in the folder (--resume), then the new ones
};

struct PoolResult {
  int finished = 0, crashed = 0;
  bool interrupted = false;
  double wall_s = 0;
};

// The row of run r before it runs: its id, law, variant and pose (the first 14 cells).
ResultRow RowFor(const CampaignConfig& c, const RunSpec& r);

// "runs/NNNNNN": the folder of run `id`, relative to the campaign folder.
std::string RunDirName(int id);
// Fills row's outcome (status to stop_rule, the failure cause, tracking) from run_dir's
// summary.json. False when there is none or it is incomplete (not JSON, a field missing).
bool ReadOutcome(const std::string& run_dir, ResultRow* row);
// Why --resume cannot keep results.csv's row of run r in the campaign folder dir: "" when
// runs/NNNNNN/summary.json is complete and records the row's outcome (and, for a row with a
// free-camera re-run, free_camera/summary.json its status). A crashed row is never kept: its run
// left no summary then, and if one is there now the row is false (docs/campaigns.md).
std::string RowDisagreement(const CampaignConfig& c, const std::string& dir, const RunSpec& r,
                            const ResultRow& row);

// Runs plan->pending with at most opt.jobs workers at a time, appending each finished run's row to
// results.csv and to plan->kept, until all are done or a SIGINT or SIGTERM arrives (then the
// running workers are told to stop and no new one starts). The SIGINT and SIGTERM handlers it
// installs stay, as a run's do: a second SIGINT (Ctrl-C twice) while the folder's files are
// written, or before the process exits, only raises the flag again (the Python module puts its
// own handler back: python/py_common.h).
PoolResult RunWorkers(const CampaignConfig& c, const CampaignOptions& opt, Plan* plan);

// Throws InputError naming the first of the campaign folder's files (campaign.json, results.csv,
// summary.json, runs/, the plot) that is a symbolic link: nothing is written through a link
// (io/atomic_file.h).
void RefuseFolderLinks(const std::string& dir);

// results.csv (sorted), summary.json and, when plot is set, the plots. Returns the warnings.
std::vector<std::string> FinishFolder(const CampaignConfig& c, const std::string& dir,
                                      const std::vector<ResultRow>& rows, int expected, bool plot);

}  // namespace pmvs::campaign
