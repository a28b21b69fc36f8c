// One servo run in named steps (docs/stop_rules.md for the stop policy):
//   Prepare   the world (scene, robot model, renderer), the law, the perturbations, the poses;
//   Teach     render the desired view and give it to the law;
//   Observe   render -> law -> stop policy, once per camera frame;
//   Act       the frame's twist -> robot motion -> log row, then the next Observe;
//   Summarize summary.json from the verdict, the last command and the recorder.
#include "loop/servo_session.h"

#include <cmath>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/plane_warp.h"
#include "io/atomic_file.h"
#include "io/output_lock.h"
#include "io/summary_json.h"
#include "io/versions.h"
#include "loop/arrival.h"
#include "loop/failure_cause.h"
#include "loop/interrupt.h"
#include "loop/run_recorder.h"
#include "loop/stop_policy.h"
#include "perturb/perturbation_engine.h"
#include "plant/servo_plant.h"
#include "plant/world_resolve.h"
#include "scenario/scenario_poses.h"
#include "schema/fields.h"

namespace pmvs {
namespace {

using Clock = RunRecorder::Clock;

// True when a pixel within margin of the image border is brighter than the background: the
// constant-border assumption of eq. (26) is then broken.
bool TouchesBorder(const GrayImage& I, int margin, float threshold = 2.0f) {
  const int w = I.cols(), h = I.rows(), b = std::max(1, margin);
  return (I.topRows(b) > threshold).any() || (I.bottomRows(b) > threshold).any() ||
         (I.leftCols(b) > threshold).any() || (I.rightCols(b) > threshold).any() ||
         (w == 0 || h == 0);
}

// One process per output folder (io/output_lock.h), taken before anything in it is touched;
// none when nothing is written (RunOptions::write_files).
std::unique_ptr<OutputLock> LockOutput(const std::string& dir, const RunOptions& o) {
  if (!o.write_files) return nullptr;
  CheckWritableDir(dir);
  return std::make_unique<OutputLock>(dir);
}

// Without files there are no images either, and the log is kept in memory.
RunOptions Effective(RunOptions o) {
  if (!o.write_files) o.write_frames = false, o.video = false, o.keep_log = true;
  return o;
}

std::string OutDir(const Scenario& sc, const RunOptions& o) {
  return o.out_dir.empty() ? sc.output.dir : o.out_dir;
}

}  // namespace

// What teaching left, kept for a reset that shows the law the same desired view again.
struct TaughtView {
  GrayImage desired;
  DepthImage depth;  // when the law asked for the desired view's depth
};

struct ServoSession::State {
  State(const Scenario& s, const RunOptions& o, std::unique_ptr<ServoPlant> kept = nullptr)
      : given(s),
        sc(ResolveWorld(s)),
        opt(Effective(o)),
        lock(LockOutput(OutDir(sc, opt), opt)),
        dir(opt.write_files ? RunRecorder::CheckOutput(OutDir(sc, opt), opt,
                                                       opt.force || sc.output.overwrite)
                            : std::string()),
        law(MakeServoLaw(sc.servo)),
        plant(kept ? std::move(kept) : MakeServoPlant(sc)),
        camera(*plant), carrier(*plant), world(*plant),
        recorder(sc, opt, dir, camera),
        windows(MakeStopWindows(sc.servo.stop, LawGain(*law, sc.servo), 1.0 / sc.camera.rate_hz)),
        stop(sc.servo, windows) {}

