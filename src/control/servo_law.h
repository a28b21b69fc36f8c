// The servo-law plugin interface. A law is taught the desired image, then turns each camera image
// into a camera twist v_c (CV camera frame, docs/domain.md, "Frames"). Laws are listed in
// control/law_list.inc; adding one is one file, one line there and one test. The run loop hands
// each twist to the plant's carrier (plant/carrier.h, Move): the MuJoCo robots map it to joint
// velocities at every physics step through mjcb_control (robot/control_callback.h), the ray-cast
// plant moves the camera by it exactly.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "control/servo_config.h"
#include "core/image.h"
#include "core/intrinsics.h"
#include "core/inverse_depth.h"
#include "core/pose.h"

namespace pmvs {

// What a law sees at one frame.
struct ServoFrame {
  const GrayImage* image = nullptr;  // gray 0..255, row 0 at the top
  Intrinsics k;                      // the controller's intrinsics (calibration errors included)
  int iteration = 0;
  double t = 0;
  // The true plane of the target in the current camera frame, from the simulator. Only the
  // "current" interaction matrix uses it with servo.depth: plane, and summary.json labels such
  // runs as using it.
  std::optional<Plane> true_plane;
  // The frame's metric depth (plant/camera.h, RenderGrayDepth), when the law asked for it
  // (ServoLaw::DepthNeeded: per_frame); else null.
  const DepthImage* depth = nullptr;
};

// The desired view's depth as a law is taught it.
struct TaughtDepth {
  Plane plane;                      // the taught plane at Z* (servo.depth: plane)
  const DepthImage* map = nullptr;  // rendered at the desired pose, when the law asked for it
  TaughtDepth(const Plane& p, const DepthImage* m = nullptr) : plane(p), map(m) {}  // NOLINT
};

// What depth a law needs from the loop: the desired view's map at teach, the frame's per frame.
struct DepthNeeds {
  bool at_teach = false, per_frame = false;
};
// servo.depth names the images whose depth is measured instead of modelled by the plane
// (docs/domain.md, "Depth"); each image's interaction matrix takes its own image's depth:
//   servo.depth  desired image's L              current image's L
//   plane        the taught plane               the simulator's plane (else the taught one)
//   desired      the desired view's map         as plane
//   current      as plane                       the frame's map
//   mean         the desired view's map         the frame's map
// A law needs a map only for an image whose L it uses (servo.interaction): the desired view's at
// teach, the frame's per frame.
DepthNeeds DepthNeedsOf(DepthMode mode, Interaction interaction);
// The depth of the desired image's L and of the current image's, by the table above. Throws
// MathError when a map is missing (the loop did not render what DepthNeeded asked).
InverseDepth DesiredImageDepth(DepthMode mode, const Plane& taught, const DepthImage* desired_map);
InverseDepth CurrentImageDepth(DepthMode mode, const Plane& taught, const ServoFrame& frame);

// kError: the law itself failed (a law written in Python raised, python/py_law.cc); the message
// says why, and the run ends with status law_error.
enum class LawStatus { kOk, kTargetLost, kSingular, kNonFinite, kError };
const char* LawStatusName(LawStatus s);

struct ServoCommand {
  Vector6d v = Vector6d::Zero();  // camera twist; zero unless status is kOk
  LawStatus status = LawStatus::kOk;
  std::string message;           // why, when status is not kOk
  Eigen::VectorXd s, s_star, e;  // the law's logged features (may be empty for dense laws)
  double error_norm = 0;         // |e|, the quantity the convergence test uses
  double tolerance = 0;          // converged when error_norm < tolerance (the law's own scale)
  double condition = 0;          // condition number of the interaction matrix used
  double m00 = 0;                // photometric area of the current image (0 when unused)
  std::string phase;             // e.g. "moments" or "luminance" for the hybrid law
  // |e| jumped at this frame because a feature changed branch (full-turn alpha took the other
  // branch): errors before and after are not comparable, so the settle and no-progress windows
  // restart here (docs/stop_rules.md).
  bool error_jump = false;
  // The law's own per-frame diagnostics, one per ServoLaw::DiagnosticNames() (log.csv columns
  // after the common ones); empty or NaN when a frame has none.
  Eigen::VectorXd diagnostics;
};

class ServoLaw {
 public:
  virtual ~ServoLaw() = default;
  // The desired image, with the controller's intrinsics and the desired view's depth (its plane,
  // and its depth map when DepthNeeded asks for it at teach).
  virtual void Teach(const GrayImage& desired, const Intrinsics& k, const TaughtDepth& depth) = 0;
  virtual ServoCommand Step(const ServoFrame& frame) = 0;
  // Names of the entries of ServoCommand::s (log.csv columns).
  virtual std::vector<std::string> FeatureNames() const = 0;
  // Names of the entries of ServoCommand::diagnostics, known once the law is taught (log.csv
  // columns; e.g. what decided full-turn alpha's branch, docs/alpha_full_turn.md).
  virtual std::vector<std::string> DiagnosticNames() const { return {}; }
  // Law-specific facts for summary.json (e.g. the hybrid law's switch iteration).
  virtual nlohmann::json Summary() const { return nlohmann::json::object(); }
  // Warnings about the run as taught, said once (stderr and summary.json "warnings"): e.g. a
  // full-turn alpha whose taught image cannot pick a branch.
  virtual std::vector<std::string> Warnings() const { return {}; }
  // The lambda of the law's time constant tau = 1 / lambda, which the stop windows are counted in
  // (docs/stop_rules.md, "Each law's time constant"): a proportional law's gain, a
  // Levenberg-Marquardt law's 1 / time_constant_s; nullopt: servo.moments.gain's (LawGain).
  virtual std::optional<double> TimeConstantGain() const { return std::nullopt; }
  // The interaction matrix the law steps with: servo.interaction, or, unset, the law's own
  // (desired; dom's is mean). summary.json's `interaction`; nullopt for a law without the choice
  // (a runtime law).
  virtual std::optional<Interaction> InteractionUsed() const { return std::nullopt; }
  // The interaction matrix of ServoCommand::s at the last Step (n x 6), for pmvs.Session's
  // observation; empty for a law without one (the dense laws, whose features are the image).
  // A copy: not called in the run loop.
  virtual Eigen::MatrixXd InteractionMatrix() const { return {}; }
  // The depth maps this law needs, which the loop renders for it: the built-in laws follow
  // servo.depth (DepthNeedsOf); a runtime law needs none, and servo.depth must be plane for it.
  virtual DepthNeeds DepthNeeded() const { return {}; }
};

// The law's TimeConstantGain, or else (runtime laws) servo.moments.gain, with the adaptive gain
// its smallest value, at_infinity, the slowest time constant.
double LawGain(const ServoLaw& law, const ServoConfig& config);

using ServoLawFactory = std::unique_ptr<ServoLaw> (*)(const ServoConfig& config);
// The law's parameter block at its defaults, or nullptr for a law without one (NoLawParams).
using LawParamsFactory = std::unique_ptr<LawParams> (*)();
std::unique_ptr<LawParams> NoLawParams();

struct ServoLawInfo {
  std::string name;
  ServoLawFactory make;
  std::string params_key;  // its block is servo.<params_key>; "" when it has none
  LawParamsFactory make_params;
  std::string variant_key;  // the key of its block whose names are its variants; "" for none
  std::string description;
};

// The laws of law_list.inc.
const std::vector<ServoLawInfo>& ServoLawRegistry();
// Throws InputError naming servo.law and the registered laws.
std::unique_ptr<ServoLaw> MakeServoLaw(const ServoConfig& config);

// Laws registered while the program runs (the Python module's pmvs.register_law, docs/python.md).
// They have no parameter block; servo.law, a campaign's laws and MakeServoLaw see them as they
// see the laws of law_list.inc. Registering a name again replaces that runtime law. Throws
// InputError when the name is a law of law_list.inc or not a name (letters, digits, '_').
using RuntimeLawFactory = std::function<std::unique_ptr<ServoLaw>(const ServoConfig&)>;
void RegisterRuntimeLaw(const std::string& name, RuntimeLawFactory make);
// Removes a runtime law; false when there was none of that name.
bool UnregisterRuntimeLaw(const std::string& name);
bool IsRuntimeLaw(const std::string& name);
// Every law's name: law_list.inc's, then the runtime ones in the order they were registered.
std::vector<std::string> ServoLawNames();

}  // namespace pmvs
