// Running a campaign with N worker processes, and merging the folders of its shards.
// One servo run per process (MuJoCo's control callback and the GL backend are per process), so
// every run is a fork + exec of this binary's own `pmvs run`, with LP_NUM_THREADS=1 (one llvmpipe
// thread per worker). The parent alone writes DIR/results.csv: one append per whole row, then a
// sorted rewrite (write-then-rename) at the end, so a killed campaign leaves no torn row behind
// (and --resume drops one if a crash ever did).
#pragma once
#include <string>
#include <vector>

#include "campaign/campaign_config.h"
#include "campaign/campaign_plan.h"

namespace pmvs::campaign {

struct CampaignOptions {
  std::string out_dir;
  int jobs = 1;
  Shard shard;
  bool resume = false;
  bool plot = true;
  bool progress = true;
};

// Checks everything before the first run (laws registered, every law x variant scenario valid,
// the folder fit for a new or resumed campaign) and throws InputError otherwise; then runs the
// missing runs. Returns 0 when every run of the shard has a result and none crashed, 1 otherwise
// (interrupted, or a worker crashed).
int RunCampaign(const CampaignConfig& c, const CampaignOptions& opt);

// Unions the results of campaign folders (shards of one campaign) into out_dir: results.csv,
// summary.json, campaign.json and the plots. Throws InputError when the folders belong to
// different campaigns or disagree about a run.
int MergeCampaigns(const std::vector<std::string>& dirs, const std::string& out_dir, bool plot);

// scripts/campaign_plot.py DIR (matplotlib): false, with a warning, when it could not run.
bool WritePlots(const std::string& dir);

}  // namespace pmvs::campaign
