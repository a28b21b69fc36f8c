#include "plant/raycast_plant.h"

#include <cmath>

#include "core/error.h"
#include "core/plane_raster.h"
#include "core/plane_warp.h"
#include "io/image_io.h"
#include "robot/world_file.h"
#include "schema/fields.h"
#include "scenario/scenario_poses.h"

namespace pmvs {
namespace {

class RaycastPlant : public ServoPlant {
 public:
  explicit RaycastPlant(const Scenario& s)
      : texture_(RgbToGray(ReadTexturePng(s.texture))),
        texture_width_(s.target.size_m),
        raster_(texture_, texture_width_),
        reference_(s.camera.raster == CameraConfig::Raster::kReference),
        world_T_target_(BodyToCvTarget(TargetWorldPose(s))),
        max_linear_(s.robot.max_linear_speed),
        max_angular_(s.robot.max_angular_speed) {
    k_ = PinholeFromFovy(s.camera.width, s.camera.height, s.camera.fovy_deg);
    opt_.width = s.camera.width;
    opt_.height = s.camera.height;
    opt_.supersample = s.camera.supersample;
    raster_opt_.width = s.camera.width;
    raster_opt_.height = s.camera.height;
    raster_opt_.supersample = s.camera.supersample;
    raster_opt_.threads = s.camera.threads;
  }

  // The camera (plant/camera.h): the plane ray-cast on the CPU.
  const Intrinsics& intrinsics() const override { return k_; }
  GrayImage RenderGray() override {
    if (reference_) return WarpPlane(texture_, texture_width_, TargetInCamera(), k_, opt_);
    GrayImage image;
    raster_.Render(TargetInCamera(), k_, raster_opt_, &image);
    return image;
  }
  void RenderGrayDepth(GrayImage* gray, DepthImage* depth) override {
    if (reference_) {
      *gray = WarpPlane(texture_, texture_width_, TargetInCamera(), k_, opt_);
      raster_.Render(TargetInCamera(), k_, raster_opt_, nullptr, depth);
      return;
    }
    raster_.Render(TargetInCamera(), k_, raster_opt_, gray, depth);
  }
  RgbImage RenderRgb() override {
    const GrayImage g = RenderGray();
    RgbImage rgb;
    rgb.width = static_cast<int>(g.cols());
    rgb.height = static_cast<int>(g.rows());
    rgb.data.resize(3 * g.size());
    for (int v = 0; v < rgb.height; ++v) {
      for (int u = 0; u < rgb.width; ++u) {
        const float x = std::round(std::clamp(g(v, u), 0.0f, 255.0f));
        std::uint8_t* p = rgb.pixel(u, v);
        p[0] = p[1] = p[2] = static_cast<std::uint8_t>(x);
      }
    }
    return rgb;
  }
  std::string RendererDescription() const override {
    const std::string n = std::to_string(raster_opt_.supersample);
    if (reference_) return "ray-cast plane (core/plane_warp, " + n + " x " + n + " sub-samples; no GL)";
    return "ray-cast plane (core/plane_raster, " + std::string(SimdPathName(ActiveSimdPath())) +
           ", " + n + " x " + n + " sub-samples, trilinear mipmaps, " +
           std::to_string(raster_opt_.threads) + (raster_opt_.threads == 1 ? " thread" : " threads") +
           "; no GL)";
  }

  // The carrier (plant/carrier.h): the free camera, moved exactly by the twist.
  Eigen::Isometry3d CameraPose() const override { return world_T_camera_; }
  void PlaceCamera(const Eigen::Isometry3d& world_T_camera) override {
    world_T_camera_ = world_T_camera;
    speed_ = 0;
  }
  FrameMotion Move(const Vector6d& v_c, double dt) override {
    const Eigen::Isometry3d T0 = world_T_camera_;
    const Vector6d v = SaturateTwist(v_c, max_linear_, max_angular_);
    world_T_camera_ = T0 * ExpTwist(v, dt);
    time_ += dt;
    speed_ = v.norm();
    FrameMotion f;
    f.achieved = LogTwist(T0.inverse() * world_T_camera_) / dt;
    const double n = v_c.norm();
    if (n >= kTrackingFloor) f.tracking_error = (f.achieved - v_c).norm() / n;
    return f;
  }
  double Speed() const override { return speed_; }
  Vector6d JointPositions() const override { return Vector6d::Constant(NAN); }
  Vector6d JointVelocities() const override { return Vector6d::Constant(NAN); }

  // The world (plant/world.h): the target alone; no MuJoCo world for the perturbations.
  const Eigen::Isometry3d& world_T_target() const override { return world_T_target_; }
  double time() const override { return time_; }
  void Reset() override {
    world_T_camera_ = Eigen::Isometry3d::Identity();
    speed_ = 0;
    time_ = 0;
  }

  // No MuJoCo world: the mechanisms that act on it refuse to be built (perturb/perturbation.h,
  // RequireWorld).
  std::unique_ptr<PerturbationEngine> MakePerturbations(const Scenario& s) override {
    return MakePerturbationEngine(s.perturbations, PerturbationContextOf(s), nullptr);
  }
  void ApplyTeachPerturbations(PerturbationEngine& e) override { e.ApplyTeach(nullptr); }
  void ApplyWorldPerturbations(PerturbationEngine& e) override { e.ApplyWorld(nullptr, time_); }

 private:
  GrayImage texture_;
  double texture_width_;
  PlaneRaster raster_;
  bool reference_;
  PlaneRasterOptions raster_opt_;
  Eigen::Isometry3d world_T_target_;
  Eigen::Isometry3d world_T_camera_ = Eigen::Isometry3d::Identity();
  Intrinsics k_;
  PlaneWarpOptions opt_;
  double max_linear_, max_angular_;
  double speed_ = 0, time_ = 0;
};

}  // namespace

std::unique_ptr<ServoPlant> MakeRaycastPlant(const Scenario& s) {
  if (IsWorldFile(s.scene))
    throw InputError(s.scene + ": robot.model raycast renders the plane scene only, not a world");
  if (s.target.shape.kind != TargetShapeKind::kPlane) {
    throw InputError("target.shape.kind: the ray-cast plant renders the plane only, not '" +
                     FieldVisitor::NameOf(s.target.shape.kind, TargetShapeNames()) +
                     "'; use robot.model free_camera or gantry");
  }
  return std::make_unique<RaycastPlant>(s);
}

}  // namespace pmvs
