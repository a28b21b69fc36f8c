// pmvs campaign CAMPAIGN.yaml --out DIR [--jobs N] [--shard i/N] [--resume] [--set key=value]:
// many servo runs from sampled initial poses (scenarios/campaigns/README.md, docs/campaigns.md).
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "app/command.h"
#include "campaign/campaign_config.h"
#include "campaign/campaign_plan.h"
#include "campaign/campaign_runner.h"
#include "core/error.h"

namespace pmvs::app {
namespace {

struct CampaignArgs {
  std::string file, out, shard = "0/1";
  std::vector<std::string> sets;
  int jobs = 0;
  bool jobs_given = false;  // else the number of CPUs
  bool resume = false, no_plot = false, quiet = false;
};

}  // namespace

// The outcome's summary on stdout, its warnings on stderr (also used by campaign-merge).
int PrintCampaignOutcome(const campaign::CampaignOutcome& o, const char* who) {
  std::printf("%s\n", o.summary.c_str());
  for (const std::string& w : o.warnings) std::fprintf(stderr, "%s: %s\n", who, w.c_str());
  return o.exit_code;
}

namespace {

int Campaign(const CampaignArgs& a) {
  campaign::CampaignOptions opt;
  opt.shard = campaign::ParseShard(a.shard);  // before anything else: a bad shard is exit 2
  const campaign::CampaignConfig c = campaign::LoadCampaign(a.file, a.sets);
  opt.out_dir = a.out;
  if (a.jobs_given && a.jobs < 1) {
    throw InputError("--jobs " + std::to_string(a.jobs) + ": must be at least 1");
  }
  opt.jobs = a.jobs_given ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.resume = a.resume;
  opt.plot = !a.no_plot;
  if (!a.quiet) {
    opt.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  }
  return PrintCampaignOutcome(campaign::RunCampaign(c, opt), "pmvs campaign");
}

}  // namespace

CommandAction AddCampaignCommand(CLI::App& app) {
  auto a = std::make_shared<CampaignArgs>();
  CLI::App* c = app.add_subcommand("campaign", "Run a campaign: many servo runs from sampled poses");
  c->add_option("campaign", a->file, "campaign YAML (scenarios/campaigns/README.md)")->required();
  c->add_option("--out", a->out, "output folder: results.csv, summary.json, plots, runs/")->required();
  c->add_option("--jobs,-j", a->jobs, "worker processes (default: the number of CPUs)")
      ->each([a](const std::string&) { a->jobs_given = true; });
  c->add_option("--shard", a->shard, "run only the runs with run_id % N == i (default 0/1)");
  c->add_flag("--resume", a->resume, "continue the campaign in --out, skipping finished runs");
  c->add_option("--set", a->sets, "override a campaign key: key.path=value (repeatable)");
  c->add_flag("--no-plot", a->no_plot, "do not write the plots (scripts/campaign_plot.py)");
  c->add_flag("--quiet", a->quiet, "no progress output");
  return [a] { return Campaign(*a); };
}

}  // namespace pmvs::app
