// MergeCampaigns, and the folder helpers it shares with RunCampaign (campaign_internal.h).
#include <filesystem>
#include <fstream>
#include <map>

#include "campaign/campaign_internal.h"
#include "campaign/campaign_runner.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/output_lock.h"
#include "io/python_script.h"
#include "io/summary_json.h"

namespace pmvs::campaign {

namespace fs = std::filesystem;

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": malformed JSON: " + e.what());
  }
}

std::string WritePlots(const std::string& dir) {
  const ScriptResult r = RunPythonScript("campaign_plot.py", {dir}, dir);
  if (r.ok) return "";
  return "warning: the campaign plots were not written (" + r.command + ": " + r.error + ")";
}

void RefuseFolderLinks(const std::string& dir) {
  for (const char* name : {"campaign.json", "results.csv", "summary.json", "runs",
                           "success_vs_displacement.png"}) {
    RefuseLink(dir + "/" + name);
  }
}

std::vector<std::string> FinishFolder(const CampaignConfig& c, const std::string& dir,
                                      const std::vector<ResultRow>& rows, int expected, bool plot) {
  WriteResults(dir + "/results.csv", rows);
  WriteJsonAtomic(dir + "/summary.json", Summarize(c, rows, expected));
  std::vector<std::string> warnings;
  if (plot) {
    const std::string w = WritePlots(dir);
    if (!w.empty()) warnings.push_back(w);
  }
  return warnings;
}

CampaignOutcome MergeCampaigns(const std::vector<std::string>& dirs, const std::string& out_dir,
                               bool plot) {
  if (dirs.empty()) throw InputError("campaign-merge: no folders to merge");
  nlohmann::json config;
  int total = 0;
  std::map<int, ResultRow> rows;
  nlohmann::json from = nlohmann::json::array();
  for (const std::string& d : dirs) {
    const nlohmann::json meta = ReadJson(d + "/campaign.json");
    if (config.is_null()) {
      config = meta.at("config");
      total = meta.at("total_runs").get<int>();
    } else if (meta.at("config") != config) {
      throw InputError(d + "/campaign.json: a different campaign than " + dirs[0]);
    }
    from.push_back(
        {{"dir", fs::absolute(d).string()}, {"shard", meta.value("shard", nlohmann::json())}});
    const std::string path = d + "/results.csv";
    if (!fs::exists(path)) throw InputError(path + ": no results");
    for (const ResultRow& r : ReadResults(path)) {
      auto [it, inserted] = rows.emplace(r.run_id, r);
      if (!inserted && it->second.cells != r.cells) {
        throw InputError(path + ": run " + std::to_string(r.run_id) +
                         " disagrees with the same run in another folder");
      }
    }
  }
  const CampaignConfig c = FromJson(config);
  CheckWritableDir(out_dir);
  RefuseFolderLinks(out_dir);
  const OutputLock lock(out_dir);
  std::vector<ResultRow> all;
  for (auto& [id, r] : rows) all.push_back(r);
  WriteJsonAtomic(out_dir + "/campaign.json", {{"config", config},
                                               {"shard", nullptr},
                                               {"total_runs", total},
                                               {"shard_runs", total},
                                               {"merged_from", from}});
  CampaignOutcome out;
  out.warnings = FinishFolder(c, out_dir, all, total, plot);
  out.summary = c.name + ": merged " + std::to_string(dirs.size()) + " folders, " +
                std::to_string(all.size()) + " of " + std::to_string(total) + " runs -> " +
                out_dir + "/summary.json";
  if (static_cast<int>(all.size()) != total) {
    out.warnings.push_back("warning: " + std::to_string(total - static_cast<int>(all.size())) +
                           " runs missing");
  }
  return out;
}

}  // namespace pmvs::campaign
