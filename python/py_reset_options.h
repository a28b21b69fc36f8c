// What pmvs.Session.reset(seed, options) and Session(initial_sampler=) accept (docs/python.md,
// "Training"), read with one-line errors naming the key (python/py_args.h):
//   options = {"initial": {"translation_m": [x, y, z], "rotation_deg": [rx, ry, rz]},
//              "set": ["servo.moments.gain=0.7", ...]}
// "set" takes the --set strings of the keys a reset can change, those that leave the world as it
// is (loop/servo_session.h ServoSession::Reset): initial.*, desired.*, servo.*, success.* and
// perturbations.*. initial_sampler is a campaign's `sampler:` block as a dict
// (scenarios/campaigns/README.md), checked as strictly.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "campaign/campaign_config.h"
#include "py_common.h"

namespace pmvs::python {

struct ResetOptions {
  std::vector<std::string> sets;
  std::optional<Eigen::Vector3d> translation_m, rotation_deg;
};

// Throws TypeError for a wrong type, ValueError for an unknown key, a bad value or a --set key
// that a reset cannot change.
ResetOptions ResetOptionsArg(const py::handle& options);

// None (no sampler) or the dict of a campaign sampler.
std::optional<campaign::SamplerConfig> SamplerArg(const py::handle& obj, const std::string& what);

}  // namespace pmvs::python
