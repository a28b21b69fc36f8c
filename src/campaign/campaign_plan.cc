#include "campaign/campaign_plan.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "control/law_variants.h"
#include "core/error.h"

namespace pmvs::campaign {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// [0, 1) from the top 53 bits: the same on every machine (std::uniform_real_distribution's output
// is implementation-defined).
double Uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

Eigen::Vector3d Direction(double u_z, double u_phi) {
  const double z = 1.0 - 2.0 * u_z;
  const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = 2.0 * kPi * u_phi;
  return {rho * std::cos(phi), rho * std::sin(phi), z};
}

// Rounds to `decimals` and returns the text "[x,y,z]"; v becomes exactly what the text says, so
// the run and the CSV agree and libm's last-ulp differences between machines disappear.
std::string RoundVec(Eigen::Vector3d* v, int decimals) {
  char buf[128];
  char c[3][40];
  for (int i = 0; i < 3; ++i) {
    double x = (*v)[i];
    std::snprintf(c[i], sizeof c[i], "%.*f", decimals, x);
    if (std::strtod(c[i], nullptr) == 0.0) std::snprintf(c[i], sizeof c[i], "%.*f", decimals, 0.0);
    (*v)[i] = std::strtod(c[i], nullptr);
  }
  std::snprintf(buf, sizeof buf, "[%s,%s,%s]", c[0], c[1], c[2]);
  return buf;
}

}  // namespace

ShellRange ShellOf(const SamplerConfig& s, int k) {
  const double n = s.shells;
  return {s.translation_min_m + (s.translation_max_m - s.translation_min_m) * k / n,
          s.translation_min_m + (s.translation_max_m - s.translation_min_m) * (k + 1) / n,
          s.rotation_min_deg + (s.rotation_max_deg - s.rotation_min_deg) * k / n,
          s.rotation_min_deg + (s.rotation_max_deg - s.rotation_min_deg) * (k + 1) / n};
}

std::vector<PoseSample> SamplePoses(const SamplerConfig& s) {
  std::vector<PoseSample> out;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < s.shells; ++k) {
    const ShellRange sh = ShellOf(s, k);
    for (int i = 0; i < s.per_shell; ++i) {
      PoseSample p;
      p.index = k * s.per_shell + i;
      p.shell = k;
      const std::uint64_t h = SplitMix64(s.seed * 0x100000001b3ULL + static_cast<std::uint64_t>(p.index));
      p.seed = static_cast<std::uint32_t>(h & 0x7fffffffu);
      double t_mag, r_mag;
      Eigen::Vector3d t_dir, r_dir;
      if (s.kind == SamplerKind::kList) {
        const std::array<double, 6>& q = s.poses[i];
        t_dir = Eigen::Vector3d(q[0], q[1], q[2]);
        r_dir = Eigen::Vector3d(q[3], q[4], q[5]);
        t_mag = t_dir.norm(), r_mag = r_dir.norm();
        if (t_mag > 0) t_dir /= t_mag;
        if (r_mag > 0) r_dir /= r_mag;
      } else if (s.kind == SamplerKind::kRandom) {
        std::mt19937_64 g(h);
        t_mag = sh.t_lo + (sh.t_hi - sh.t_lo) * Uniform(g);
        const double a = Uniform(g), b = Uniform(g);
        t_dir = Direction(a, b);
        r_mag = sh.r_lo + (sh.r_hi - sh.r_lo) * Uniform(g);
        const double c = Uniform(g), d = Uniform(g);
        r_dir = Direction(c, d);
      } else {  // grid: shell mid-magnitudes, Fibonacci-lattice directions
        t_mag = 0.5 * (sh.t_lo + sh.t_hi);
        r_mag = 0.5 * (sh.r_lo + sh.r_hi);
        const double n = s.per_shell;
        const double z = 1.0 - (2.0 * i + 1.0) / n;
        const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        t_dir = {rho * std::cos(golden * i), rho * std::sin(golden * i), z};
        // The rotation axes walk the same lattice backwards, a quarter turn apart.
        const int j = s.per_shell - 1 - i;
        const double zr = 1.0 - (2.0 * j + 1.0) / n;
        const double rr = std::sqrt(std::max(0.0, 1.0 - zr * zr));
        r_dir = {rr * std::cos(golden * j + kPi / 2), rr * std::sin(golden * j + kPi / 2), zr};
      }
      if (s.farther_only && t_dir.z() < 0) t_dir.z() = -t_dir.z();
      p.dT = t_mag * t_dir;
      p.dR = r_mag * r_dir;
      p.dT_text = RoundVec(&p.dT, 6);
      p.dR_text = RoundVec(&p.dR, 4);
      out.push_back(p);
    }
  }
  return out;
}

std::vector<RunSpec> PlanRuns(const CampaignConfig& c) {
  std::vector<RunSpec> runs;
  const int nl = static_cast<int>(c.laws.size()), nv = static_cast<int>(c.variants.size());
  for (const PoseSample& p : SamplePoses(c.sampler)) {
    for (int l = 0; l < nl; ++l) {
      for (int v = 0; v < nv; ++v) {
        runs.push_back({(p.index * nl + l) * nv + v, p, l, v});
      }
    }
  }
  return runs;
}

Shard ParseShard(const std::string& text) {
  const auto bad = [&](const std::string& why) -> Shard {
    throw InputError("--shard " + text + ": " + why);
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) return bad("expected i/N, e.g. 0/4");
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 9 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (!digits(a) || !digits(b)) return bad("expected i/N with non-negative integers, e.g. 0/4");
  Shard s{std::atoi(a.c_str()), std::atoi(b.c_str())};
  if (s.count < 1) return bad("N must be at least 1");
  if (s.index >= s.count) {
    return bad("the shard index must be in [0, " + std::to_string(s.count - 1) + "]");
  }
  return s;
}

namespace {

// The shortest text that reads back as the same double.
std::string Shortest(double x) {
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

}  // namespace

std::vector<std::string> RunSets(const CampaignConfig& c, const RunSpec& r) {
  std::vector<std::string> sets = c.set;
  // A law variant's --set lines (control/law_variants.h: "pgm_fixed"), or else the law itself.
  const LawVariant* variant = FindLawVariant(c.laws[r.law]);
  if (variant != nullptr) {
    sets.insert(sets.end(), variant->sets.begin(), variant->sets.end());
  } else {
    sets.push_back("servo.law=" + c.laws[r.law]);
  }
  sets.push_back("success.translation_mm=" + Shortest(c.success.translation_mm));
  sets.push_back("success.rotation_deg=" + Shortest(c.success.rotation_deg));
  if (c.max_iterations) sets.push_back("servo.max_iterations=" + std::to_string(*c.max_iterations));
  sets.push_back("initial.translation_m=" + r.pose.dT_text);
  sets.push_back("initial.rotation_deg=" + r.pose.dR_text);
  for (std::string s : c.variants[r.variant].set) {
    for (std::size_t at; (at = s.find("{seed}")) != std::string::npos;) {
      s.replace(at, 6, std::to_string(r.pose.seed));
    }
    sets.push_back(s);
  }
  // The counterfactual of a failed run: the same pose, law, tuning and scene on the free camera.
  if (r.counterfactual) sets.push_back("robot.model=free_camera");
  return sets;
}

}  // namespace pmvs::campaign
