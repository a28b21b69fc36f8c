#include "loop/servo_run.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "control/servo_law.h"
#include "core/error.h"
#include "core/plane_warp.h"
#include "io/atomic_file.h"
#include "io/image_io.h"
#include "io/summary_json.h"
#include "io/versions.h"
#include "loop/control_callback.h"
#include "loop/interrupt.h"
#include "loop/progress.h"
#include "loop/run_log.h"
#include "loop/servo_world.h"
#include "perturb/perturbation_engine.h"
#include "scenario/scenario_poses.h"

namespace pmvs {
namespace {

using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}
double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// True when a pixel within margin of the image border is brighter than the background: the
// constant-border assumption of eq. (26) is then broken.
bool TouchesBorder(const GrayImage& I, int margin, float threshold = 2.0f) {
  const int w = I.cols(), h = I.rows(), b = std::max(1, margin);
  return (I.topRows(b) > threshold).any() || (I.bottomRows(b) > threshold).any() ||
         (I.leftCols(b) > threshold).any() || (I.rightCols(b) > threshold).any() ||
         (w == 0 || h == 0);
}

GrayImage AbsDiff(const GrayImage& a, const GrayImage& b) { return (a - b).abs(); }

std::string FramePath(const std::string& dir, const char* stem, int i) {
  char name[64];
  std::snprintf(name, sizeof(name), "%s_%05d.png", stem, i);
  return dir + "/frames/" + name;
}

}  // namespace

