// A campaign: many servo runs of one base scenario from sampled initial poses, for several laws and
// variants (scenarios/campaigns/README.md documents every key). The parser is strict like the
// scenario's: an unknown key, a wrong type or a value out of range is an InputError of one line
// naming the file (or the --set) and the key path.
#pragma once
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenario/success_config.h"

namespace pmvs::campaign {

enum class SamplerKind { kRandom, kGrid, kList };
const std::vector<std::pair<std::string, SamplerKind>>& SamplerKindNames();

struct SamplerConfig {
  SamplerKind kind = SamplerKind::kRandom;
  int shells = 5;
  int per_shell = 10;
  std::uint64_t seed = 1;
  double translation_min_m = 0.0, translation_max_m = 0.2;  // |dT| over all shells
  double rotation_min_deg = 0.0, rotation_max_deg = 30.0;   // |dR| over all shells
  // dT_z >= 0: the target is never brought closer than Z* (directions with dT_z < 0 are mirrored).
  bool farther_only = false;
  // kind "list": the poses themselves, each dT (m) then dR (deg); one shell of poses.size().
  std::vector<std::array<double, 6>> poses;
};

struct Variant {
  std::string name = "nominal";
  std::vector<std::string> set;  // scenario --set overrides; "{seed}" becomes the run's seed
};

// The campaign's `success` block is the scenario's (scenario/success_config.h): it is set on
// every run, and each run's summary.json decides its own success.
std::string SuccessText(const SuccessConfig& s);

// How a failed run's cause is found (docs/stop_rules.md, "Failure causes"): inferred from the run
// itself, or, for the runs of a robot other than the free camera, proved by running the same pose
// on the free camera with the same law, tuning and scene (counterfactual).
enum class Attribution { kInferred, kCounterfactual };
const std::vector<std::pair<std::string, Attribution>>& AttributionNames();

struct CampaignConfig {
  std::string name;
  std::string description;
  std::string source;     // the campaign file
  std::string base;       // the base scenario as written in the file (required)
  std::string base_path;  // ... resolved: absolute, known to exist
  SamplerConfig sampler;
  std::vector<std::string> laws = {"moments"};
  std::vector<Variant> variants = {Variant{}};
  std::vector<std::string> set;  // scenario overrides for every run
  SuccessConfig success;
  Attribution attribution = Attribution::kInferred;
  std::optional<int> max_iterations;  // servo.max_iterations of every run
  bool keep_logs = false;             // keep each run's log.csv (summary.json is always kept)
  std::vector<std::string> sets;      // the campaign --set overrides applied (provenance only)

  int TotalRuns() const {
    return sampler.shells * sampler.per_shell * static_cast<int>(laws.size() * variants.size());
  }
};

// Parses a campaign file; `sets` ("key.path=value") edit the campaign tree before validation.
CampaignConfig LoadCampaign(const std::string& path, const std::vector<std::string>& sets = {});
CampaignConfig ParseCampaign(const std::string& yaml_text, const std::string& source_name,
                             const std::vector<std::string>& sets = {});

// The schema: every key, once (docs/schema.md). The parser, ToJson and FromJson walk it.
void Fields(FieldVisitor& v, SamplerConfig& s);
// After reading a sampler: kind list is one shell of the listed poses (shells and per_shell
// follow from the list).
void NormalizeSampler(SamplerConfig* s);
void Fields(FieldVisitor& v, CampaignConfig& c);

// What identifies the campaign's runs (everything but provenance): resume and merge compare it.
nlohmann::json ToJson(const CampaignConfig& c);
CampaignConfig FromJson(const nlohmann::json& j);

}  // namespace pmvs::campaign
