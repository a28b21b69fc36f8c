// A servo run one frame at a time: the loop of RunServo (loop/servo_run.h) opened up, so that the
// twist of each frame can come from outside (pmvs.Session, docs/python.md). RunServo is this
// session stepped with the law's own twist, so both write the same log.csv and summary.json.
//
//   ServoSession s(scenario, options);   // prepare, teach, observe frame 0
//   while (!s.done()) s.Step(s.command().v);
//   RunResult r = s.Finish();            // final images, summary.json
//   s.Reset(scenario2, options);         // the next run, in the same world
//
// Each observation is one camera frame: the image, the law's command for it (features, error,
// twist) and the stop policy's verdict on it. Step(v) sends v to the robot for one frame, then
// observes the next frame.
#pragma once
#include <memory>

#include "control/servo_law.h"
#include "core/image.h"
#include "loop/pose_error.h"
#include "loop/run_log.h"
#include "loop/servo_run.h"
#include "robot/frame_motion.h"

namespace pmvs {

class ServoSession {
 public:
  // Throws InputError / SetupError as RunServo does (nothing written then).
  ServoSession(const Scenario& scenario, const RunOptions& options);
  ~ServoSession();
  ServoSession(const ServoSession&) = delete;
  ServoSession& operator=(const ServoSession&) = delete;

  // The twist v (the controller's camera frame, as ServoCommand::v) for one frame. A twist that
  // is not finite is never sent: the run stops with status non_finite. No-op once done().
  void Step(const Vector6d& v);
  // The run has stopped: a verdict of the stop policy, or servo.max_iterations frames.
  bool done() const;
  // done() by servo.max_iterations (Gymnasium's "truncated") rather than by a stop rule.
  bool truncated() const;
  // Closes the run (an unfinished one ends `interrupted`, "closed before it ended"), writes the
  // final images and summary.json. Once; later calls return the same result.
  const RunResult& Finish();
  // Finishes this run and starts another of `scenario` in the same world: the plant is reset
  // (PlantWorld::Reset, plant/world.h: the MuJoCo model as built, mj_resetData, the same GL
  // context), then prepare, teach and observe frame 0 as the constructor does, so the run is the
  // one a new session of `scenario` would make, bit for bit. The desired view is rendered again
  // only when the desired pose or a world-side perturbation changed; the law is made anew and
  // taught. The world's keys (scene, texture, camera, target, robot, physics) must not change:
  // InputError. After a throw this ServoSession has no run and must not be used.
  void Reset(const Scenario& scenario, const RunOptions& options);

  // The observed frame: its index, the law's input image (gray 0..255, after the sensor), the
  // law's command (its s, s*, e and twist; v is zero on a stopping frame), the controller's
  // intrinsics, and the true camera pose error.
  int iteration() const;
  const GrayImage& image() const;
  // The frame's metric depth (docs/domain.md, "Depth": Z in metres per pixel, 0 where nothing is
  // seen), as rendered, before any sensor model; null unless the law needs it per frame or
  // RunOptions::render_depth.
  const DepthImage* depth() const;
  const ServoCommand& command() const;
  const Intrinsics& intrinsics() const;
  PoseError pose_error() const;
  // The frame's log row as recorded (joint positions and velocities, pose error, border and
  // joint-limit facts), the motion that led to it (the achieved twist, the joint-velocity
  // scaling; zero before the first move) and world_T_camera now.
  const FrameRecord& record() const;
  const FrameMotion& motion() const;
  Eigen::Isometry3d camera_pose() const;
  // The law, for its interaction matrix (ServoLaw::InteractionMatrix) and names.
  const ServoLaw& law() const;
  // The camera's colour view now (no sensor model), as `pmvs render`.
  RgbImage RenderRgb();

  struct State;  // servo_session.cc

 private:
  std::unique_ptr<State> r_;
};

}  // namespace pmvs