RunResult RunServo(const Scenario& sc, const RunOptions& opt) {
  RunResult res;
  res.out_dir = opt.out_dir.empty() ? sc.output.dir : opt.out_dir;
  const std::string dir = res.out_dir;
  CheckWritableDir(dir);  // before anything slow, so a bad folder fails at once
  std::filesystem::remove(dir + "/summary.json");
  if (opt.write_frames) CheckWritableDir(dir + "/frames");

  std::unique_ptr<ServoLaw> law = MakeServoLaw(sc.servo);
  std::unique_ptr<ServoWorld> world = CreateServoWorld(sc);
  // Perturbations (src/perturb, docs/robustness.md): world, sensor and controller side.
  std::unique_ptr<PerturbationEngine> perturb = MakePerturbationEngine(sc, world->m());
  perturb->set_texture_uploader([&world](int id) { world->renderer->UploadTexture(id); });
  const Intrinsics k_ctl = perturb->ControllerIntrinsics(world->k);
  // --video: the external view too, every frame_every frames (every frame when that is 0).
  const int overview_cam =
      opt.video && opt.write_frames ? mj_name2id(world->m(), mjOBJ_CAMERA, "overview") : -1;
  if (opt.video && opt.write_frames && overview_cam < 0)
    throw InputError("--video: the scene has no camera named \"overview\"");
  const int video_every = std::max(1, sc.output.frame_every);
  const Eigen::Isometry3d w_T_des = world->world_T_target * DesiredTargetPose(sc).inverse();
  const Eigen::Isometry3d w_T_init = world->world_T_target * InitialTargetPose(sc).inverse();

  // Teach: render the desired view, as a robot is taught by showing.
  world->PlaceCamera(w_T_des);
  perturb->ApplyTeach(world->m(), world->d());
  const GrayImage desired = world->RenderGray();
  Plane plane_des = PlaneFromPose(world->TargetInCamera());
  const double zscale = perturb->ControllerZstar(1.0 / plane_des.C) * plane_des.C;
  plane_des.A /= zscale, plane_des.B /= zscale, plane_des.C /= zscale;
  law->Teach(desired, k_ctl, plane_des);
  world->PlaceCamera(w_T_init);
  if (opt.write_frames) WritePng(dir + "/desired.png", desired);

  InstallInterruptHandlers();
  ControlState ctl;
  ctl.site_id = world->scene.site_id;
  ctl.gravity_compensation = sc.physics.gravity_compensation;
  ctl.mapping.max_damping = std::max(ctl.mapping.max_damping, sc.robot.damping);
  ScopedControlCallback callback(&ctl);
  RunLog log(dir + "/log.csv", law->FeatureNames());

  mjModel* m = world->m();
  mjData* d = world->d();
  const int substeps =
      std::max(1, static_cast<int>(std::lround(1.0 / (sc.camera.rate_hz * m->opt.timestep))));
  std::vector<double> t_render, t_feat, t_ctrl, t_iter;
  RunStatus status = RunStatus::kMaxIterations;
  std::string message;
  double e0 = -1, e_prev = INFINITY;
  int growing = 0, it = 0, border_frames = 0;
  ServoCommand cmd;
  GrayImage img;
  Progress progress(opt.progress, sc.servo.max_iterations);
  for (it = 0; it < sc.servo.max_iterations; ++it) {
    const auto t0 = Clock::now();
    perturb->ApplyWorld(m, d, d->time);
    img = perturb->ProcessImage(world->RenderGray(), it);
    const auto t1 = Clock::now();
    ServoFrame f;
    f.image = &img;
    f.k = k_ctl;
    f.iteration = it;
    f.t = d->time;
    f.true_plane = PlaneFromPose(world->TargetInCamera());
    cmd = law->Step(f);
    const auto t2 = Clock::now();

    FrameRecord rec;
    rec.iteration = it;
    rec.t = d->time;
    rec.cmd = &cmd;
    rec.q = Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq).head(6);
    rec.qdot = Eigen::Map<Eigen::VectorXd>(d->qvel, m->nv).head(6);
    rec.pose = ComputePoseError(w_T_des, world->CameraPose());
    rec.border_touch = TouchesBorder(img, sc.servo.border.margin_px);
    rec.joint_limit = ctl.last.stopped_at_limit;
    border_frames += rec.border_touch;
    if (opt.write_frames) {
      if (it == 0) WritePng(dir + "/initial.png", img);
      if ((sc.output.frame_every > 0 && it % sc.output.frame_every == 0) ||
          (overview_cam >= 0 && it % video_every == 0)) {
        WritePng(FramePath(dir, "frame", it), img);
        if (sc.output.save_diff) WritePng(FramePath(dir, "diff", it), AbsDiff(img, desired));
      }
      if (overview_cam >= 0 && it % video_every == 0)
        WritePng(FramePath(dir, "overview", it), world->renderer->RenderRgb(d, overview_cam));
    }

    // Stop conditions, checked before anything reaches the joints.
    bool stop = true;
    if (InterruptRequested()) {
      status = RunStatus::kInterrupted;
      message = "interrupted by a signal";
    } else if (cmd.status == LawStatus::kTargetLost) {
      status = RunStatus::kTargetLost;
    } else if (cmd.status == LawStatus::kSingular) {
      status = RunStatus::kSingular;
    } else if (cmd.status == LawStatus::kNonFinite || !cmd.v.allFinite()) {
      status = RunStatus::kNonFinite;
    } else if (rec.border_touch && sc.servo.border.policy == "stop") {
      status = RunStatus::kBorder;
      message = "the target touches the image border (constant-border assumption broken)";
    } else if (cmd.error_norm < cmd.tolerance &&
               std::max(cmd.v.norm(), rec.qdot.norm()) < sc.servo.still_velocity) {
      status = RunStatus::kConverged;
    } else if (rec.joint_limit) {
      status = RunStatus::kJointLimit;
      message = "a joint reached its position limit";
    } else {
      if (e0 < 0) e0 = cmd.error_norm;
      growing = cmd.error_norm > e_prev ? growing + 1 : 0;
      e_prev = cmd.error_norm;
      stop = growing >= sc.servo.divergence_frames || cmd.error_norm > 5 * e0 + 1e-12;
      if (stop) {
        status = RunStatus::kDiverged;
        message = "feature error grew for " + std::to_string(growing) + " frames";
      }
    }
    if (stop && message.empty()) message = cmd.message;
    if (stop) cmd.v.setZero();
    log.Write(rec);
    if (stop) break;

    ctl.v_c = perturb->HoldCommand(perturb->ControllerTwistToCamera(cmd.v), it);
    for (int k = 0; k < substeps; ++k) mj_step(m, d);
    const auto t3 = Clock::now();
    t_render.push_back(Ms(t0, t1));
    t_feat.push_back(Ms(t1, t2));
    t_ctrl.push_back(Ms(t2, t3));
    t_iter.push_back(Ms(t0, t3));
    progress.Update(it, cmd.error_norm);
  }
  progress.Finish();
  ctl.v_c.setZero();
  log.Close();
  const PoseError final_pose = ComputePoseError(w_T_des, world->CameraPose());
  if (opt.write_frames) {
    WritePng(dir + "/final.png", img);
    WritePng(dir + "/final_diff.png", AbsDiff(img, desired));
  }

  nlohmann::json& s = res.summary;
  s["status"] = RunStatusName(status);
  s["message"] = message;
  s["iterations"] = it;
  s["sim_time_s"] = d->time;
  s["final_pose_error"] = ToJson(final_pose);
  s["final_feature_error_norm"] = cmd.error_norm;
  s["final_feature_error"] = std::vector<double>(cmd.e.data(), cmd.e.data() + cmd.e.size());
  s["feature_names"] = law->FeatureNames();
  s["law"] = sc.servo.law;
  s["law_details"] = law->Summary();
  s["border_touch_frames"] = border_frames;
  s["interaction_uses_true_plane"] = sc.servo.interaction != "desired";
  s["timing"] = {{"render_ms", Median(t_render)}, {"features_ms", Median(t_feat)},
                 {"control_ms", Median(t_ctrl)}, {"iteration_ms", Median(t_iter)},
                 {"note", "medians; features_ms = law step (moments, features, pinv), "
                          "control_ms = physics steps with the Jacobian mapping"}};
  s["intrinsics"] = {{"fx", world->k.fx}, {"fy", world->k.fy}, {"cx", world->k.cx},
                     {"cy", world->k.cy}};
  s["gl"] = world->renderer->gl().description();
  s["scenario"] = ToJson(sc);
  s["versions"] = SoftwareVersions();
  WriteJsonAtomic(dir + "/summary.json", s);
  res.status = status;
  res.iterations = it;
  return res;
}

}  // namespace pmvs
