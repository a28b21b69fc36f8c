// The pmvs subcommands: one line each, PMVS_COMMAND(factory), defined in the named file.
PMVS_COMMAND(AddMomentsCommand)  // cmd_moments.cc
PMVS_COMMAND(AddRunCommand)      // cmd_run.cc
PMVS_COMMAND(AddRenderCommand)   // cmd_render.cc
PMVS_COMMAND(AddReportCommand)   // cmd_report.cc
PMVS_COMMAND(AddCampaignCommand)       // cmd_campaign.cc
PMVS_COMMAND(AddCampaignMergeCommand)  // cmd_campaign_merge.cc
PMVS_COMMAND(AddFingerprintCommand)     // cmd_fingerprint.cc
PMVS_COMMAND(AddLawsCommand)            // cmd_laws.cc
