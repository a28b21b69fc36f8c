// A resolved Scenario as JSON (for summary.json) and as YAML that parses back to it: the schema
// (Fields, scenario_fields.cc) walked by the JSON writer, so the keys are exactly the parser's and
// a run's summary doubles as a scenario file that reproduces it.
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <string>

#include "scenario/scenario.h"
#include "schema/json_fields.h"

namespace pmvs {
namespace {

using nlohmann::json;

// Block-style YAML from JSON. Strings are always quoted, so a name like "true" or "1e3" reads
// back as the string it was.
void Emit(YAML::Emitter& out, const json& j) {
  if (j.is_object()) {
    out << YAML::BeginMap;
    for (auto it = j.begin(); it != j.end(); ++it) {
      out << YAML::Key << it.key() << YAML::Value;
      Emit(out, it.value());
    }
    out << YAML::EndMap;
  } else if (j.is_array()) {
    bool flat = true;
    for (const auto& e : j) flat = flat && e.is_primitive();
    out << (flat ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const auto& e : j) Emit(out, e);
    out << YAML::EndSeq;
  } else if (j.is_string()) {
    out << YAML::DoubleQuoted << j.get<std::string>();
  } else if (j.is_boolean()) {
    out << (j.get<bool>() ? "true" : "false");
  } else if (j.is_number_float()) {
    // The shortest text that reads back to the same double: 0.1, not 0.10000000000000001.
    char buf[32];
    auto res = std::to_chars(buf, buf + sizeof buf, j.get<double>());
    out << std::string(buf, res.ptr);
  } else {
    out << j.dump();  // integers (and null, which the schema never holds)
  }
}

}  // namespace

json ToJson(const Scenario& s) {
  Scenario copy = s;  // the writer only reads, but Fields takes the struct by reference
  return WriteJsonFields([&](FieldVisitor& v) { Fields(v, copy); });
}

std::string ToYaml(const Scenario& s) {
  YAML::Emitter out;
  Emit(out, ToJson(s));
  return std::string(out.c_str()) + "\n";
}

}  // namespace pmvs
