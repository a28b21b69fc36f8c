#include "campaign/campaign_config.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.h"
#include "io/strict_yaml.h"

namespace pmvs::campaign {
namespace {

namespace fs = std::filesystem;
using strict_yaml::Context;
using strict_yaml::Fail;
using strict_yaml::MapReader;

// Names go into CSV cells and folder names unquoted.
bool IsName(const std::string& s) {
  if (s.empty()) return false;
  for (unsigned char c : s) {
    if (!std::isalnum(c) && c != '_' && c != '-') return false;
  }
  return true;
}

std::string ReadName(const Context& ctx, const YAML::Node& node, const std::string& path) {
  const std::string s = strict_yaml::ReadString(ctx, node, path);
  if (!IsName(s)) Fail(ctx, path, node, "must be a name of letters, digits, '_' and '-', got \"" + s + "\"");
  return s;
}

std::vector<std::string> ReadSetList(const Context& ctx, const YAML::Node& node,
                                     const std::string& path) {
  std::vector<std::string> out;
  const auto items = strict_yaml::ReadSequence(ctx, node, path);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    const std::string s = strict_yaml::ReadString(ctx, items[i], p);
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      Fail(ctx, p, items[i], "must be a scenario override key.path=value, got \"" + s + "\"");
    }
    out.push_back(s);
  }
  return out;
}

// [min, max] with 0 <= min <= max.
void ReadInterval(MapReader& r, const std::string& key, double* lo, double* hi) {
  if (!r.Has(key)) return;
  const YAML::Node n = r.Get(key);
  Eigen::VectorXd v =
      strict_yaml::ReadVector(r.ctx(), n, r.PathOf(key), 2, strict_yaml::NonNegative());
  if (v[0] > v[1]) Fail(r.ctx(), r.PathOf(key), n, "must be [min, max] with min <= max");
  *lo = v[0];
  *hi = v[1];
}

std::string ResolveBase(const Context& ctx, const YAML::Node& node, const std::string& text,
                        const fs::path& campaign_dir) {
  std::vector<fs::path> tries;
  const fs::path p(text);
  if (p.is_absolute()) {
    tries.push_back(p);
  } else {
    tries.push_back(fs::path(PMVS_SOURCE_DIR) / p);
    tries.push_back(campaign_dir / p);
    tries.push_back(fs::current_path() / p);
  }
  for (const auto& t : tries) {
    std::error_code ec;
    if (fs::is_regular_file(t, ec)) return fs::weakly_canonical(t).string();
  }
  Fail(ctx, "base", node,
       "no such scenario file \"" + text +
           "\" (looked under the repository root, next to the campaign and in the working folder)");
}

CampaignConfig ParseTree(YAML::Node root, const std::string& source, const fs::path& dir,
                         const std::vector<std::string>& sets) {
  Context ctx{source, {}};
  if (root.IsNull()) root.reset(YAML::Node(YAML::NodeType::Map));
  if (!root.IsMap()) Fail(ctx, "", root, "a campaign must be a YAML map, got " + strict_yaml::Describe(root));
  strict_yaml::ApplyOverrides(root, sets, &ctx);

  CampaignConfig c;
  c.source = source;
  c.sets = sets;
  MapReader r(ctx, root, "");
  const std::string stem = fs::path(source).stem().string();
  c.name = IsName(stem) ? stem : "campaign";
  if (r.Has("name")) c.name = ReadName(ctx, r.Get("name"), "name");
  r.String("description", &c.description);
  if (!r.Has("base")) Fail(ctx, "base", YAML::Node(), "is required: the base scenario file");
  c.base = strict_yaml::ReadString(ctx, r.Get("base"), "base");
  c.base_path = ResolveBase(ctx, r.Get("base"), c.base, dir);
  {
    MapReader s(ctx, r.Get("sampler"), "sampler");
    SamplerConfig& sc = c.sampler;
    s.OneOf("kind", &sc.kind, {"random", "grid"});
    s.Int("shells", &sc.shells, 1, 1000);
    s.Int("per_shell", &sc.per_shell, 1, 1000000);
    int seed = static_cast<int>(sc.seed);
    s.Int("seed", &seed, 0, INT32_MAX);
    sc.seed = static_cast<std::uint64_t>(seed);
    ReadInterval(s, "translation_m", &sc.translation_min_m, &sc.translation_max_m);
    ReadInterval(s, "rotation_deg", &sc.rotation_min_deg, &sc.rotation_max_deg);
    if (sc.rotation_max_deg > 180) {
      Fail(ctx, "sampler.rotation_deg", s.Get("rotation_deg"), "must not exceed 180 deg");
    }
    s.Finish();
  }
  if (r.Has("laws")) {
    c.laws.clear();
    const auto items = strict_yaml::ReadSequence(ctx, r.Get("laws"), "laws");
    if (items.empty()) Fail(ctx, "laws", r.Get("laws"), "must name at least one law");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string p = "laws[" + std::to_string(i) + "]";
      c.laws.push_back(ReadName(ctx, items[i], p));
      if (!seen.insert(c.laws.back()).second) Fail(ctx, p, items[i], "repeats a law");
    }
  }
  if (r.Has("variants")) {
    c.variants.clear();
    const auto items = strict_yaml::ReadSequence(ctx, r.Get("variants"), "variants");
    if (items.empty()) Fail(ctx, "variants", r.Get("variants"), "must list at least one variant");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string p = "variants[" + std::to_string(i) + "]";
      MapReader v(ctx, items[i], p);
      Variant var;
      if (!v.Has("name")) Fail(ctx, p + ".name", YAML::Node(), "is required");
      var.name = ReadName(ctx, v.Get("name"), p + ".name");
      if (!seen.insert(var.name).second) Fail(ctx, p + ".name", v.Get("name"), "repeats a variant's name");
      var.set = ReadSetList(ctx, v.Get("set"), p + ".set");
      v.Finish();
      c.variants.push_back(var);
    }
  }
  c.set = ReadSetList(ctx, r.Get("set"), "set");
  {
    MapReader s(ctx, r.Get("success"), "success");
    s.Double("translation_mm", &c.success.translation_mm, strict_yaml::Positive());
    s.Double("rotation_deg", &c.success.rotation_deg, strict_yaml::Positive());
    if (s.Has("status")) {
      c.success.statuses.clear();
      const auto items = strict_yaml::ReadSequence(ctx, s.Get("status"), "success.status");
      static const std::set<std::string> kStatuses = {
          "converged", "max_iterations", "target_lost", "diverged", "singular",
          "non_finite", "joint_limit", "border"};
      for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string p = "success.status[" + std::to_string(i) + "]";
        const std::string st = strict_yaml::ReadString(ctx, items[i], p);
        if (!kStatuses.count(st)) Fail(ctx, p, items[i], "must be a run status (converged, max_iterations, ...), got \"" + st + "\"");
        c.success.statuses.push_back(st);
      }
      if (c.success.statuses.empty()) Fail(ctx, "success.status", s.Get("status"), "must list at least one status");
    }
    s.Finish();
  }
  if (r.Has("max_iterations")) {
    int m = 0;
    r.Int("max_iterations", &m, 1, INT_MAX);
    c.max_iterations = m;
  }
  r.Bool("keep_logs", &c.keep_logs);
  r.Finish();
  return c;
}

}  // namespace

