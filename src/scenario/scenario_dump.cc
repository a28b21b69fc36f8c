// A resolved Scenario as JSON (for summary.json) and as YAML that parses back to it. The keys are
// the schema's, so a run's summary doubles as a scenario file that reproduces it.
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <string>

#include "scenario/scenario.h"

namespace pmvs {
namespace {

using nlohmann::json;

json Vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

template <typename T>
void PutOpt(json& j, const char* key, const std::optional<T>& v) {
  if (v) j[key] = *v;
}
void PutOpt(json& j, const char* key, const std::optional<Eigen::Vector3d>& v) {
  if (v) j[key] = Vec(*v);
}

json LightJson(const LightingEvent& e, bool timed) {
  json j;
  j["light"] = e.light;
  if (timed) {
    j["start_s"] = e.start_s;
    PutOpt(j, "end_s", e.end_s);
    j["kind"] = e.kind;
    if (e.kind == "sine") {
      j["frequency_hz"] = e.frequency_hz;
      j["amplitude"] = e.amplitude;
    }
  }
  PutOpt(j, "diffuse", e.diffuse);
  PutOpt(j, "ambient", e.ambient);
  PutOpt(j, "specular", e.specular);
  PutOpt(j, "position", e.position);
  PutOpt(j, "direction", e.direction);
  return j;
}

json PerturbationsJson(const Perturbations& p) {
  json j = json::object();
  j["lighting"] = json::array();
  for (const auto& e : p.lighting) j["lighting"].push_back(LightJson(e, true));
  j["teach_lighting"] = json::array();
  for (const auto& e : p.teach_lighting) j["teach_lighting"].push_back(LightJson(e, false));
  if (p.material) {
    json m = json::object();
    PutOpt(m, "specular", p.material->specular);
    PutOpt(m, "shininess", p.material->shininess);
    PutOpt(m, "reflectance", p.material->reflectance);
    j["material"] = m;
  }
  j["occluders"] = json::array();
  for (const auto& o : p.occluders) {
    json path = json::array();
    for (const auto& w : o.path)
      path.push_back({{"t_s", w.t_s}, {"position_m", Vec(w.position_m)}});
    j["occluders"].push_back(
        {{"shape", o.shape}, {"size", Vec(o.size)}, {"rgba", Vec(o.rgba)}, {"path", path}});
  }
  j["static_occlusion"] = json::array();
  for (const auto& s : p.static_occlusion) {
    j["static_occlusion"].push_back({{"rect_uv", Vec(s.rect_uv)}, {"gray", s.gray}});
  }
  const SensorPerturbation& s = p.sensor;
  j["sensor"] = {{"noise_sigma", s.noise_sigma},       {"quantize", s.quantize},
                 {"blur_sigma_px", s.blur_sigma_px},   {"vignetting", s.vignetting},
                 {"latency_frames", s.latency_frames}, {"seed", s.seed}};
  const CalibrationPerturbation& c = p.calibration;
  j["calibration"] = {
      {"fx_scale", c.fx_scale},         {"fy_scale", c.fy_scale},
      {"cx_offset_px", c.cx_offset_px}, {"cy_offset_px", c.cy_offset_px},
      {"zstar_scale", c.zstar_scale},   {"hand_eye_rotation_deg", Vec(c.hand_eye_rotation_deg)}};
  json r = json::object();
  PutOpt(r, "joint_velocity_saturation", p.robot.joint_velocity_saturation);
  PutOpt(r, "control_rate_hz", p.robot.control_rate_hz);
  j["robot"] = r;
  return j;
}

json ServoJson(const ServoConfig& s) {
  json lum = {{"border_px", s.luminance.border_px},
              {"mu_initial", s.luminance.mu_initial},
              {"mu_final", s.luminance.mu_final},
              {"switch_iteration", s.luminance.switch_iteration},
              {"tolerance", s.luminance.tolerance},
              {"method", s.luminance.method}};
  PutOpt(lum, "gain", s.luminance.gain);
  return {{"law", s.law},
          {"features", s.features},
          {"dof", s.dof},
          {"gain", s.gain},
          {"adaptive_gain",
           {{"enabled", s.adaptive_gain.enabled},
            {"at_zero", s.adaptive_gain.at_zero},
            {"at_infinity", s.adaptive_gain.at_infinity},
            {"slope_at_zero", s.adaptive_gain.slope_at_zero}}},
          {"interaction", s.interaction},
          {"max_iterations", s.max_iterations},
          {"tolerance", s.tolerance},
          {"still_velocity", s.still_velocity},
          {"luminance", lum},
          {"hybrid",
           {{"switch_feature_error", s.hybrid.switch_feature_error},
            {"switch_image_error", s.hybrid.switch_image_error}}},
          {"border", {{"policy", s.border.policy}, {"margin_px", s.border.margin_px}}},
          {"lost_m00_fraction", s.lost_m00_fraction},
          {"divergence_frames", s.divergence_frames},
          {"weighted", {{"K", s.weighted.K}}},
          {"intensity_compensation", s.intensity_compensation},
          {"black_level", s.black_level}};
}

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
  json j;
  j["name"] = s.name;
  j["description"] = s.description;
  j["scene"] = s.scene;
  j["texture"] = s.texture;
  const CameraConfig& c = s.camera;
  j["camera"] = {{"width", c.width},     {"height", c.height}, {"fovy_deg", c.fovy_deg},
                 {"rate_hz", c.rate_hz}, {"msaa", c.msaa},     {"gl", c.gl}};
  j["target"] = {
      {"size_m", s.target.size_m},
      {"pose",
       {{"position_m", Vec(s.target.position_m)}, {"rotation_deg", Vec(s.target.rotation_deg)}}}};
  j["desired"] = {{"depth_m", s.desired.depth_m}, {"rotation_deg", s.desired.rotation_deg}};
  j["initial"] = {{"translation_m", Vec(s.initial.translation_m)},
                  {"rotation_deg", Vec(s.initial.rotation_deg)}};
  j["servo"] = ServoJson(s.servo);
  j["physics"] = {{"timestep", s.physics.timestep},
                  {"gravity_compensation", s.physics.gravity_compensation}};
  j["robot"] = {{"joint_velocity_limit", Vec(s.robot.joint_velocity_limit)},
                {"damping", s.robot.damping}};
  j["perturbations"] = PerturbationsJson(s.perturbations);
  j["output"] = {{"dir", s.output.dir},
                 {"frame_every", s.output.frame_every},
                 {"save_diff", s.output.save_diff},
                 {"report", s.output.report}};
  return j;
}

std::string ToYaml(const Scenario& s) {
  YAML::Emitter out;
  Emit(out, ToJson(s));
  return std::string(out.c_str()) + "\n";
}

}  // namespace pmvs
