// A campaign's schema (Fields, docs/schema.md) and the strict parser, ToJson and FromJson that walk
// it; scenarios/campaigns/README.md documents every key.
#include "campaign/campaign_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "core/error.h"
#include "io/share_dir.h"
#include "io/strict_yaml.h"
#include "schema/fields.h"
#include "schema/json_fields.h"
#include "schema/yaml_fields.h"

namespace pmvs::campaign {

const std::vector<std::pair<std::string, SamplerKind>>& SamplerKindNames() {
  static const std::vector<std::pair<std::string, SamplerKind>> names = {
      {"random", SamplerKind::kRandom}, {"grid", SamplerKind::kGrid}, {"list", SamplerKind::kList}};
  return names;
}

const std::vector<std::pair<std::string, Attribution>>& AttributionNames() {
  static const std::vector<std::pair<std::string, Attribution>> names = {
      {"inferred", Attribution::kInferred}, {"counterfactual", Attribution::kCounterfactual}};
  return names;
}
namespace {

namespace fs = std::filesystem;
using strict_yaml::Context;

// The most runs (and poses) a campaign may plan: its plan is held in memory, row by row.
constexpr double kMaxCampaignRuns = 1e6;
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

std::string NameCheck(const std::string& s) {
  return IsName(s) ? "" : "must be a name of letters, digits, '_' and '-', got \"" + s + "\"";
}

std::string SetCheck(const std::string& s) {
  const auto eq = s.find('=');
  return eq == std::string::npos || eq == 0
             ? "must be a scenario override key.path=value, got \"" + s + "\""
             : "";
}

// A list of scenario overrides "key.path=value".
void SetList(FieldVisitor& v, const std::string& key, std::vector<std::string>& sets) {
  v.ListOf(key, sets, {}, [](FieldVisitor& item, std::string& set, std::size_t) {
    item.String("", set, SetCheck);
  });
}

// [min, max] with 0 <= min <= max.
void Interval(FieldVisitor& v, const std::string& key, double& lo, double& hi) {
  Eigen::Vector2d x(lo, hi);
  v.Vector(key, x, NonNegative());
  v.Check(x[0] <= x[1], key, "must be [min, max] with min <= max");
  lo = x[0];
  hi = x[1];
}

// True when list[i] equals an item before it.
template <class T, class Same>
bool Repeats(const std::vector<T>& list, std::size_t i, Same same) {
  for (std::size_t k = 0; k < i; ++k) {
    if (same(list[k], list[i])) return true;
  }
  return false;
}

std::string ResolveBase(const Context& ctx, const YAML::Node& node, const std::string& text,
                        const fs::path& campaign_dir) {
  std::vector<fs::path> tries;
  const fs::path p(text);
  if (p.is_absolute()) {
    tries.push_back(p);
  } else {
    // Next to the campaign, then pmvs's share folder (io/share_dir.h), then the working folder.
    tries.push_back(campaign_dir / p);
    if (!ShareDir().empty()) tries.push_back(fs::path(ShareDir()) / p);
    tries.push_back(fs::current_path() / p);
  }
  for (const auto& t : tries) {
    std::error_code ec;
    if (fs::is_regular_file(t, ec)) return fs::weakly_canonical(t).string();
  }
  Fail(ctx, "base", node,
       "no such scenario file \"" + text +
           "\" (looked next to the campaign, in pmvs's share folder " +
           (ShareDir().empty() ? std::string("(none found)") : ShareDir()) +
           " and in the working folder)");
}

CampaignConfig ParseTree(YAML::Node root, const std::string& source, const fs::path& dir,
                         const std::vector<std::string>& sets) {
  Context ctx{source, {}};
  if (root.IsNull()) root.reset(YAML::Node(YAML::NodeType::Map));
  if (!root.IsMap()) {
    Fail(ctx, "", root, "a campaign must be a YAML map, got " + strict_yaml::Describe(root));
  }
  strict_yaml::ApplyOverrides(root, sets, &ctx);
  CampaignConfig c;
  c.source = source;
  c.sets = sets;
  const std::string stem = fs::path(source).stem().string();
  c.name = IsName(stem) ? stem : "campaign";
  // base keeps the text as written (campaign.json compares it); base_path is the file.
  ReadYamlFields(
      ctx, root, "", [&](FieldVisitor& v) { Fields(v, c); },
      [&](MapReader& r, const std::string& key, const std::string& fallback) {
        std::string text = fallback;
        r.String(key, &text);
        c.base_path = ResolveBase(ctx, r.Get(key), text, dir);
        return text;
      });
  NormalizeSampler(&c.sampler);
  return c;
}

}  // namespace

void NormalizeSampler(SamplerConfig* s) {
  if (s->kind != SamplerKind::kList) return;
  s->shells = 1;
  s->per_shell = static_cast<int>(s->poses.size());
}

std::string SuccessText(const SuccessConfig& s) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "arrived (converged or settled) with a final translation error < %g mm and "
                "rotation error < %g deg",
                s.translation_mm, s.rotation_deg);
  return buf;
}

