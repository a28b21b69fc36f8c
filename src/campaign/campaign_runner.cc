#include "campaign/campaign_runner.h"

#include <cstdarg>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "campaign/campaign_internal.h"
#include "control/law_variants.h"
#include "control/servo_law.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/output_lock.h"
#include "io/summary_json.h"
#include "scenario/scenario.h"

namespace pmvs::campaign {

std::string Format(const char* fmt, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return buf;
}

void Say(const CampaignOptions& opt, const std::string& line) {
  if (opt.progress) opt.progress(line);
}

std::string ShardText(const Shard& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

namespace {

namespace fs = std::filesystem;

void CheckLaws(const CampaignConfig& c) {
  std::vector<std::string> names = ServoLawNames();  // runtime laws too (servo_law.h)
  for (const LawVariant& v : LawVariants()) {           // and the law variants ("pgm_fixed")
    if (v.name != v.law) names.push_back(v.name);
  }
  std::string known;
  for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
  for (std::size_t i = 0; i < c.laws.size(); ++i) {
    bool found = false;
    for (const std::string& name : names) found = found || name == c.laws[i];
    if (!found) {
      throw InputError(c.source + ": laws[" + std::to_string(i) + "]: unknown law \"" + c.laws[i] +
                       "\" (registered laws and law variants, pmvs laws: " + known + "); nothing was run");
    }
  }
}

// Every law x variant scenario must load (a bad override fails now, not in every worker).
void CheckScenarios(const CampaignConfig& c, const std::vector<RunSpec>& runs) {
  std::set<std::pair<int, int>> seen;
  for (const RunSpec& r : runs) {
    if (!seen.insert({r.law, r.variant}).second) continue;
    try {
      LoadScenario(c.base_path, RunSets(c, r));
    } catch (const InputError& e) {
      throw InputError(c.source + ": law " + c.laws[r.law] + ", variant " +
                       c.variants[r.variant].name + ": " + e.what());
    }
  }
}

// Step 1: everything that can be wrong in the campaign or the options is found now.
Plan CheckCampaign(const CampaignConfig& c, const CampaignOptions& opt) {
  CheckLaws(c);
  Plan p;
  p.all = PlanRuns(c);
  CheckScenarios(c, p.all);
  if (opt.out_dir.empty()) throw InputError("--out: a campaign needs an output folder");
  if (opt.jobs < 1) throw InputError("--jobs must be at least 1");
  if (opt.run_here && opt.jobs != 1) {
    throw InputError("--jobs " + std::to_string(opt.jobs) +
                     ": runs made in this process go one at a time (jobs 1)");
  }
  p.dir = opt.out_dir;
  CheckWritableDir(p.dir);
  RefuseFolderLinks(p.dir);
  p.results = p.dir + "/results.csv";
  p.meta = p.dir + "/campaign.json";
  for (const RunSpec& r : p.all) {
    if (opt.shard.Contains(r.run_id)) p.mine.push_back(r);
  }
  return p;
}

// Step 2: campaign.json and results.csv, new or resumed. A resumed folder must hold the same
// campaign and shard; its rows are kept once each (a torn last row is dropped).
void PrepareFolder(const CampaignConfig& c, const CampaignOptions& opt, Plan* p) {
  const nlohmann::json desc = {{"config", ToJson(c)},         {"shard", ShardText(opt.shard)},
                               {"total_runs", p->all.size()}, {"shard_runs", p->mine.size()},
                               {"source", c.source},          {"sets", c.sets}};
  bool torn = false;
  std::vector<ResultRow> done;
  if (fs::exists(p->meta) || fs::exists(p->results)) {
    if (!opt.resume) {
      throw InputError(p->dir +
                       ": already holds a campaign (campaign.json, results.csv); use "
                       "--resume to continue it, or another --out");
    }
    if (!fs::exists(p->meta)) {
      throw InputError(p->meta + ": missing, so " + p->results +
                       " cannot be shown to belong to this campaign; --resume continues only a "
                       "folder whose campaign.json it finds (use another --out)");
    }
    {
      const nlohmann::json old = ReadJson(p->meta);
      if (old.value("config", nlohmann::json()) != desc["config"] ||
          old.value("shard", std::string()) != desc["shard"]) {
        throw InputError(p->meta +
                         ": --resume with a different campaign or shard than the one "
                         "this folder holds");
      }
    }
    done = ReadResults(p->results, &torn);
  }
  std::map<int, const ResultRow*> done_ids;
  for (std::size_t i = 0; i < done.size(); ++i) {
    const ResultRow& r = done[i];
    const std::string row = p->results + ": line " + std::to_string(i + 2) + ": run " +
                            std::to_string(r.run_id);
    const auto spec = std::find_if(p->all.begin(), p->all.end(),
                                   [&](const RunSpec& s) { return s.run_id == r.run_id; });
    if (spec == p->all.end()) {
      throw InputError(row + " is not a run of this campaign (run ids 0 to " +
                       std::to_string(p->all.size() - 1) + ")");
    }
    if (!opt.shard.Contains(r.run_id)) throw InputError(row + " is not in this shard");
    // The plan's own row for that id, to the printed precision: id, seed, shell, pose, law,
    // variant, dT, dR and their norms (the first 14 cells).
    ResultRow planned = RowFor(c, *spec);
    FormatRow(&planned);
    if (!std::equal(planned.cells.begin(), planned.cells.begin() + 14, r.cells.begin())) {
      throw InputError(row + " has another law, variant or pose than this campaign's run " +
                       std::to_string(r.run_id) + " (a row of another campaign?)");
    }
    const auto [seen, first] = done_ids.emplace(r.run_id, &r);
    if (!first && seen->second->cells != r.cells) {
      throw InputError(row + " is there twice, with different results");
    }
  }
  // A row is kept only with its run's complete summary.json that records the same outcome; the
  // other runs run again (docs/campaigns.md).
  std::set<int> again;
  for (const auto& [id, r] : done_ids) {
    const auto spec = std::find_if(p->all.begin(), p->all.end(),
                                   [&](const RunSpec& s) { return s.run_id == id; });
    const std::string why = RowDisagreement(c, p->dir, *spec, *r);
    if (why.empty()) {
      p->kept.push_back(*r);
    } else {
      again.insert(id);
      Say(opt, "pmvs campaign: run " + std::to_string(id) + " runs again: " + why);
    }
  }
  WriteJsonAtomic(p->meta, desc);
  WriteResults(p->results, p->kept);  // header, drops a torn or repeated row
  if (torn) Say(opt, "pmvs campaign: dropped a torn last row of " + p->results);
  for (const RunSpec& r : p->mine) {
    if (!done_ids.count(r.run_id) || again.count(r.run_id)) p->pending.push_back(r);
  }
  Say(opt, Format("pmvs campaign %s: shard %s, %zu runs, %zu done, %zu to run with %d jobs",
                  c.name.c_str(), ShardText(opt.shard).c_str(), p->mine.size(), p->kept.size(),
                  p->pending.size(), opt.jobs));
}

// Step 4: the folder's results and plots, and the lines the caller shows.
CampaignOutcome Finish(const CampaignConfig& c, const CampaignOptions& opt, const Plan& p,
                       const PoolResult& pool) {
  CampaignOutcome out;
  out.warnings = FinishFolder(c, p.dir, p.kept, static_cast<int>(p.mine.size()),
                              opt.plot && !pool.interrupted);
  int ok = 0;
  for (const auto& r : p.kept) ok += r.success;
  out.summary = Format(
      "%s: shard %s, %zu of %zu runs done (%d now, %.1f s wall, %d jobs), "
      "%d successes -> %s/summary.json",
      c.name.c_str(), ShardText(opt.shard).c_str(), p.kept.size(), p.mine.size(), pool.finished,
      pool.wall_s, opt.jobs, ok, p.dir.c_str());
  if (pool.interrupted) {
    out.warnings.push_back("interrupted; --resume continues it");
    out.exit_code = 1;
  } else if (pool.crashed) {
    out.warnings.push_back(std::to_string(pool.crashed) +
                           " runs crashed (status \"crashed\"; see runs/*/run.log)");
    out.exit_code = 1;
  }
  return out;
}

}  // namespace

CampaignOutcome RunCampaign(const CampaignConfig& c, const CampaignOptions& opt) {
  Plan plan = CheckCampaign(c, opt);
  // One process per folder (io/output_lock.h); the workers lock their own runs/*.
  const OutputLock lock(plan.dir);
  PrepareFolder(c, opt, &plan);
  const PoolResult pool = RunWorkers(c, opt, &plan);
  return Finish(c, opt, plan, pool);
}

}  // namespace pmvs::campaign
