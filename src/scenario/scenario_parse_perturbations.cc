// The `perturbations` section: typed, range-checked events. What they do to a run lives in
// src/perturb; here they are only read and validated, so a bad event fails before the run.
#include <string>
#include <vector>

#include "scenario/scenario_internal.h"

namespace pmvs::scenario_internal {
namespace {

using scenario_yaml::AnyFinite;
using scenario_yaml::Context;
using scenario_yaml::Fail;
using scenario_yaml::Fraction;
using scenario_yaml::MapReader;
using scenario_yaml::NonNegative;
using scenario_yaml::Positive;
using scenario_yaml::Range;

std::string Item(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// A light event; `timed` = false for teach_lighting, whose events have no times.
LightingEvent ParseLight(const Context& ctx, const YAML::Node& node, const std::string& path,
                         bool timed) {
  LightingEvent e;
  MapReader r(ctx, node, path);
  r.String("light", &e.light);
  if (e.light.empty()) Fail(ctx, r.PathOf("light"), r.Get("light"), "must name a light");
  r.Vec3("diffuse", &e.diffuse, NonNegative(), /*scalar_ok=*/true);
  r.Vec3("ambient", &e.ambient, NonNegative(), /*scalar_ok=*/true);
  r.Vec3("specular", &e.specular, NonNegative(), /*scalar_ok=*/true);
  r.Vec3("position", &e.position, AnyFinite());
  r.Vec3("direction", &e.direction, AnyFinite());
  if (e.direction) {
    if (e.direction->norm() < 1e-9) {
      Fail(ctx, r.PathOf("direction"), r.Get("direction"), "must not be the zero vector");
    }
    e.direction->normalize();
  }
  if (timed) {
    r.Double("start_s", &e.start_s, NonNegative());
    r.Double("end_s", &e.end_s, NonNegative());
    r.OneOf("kind", &e.kind, {"step", "ramp", "sine"});
    r.Double("frequency_hz", &e.frequency_hz, NonNegative());
    r.Double("amplitude", &e.amplitude, NonNegative());
    if (e.end_s && *e.end_s <= e.start_s) {
      Fail(ctx, r.PathOf("end_s"), r.Get("end_s"), "must be later than start_s");
    }
    if (e.kind == "ramp" && !e.end_s) {
      Fail(ctx, r.PathOf("end_s"), r.Get("end_s"), "a ramp needs end_s");
    }
    if (e.kind == "sine" && e.frequency_hz <= 0) {
      Fail(ctx, r.PathOf("frequency_hz"), r.Get("frequency_hz"), "a sine needs frequency_hz > 0");
    }
  }
  if (!e.diffuse && !e.ambient && !e.specular && !e.position && !e.direction) {
    Fail(ctx, path, node,
         "changes nothing: give diffuse, ambient, specular, position or direction");
  }
  r.Finish();
  return e;
}

std::vector<LightingEvent> ParseLights(MapReader& parent, const std::string& key, bool timed) {
  std::vector<LightingEvent> out;
  const std::string path = parent.PathOf(key);
  auto items = scenario_yaml::ReadSequence(parent.ctx(), parent.Get(key), path);
  for (std::size_t i = 0; i < items.size(); ++i) {
    out.push_back(ParseLight(parent.ctx(), items[i], Item(path, i), timed));
  }
  return out;
}

Occluder ParseOccluder(const Context& ctx, const YAML::Node& node, const std::string& path) {
  Occluder o;
  MapReader r(ctx, node, path);
  r.OneOf("shape", &o.shape, {"box", "sphere", "cylinder"});
  r.Vec3("size", &o.size, Positive());
  YAML::Node rgba = r.Get("rgba");
  if (rgba.IsDefined())
    o.rgba = scenario_yaml::ReadVector(ctx, rgba, r.PathOf("rgba"), 4, Fraction());
  const std::string path_key = r.PathOf("path");
  YAML::Node path_node = r.Get("path");
  auto points = scenario_yaml::ReadSequence(ctx, path_node, path_key);
  if (points.empty())
    Fail(ctx, path_key, path_node, "needs at least one waypoint {t_s, position_m}");
  for (std::size_t i = 0; i < points.size(); ++i) {
    OccluderWaypoint w;
    MapReader p(ctx, points[i], Item(path_key, i));
    p.Double("t_s", &w.t_s, NonNegative());
    p.Vec3("position_m", &w.position_m, AnyFinite());
    if (!p.Has("position_m")) Fail(ctx, p.PathOf("position_m"), points[i], "is required");
    if (!o.path.empty() && w.t_s <= o.path.back().t_s) {
      Fail(ctx, p.PathOf("t_s"), p.Get("t_s"), "must be later than the previous waypoint's");
    }
    p.Finish();
    o.path.push_back(w);
  }
  r.Finish();
  return o;
}

StaticOcclusion ParseStaticOcclusion(const Context& ctx, const YAML::Node& node,
                                     const std::string& path) {
  StaticOcclusion s;
  MapReader r(ctx, node, path);
  YAML::Node rect = r.Get("rect_uv");
  if (!rect.IsDefined()) Fail(ctx, r.PathOf("rect_uv"), node, "is required: [u0, v0, u1, v1]");
  s.rect_uv = scenario_yaml::ReadVector(ctx, rect, r.PathOf("rect_uv"), 4, Fraction());
  if (s.rect_uv[2] <= s.rect_uv[0] || s.rect_uv[3] <= s.rect_uv[1]) {
    Fail(ctx, r.PathOf("rect_uv"), rect, "must have u0 < u1 and v0 < v1");
  }
  r.Double("gray", &s.gray, Range{0, 255, false, false, "must be a number in [0, 255]"});
  r.Finish();
  return s;
}

void ParseSensor(MapReader r, SensorPerturbation* s) {
  r.Double("noise_sigma", &s->noise_sigma, NonNegative());
  r.Bool("quantize", &s->quantize);
  r.Double("blur_sigma_px", &s->blur_sigma_px, NonNegative());
  r.Double("vignetting", &s->vignetting, Fraction());
  r.Int("latency_frames", &s->latency_frames, 0, 1000);
  int seed = static_cast<int>(s->seed);
  r.Int("seed", &seed, 0, INT32_MAX);
  s->seed = static_cast<std::uint64_t>(seed);
  r.Finish();
}

void ParseCalibration(MapReader r, CalibrationPerturbation* c) {
  r.Double("fx_scale", &c->fx_scale, Positive());
  r.Double("fy_scale", &c->fy_scale, Positive());
  r.Double("cx_offset_px", &c->cx_offset_px, AnyFinite());
  r.Double("cy_offset_px", &c->cy_offset_px, AnyFinite());
  r.Double("zstar_scale", &c->zstar_scale, Positive());
  r.Vec3("hand_eye_rotation_deg", &c->hand_eye_rotation_deg, AnyFinite());
  r.Finish();
}

}  // namespace

Perturbations ParsePerturbations(const Context& ctx, const YAML::Node& node,
                                 const std::string& path) {
  Perturbations p;
  MapReader r(ctx, node, path);
  p.lighting = ParseLights(r, "lighting", /*timed=*/true);
  p.teach_lighting = ParseLights(r, "teach_lighting", /*timed=*/false);
  if (r.Has("material")) {
    MaterialPerturbation m;
    MapReader mr(ctx, r.Get("material"), r.PathOf("material"));
    mr.Double("specular", &m.specular, Fraction());
    mr.Double("shininess", &m.shininess, Fraction());
    mr.Double("reflectance", &m.reflectance, Fraction());
    mr.Finish();
    p.material = m;
  } else {
    r.Get("material");  // a known key even when absent
  }
  {
    const std::string key = r.PathOf("occluders");
    auto items = scenario_yaml::ReadSequence(ctx, r.Get("occluders"), key);
    for (std::size_t i = 0; i < items.size(); ++i) {
      p.occluders.push_back(ParseOccluder(ctx, items[i], Item(key, i)));
    }
  }
  {
    // One rectangle as a map, or several as a list of maps.
    const std::string key = r.PathOf("static_occlusion");
    YAML::Node n = r.Get("static_occlusion");
    if (n.IsDefined() && n.IsMap()) {
      p.static_occlusion.push_back(ParseStaticOcclusion(ctx, n, key));
    } else {
      auto items = scenario_yaml::ReadSequence(ctx, n, key);
      for (std::size_t i = 0; i < items.size(); ++i) {
        p.static_occlusion.push_back(ParseStaticOcclusion(ctx, items[i], Item(key, i)));
      }
    }
  }
  ParseSensor(MapReader(ctx, r.Get("sensor"), r.PathOf("sensor")), &p.sensor);
  ParseCalibration(MapReader(ctx, r.Get("calibration"), r.PathOf("calibration")), &p.calibration);
  {
    MapReader rr(ctx, r.Get("robot"), r.PathOf("robot"));
    rr.Double("joint_velocity_saturation", &p.robot.joint_velocity_saturation, Positive());
    rr.Double("control_rate_hz", &p.robot.control_rate_hz, Positive());
    rr.Finish();
  }
  r.Finish();
  return p;
}

}  // namespace pmvs::scenario_internal
