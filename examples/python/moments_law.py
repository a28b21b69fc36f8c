#!/usr/bin/python3
"""A servo law written in Python: the paper's moments law, v = -lambda pinv(L*) (s - s*) (eq. 35)
with L at the desired pose, built on pmvs.features. It is the law of src/control/moments_law.cc
(servo.interaction: desired), and tests/pymodule/test_laws.py checks that both end the paper's
6-DOF run alike.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/moments_law.py [--size 320x240]
"""
import argparse
import math

import numpy as np

import pmvs


class MomentsLaw(pmvs.ServoLaw):
    def teach(self, desired, k, plane):
        # self.servo is the scenario's servo block (a dict), set before teach.
        self.names = self.servo["features"]
        self.s_star, L_star, _ = pmvs.features(desired, k, plane=plane, names=self.names)
        self.pinv = np.linalg.pinv(L_star)
        self.zstar = 1 / plane[2]
        self.area_star = pmvs.moments(desired, k, order=0)["00"]

    def step(self, frame):
        s, _, _ = pmvs.features(frame.image, frame.k, desired=self.area_star, zstar=self.zstar,
                                names=self.names)
        e = s - self.s_star
        if "alpha" in self.names:  # an angle, defined modulo pi (eq. 31): wrap the error
            i = self.names.index("alpha")
            e[i] = math.remainder(e[i], math.pi)
        v = -self.servo["moments"]["gain"] * (self.pinv @ e)
        return pmvs.Command(v=v, error=e, s=s, s_star=self.s_star)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario", nargs="?", help="scenario YAML (default: the paper's 6-DOF run)")
    ap.add_argument("--size", default="320x240", help="camera WxH (default 320x240)")
    ap.add_argument("--out", default="runs/python_moments_law")
    a = ap.parse_args()
    w, h = a.size.split("x")
    pmvs.register_law("py_moments", MomentsLaw)
    r = pmvs.run(a.scenario, out=a.out, progress=True,
                 set=[f"camera.width={w}", f"camera.height={h}", "servo.law=py_moments"])
    pe = r.summary["final_pose_error"]
    print(f"{r.summary['status']} after {r.summary['iterations']} iterations, "
          f"{pe['translation_norm_mm']:.4f} mm, {pe['rotation_norm_deg']:.5f} deg -> {r.out}")


if __name__ == "__main__":
    main()
