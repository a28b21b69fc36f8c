#include "campaign/campaign_results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "campaign/campaign_plan.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "schema/fields.h"

namespace pmvs::campaign {
namespace {

std::string Num(const char* fmt, double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json Stats(const std::vector<const ResultRow*>& rows) {
  int k = 0;
  std::vector<double> t, r, it;
  std::map<std::string, int> statuses, causes;
  for (const ResultRow* row : rows) {
    ++statuses[row->status];
    if (!row->success) ++causes[row->cause];
    if (!row->success) continue;
    ++k;
    t.push_back(row->final_t_mm);
    r.push_back(row->final_r_deg);
    it.push_back(row->iterations);
  }
  const int n = static_cast<int>(rows.size());
  double lo = 0, hi = 1;
  Wilson95(k, n, &lo, &hi);
  return {{"runs", n},
          {"successes", k},
          {"success_rate", n ? Num(static_cast<double>(k) / n) : nlohmann::json()},
          {"wilson95", {Num(n ? lo : std::nan("")), Num(n ? hi : std::nan(""))}},
          {"median_final_translation_mm", Num(Median(t))},
          {"median_final_rotation_deg", Num(Median(r))},
          {"median_iterations", Num(Median(it))},
          {"statuses", statuses},
          {"failure_causes", causes}};
}

}  // namespace

const std::string& ResultsHeader() {
  static const std::string h =
      "run_id,seed,shell,pose,law,variant,dT_x_m,dT_y_m,dT_z_m,dR_x_deg,dR_y_deg,dR_z_deg,"
      "dT_norm_mm,dR_norm_deg,status,success,final_translation_mm,final_rotation_deg,"
      "final_feature_error,iterations,robot,stop_rule,cause,cause_inferred,free_camera_status,"
      "free_camera_success,tracking_median,wall_s";
  return h;
}

std::string FormatRow(ResultRow* r) {
  r->cells = {std::to_string(r->run_id), std::to_string(r->seed), std::to_string(r->shell),
              std::to_string(r->pose), r->law, r->variant};
  for (double v : r->dT) r->cells.push_back(Num("%.6f", v));
  for (double v : r->dR) r->cells.push_back(Num("%.4f", v));
  r->cells.push_back(Num("%.3f", r->t_mag_mm));
  r->cells.push_back(Num("%.4f", r->r_mag_deg));
  r->cells.push_back(r->status);
  r->cells.push_back(r->success ? "1" : "0");
  r->cells.push_back(Num("%.6g", r->final_t_mm));
  r->cells.push_back(Num("%.6g", r->final_r_deg));
  r->cells.push_back(Num("%.6g", r->final_feature_error));
  r->cells.push_back(std::to_string(r->iterations));
  r->cells.push_back(r->robot);
  r->cells.push_back(r->stop_rule);
  r->cells.push_back(r->cause);
  r->cells.push_back(r->cause_inferred);
  r->cells.push_back(r->free_camera_status);
  r->cells.push_back(r->free_camera_success);
  r->cells.push_back(Num("%.3g", r->tracking_median));
  std::string line;
  for (const auto& c : r->cells) line += c + ",";
  return line + Num("%.3f", r->wall_s) + "\n";
}

std::vector<ResultRow> ReadResults(const std::string& path, bool* torn) {
  if (torn) *torn = false;
  std::vector<ResultRow> rows;
  std::ifstream in(path, std::ios::binary);
  if (!in) return rows;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    ++line_no;
    if (nl == std::string::npos) {  // torn last line
      if (torn) *torn = true;
      break;
    }
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    const auto bad = [&](const std::string& why) {
      throw InputError(path + ": line " + std::to_string(line_no) + ": " + why);
    };
    if (line_no == 1) {
      if (line != ResultsHeader()) bad("not a campaign results.csv header");
      continue;
    }
    const auto c = Split(line);
    if (c.size() != 28) bad("expected 28 cells, got " + std::to_string(c.size()));
    ResultRow r;
    try {
      r.run_id = std::stoi(c[0]);
      r.seed = static_cast<std::uint32_t>(std::stoul(c[1]));
      r.shell = std::stoi(c[2]);
      r.pose = std::stoi(c[3]);
      r.law = c[4];
      r.variant = c[5];
      for (int i = 0; i < 3; ++i) r.dT[i] = std::strtod(c[6 + i].c_str(), nullptr);
      for (int i = 0; i < 3; ++i) r.dR[i] = std::strtod(c[9 + i].c_str(), nullptr);
      r.t_mag_mm = std::strtod(c[12].c_str(), nullptr);
      r.r_mag_deg = std::strtod(c[13].c_str(), nullptr);
      r.status = c[14];
      r.success = c[15] == "1";
      r.final_t_mm = std::strtod(c[16].c_str(), nullptr);
      r.final_r_deg = std::strtod(c[17].c_str(), nullptr);
      r.final_feature_error = std::strtod(c[18].c_str(), nullptr);
      r.iterations = std::stoi(c[19]);
      r.robot = c[20];
      r.stop_rule = c[21];
      r.cause = c[22];
      r.cause_inferred = c[23];
      r.free_camera_status = c[24];
      r.free_camera_success = c[25];
      r.tracking_median = std::strtod(c[26].c_str(), nullptr);
      r.wall_s = std::strtod(c[27].c_str(), nullptr);
    } catch (const std::exception&) {
      bad("malformed number");
    }
    r.cells.assign(c.begin(), c.end() - 1);
    rows.push_back(r);
  }
  if (line_no == 0 && torn) *torn = false;
  return rows;
}

void WriteResults(const std::string& path, std::vector<ResultRow> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const ResultRow& a, const ResultRow& b) { return a.run_id < b.run_id; });
  std::string text = ResultsHeader() + "\n";
  for (ResultRow& r : rows) text += FormatRow(&r);
  WriteFileAtomic(path, text);
}