CampaignConfig ParseCampaign(const std::string& yaml_text, const std::string& source_name,
                             const std::vector<std::string>& sets) {
  return strict_yaml::ParseYamlDocument(yaml_text, source_name,
                                        [&](YAML::Node root, const fs::path& dir) {
                                          return ParseTree(root, source_name, dir, sets);
                                        });
}

CampaignConfig LoadCampaign(const std::string& path, const std::vector<std::string>& sets) {
  return ParseCampaign(strict_yaml::ReadYamlFile(path, "campaign"), path, sets);
}

nlohmann::json ToJson(const CampaignConfig& c) {
  CampaignConfig copy = c;
  nlohmann::json j = WriteJsonFields([&](FieldVisitor& v) { Fields(v, copy); });
  // campaign.json has always written an unset max_iterations as null (--resume compares it).
  if (!c.max_iterations) j["max_iterations"] = nullptr;
  return j;
}

CampaignConfig FromJson(const nlohmann::json& j) {
  CampaignConfig c;
  try {
    ReadJsonFields(j, [&](FieldVisitor& v) { Fields(v, c); });
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("campaign.json: not a campaign description: ") + e.what());
  }
  c.base_path = c.base;
  return c;
}

void Fields(FieldVisitor& v, SamplerConfig& s) {
  v.Enum("kind", s.kind, SamplerKindNames());
  v.Int("shells", s.shells, 1, 1000);
  v.Int("per_shell", s.per_shell, 1, 1000000);
  // Bounded before a pose is drawn: shells x per_shell poses are held in memory.
  v.Check(static_cast<double>(s.shells) * s.per_shell <= kMaxCampaignRuns, "per_shell",
          "shells x per_shell must be at most 1000000 poses, got " + std::to_string(s.shells) +
              " x " + std::to_string(s.per_shell));
  v.Bool("farther_only", s.farther_only);
  v.ListOf("poses", s.poses, {}, [](FieldVisitor& item, std::array<double, 6>& p, std::size_t) {
    item.Numbers("", p.data(), 6, AnyFinite(), false);
  });
  v.Check(s.kind != SamplerKind::kList || !s.poses.empty(), "poses",
          "must list the poses of kind list, each [dT_x, dT_y, dT_z (m), dR_x, dR_y, dR_z (deg)]");
  v.Int("seed", s.seed, 0, INT32_MAX);
  Interval(v, "translation_m", s.translation_min_m, s.translation_max_m);
  Interval(v, "rotation_deg", s.rotation_min_deg, s.rotation_max_deg);
  v.Check(s.rotation_max_deg <= 180, "rotation_deg", "must not exceed 180 deg");
}

void Fields(FieldVisitor& v, CampaignConfig& c) {
  v.String("name", c.name, NameCheck);
  v.String("description", c.description);
  v.Require("base", "is required: the base scenario file");
  v.Path("base", c.base);
  v.Struct("sampler", c.sampler);
  ListRule laws;
  laws.min_items = 1;
  laws.too_few = "must name at least one law";
  v.ListOf("laws", c.laws, laws, [&](FieldVisitor& item, std::string& law, std::size_t i) {
    item.String("", law, NameCheck);
    item.Check(!Repeats(c.laws, i, std::equal_to<>()), "", "repeats a law");
  });
  ListRule variants;
  variants.min_items = 1;
  variants.too_few = "must list at least one variant";
  v.ListOf("variants", c.variants, variants, [&](FieldVisitor& item, Variant& var, std::size_t i) {
    item.Require("name", "is required");
    item.String("name", var.name, NameCheck);
    item.Check(!Repeats(c.variants, i, [](auto& a, auto& b) { return a.name == b.name; }), "name",
               "repeats a variant's name");
    SetList(item, "set", var.set);
  });
  SetList(v, "set", c.set);
  v.Struct("success", c.success);
  v.Enum("attribution", c.attribution, AttributionNames());
  v.Int("max_iterations", c.max_iterations, 1, INT_MAX);
  v.Bool("keep_logs", c.keep_logs);
  const double runs = static_cast<double>(c.sampler.kind == SamplerKind::kList
                                              ? c.sampler.poses.size()
                                              : static_cast<std::size_t>(c.sampler.shells) *
                                                    static_cast<std::size_t>(c.sampler.per_shell)) *
                      static_cast<double>(std::max<std::size_t>(1, c.laws.size())) *
                      static_cast<double>(std::max<std::size_t>(1, c.variants.size()));
  v.Check(runs <= kMaxCampaignRuns, "laws",
          "poses x laws x variants must be at most 1000000 runs, got " +
              std::to_string(static_cast<long long>(runs)));
}

}  // namespace pmvs::campaign
