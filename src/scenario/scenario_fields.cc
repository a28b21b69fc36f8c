// The scenario's schema: every key of scenario.h once, with its type, range and checks
// (schema/fields.h, docs/schema.md); the servo block's is control/servo_config.cc, the laws' own
// blocks are in their files. The parser, ToJson and the documentation test all walk it;
// scenarios/README.md says what each key means.
#include <cctype>
#include <climits>
#include <cstdio>
#include <string>

#include "scenario/scenario.h"
#include "scenario/scenario_internal.h"
#include "schema/fields.h"

namespace pmvs {

bool scenario_internal::IsValidName(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (unsigned char c : name) {
    if (!std::isalnum(c) && c != '_' && c != '-' && c != '.') return false;
  }
  return true;
}

void Fields(FieldVisitor& v, CameraConfig& c) {
  // At least 64 x 48: the smallest image on which every law runs with its default parameters
  // (servo.pgm's final spread, 0.01 of the width, must reach half a pixel; servo.dom's border and
  // orders need 40 pixels; the moment laws' features are not finite below about 8 x 6).
  v.Int("width", c.width, 64, 16384);
  v.Int("height", c.height, 48, 16384);
  v.Double("fovy_deg", c.fovy_deg, Range{0, 180, true, true, "must be a number in (0, 180)"});
  v.Double("rate_hz", c.rate_hz, Positive());
  v.Int("msaa", c.msaa, 0, 16);
  v.OneOf("gl", c.gl, {"", "osmesa", "egl"});
  v.Enum("raster", c.raster,
         {{"simd", CameraConfig::Raster::kSimd}, {"reference", CameraConfig::Raster::kReference}});
  v.Int("supersample", c.supersample, 1, 8);
  v.Int("threads", c.threads, 1, 256);
}

void Fields(FieldVisitor& v, TargetConfig& t) {
  v.Double("size_m", t.size_m, Positive());
  v.Map("shape", [&](FieldVisitor& s) {
    s.Enum("kind", t.shape.kind, TargetShapeNames());
    s.Double("amplitude_m", t.shape.amplitude_m, AnyFinite());
    s.Double("angle_deg", t.shape.angle_deg, Range{0, 180, true, false, "must be a number in (0, 180]"});
    s.Double("radius_m", t.shape.radius_m, Positive());
    s.Double("step_m", t.shape.step_m, AnyFinite());
    s.Int("grid", t.shape.grid, 4, 512);
  });
  v.Map("pose", [&](FieldVisitor& pose) {
    pose.Vector("position_m", t.position_m, AnyFinite());
    pose.Vector("rotation_deg", t.rotation_deg, AnyFinite());
  });
}

void Fields(FieldVisitor& v, DesiredConfig& d) {
  v.Double("depth_m", d.depth_m, Positive());
  v.Double("rotation_deg", d.rotation_deg, AnyFinite());
}

void Fields(FieldVisitor& v, InitialConfig& i) {
  v.Vector("translation_m", i.translation_m, AnyFinite());
  v.Vector("rotation_deg", i.rotation_deg, AnyFinite());
}

void Fields(FieldVisitor& v, OutputConfig& o) {
  v.String("dir", o.dir, [](const std::string& dir) {
    return dir.empty() ? "must name a folder, got an empty string" : "";
  });
  v.Int("frame_every", o.frame_every, 0, INT_MAX);
  v.Bool("save_diff", o.save_diff);
  v.Bool("depth_frames", o.depth_frames);
  v.Bool("report", o.report);
  v.Bool("overwrite", o.overwrite);
}

void Fields(FieldVisitor& v, SuccessConfig& s) {
  v.Double("translation_mm", s.translation_mm, Positive());
  v.Double("rotation_deg", s.rotation_deg, Positive());
}

void Fields(FieldVisitor& v, Scenario& s) {
  v.String("name", s.name, [](const std::string& name) {
    return scenario_internal::IsValidName(name)
               ? std::string()
               : "must be a non-empty name of letters, digits, '_', '-' and '.', got " + name;
  });
  v.String("description", s.description);
  v.Path("scene", s.scene);
  v.Path("texture", s.texture);
  v.Struct("camera", s.camera);
  v.Struct("target", s.target);
  v.Struct("desired", s.desired);
  v.Struct("initial", s.initial);
  v.Struct("servo", s.servo);
  v.Struct("success", s.success);
  v.Map("physics", [&](FieldVisitor& p) {
    Fields(p, s.physics);
    // One camera frame must span at least one physics step.
    p.Check(s.physics.timestep <= 1.0 / s.camera.rate_hz, "timestep",
            "must not exceed one camera frame (1 / camera.rate_hz = " +
                std::to_string(1.0 / s.camera.rate_hz) + " s)");
    // ... and at most 1e5 of them: a tiny step would make one frame take hours.
    const double substeps = 1.0 / (s.camera.rate_hz * s.physics.timestep);
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "must give at most 1e5 physics steps per camera frame (at least %.3g s at "
                  "camera.rate_hz = %g), got %g s (%.3g steps)",
                  1e-5 / s.camera.rate_hz, s.camera.rate_hz, s.physics.timestep, substeps);
    p.Check(substeps <= 1e5, "timestep", buf);
  });
  v.Struct("robot", s.robot);
  v.Struct("perturbations", s.perturbations);
  v.Struct("output", s.output);
}

}  // namespace pmvs
