// The worker processes of a campaign: one `pmvs run` per run, fork + exec of this binary (or of
// CampaignOptions::worker_exe); or, with CampaignOptions::run_here, the runs one at a time here.
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <deque>
#include <map>

#include "campaign/campaign_internal.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "loop/interrupt.h"

namespace pmvs::campaign {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string SelfExe() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw SetupError("cannot find this executable (/proc/self/exe): " + ec.message());
  return p.string();
}

}  // namespace

std::string RunDirName(int id) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "runs/%06d", id);
  return buf;
}

// Fills the outcome from the worker's summary.json; false when there is none, or it is not a
// complete summary (not JSON, or a field a row needs is missing).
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
    row->success = s.value("success", false);
    row->iterations = s.at("iterations").get<int>();
    row->final_t_mm = num(s.at("final_pose_error").at("translation_norm_mm"));
    row->final_r_deg = num(s.at("final_pose_error").at("rotation_norm_deg"));
    row->final_feature_error = num(s.at("final_feature_error_norm"));
    row->robot = s.value("robot_model", "");
    row->stop_rule = s.value("stop_rule", "");
    row->cause_inferred = s.contains("failure") ? s.at("failure").value("cause_inferred", "") : "";
    row->cause = row->cause_inferred;
    row->tracking_median =
        s.contains("twist_tracking") ? num(s.at("twist_tracking").at("median")) : std::nan("");
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

