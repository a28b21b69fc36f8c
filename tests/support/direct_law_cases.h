// The direct laws at their reference tunings, which are their defaults (docs/direct_laws.md), as
// `--set` lines on the default scenario: the cases that tests/unit/direct_laws_raycast_test.cc
// (ray-cast loop) and tests/gl/direct_laws_run_test.cc (MuJoCo) run from the paper's 6-DOF pose.
#pragma once
#include <string>
#include <vector>

namespace pmvs::test {

struct DirectLawCase {
  const char* name;
  std::vector<std::string> sets;
  // From the paper's pose at 640 x 480 on the MuJoCo testbed: arrives, or stalls far from the
  // goal as docs/results.md records ("The paper's experiments": dom's Krawtchouk family, with the
  // public implementation's inverted image).
  bool arrives_at_640 = true;
};

inline const std::vector<DirectLawCase>& DirectLawReferenceCases() {
  static const std::vector<DirectLawCase> cases = {
      {"pgm_extended", {"servo.law=pgm"}},
      {"pgm_fixed", {"servo.law=pgm", "servo.pgm.spread=fixed"}},
      {"dom_hahn", {"servo.law=dom"}},
      {"dom_krawtchouk", {"servo.law=dom", "servo.dom.family=krawtchouk"}, false},
      {"dom_tchebichef", {"servo.law=dom", "servo.dom.family=tchebichef"}},
  };
  return cases;
}

}  // namespace pmvs::test
