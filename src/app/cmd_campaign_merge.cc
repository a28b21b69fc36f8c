// pmvs campaign-merge DIR... --out DIR: one campaign folder from the folders of its shards.
#include <string>
#include <vector>

#include "app/command.h"
#include "campaign/campaign_runner.h"

namespace pmvs::app {

int PrintCampaignOutcome(const campaign::CampaignOutcome& o, const char* who);  // cmd_campaign.cc

CommandAction AddCampaignMergeCommand(CLI::App& app) {
  struct Args {
    std::vector<std::string> dirs;
    std::string out;
    bool no_plot = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand("campaign-merge", "Merge the shard folders of one campaign");
  c->add_option("dirs", a->dirs, "campaign folders (pmvs campaign --shard i/N --out DIR)")->required();
  c->add_option("--out", a->out, "merged folder")->required();
  c->add_flag("--no-plot", a->no_plot, "do not write the plots");
  return [a] {
    return PrintCampaignOutcome(campaign::MergeCampaigns(a->dirs, a->out, !a->no_plot),
                                "pmvs campaign-merge");
  };
}

}  // namespace pmvs::app
