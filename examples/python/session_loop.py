#!/usr/bin/python3
"""A proportional law on pmvs.Session's observations (docs/python.md, "Sessions"): each frame,
v = -lambda pinv(L) (s - s*) from the obs's L and error, the paper's moments law written in a
few lines of numpy; the C++ moments law's run from the same scenario is the reference.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/session_loop.py [--set key=value ...]
"""
import argparse

import numpy as np
import pmvs


def proportional_run(sets, gain=0.5):
    """Steps a session with v = -gain pinv(L) e until it ends; returns its summary."""
    with pmvs.Session(None, set=sets) as s:
        obs, info = s.reset()
        done = False
        while not done:
            v = -gain * np.linalg.pinv(obs["L"]) @ obs["error"]
            obs, reward, terminated, truncated, info = s.step(v)
            done = terminated or truncated
        return s.summary


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    py = proportional_run(a.set)
    cpp = pmvs.run(None, set=a.set).summary
    for name, s in (("Python on Session", py), ("C++ moments law", cpp)):
        e = s["final_pose_error"]
        print(f"{name:18s} {s['status']:10s} {s['iterations']:5d} frames, "
              f"{e['translation_norm_mm']:.4f} mm, {e['rotation_norm_deg']:.5f} deg")
    d = abs(py["final_pose_error"]["translation_norm_mm"] -
            cpp["final_pose_error"]["translation_norm_mm"])
    print(f"final translation error difference: {d:.5f} mm")


if __name__ == "__main__":
    main()
