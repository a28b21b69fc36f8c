// Strict parsing of a scenario's YAML text into a Scenario: the schema (Fields, scenario_fields.cc)
// read by the strict YAML reader, so every key is known, typed and range-checked, and referenced
// files exist, before a run starts (scenarios/README.md).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "io/share_dir.h"
#include "io/strict_yaml.h"
#include "scenario/scenario.h"
#include "scenario/scenario_internal.h"
#include "schema/fields.h"
#include "schema/yaml_fields.h"

namespace pmvs {

namespace {

namespace fs = std::filesystem;
using strict_yaml::Context;
using strict_yaml::Fail;
using strict_yaml::MapReader;

// Relative paths are looked up next to the scenario file first, then in pmvs's share folder
// (io/share_dir.h: the source tree for a build-tree binary, <prefix>/share/pmvs once installed),
// so a user's scenario can sit beside its own files and the shipped ones name "models/...".
// An empty scenario_dir (the built-in scenario, which has no file) looks in the share folder only.
std::string ResolveFile(MapReader& r, const std::string& key, const std::string& fallback,
                        const fs::path& scenario_dir) {
  std::string rel = fallback;
  r.String(key, &rel);
  const YAML::Node node = r.Get(key);
  if (rel.empty()) Fail(r.ctx(), r.PathOf(key), node, "must name a file, got an empty string");
  std::vector<fs::path> candidates;
  if (fs::path(rel).is_absolute()) {
    candidates.push_back(rel);
  } else {
    if (!scenario_dir.empty()) {
      candidates.push_back(fs::absolute(scenario_dir / rel).lexically_normal());
    }
    if (!ShareDir().empty()) candidates.push_back(fs::path(ShareDir()) / rel);
  }
  std::error_code ec;
  std::string looked;
  for (const auto& c : candidates) {
    if (fs::is_regular_file(c, ec)) return fs::absolute(c).lexically_normal().string();
    looked += (looked.empty() ? "" : " or ") + c.string();
  }
  std::string msg = "file not found: " + rel;
  if (!looked.empty()) msg += " (looked for " + looked + ")";
  if (ShareDir().empty() && !fs::path(rel).is_absolute()) {
    msg += "; pmvs's share folder was not found (" + ShareDirCandidates() + ")";
  }
  Fail(r.ctx(), r.PathOf(key), node, msg);
}

// The moment laws' keys that moved from servo into servo.moments: read as their new keys for this
// release, with a one-line deprecation warning on stderr (scenarios/README.md, "servo").
void MoveDeprecatedMomentKeys(YAML::Node root, const std::string& source) {
  YAML::Node servo = root["servo"];
  if (!servo || !servo.IsMap()) return;
  for (const char* key : {"alpha", "black_level", "intensity_compensation"}) {
    if (!servo[key]) continue;
    if (!servo["moments"] || !servo["moments"].IsMap()) servo["moments"] = YAML::Node(YAML::NodeType::Map);
    if (!servo["moments"][key]) servo["moments"][key] = servo[key];
    servo.remove(key);
    std::fprintf(stderr,
                 "pmvs: warning: %s: servo.%s is deprecated, read as servo.moments.%s (the old "
                 "key goes in the next release)\n",
                 source.c_str(), key, key);
  }
}

// servo.gain, the moment laws' gain before each law had its own: read for this release as
// servo.moments.gain and servo.weighted.gain, with a one-line deprecation warning on stderr
// (scenarios/README.md, "servo"). Given beside either new key it is an error naming both, since
// one of the two values would be dropped. It does not set servo.luminance.gain (30).
void MoveDeprecatedGain(YAML::Node root, const Context& ctx) {
  YAML::Node servo = root["servo"];
  if (!servo || !servo.IsMap() || !servo["gain"]) return;
  const YAML::Node gain = servo["gain"];
  strict_yaml::ReadDouble(ctx, gain, "servo.gain", Positive());  // its errors name the old key
  for (const char* block : {"moments", "weighted"}) {
    const YAML::Node b = servo[block];
    if (b && b.IsMap() && b["gain"]) {
      Fail(ctx, "servo.gain", gain,
           std::string("given with servo.") + block +
               ".gain; servo.gain is deprecated (it sets servo.moments.gain and "
               "servo.weighted.gain): give the new keys only");
    }
  }
  for (const char* block : {"moments", "weighted"}) {
    if (!servo[block] || !servo[block].IsMap()) servo[block] = YAML::Node(YAML::NodeType::Map);
    servo[block]["gain"] = gain;
  }
  servo.remove("gain");
  std::fprintf(stderr,
               "pmvs: warning: %s: servo.gain is deprecated, read as servo.moments.gain and "
               "servo.weighted.gain (the luminance law's gain is servo.luminance.gain, 30 by "
               "default; the old key goes in the next release)\n",
               ctx.source.c_str());
}

Scenario ParseTree(YAML::Node root, const std::string& source, const fs::path& scenario_dir,
                   const std::vector<std::string>& sets) {
  Context ctx{source, {}};
  if (root.IsNull()) root.reset(YAML::Node(YAML::NodeType::Map));
  if (!root.IsMap())
    Fail(ctx, "", root, "a scenario must be a YAML map, got " + strict_yaml::Describe(root));
  strict_yaml::ApplyOverrides(root, sets, &ctx);
  MoveDeprecatedMomentKeys(root, source);
  MoveDeprecatedGain(root, ctx);

  Scenario s;
  s.source = source;
  s.sets = sets;
  const std::string stem = fs::path(source).stem().string();
  s.name = scenario_internal::IsValidName(stem) ? stem : "scenario";
  ReadYamlFields(
      ctx, root, "", [&](FieldVisitor& v) { Fields(v, s); },
      [&](MapReader& r, const std::string& key, const std::string& fallback) {
        return ResolveFile(r, key, fallback, scenario_dir);
      });
  if (s.output.dir.empty()) s.output.dir = "runs/" + s.name;
  return s;
}

}  // namespace

Scenario ParseScenario(const std::string& yaml_text, const std::string& source_name,
                       const std::vector<std::string>& sets) {
  return strict_yaml::ParseYamlDocument(yaml_text, source_name,
                                        [&](YAML::Node root, const fs::path& dir) {
                                          // The built-in scenario (scenario_defaults.cc.in)
                                          // has no folder of its own.
                                          const fs::path files_dir =
                                              source_name == "<default>" ? fs::path() : dir;
                                          return ParseTree(root, source_name, files_dir, sets);
                                        });
}

// A scenario path as given (relative to the working folder), else, when relative, in pmvs's share
// folder, as a scenario's own files are found (ResolveFile above): `scenarios/paper_sim_6dof.yaml`
// names the shipped scenario from any folder. The share folder's copy is named by its full path.
namespace {
std::string ResolveScenarioPath(const std::string& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec) || fs::path(path).is_absolute() || ShareDir().empty()) {
    return path;
  }
  const fs::path shared = fs::path(ShareDir()) / path;
  if (fs::is_regular_file(shared, ec)) return shared.lexically_normal().string();
  throw InputError(path + ": scenario file not found (looked in the working folder and in " +
                   ShareDir() + ")");
}
}  // namespace

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& sets) {
  const std::string file = ResolveScenarioPath(path);
  return ParseScenario(strict_yaml::ReadYamlFile(file, "scenario"), file, sets);
}

}  // namespace pmvs
