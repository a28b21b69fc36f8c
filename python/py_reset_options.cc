#include "py_reset_options.h"

#include <yaml-cpp/yaml.h>

#include "io/strict_yaml.h"
#include "py_args.h"
#include "schema/yaml_fields.h"

namespace pmvs::python {
namespace {

// The scenario blocks a reset may override: none of them makes the world.
constexpr const char* kResettable[] = {"initial", "desired", "servo", "success", "perturbations"};

void CheckKeys(const py::dict& d, const std::string& what, const std::vector<std::string>& known) {
  for (const auto& [k, v] : d) {
    const std::string key = py::isinstance<py::str>(k) ? k.cast<std::string>() : std::string(py::repr(k));
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string words;
    for (const std::string& n : known) words += (words.empty() ? "" : ", ") + n;
    throw py::value_error(what + ": unknown key " + std::string(py::repr(k)) + "; known keys: " +
                          words);
  }
}

void CheckResettable(const std::string& set, const std::string& what) {
  const std::string key = set.substr(0, set.find('='));
  const std::string block = key.substr(0, key.find_first_of(".["));
  for (const char* b : kResettable) {
    if (block == b) return;
  }
  throw py::value_error(what + ": " + set + ": " + key +
                        " would change the world (the model, camera or robot), which a reset "
                        "keeps; a reset may set initial.*, desired.*, servo.*, success.* and "
                        "perturbations.* (make a new Session for the others)");
}

Eigen::Vector3d Finite3(const py::handle& obj, const std::string& what) {
  const Eigen::VectorXd v = NumbersArg(obj, what, 3, "3 numbers");
  if (!v.allFinite()) throw py::value_error(what + ": must be 3 finite numbers");
  return v;
}

}  // namespace

ResetOptions ResetOptionsArg(const py::handle& options) {
  ResetOptions out;
  if (options.is_none()) return out;
  if (!py::isinstance<py::dict>(options)) {
    throw py::type_error("options: must be a dict (keys initial, set) or None, got " +
                         TypeName(options));
  }
  const py::dict d = py::reinterpret_borrow<py::dict>(options);
  CheckKeys(d, "options", {"initial", "set"});
  if (d.contains("set")) {
    out.sets = SetsArg(d["set"], "options['set']");
    for (const std::string& s : out.sets) CheckResettable(s, "options['set']");
  }
  if (d.contains("initial")) {
    const py::handle initial = d["initial"];
    if (!py::isinstance<py::dict>(initial)) {
      throw py::type_error("options['initial']: must be a dict (keys translation_m, rotation_deg), "
                           "got " + TypeName(initial));
    }
    const py::dict i = py::reinterpret_borrow<py::dict>(initial);
    CheckKeys(i, "options['initial']", {"translation_m", "rotation_deg"});
    if (i.contains("translation_m")) {
      out.translation_m = Finite3(i["translation_m"], "options['initial']['translation_m']");
    }
    if (i.contains("rotation_deg")) {
      out.rotation_deg = Finite3(i["rotation_deg"], "options['initial']['rotation_deg']");
    }
  }
  return out;
}

std::optional<campaign::SamplerConfig> SamplerArg(const py::handle& obj, const std::string& what) {
  if (obj.is_none()) return std::nullopt;
  if (!py::isinstance<py::dict>(obj)) {
    throw py::type_error(what + ": must be a dict with a campaign's sampler keys or None, got " +
                         TypeName(obj));
  }
  // YAML reads JSON; errors name "<initial_sampler>" and the key path (io/strict_yaml.h).
  const YAML::Node node = strict_yaml::LoadYamlText(PyToJson(obj).dump(), "<" + what + ">");
  const strict_yaml::Context ctx{"<" + what + ">", {}};
  campaign::SamplerConfig c;
  ReadYamlFields(ctx, node, "", [&](FieldVisitor& v) { campaign::Fields(v, c); });
  campaign::NormalizeSampler(&c);
  return c;
}

}  // namespace pmvs::python
