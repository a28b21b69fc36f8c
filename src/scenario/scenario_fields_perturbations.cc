// The `perturbations` section's schema: typed, range-checked events, so a bad event fails before
// the run. What they do to a run lives in src/perturb.
#include <climits>
#include <cstdint>
#include <string>

#include "scenario/scenario.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

// A light event; `timed` = false for teach_lighting, whose events have no times.
void LightFields(FieldVisitor& v, LightingEvent& e, bool timed) {
  v.String("light", e.light,
           [](const std::string& light) { return light.empty() ? "must name a light" : ""; });
  v.Vector("diffuse", e.diffuse, NonNegative(), /*scalar_ok=*/true);
  v.Vector("ambient", e.ambient, NonNegative(), /*scalar_ok=*/true);
  v.Vector("specular", e.specular, NonNegative(), /*scalar_ok=*/true);
  v.Vector("position", e.position, AnyFinite());
  v.Vector("direction", e.direction, AnyFinite());
  v.Check(!e.direction || e.direction->norm() >= 1e-9, "direction", "must not be the zero vector");
  if (timed) {
    v.Double("start_s", e.start_s, NonNegative());
    v.Double("end_s", e.end_s, NonNegative());
    v.OneOf("kind", e.kind, {"step", "ramp", "sine"});
    v.Double("frequency_hz", e.frequency_hz, NonNegative());
    v.Double("amplitude", e.amplitude, NonNegative());
    v.Check(!e.end_s || *e.end_s > e.start_s, "end_s", "must be later than start_s");
    v.Check(e.kind != "ramp" || e.end_s, "end_s", "a ramp needs end_s");
    v.Check(e.kind != "sine" || e.frequency_hz > 0, "frequency_hz",
            "a sine needs frequency_hz > 0");
  }
  v.Check(e.diffuse || e.ambient || e.specular || e.position || e.direction, "",
          "changes nothing: give diffuse, ambient, specular, position or direction");
}

void WaypointFields(FieldVisitor& v, std::vector<OccluderWaypoint>& path, std::size_t i) {
  OccluderWaypoint& w = path[i];
  v.Double("t_s", w.t_s, NonNegative());
  v.Vector("position_m", w.position_m, AnyFinite());
  v.Require("position_m", "is required");
  v.Check(i == 0 || w.t_s > path[i - 1].t_s, "t_s", "must be later than the previous waypoint's");
}

}  // namespace

void Fields(FieldVisitor& v, MaterialPerturbation& m) {
  v.Double("specular", m.specular, Fraction());
  v.Double("shininess", m.shininess, Fraction());
  v.Double("reflectance", m.reflectance, Fraction());
}

void Fields(FieldVisitor& v, Occluder& o) {
  v.OneOf("shape", o.shape, {"box", "sphere", "cylinder"});
  v.Vector("size", o.size, Positive());
  v.Vector("rgba", o.rgba, Fraction());
  ListRule waypoints;
  waypoints.min_items = 1;
  waypoints.required = true;
  waypoints.too_few = "needs at least one waypoint {t_s, position_m}";
  v.ListOf("path", o.path, waypoints, [&](FieldVisitor& p, OccluderWaypoint&, std::size_t i) {
    WaypointFields(p, o.path, i);
  });
}

void Fields(FieldVisitor& v, StaticOcclusion& s) {
  v.Require("rect_uv", "is required: [u0, v0, u1, v1]");
  v.Vector("rect_uv", s.rect_uv, Fraction());
  v.Check(s.rect_uv[2] > s.rect_uv[0] && s.rect_uv[3] > s.rect_uv[1], "rect_uv",
          "must have u0 < u1 and v0 < v1");
  v.Double("gray", s.gray, Range{0, 255, false, false, "must be a number in [0, 255]"});
}

void Fields(FieldVisitor& v, SensorPerturbation& s) {
  v.Double("noise_sigma", s.noise_sigma, NonNegative());
  v.Bool("quantize", s.quantize);
  v.Double("blur_sigma_px", s.blur_sigma_px, NonNegative());
  v.Double("vignetting", s.vignetting, Fraction());
  v.Int("latency_frames", s.latency_frames, 0, 1000);
  v.Int("seed", s.seed, 0, INT32_MAX);
}

void Fields(FieldVisitor& v, CalibrationPerturbation& c) {
  v.Double("fx_scale", c.fx_scale, Positive());
  v.Double("fy_scale", c.fy_scale, Positive());
  v.Double("cx_offset_px", c.cx_offset_px, AnyFinite());
  v.Double("cy_offset_px", c.cy_offset_px, AnyFinite());
  v.Double("zstar_scale", c.zstar_scale, Positive());
  v.Vector("hand_eye_rotation_deg", c.hand_eye_rotation_deg, AnyFinite());
}

void Fields(FieldVisitor& v, RobotPerturbation& r) {
  v.Double("joint_velocity_saturation", r.joint_velocity_saturation, Positive());
  v.Double("control_rate_hz", r.control_rate_hz, Positive());
}

void Fields(FieldVisitor& v, Perturbations& p) {
  v.ListOf("lighting", p.lighting, {},
           [](FieldVisitor& e, LightingEvent& event, std::size_t) { LightFields(e, event, true); });
  v.ListOf(
      "teach_lighting", p.teach_lighting, {},
      [](FieldVisitor& e, LightingEvent& event, std::size_t) { LightFields(e, event, false); });
  v.Optional("material", p.material,
             [](FieldVisitor& m, MaterialPerturbation& material) { Fields(m, material); });
  v.ListOf("occluders", p.occluders, {},
           [](FieldVisitor& o, Occluder& occluder, std::size_t) { Fields(o, occluder); });
  ListRule one_or_many;
  one_or_many.single_map_ok = true;  // one rectangle as a map, or several as a list of maps
  v.ListOf("static_occlusion", p.static_occlusion, one_or_many,
           [](FieldVisitor& s, StaticOcclusion& rect, std::size_t) { Fields(s, rect); });
  v.Struct("sensor", p.sensor);
  v.Struct("calibration", p.calibration);
  v.Struct("robot", p.robot);
}

}  // namespace pmvs