namespace {

struct Worker {
  RunSpec spec;
  std::string run_dir;
  Clock::time_point start;
};

pid_t Launch(const std::string& exe, const CampaignConfig& c, const RunSpec& r,
             const std::string& run_dir) {
  // --force: the run folder is the campaign's own, and what an earlier try left there goes.
  std::vector<std::string> args = {exe,         "run",     c.base_path, "--out", run_dir,
                                   "--no-frames", "--quiet", "--force"};
  for (const std::string& s : RunSets(c, r)) args.push_back("--set=" + s);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // Opened here, so that a link planted at run.log is refused (io/atomic_file.h).
  const int fd = OpenOutputFile(run_dir + "/run.log", 0, /*truncate=*/true, "run log");
  std::fflush(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    ::close(fd);
    throw SetupError(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // A worker dies with its campaign (SIGKILL when the parent ends, however it ends), so that no
    // orphan keeps writing into a run folder that --resume gives to a new worker. The parent may
    // have died before prctl: then stop at once.
    if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) _exit(127);
    RemoveInterruptHandlers();  // the worker's own pmvs run installs its handler
    dup2(fd, 1);
    dup2(fd, 2);
    close(fd);
    setenv("LP_NUM_THREADS", "1", 1);
    execv(argv[0], argv.data());
    std::fprintf(stderr, "exec %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  ::close(fd);
  return pid;
}

void AppendRow(int fd, ResultRow* row) {
  const std::string line = FormatRow(row);
  // One write of the whole row (O_APPEND): a kill leaves the row or nothing. A full disk can take
  // part of it: cut the file back to its last whole row, as io/csv_log.cc does.
  struct stat st;
  const off_t before = ::fstat(fd, &st) == 0 ? st.st_size : -1;
  const ssize_t n = ::write(fd, line.data(), line.size());
  if (n != static_cast<ssize_t>(line.size())) {
    const std::string why = n < 0 ? std::strerror(errno) : "short write (disk full?)";
    if (n > 0 && before >= 0) (void)::ftruncate(fd, before);
    throw InputError("results.csv: cannot append a row: " + why);
  }
}

// Where a run's worker writes; a counterfactual re-run writes into its run's folder.
std::string WorkerDir(const Plan& p, const RunSpec& r) {
  return p.dir + "/" + RunDirName(r.run_id) + (r.counterfactual ? "/free_camera" : "");
}

// The worker's folder, made, with no link on the way (runs/, runs/NNNNNN/, free_camera/:
// io/atomic_file.h) and without the summary.json of an earlier try. Returns it.
std::string MakeRunDir(const Plan& p, const RunSpec& r) {
  CheckOwnDir(p.dir + "/runs");
  CheckOwnDir(p.dir + "/" + RunDirName(r.run_id));
  const std::string dir = WorkerDir(p, r);
  CheckOwnDir(dir);
  RefuseLink(dir + "/summary.json");
  fs::remove(dir + "/summary.json");
  return dir;
}

// The rows of failed runs that wait for their counterfactual re-run, and those re-runs.
struct Counterfactuals {
  std::map<int, ResultRow> waiting;  // by run_id
  std::deque<RunSpec> queue;
};

// A failed run of a robot other than the free camera, under attribution: counterfactual.
bool NeedsCounterfactual(const CampaignConfig& c, const ResultRow& row) {
  return c.attribution == Attribution::kCounterfactual && !row.success &&
         row.robot != "free_camera" && row.status != "crashed";
}

void Append(const CampaignConfig& c, const CampaignOptions& opt, const Worker& w, int fd, Plan* p,
            PoolResult* pool, ResultRow row) {
  AppendRow(fd, &row);
  p->kept.push_back(row);
  ++pool->finished;
  if (!c.keep_logs) {
    fs::remove(w.run_dir + "/log.csv");
    fs::remove(w.run_dir + "/free_camera/log.csv");
  }
  Say(opt, Format("[%zu/%zu] run %d %s/%s shell %d: %s, %.3g mm, %.3g deg, %d it, %.1f s%s%s",
                  p->kept.size(), p->mine.size(), row.run_id, row.law.c_str(), row.variant.c_str(),
                  row.shell, row.status.c_str(), row.final_t_mm, row.final_r_deg, row.iterations,
                  row.wall_s, row.free_camera_status.empty() ? "" : "; on the free camera: ",
                  row.free_camera_status.c_str()));
}

// One worker has exited: its row is appended (unless it was interrupted, so that --resume runs
// it again), or, when it needs its counterfactual, held until that re-run has ended.
void Collect(const CampaignConfig& c, const CampaignOptions& opt, const Worker& w, int fd, Plan* p,
             PoolResult* pool, Counterfactuals* cf) {
  ResultRow row = RowFor(c, w.spec);
  row.wall_s = std::chrono::duration<double>(Clock::now() - w.start).count();
  if (!ReadOutcome(w.run_dir, &row)) {
    if (InterruptRequested()) return;  // killed by the interrupt
    row.status = row.cause = row.cause_inferred = "crashed";
    row.success = false;
    row.final_t_mm = row.final_r_deg = row.final_feature_error = std::nan("");
    if (!w.spec.counterfactual) ++pool->crashed;
  }
  if (row.status == "interrupted") return;
  if (w.spec.counterfactual) {
    auto it = cf->waiting.find(w.spec.run_id);
    if (it == cf->waiting.end()) return;
    ResultRow original = it->second;
    cf->waiting.erase(it);
    // The robot's fault exactly when the free camera succeeds from the same pose; otherwise the
    // free camera's own verdict says whose (docs/stop_rules.md, "Failure causes").
    original.free_camera_status = row.status;
    original.free_camera_success = row.success ? "1" : "0";
    original.cause = row.success ? "robot" : row.cause_inferred;
    original.wall_s += row.wall_s;
    Append(c, opt, w, fd, p, pool, original);
    return;
  }
  if (row.success) row.cause = "none";
  if (NeedsCounterfactual(c, row)) {
    RunSpec again = w.spec;
    again.counterfactual = true;
    cf->waiting[row.run_id] = row;
    cf->queue.push_back(again);
    return;
  }
  Append(c, opt, w, fd, p, pool, row);
}

// The runs one at a time in this process (CampaignOptions::run_here).
void RunHere(const CampaignConfig& c, const CampaignOptions& opt, int fd, Plan* p,
             PoolResult* pool, Counterfactuals* cf) {
  std::deque<RunSpec> todo(p->pending.begin(), p->pending.end());
  while (!todo.empty()) {
    if (InterruptRequested()) break;
    const RunSpec r = todo.front();
    todo.pop_front();
    Worker w{r, MakeRunDir(*p, r), Clock::now()};
    try {
      opt.run_here(c.base_path, RunSets(c, r), w.run_dir);
    } catch (const std::exception& e) {
      fs::remove(w.run_dir + "/summary.json");
      const int log = OpenOutputFile(w.run_dir + "/run.log", 0, /*truncate=*/true, "run log");
      const std::string line = std::string(e.what()) + "\n";
      (void)!::write(log, line.data(), line.size());
      ::close(log);
    }
    Collect(c, opt, w, fd, p, pool, cf);
    while (!cf->queue.empty()) {  // a counterfactual runs right after its run
      todo.push_front(cf->queue.back());
      cf->queue.pop_back();
    }
  }
}

}  // namespace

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

std::string RowDisagreement(const CampaignConfig& c, const std::string& dir, const RunSpec& r,
                            const ResultRow& row) {
  const std::string run_dir = dir + "/" + RunDirName(r.run_id);
  if (row.status == "crashed") {
    ResultRow found;
    return ReadOutcome(run_dir, &found)
               ? RunDirName(r.run_id) + "/summary.json says " + found.status + ", not crashed"
               : "it crashed";
  }
  // The cells that come from summary.json alone: status to stop_rule (14 to 21).
  ResultRow fresh = RowFor(c, r);
  if (!ReadOutcome(run_dir, &fresh)) {
    return RunDirName(r.run_id) + "/summary.json is missing or incomplete";
  }
  FormatRow(&fresh);
  if (!std::equal(fresh.cells.begin() + 14, fresh.cells.begin() + 22, row.cells.begin() + 14)) {
    return RunDirName(r.run_id) + "/summary.json records another outcome (" + fresh.status +
           ", " + std::to_string(fresh.iterations) + " iterations) than its row";
  }
  if (!row.free_camera_status.empty()) {  // its counterfactual re-run on the free camera
    ResultRow cf;
    if (!ReadOutcome(run_dir + "/free_camera", &cf)) {
      return RunDirName(r.run_id) + "/free_camera/summary.json is missing or incomplete";
    }
    if (cf.status != row.free_camera_status) {
      return RunDirName(r.run_id) + "/free_camera/summary.json says " + cf.status + ", not " +
             row.free_camera_status;
    }
  }
  return "";
}

PoolResult RunWorkers(const CampaignConfig& c, const CampaignOptions& opt, Plan* p) {
  const std::string exe = opt.run_here ? "" : opt.worker_exe.empty() ? SelfExe() : opt.worker_exe;
  const int fd = OpenOutputFile(p->results, O_APPEND, /*truncate=*/false, "results");
  ClearInterrupt();
  InstallInterruptHandlers();
  std::map<pid_t, Worker> running;
  std::size_t next = 0;
  PoolResult pool;
  Counterfactuals cf;
  const auto t0 = Clock::now();
  if (opt.run_here) {
    RunHere(c, opt, fd, p, &pool, &cf);
    next = p->pending.size();
  }
  while (true) {
    // Counterfactual re-runs first, so that their runs' rows are not held for long.
    while (!InterruptRequested() && running.size() < static_cast<std::size_t>(opt.jobs) &&
           (!cf.queue.empty() || next < p->pending.size())) {
      RunSpec r;
      if (!cf.queue.empty()) {
        r = cf.queue.front();
        cf.queue.pop_front();
      } else {
        r = p->pending[next++];
      }
      const std::string run_dir = MakeRunDir(*p, r);
      running[Launch(exe, c, r, run_dir)] = {r, run_dir, Clock::now()};
    }
    if (running.empty()) break;
    int wstatus = 0;
    const pid_t pid = waitpid(-1, &wstatus, 0);
    if (pid < 0) {
      if (errno != EINTR) break;
      if (InterruptRequested()) {
        for (auto& [worker, w] : running) kill(worker, SIGTERM);
      }
      continue;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Worker w = it->second;
    running.erase(it);
    Collect(c, opt, w, fd, p, &pool, &cf);
  }
  ::close(fd);
  pool.interrupted = InterruptRequested();
  pool.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return pool;
}

}  // namespace pmvs::campaign