  // Copies (a session outlives its caller's arguments): as given, which a reset compares, and
  const Scenario given, sc;  // with a world resolved to the pose convention (plant/world_resolve.h)
  const RunOptions opt;
  std::unique_ptr<OutputLock> lock;  // held until the run ends
  std::string dir;
  std::unique_ptr<ServoLaw> law;
  std::unique_ptr<ServoPlant> plant;
  // The plant by concern (plant/servo_plant.h): each step uses the narrowest.
  PlantCamera& camera;
  PlantCarrier& carrier;
  PlantWorld& world;
  RunRecorder recorder;
  StopWindows windows;
  StopPolicy stop;
  std::unique_ptr<PerturbationEngine> perturb;
  Intrinsics k_ctl;
  Eigen::Isometry3d w_T_des, w_T_init;
  ServoCommand cmd;
  GrayImage image;
  DepthImage depth;  // the frame's depth, when the law asked for it
  // The observed frame, waiting for its twist.
  int it = 0;
  FrameRecord rec;
  FrameMotion arrived;  // the motion that led to this frame
  Clock::time_point t0, t1, t2;
  std::optional<StopVerdict> verdict;
  int iterations = 0;
  bool truncated = false;
  std::optional<RunResult> result;
  TaughtView taught;
};

namespace {

using State = ServoSession::State;

void Prepare(State& r) {
  // Perturbations: world, sensor and controller side (src/perturb).
  r.perturb = r.world.MakePerturbations(r.sc);
  r.k_ctl = r.perturb->ControllerIntrinsics(r.camera.intrinsics());
  r.w_T_des = r.world.world_T_target() * DesiredTargetPose(r.sc).inverse();
  r.w_T_init = r.world.world_T_target() * InitialTargetPose(r.sc).inverse();
}

// Render the desired view, as a robot is taught by showing, then go to the initial pose. With
// `seen`, the view of an earlier run of the same world, desired pose and world-side perturbations
// (ServoSession::Reset), the camera goes through the same motions but the view is not rendered
// again.
void Teach(State& r, const TaughtView* seen = nullptr) {
  r.carrier.PlaceCamera(r.w_T_des);
  r.world.ApplyTeachPerturbations(*r.perturb);
  const DepthNeeds needs = r.law->DepthNeeded();
  const bool depth = needs.at_teach || r.recorder.WantsDepth();
  if (seen && (!depth || seen->depth.size())) {
    r.taught = *seen;
  } else if (depth) {
    r.camera.RenderGrayDepth(&r.taught.desired, &r.taught.depth);
    r.perturb->ProcessTaughtDepth(&r.taught.depth);  // the same RGB-D camera takes it
  } else {
    r.taught.desired = r.camera.RenderGray();
  }
  const GrayImage& desired = r.taught.desired;
  Plane plane_des = PlaneFromPose(r.plant->TargetInCamera());
  const double zscale = r.perturb->ControllerZstar(1.0 / plane_des.C) * plane_des.C;
  plane_des.A /= zscale, plane_des.B /= zscale, plane_des.C /= zscale;
  r.law->Teach(desired, r.k_ctl,
               TaughtDepth(plane_des, needs.at_teach ? &r.taught.depth : nullptr));
  r.carrier.PlaceCamera(r.w_T_init);
  r.recorder.Taught(desired, r.law->FeatureNames(), r.law->DiagnosticNames(),
                    r.taught.depth.size() ? &r.taught.depth : nullptr);
  for (FrameObserver* o : r.opt.observers) {
    o->Taught(desired, r.taught.depth.size() ? &r.taught.depth : nullptr);
  }
  for (const std::string& warning : r.law->Warnings()) {
    std::fprintf(stderr, "pmvs: warning: %s\n", warning.c_str());
  }
}

// Camera frame `it`: render, the law's command, the stop policy. A stopping frame is logged at
// once, with a zero twist (nothing reaches the robot after a stop).
void Observe(State& r, int it) {
  r.it = it;
  r.t0 = Clock::now();
  r.world.ApplyWorldPerturbations(*r.perturb);
  if (r.law->DepthNeeded().per_frame || r.opt.render_depth || r.recorder.WantsDepth()) {
    GrayImage gray;
    r.camera.RenderGrayDepth(&gray, &r.depth);
    r.image = r.perturb->ProcessImage(std::move(gray), it);
    r.perturb->ProcessDepth(&r.depth, it);
  } else {
    r.image = r.perturb->ProcessImage(r.camera.RenderGray(), it);
  }
  r.t1 = Clock::now();
  ServoFrame f;
  f.image = &r.image;
  f.k = r.k_ctl;
  f.iteration = it;
  f.t = r.world.time();
  const Eigen::Isometry3d c_T_t = r.plant->TargetInCamera();
  f.true_plane = PlaneFromPose(c_T_t);
  if (r.depth.size()) f.depth = &r.depth;
  r.cmd = r.law->Step(f);
  r.t2 = Clock::now();

  FrameRecord& rec = r.rec;
  rec = FrameRecord();
  rec.iteration = it;
  rec.t = r.world.time();
  rec.cmd = &r.cmd;
  rec.q = r.carrier.JointPositions();
  rec.qdot = r.carrier.JointVelocities();
  rec.pose = ComputePoseError(r.w_T_des, r.carrier.CameraPose());
  rec.border_touch = TouchesBorder(r.image, r.sc.servo.border.margin_px);
  rec.joint_limit = r.arrived.joint_limit;

  FrameFacts facts;
  facts.cmd = &r.cmd;
  facts.speed = std::max(r.cmd.v.norm(), r.carrier.Speed());
  facts.interrupted = InterruptRequested();
  facts.border_touch = rec.border_touch;
  facts.joint_limit = rec.joint_limit;
  facts.plane_distance_m = r.world.SurfaceDistance(c_T_t);
  facts.camera_pose = r.carrier.CameraPose();
  r.verdict = r.stop.Check(facts);
  if (r.verdict) r.cmd.v.setZero();
  ObservedFrame seen;
  seen.iteration = it;
  seen.t = rec.t;
  seen.image = &r.image;
  seen.depth = r.depth.size() ? &r.depth : nullptr;
  seen.command = &r.cmd;
  seen.record = &rec;
  seen.camera_pose = facts.camera_pose;
  seen.stopping = r.verdict.has_value();
  r.recorder.Observed(seen);
  for (FrameObserver* o : r.opt.observers) o->Observed(seen);
  if (r.verdict) {
    r.recorder.Row(rec, nullptr);
    r.iterations = it;  // the stopping frame is not counted as an iteration
  }
}

// The observed frame's twist v for one frame period, its log row, then the next frame.
void Act(State& r, const Vector6d& v) {
  if (!v.allFinite()) {
    r.cmd.v.setZero();
    r.verdict = StopVerdict{RunStatus::kNonFinite, "twist",
                            "the twist given for frame " + std::to_string(r.it) +
                                " is not finite (not sent to the robot)"};
    r.recorder.Row(r.rec, nullptr);
    r.iterations = r.it;
    return;
  }
  r.cmd.v = v;  // the log shows the twist that was sent
  const Vector6d vc = r.perturb->HoldCommand(r.perturb->ControllerTwistToCamera(v), r.it);
  const FrameMotion motion = r.carrier.Move(vc, 1.0 / r.sc.camera.rate_hz);
  r.rec.tracking_error = motion.tracking_error;
  r.recorder.Row(r.rec, &motion);
  r.recorder.Timing(r.t0, r.t1, r.t2, Clock::now());
  r.arrived = motion;
  if (r.it + 1 >= r.sc.servo.max_iterations) {
    r.verdict = r.stop.OutOfIterations();
    r.iterations = r.sc.servo.max_iterations;
    r.truncated = true;
    return;
  }
  Observe(r, r.it + 1);
}

nlohmann::json Summarize(State& r, StopVerdict verdict, int iterations) {
  const ServoCommand& cmd = r.cmd;
  const PoseError final_error = ComputePoseError(r.w_T_des, r.carrier.CameraPose());
  const bool success = JudgeArrival(r.sc.success, final_error, &verdict);
  const CauseEvidence evidence{success, &r.stop.errors(), &r.stop.jumps(), r.windows,
                               &r.recorder.robot_trace()};
  nlohmann::json s;
  s["status"] = RunStatusName(verdict.status);
  s["success"] = success;
  s["message"] = verdict.message;
  s["stop_rule"] = verdict.rule;
  s["failure"] = ToJson(ClassifyFailure(verdict, evidence));
  s["iterations"] = iterations;
  s["sim_time_s"] = r.world.time();
  s["final_pose_error"] = ToJson(final_error);
  s["success_tolerance"] = {{"translation_mm", r.sc.success.translation_mm},
                            {"rotation_deg", r.sc.success.rotation_deg}};
  s["error_jumps"] = r.stop.jumps().size();
  s["stop_windows"] = ToJson(r.windows);
  s["warnings"] = r.law->Warnings();
  s["final_feature_error_norm"] = cmd.error_norm;
  s["final_feature_error"] = std::vector<double>(cmd.e.data(), cmd.e.data() + cmd.e.size());
  s["feature_names"] = r.law->FeatureNames();
  s["law"] = r.sc.servo.law;
  s["law_details"] = r.law->Summary();
  s["robot_model"] = r.sc.robot.model;
  s["twist_tracking"] = r.recorder.TrackingJson();
  s["border_touch_frames"] = r.recorder.border_frames();
  const std::optional<Interaction> interaction = r.law->InteractionUsed();
  nlohmann::json interaction_name;  // null for a law without the choice (a runtime law)
  if (interaction) interaction_name = FieldVisitor::NameOf(*interaction, InteractionNames());
  s["interaction"] = interaction_name;
  s["interaction_uses_true_plane"] =
      interaction && *interaction != Interaction::kDesired && r.sc.servo.depth == DepthMode::kPlane;
  s["depth"] = FieldVisitor::NameOf(r.sc.servo.depth, DepthModeNames());
  s["timing"] = r.recorder.TimingJson();
  const Intrinsics& k = r.camera.intrinsics();
  s["intrinsics"] = {{"fx", k.fx}, {"fy", k.fy}, {"cx", k.cx}, {"cy", k.cy}};
  s["gl"] = r.camera.RendererDescription();
  s["scenario"] = ToJson(r.sc);
  s["versions"] = SoftwareVersions();
  return s;
}

}  // namespace

namespace {

// The scenario keys that make the world (the plant's model, renderer and robot): a reset keeps
// them. The keys that make the desired view: the world, the desired pose and the world-side
// perturbations (the sensor, exposure, calibration and robot ones act after the render).
nlohmann::json WorldKeys(const nlohmann::json& j) {
  nlohmann::json w;
  for (const char* k : {"scene", "texture", "camera", "target", "robot", "physics"}) w[k] = j[k];
  return w;
}

nlohmann::json ViewKeys(const nlohmann::json& j) {
  nlohmann::json v = WorldKeys(j);
  v["desired"] = j["desired"];
  v["perturbations"] = j["perturbations"];
  for (const char* k : {"sensor", "exposure", "calibration", "robot"}) v["perturbations"].erase(k);
  return v;
}

void Start(State& r, const TaughtView* seen) {
  Prepare(r);
  Teach(r, seen);
  if (r.opt.handle_signals) InstallInterruptHandlers();
  if (r.sc.servo.max_iterations > 0) Observe(r, 0);
  else r.verdict = r.stop.OutOfIterations(), r.truncated = true;
}

}  // namespace

ServoSession::ServoSession(const Scenario& sc, const RunOptions& opt)
    : r_(std::make_unique<State>(sc, opt)) {
  Start(*r_, nullptr);
}

void ServoSession::Reset(const Scenario& sc, const RunOptions& opt) {
  Finish();
  const nlohmann::json before = ToJson(r_->given), after = ToJson(sc);
  if (WorldKeys(before) != WorldKeys(after)) {
    throw InputError("a reset keeps the world: scene, texture, camera, target, robot and physics "
                     "cannot change (make a new session)");
  }
  std::unique_ptr<State> old = std::move(r_);
  old->world.Reset();
  const bool same_view = ViewKeys(before) == ViewKeys(after);
  const TaughtView seen = std::move(old->taught);
  std::unique_ptr<ServoPlant> plant = std::move(old->plant);
  old.reset();
  r_ = std::make_unique<State>(sc, opt, std::move(plant));
  Start(*r_, same_view ? &seen : nullptr);
}

ServoSession::~ServoSession() = default;

void ServoSession::Step(const Vector6d& v) {
  if (!done()) Act(*r_, v);
}

bool ServoSession::done() const { return r_->verdict.has_value(); }
bool ServoSession::truncated() const { return r_->truncated; }

const RunResult& ServoSession::Finish() {
  State& r = *r_;
  if (r.result) return *r.result;
  if (!r.verdict) {
    r.verdict = StopVerdict{RunStatus::kInterrupted, "closed",
                            "closed before it ended, at frame " + std::to_string(r.it)};
    r.cmd.v.setZero();
    r.recorder.Row(r.rec, nullptr);
    r.iterations = r.it;
  }
  r.recorder.Finish(r.image);
  for (FrameObserver* o : r.opt.observers) o->Ended(r.image);
  RunResult res;
  res.out_dir = r.dir;
  res.summary = Summarize(r, *r.verdict, r.iterations);
  if (r.opt.write_files) WriteJsonAtomic(r.dir + "/summary.json", res.summary);
  res.status = RunStatusFromName(res.summary["status"].get<std::string>());
  res.success = res.summary["success"].get<bool>();
  res.iterations = r.iterations;
  res.log = r.recorder.LogTable();
  r.result = std::move(res);
  r.lock.reset();
  return *r.result;
}

int ServoSession::iteration() const { return r_->it; }
const GrayImage& ServoSession::image() const { return r_->image; }
const DepthImage* ServoSession::depth() const {
  return r_->depth.size() ? &r_->depth : nullptr;
}
const ServoCommand& ServoSession::command() const { return r_->cmd; }
const Intrinsics& ServoSession::intrinsics() const { return r_->k_ctl; }
PoseError ServoSession::pose_error() const { return r_->rec.pose; }
const FrameRecord& ServoSession::record() const { return r_->rec; }
const FrameMotion& ServoSession::motion() const { return r_->arrived; }
Eigen::Isometry3d ServoSession::camera_pose() const { return r_->carrier.CameraPose(); }
const ServoLaw& ServoSession::law() const { return *r_->law; }
RgbImage ServoSession::RenderRgb() { return r_->camera.RenderRgb(); }

}  // namespace pmvs