void Wilson95(int k, int n, double* lo, double* hi) {
  if (n <= 0) {
    *lo = 0;
    *hi = 1;
    return;
  }
  const double z = 1.959963984540054, p = static_cast<double>(k) / n, z2 = z * z;
  const double denom = 1 + z2 / n;
  const double centre = (p + z2 / (2 * n)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / denom;
  *lo = k == 0 ? 0.0 : std::max(0.0, centre - half);  // exact at the ends, despite rounding
  *hi = k == n ? 1.0 : std::min(1.0, centre + half);
}

nlohmann::json Summarize(const CampaignConfig& c, const std::vector<ResultRow>& rows,
                         int expected) {
  nlohmann::json by_law = nlohmann::json::array(), by_shell = nlohmann::json::array();
  double wall = 0;
  for (const auto& r : rows) wall += r.wall_s;
  for (const std::string& law : c.laws) {
    for (const Variant& v : c.variants) {
      std::vector<const ResultRow*> all;
      std::vector<std::vector<const ResultRow*>> shells(c.sampler.shells);
      for (const auto& r : rows) {
        if (r.law != law || r.variant != v.name) continue;
        all.push_back(&r);
        if (r.shell >= 0 && r.shell < c.sampler.shells) shells[r.shell].push_back(&r);
      }
      nlohmann::json j = Stats(all);
      j["law"] = law;
      j["variant"] = v.name;
      by_law.push_back(j);
      for (int k = 0; k < c.sampler.shells; ++k) {
        const ShellRange sh = ShellOf(c.sampler, k);
        nlohmann::json s = Stats(shells[k]);
        s["law"] = law;
        s["variant"] = v.name;
        s["shell"] = k;
        s["translation_mm"] = {sh.t_lo * 1e3, sh.t_hi * 1e3};
        s["rotation_deg"] = {sh.r_lo, sh.r_hi};
        by_shell.push_back(s);
      }
    }
  }
  return {{"campaign", c.name},
          {"description", c.description},
          {"success_criterion",
           {{"text", SuccessText(c.success)},
            {"translation_mm", c.success.translation_mm},
            {"rotation_deg", c.success.rotation_deg}}},
          {"attribution", FieldVisitor::NameOf(c.attribution, AttributionNames())},
          {"interval", "Wilson score interval, 95 %"},
          {"runs_expected", expected},
          {"runs_done", rows.size()},
          {"complete", static_cast<int>(rows.size()) == expected},
          {"sum_of_run_wall_s", wall},
          {"by_law", by_law},
          {"by_law_shell", by_shell},
          {"config", ToJson(c)}};
}

}  // namespace pmvs::campaign
