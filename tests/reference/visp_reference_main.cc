// visp_reference: ViSP's own closed loop (visp_closed_loop.h) from the initial poses of a pmvs
// campaign's results.csv, one output row per pose, for comparing verdicts at scale
// (scripts/visp-reference, docs/stop_rules.md "The ViSP reference").
//
//   visp_reference RESULTS.csv OUT.csv [--law NAME] [--only-failures] [--shard i/N]
//                  [--rate HZ] [--lambda L] [--max-iterations N] [--texture PNG]
//
// Rows of RESULTS.csv are taken when their law column is NAME (default moments); the pose is
// dT_x_m..dR_z_deg. Success: final error below 1 mm and 0.1 deg.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "visp_closed_loop.h"

namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

int Usage(const char* msg) {
  std::fprintf(stderr, "visp_reference: %s\nusage: visp_reference RESULTS.csv OUT.csv [--law NAME] "
               "[--only-failures] [--shard i/N] [--rate HZ] [--lambda L] [--max-iterations N] "
               "[--texture PNG]\n", msg);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return Usage("needs RESULTS.csv and OUT.csv");
  pmvs::reference::VispLoopOptions o;
  o.texture = std::string(PMVS_TEXTURE_DIR) + "/natural.png";
  std::string law = "moments";
  bool only_failures = false;
  int shard = 0, shards = 1;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) std::exit(Usage((a + " needs a value").c_str()));
      return argv[++i];
    };
    if (a == "--law") law = next();
    else if (a == "--only-failures") only_failures = true;
    else if (a == "--rate") o.rate_hz = std::atof(next().c_str());
    else if (a == "--lambda") o.lambda = std::atof(next().c_str());
    else if (a == "--max-iterations") o.max_iterations = std::atoi(next().c_str());
    else if (a == "--texture") o.texture = next();
    else if (a == "--shard") {
      if (std::sscanf(next().c_str(), "%d/%d", &shard, &shards) != 2 || shards < 1 || shard < 0 ||
          shard >= shards)
        return Usage("--shard must be i/N with 0 <= i < N");
    } else {
      return Usage(("unknown option " + a).c_str());
    }
  }
  std::ifstream in(argv[1]);
  if (!in) return Usage((std::string("cannot read ") + argv[1]).c_str());
  std::string line;
  std::getline(in, line);
  std::map<std::string, int> col;
  const std::vector<std::string> header = Split(line);
  for (size_t i = 0; i < header.size(); ++i) col[header[i]] = static_cast<int>(i);
  for (const char* c : {"run_id", "law", "success", "dT_x_m", "dT_y_m", "dT_z_m", "dR_x_deg",
                        "dR_y_deg", "dR_z_deg"})
    if (!col.count(c)) return Usage((std::string(argv[1]) + ": no column " + c).c_str());
  std::ofstream out(argv[2]);
  if (!out) return Usage((std::string("cannot write ") + argv[2]).c_str());
  out << "run_id,iterations,iterations_to_1e3,final_error,final_translation_mm,"
         "final_rotation_deg,target_lost,success\n";
  int index = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> r = Split(line);
    if (r.size() < header.size() || r[col["law"]] != law) continue;
    if (only_failures && r[col["success"]] == "1") continue;
    if (index++ % shards != shard) continue;
    auto num = [&](const char* c) { return std::atof(r[col[c]].c_str()); };
    const Eigen::Vector3d dT(num("dT_x_m"), num("dT_y_m"), num("dT_z_m"));
    const Eigen::Vector3d dR(num("dR_x_deg"), num("dR_y_deg"), num("dR_z_deg"));
    const pmvs::reference::VispLoopResult v = pmvs::reference::RunVispMomentServo(o, dT, dR);
    const bool ok = !v.target_lost && v.final_translation_mm < 1 && v.final_rotation_deg < 0.1;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s,%d,%d,%.6g,%.6g,%.6g,%d,%d\n", r[col["run_id"]].c_str(),
                  v.iterations, v.iterations_to_1e3, v.final_error, v.final_translation_mm,
                  v.final_rotation_deg, v.target_lost ? 1 : 0, ok ? 1 : 0);
    out << buf << std::flush;
  }
  return 0;
}
