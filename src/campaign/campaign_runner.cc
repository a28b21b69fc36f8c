#include "campaign/campaign_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "campaign/campaign_results.h"
#include "control/servo_law.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/summary_json.h"
#include "scenario/scenario.h"

namespace pmvs::campaign {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

volatile sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

void InstallHandlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: waitpid returns EINTR so the parent notices at once
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

std::string SelfExe() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw SetupError("cannot find this executable (/proc/self/exe): " + ec.message());
  return p.string();
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": malformed JSON: " + e.what());
  }
}

std::string ShardText(const Shard& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

std::string RunDirName(int id) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "runs/%06d", id);
  return buf;
}

void CheckLaws(const CampaignConfig& c) {
  std::string known;
  for (const auto& info : ServoLawRegistry()) known += (known.empty() ? "" : ", ") + info.name;
  for (std::size_t i = 0; i < c.laws.size(); ++i) {
    bool found = false;
    for (const auto& info : ServoLawRegistry()) found = found || info.name == c.laws[i];
    if (!found) {
      throw InputError(c.source + ": laws[" + std::to_string(i) + "]: unknown law \"" + c.laws[i] +
                       "\" (registered: " + known + "); nothing was run");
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

ResultRow RowFor(const CampaignConfig& c, const RunSpec& r) {
  ResultRow row;
  row.run_id = r.run_id;
  row.seed = r.pose.seed;
  row.shell = r.pose.shell;
  row.pose = r.pose.index;
  row.law = c.laws[r.law];
  row.variant = c.variants[r.variant].name;
  for (int i = 0; i < 3; ++i) {
    row.dT[i] = r.pose.dT[i];
    row.dR[i] = r.pose.dR[i];
  }
  row.t_mag_mm = r.pose.dT.norm() * 1e3;
  row.r_mag_deg = r.pose.dR.norm();
  return row;
}

// Fills the outcome from the worker's summary.json; false when there is none.
bool ReadOutcome(const std::string& run_dir, ResultRow* row) {
  const std::string path = run_dir + "/summary.json";
  std::error_code ec;
  if (!fs::exists(path, ec)) return false;
  try {
    const nlohmann::json s = ReadJson(path);
    const auto num = [](const nlohmann::json& v) {
      return v.is_number() ? v.get<double>() : std::nan("");
    };
    row->status = s.at("status").get<std::string>();
    row->iterations = s.at("iterations").get<int>();
    row->final_t_mm = num(s.at("final_pose_error").at("translation_norm_mm"));
    row->final_r_deg = num(s.at("final_pose_error").at("rotation_norm_deg"));
    row->final_feature_error = num(s.at("final_feature_error_norm"));
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

struct Worker {
  RunSpec spec;
  std::string run_dir;
  Clock::time_point start;
};

pid_t Launch(const std::string& exe, const CampaignConfig& c, const RunSpec& r,
             const std::string& run_dir) {
  std::vector<std::string> args = {exe, "run", c.base_path, "--out", run_dir, "--no-frames",
                                   "--quiet"};
  for (const std::string& s : RunSets(c, r)) args.push_back("--set=" + s);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = run_dir + "/run.log";
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw SetupError(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    setenv("LP_NUM_THREADS", "1", 1);
    execv(argv[0], argv.data());
    std::fprintf(stderr, "exec %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  return pid;
}

void AppendRow(int fd, ResultRow* row) {
  const std::string line = FormatRow(row);
  // One write of the whole row (O_APPEND): a kill leaves the row or nothing.
  const ssize_t n = ::write(fd, line.data(), line.size());
  if (n != static_cast<ssize_t>(line.size())) {
    throw InputError(std::string("results.csv: cannot append a row: ") + std::strerror(errno));
  }
}

void FinishFolder(const CampaignConfig& c, const std::string& dir, const std::vector<ResultRow>& rows,
                  int expected, bool plot) {
  WriteResults(dir + "/results.csv", rows);
  WriteJsonAtomic(dir + "/summary.json", Summarize(c, rows, expected));
  if (plot) WritePlots(dir);
}

}  // namespace

bool WritePlots(const std::string& dir) {
  const std::string py = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = py + " \"" + std::string(PMVS_SOURCE_DIR) +
                          "/scripts/campaign_plot.py\" \"" + dir + "\"";
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "pmvs: warning: the campaign plots were not written (%s)\n", cmd.c_str());
    return false;
  }
  return true;
}

int RunCampaign(const CampaignConfig& c, const CampaignOptions& opt) {
  // ---- everything that can be wrong is found before the first run ----
  CheckLaws(c);
  const std::vector<RunSpec> all = PlanRuns(c);
  CheckScenarios(c, all);
  if (opt.out_dir.empty()) throw InputError("--out: a campaign needs an output folder");
  if (opt.jobs < 1) throw InputError("--jobs must be at least 1");
  const std::string dir = opt.out_dir;
  CheckWritableDir(dir);
  const std::string results = dir + "/results.csv", meta = dir + "/campaign.json";
  std::vector<RunSpec> mine;
  for (const RunSpec& r : all) {
    if (opt.shard.Contains(r.run_id)) mine.push_back(r);
  }
  nlohmann::json desc = {{"config", ToJson(c)},
                         {"shard", ShardText(opt.shard)},
                         {"total_runs", all.size()},
                         {"shard_runs", mine.size()},
                         {"source", c.source},
                         {"sets", c.sets}};
  bool torn = false;
  std::vector<ResultRow> done;
  if (fs::exists(meta) || fs::exists(results)) {
    if (!opt.resume) {
      throw InputError(dir + ": already holds a campaign (campaign.json, results.csv); use --resume "
                             "to continue it, or another --out");
    }
    if (fs::exists(meta)) {
      const nlohmann::json old = ReadJson(meta);
      if (old.value("config", nlohmann::json()) != desc["config"] ||
          old.value("shard", std::string()) != desc["shard"]) {
        throw InputError(dir + "/campaign.json: --resume with a different campaign or shard than "
                               "the one this folder holds");
      }
    }
    done = ReadResults(results, &torn);
  }
  std::set<int> done_ids;
  std::vector<ResultRow> kept;
  for (const ResultRow& r : done) {
    if (!opt.shard.Contains(r.run_id) || r.run_id >= static_cast<int>(all.size())) {
      throw InputError(results + ": run " + std::to_string(r.run_id) + " is not in this shard");
    }
    if (done_ids.insert(r.run_id).second) kept.push_back(r);
  }
  WriteJsonAtomic(meta, desc);
  WriteResults(results, kept);  // header, drops a torn or repeated row
  if (torn && opt.progress) std::fprintf(stderr, "pmvs campaign: dropped a torn last row of %s\n", results.c_str());

  std::vector<RunSpec> pending;
  for (const RunSpec& r : mine) {
    if (!done_ids.count(r.run_id)) pending.push_back(r);
  }
  if (opt.progress) {
    std::fprintf(stderr, "pmvs campaign %s: shard %s, %zu runs, %zu done, %zu to run with %d jobs\n",
                 c.name.c_str(), ShardText(opt.shard).c_str(), mine.size(), kept.size(),
                 pending.size(), opt.jobs);
  }

  // ---- the workers ----
  const std::string exe = SelfExe();
  const int fd = ::open(results.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) throw InputError(results + ": cannot open for appending: " + std::strerror(errno));
  g_stop = 0;
  InstallHandlers();
  std::map<pid_t, Worker> running;
  std::size_t next = 0;
  int crashed = 0, finished = 0;
  const auto t0 = Clock::now();
  while (true) {
    while (!g_stop && running.size() < static_cast<std::size_t>(opt.jobs) && next < pending.size()) {
      const RunSpec& r = pending[next++];
      const std::string run_dir = dir + "/" + RunDirName(r.run_id);
      fs::create_directories(run_dir);
      fs::remove(run_dir + "/summary.json");
      const pid_t pid = Launch(exe, c, r, run_dir);
      running[pid] = {r, run_dir, Clock::now()};
    }
    if (running.empty()) break;
    int wstatus = 0;
    const pid_t pid = waitpid(-1, &wstatus, 0);
    if (pid < 0) {
      if (errno == EINTR) {
        if (g_stop) {
          for (auto& [p, w] : running) kill(p, SIGTERM);
        }
        continue;
      }
      break;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    Worker w = it->second;
    running.erase(it);
    ResultRow row = RowFor(c, w.spec);
    row.wall_s = std::chrono::duration<double>(Clock::now() - w.start).count();
    if (!ReadOutcome(w.run_dir, &row)) {
      if (g_stop) continue;  // killed by the interrupt: run again on --resume
      row.status = "crashed";
      row.final_t_mm = row.final_r_deg = row.final_feature_error = std::nan("");
      ++crashed;
    }
    if (row.status == "interrupted") continue;
    row.success = IsSuccess(c.success, row.status, row.final_t_mm, row.final_r_deg);
    AppendRow(fd, &row);
    kept.push_back(row);
    ++finished;
    if (!c.keep_logs) fs::remove(w.run_dir + "/log.csv");
    if (opt.progress) {
      std::fprintf(stderr, "[%zu/%zu] run %d %s/%s shell %d: %s, %.3g mm, %.3g deg, %d it, %.1f s\n",
                   kept.size(), mine.size(), row.run_id, row.law.c_str(), row.variant.c_str(),
                   row.shell, row.status.c_str(), row.final_t_mm, row.final_r_deg, row.iterations,
                   row.wall_s);
    }
  }
  ::close(fd);
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  FinishFolder(c, dir, kept, static_cast<int>(mine.size()), opt.plot && !g_stop);
  int ok = 0;
  for (const auto& r : kept) ok += r.success;
  std::printf("%s: shard %s, %zu of %zu runs done (%d now, %.1f s wall, %d jobs), %d successes "
              "-> %s/summary.json\n",
              c.name.c_str(), ShardText(opt.shard).c_str(), kept.size(), mine.size(), finished,
              wall, opt.jobs, ok, dir.c_str());
  if (g_stop) {
    std::fprintf(stderr, "pmvs campaign: interrupted; --resume continues it\n");
    return 1;
  }
  if (crashed) {
    std::fprintf(stderr, "pmvs campaign: %d runs crashed (status \"crashed\"; see runs/*/run.log)\n",
                 crashed);
    return 1;
  }
  return 0;
}

int MergeCampaigns(const std::vector<std::string>& dirs, const std::string& out_dir, bool plot) {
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
    from.push_back({{"dir", fs::absolute(d).string()}, {"shard", meta.value("shard", nlohmann::json())}});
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
  std::vector<ResultRow> all;
  for (auto& [id, r] : rows) all.push_back(r);
  WriteJsonAtomic(out_dir + "/campaign.json", {{"config", config},
                                               {"shard", nullptr},
                                               {"total_runs", total},
                                               {"shard_runs", total},
                                               {"merged_from", from}});
  FinishFolder(c, out_dir, all, total, plot);
  std::printf("%s: merged %zu folders, %zu of %d runs -> %s/summary.json\n", c.name.c_str(),
              dirs.size(), all.size(), total, out_dir.c_str());
  if (static_cast<int>(all.size()) != total) {
    std::fprintf(stderr, "pmvs campaign-merge: warning: %d runs missing\n",
                 total - static_cast<int>(all.size()));
  }
  return 0;
}

}  // namespace pmvs::campaign
