#!/usr/bin/python3
"""Gain sweep of a law: iterations and final pose error against its lambda (servo.moments.gain for
the moments law, each law's own block's gain otherwise), one in-process run per gain, plotted with
matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/gain_sweep.py \
        [--gains 0.1,0.2,0.35,0.5,0.75,1.0] [--size 320x240] [--out runs/gain_sweep]

Writes OUT/gain_sweep.csv and OUT/gain_sweep.png; each run's folder is OUT/gain_<lambda>.
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import pmvs  # noqa: E402

# Each law's gain key (scenarios/README.md, "servo"); the hybrid law's moment phase takes the
# moments law's.
GAIN_KEY = {"moments": "servo.moments.gain", "hybrid": "servo.moments.gain",
            "weighted_moments": "servo.weighted.gain", "luminance": "servo.luminance.gain",
            "pgm": "servo.pgm.gain", "dom": "servo.dom.gain"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario", nargs="?", help="scenario YAML (default: the paper's 6-DOF run)")
    ap.add_argument("--gains", default="0.1,0.2,0.35,0.5,0.75,1.0")
    ap.add_argument("--size", default="320x240", help="camera WxH (default 320x240)")
    ap.add_argument("--law", default="moments", help="servo.law (default moments)")
    ap.add_argument("--out", default="runs/gain_sweep")
    a = ap.parse_args()
    w, h = a.size.split("x")
    gains = [float(g) for g in a.gains.split(",")]
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for lam in gains:
        r = pmvs.run(a.scenario, out=os.path.join(a.out, f"gain_{lam:g}"),
                     set=[f"camera.width={w}", f"camera.height={h}", f"servo.law={a.law}",
                          f"{GAIN_KEY.get(a.law, 'servo.moments.gain')}={lam}"])
        s = r.summary
        pe = s["final_pose_error"]
        rows.append([lam, s["status"], s["iterations"], pe["translation_norm_mm"],
                     pe["rotation_norm_deg"]])
        print(f"lambda {lam:g}: {s['status']}, {s['iterations']} iterations, "
              f"{pe['translation_norm_mm']:.4f} mm, {pe['rotation_norm_deg']:.5f} deg")
    with open(os.path.join(a.out, "gain_sweep.csv"), "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["gain", "status", "iterations", "final_translation_mm", "final_rotation_deg"])
        wr.writerows(rows)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.5))
    lam = [r[0] for r in rows]
    ax1.plot(lam, [r[2] for r in rows], "o-")
    ax1.set_xlabel("lambda (1/s)")
    ax1.set_ylabel("iterations")
    ax2.semilogy(lam, [r[3] for r in rows], "o-", label="translation (mm)")
    ax2.semilogy(lam, [r[4] for r in rows], "s--", label="rotation (deg)")
    ax2.set_xlabel("lambda (1/s)")
    ax2.set_ylabel("final pose error")
    ax2.legend()
    for r in rows:
        if r[1] not in ("converged", "settled"):
            ax1.annotate(r[1], (r[0], r[2]), fontsize=7)
    fig.suptitle(f"{a.law} law, gain sweep ({a.size})")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "gain_sweep.png"), dpi=120)
    print(os.path.join(a.out, "gain_sweep.png"))


if __name__ == "__main__":
    main()
