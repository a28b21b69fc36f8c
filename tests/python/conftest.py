"""pytest set-up for the report code (scripts/pmvs_report, scripts/results): run by ctest as
`/usr/bin/python3 -m pytest tests/python` (label python). Fixtures write small synthetic run and
campaign folders whose every value is known, so the tests can check what is drawn."""
import csv
import json
import os
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
sys.dont_write_bytecode = True

import matplotlib  # noqa: E402

matplotlib.use("Agg")

FEATURES = ["xn", "yn", "an", "sx", "sy", "alpha"]
N = 40  # frames of the synthetic run


def write_png(path, img):
    import matplotlib.pyplot as plt
    plt.imsave(path, img, cmap="gray", vmin=0, vmax=1)


@pytest.fixture
def run_dir(tmp_path):
    """A run folder like `pmvs run` writes: summary.json, log.csv (exponential decrease of every
    error, e_k(t) = (k + 1) 0.01 exp(-t / 10)), initial/desired/final images and frames."""
    d = tmp_path / "run"
    (d / "frames").mkdir(parents=True)
    it = np.arange(N)
    decay = np.exp(-it / 10.0)
    cols = {"iteration": it, "t": it / 30.0}
    for k, f in enumerate(FEATURES):
        cols["e_" + f] = (k + 1) * 0.01 * decay
    for k, c in enumerate(("vx", "vy", "vz", "wx", "wy", "wz")):
        cols["v_" + c] = (k - 2.5) * 0.01 * decay
    for k, c in enumerate(("tx_mm", "ty_mm", "tz_mm")):
        cols["pose_" + c] = (k + 1) * 10.0 * decay
    for c in ("rx_deg", "ry_deg", "rz_deg"):
        cols["pose_" + c] = 5.0 * decay
    cols["law_status"] = ["ok"] * N
    with open(d / "log.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(list(cols))
        for i in range(N):
            w.writerow([cols[c][i] for c in cols])
        f.write("39,1.3,0.1\n")  # a torn last row, as an interrupted run can leave
    summary = {
        "status": "converged", "message": "", "iterations": N, "sim_time_s": N / 30.0,
        "final_pose_error": {"translation_mm": [0.01, -0.02, 0.0], "rotation_deg": [0, 0, 0.001],
                             "translation_norm_mm": 0.0224, "rotation_norm_deg": 0.001},
        "final_feature_error_norm": 1e-6, "feature_names": FEATURES, "interaction": "desired",
        "timing": {"render_ms": 4.0, "iteration_ms": 5.0},
        "scenario": {"name": "synthetic<&>", "description": "a test run",
                     "servo": {"law": "moments", "moments": {"gain": 1}},
                     "camera": {"width": 32, "height": 24}},
        "versions": {"pmvs": "0.1.0", "mujoco": "2.2.2"},
    }
    (d / "summary.json").write_text(json.dumps(summary))
    img = np.linspace(0, 1, 32 * 24).reshape(24, 32)
    for name in ("initial", "desired", "final", "final_diff"):
        write_png(str(d / (name + ".png")), img)
    for i in (0, 10, 20, 30):
        write_png(str(d / "frames" / ("frame_%05d.png" % i)), img)
        write_png(str(d / "frames" / ("diff_%05d.png" % i)), 1 - img)
    return str(d)


def by_law_shell(law, shell, runs, successes, lo, hi):
    return {"law": law, "variant": "nominal", "shell": shell, "runs": runs,
            "successes": successes, "success_rate": successes / runs if runs else None,
            "wilson95": [lo, hi], "translation_mm": [50.0 * shell, 50.0 * (shell + 1)],
            "rotation_deg": [8.0 * shell, 8.0 * (shell + 1)]}


@pytest.fixture
def campaign_dir(tmp_path):
    """A campaign folder: two laws, two shells; shell 1 of law "b" has no runs."""
    d = tmp_path / "campaign"
    d.mkdir()
    summary = {
        "campaign": "tiny",
        "by_law_shell": [by_law_shell("a", 0, 4, 3, 0.3, 0.95), by_law_shell("a", 1, 4, 1, 0.05, 0.7),
                         by_law_shell("b", 0, 4, 4, 0.5, 1.0), by_law_shell("b", 1, 0, 0, 0, 1)],
        "success_criterion": {"translation_mm": 1.0, "rotation_deg": 0.1,
                              "text": "final translation error < 1 mm"},
    }
    (d / "summary.json").write_text(json.dumps(summary))
    rows = [("a", "1", 20.0, 0.1), ("a", "0", 70.0, 30.0), ("a", "0", 80.0, float("nan")),
            ("b", "1", 30.0, 0.01)]
    with open(d / "results.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["law", "variant", "success", "dT_norm_mm", "final_translation_mm"])
        for law, ok, dt, err in rows:
            w.writerow([law, "nominal", ok, dt, err])
    return str(d)