std::string SuccessCriterion::Text() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "final translation error < %g mm and rotation error < %g deg and status in [",
                translation_mm, rotation_deg);
  std::string s = buf;
  for (std::size_t i = 0; i < statuses.size(); ++i) s += (i ? ", " : "") + statuses[i];
  return s + "]";
}

CampaignConfig ParseCampaign(const std::string& yaml_text, const std::string& source_name,
                             const std::vector<std::string>& sets) {
  return strict_yaml::ParseYamlDocument(
      yaml_text, source_name,
      [&](YAML::Node root, const fs::path& dir) { return ParseTree(root, source_name, dir, sets); });
}

CampaignConfig LoadCampaign(const std::string& path, const std::vector<std::string>& sets) {
  return ParseCampaign(strict_yaml::ReadYamlFile(path, "campaign"), path, sets);
}

nlohmann::json ToJson(const CampaignConfig& c) {
  nlohmann::json variants = nlohmann::json::array();
  for (const auto& v : c.variants) variants.push_back({{"name", v.name}, {"set", v.set}});
  const SamplerConfig& s = c.sampler;
  nlohmann::json j = {
      {"name", c.name},
      {"description", c.description},
      {"base", c.base},
      {"sampler",
       {{"kind", s.kind},
        {"shells", s.shells},
        {"per_shell", s.per_shell},
        {"seed", s.seed},
        {"translation_m", {s.translation_min_m, s.translation_max_m}},
        {"rotation_deg", {s.rotation_min_deg, s.rotation_max_deg}}}},
      {"laws", c.laws},
      {"variants", variants},
      {"set", c.set},
      {"success",
       {{"translation_mm", c.success.translation_mm},
        {"rotation_deg", c.success.rotation_deg},
        {"status", c.success.statuses}}},
      {"max_iterations", c.max_iterations ? nlohmann::json(*c.max_iterations) : nlohmann::json()},
      {"keep_logs", c.keep_logs}};
  return j;
}

CampaignConfig FromJson(const nlohmann::json& j) {
  CampaignConfig c;
  try {
    c.name = j.at("name");
    c.description = j.at("description");
    c.base = j.at("base");
    c.base_path = c.base;
    const auto& s = j.at("sampler");
    c.sampler.kind = s.at("kind");
    c.sampler.shells = s.at("shells");
    c.sampler.per_shell = s.at("per_shell");
    c.sampler.seed = s.at("seed");
    c.sampler.translation_min_m = s.at("translation_m").at(0);
    c.sampler.translation_max_m = s.at("translation_m").at(1);
    c.sampler.rotation_min_deg = s.at("rotation_deg").at(0);
    c.sampler.rotation_max_deg = s.at("rotation_deg").at(1);
    c.laws = j.at("laws").get<std::vector<std::string>>();
    c.variants.clear();
    for (const auto& v : j.at("variants")) {
      c.variants.push_back({v.at("name"), v.at("set").get<std::vector<std::string>>()});
    }
    c.set = j.at("set").get<std::vector<std::string>>();
    c.success.translation_mm = j.at("success").at("translation_mm");
    c.success.rotation_deg = j.at("success").at("rotation_deg");
    c.success.statuses = j.at("success").at("status").get<std::vector<std::string>>();
    if (!j.at("max_iterations").is_null()) c.max_iterations = j.at("max_iterations").get<int>();
    c.keep_logs = j.at("keep_logs");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("campaign.json: not a campaign description: ") + e.what());
  }
  return c;
}

}  // namespace pmvs::campaign
