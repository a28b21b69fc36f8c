"""pmvs.run and pmvs.render: the loop and the renderer of `pmvs run` / `pmvs render`, in process."""
import csv
import json
import math

import numpy as np
import pytest

from conftest import ROOT, SMALL, cli


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [r[k] for r in rows] for k in rows[0]}


def test_log_matches_log_csv_and_summary_matches_summary_json(pmvs, tmp_path):
    r = pmvs.run(None, out=tmp_path / "run", set=SMALL)
    assert r.out == str(tmp_path / "run")
    with open(tmp_path / "run" / "summary.json") as f:
        assert r.summary == json.load(f)
    want = read_csv(tmp_path / "run" / "log.csv")
    assert list(r.log) == list(want)  # the same columns, in order
    n = len(want["iteration"])
    # a stopping frame is logged too; running out of iterations has none
    stopped = r.summary["status"] != "max_iterations"
    assert n == r.summary["iterations"] + stopped
    for col, texts in want.items():
        got = r.log[col]
        assert len(got) == n, col
        if got.dtype.kind == "f":
            for a, t in zip(got, texts):
                b = float(t)
                assert a == b or (math.isnan(a) and math.isnan(b)), (col, a, t)
        else:
            assert list(got) == texts, col
    assert set(r.log["law_status"]) == {"ok"}
    np.testing.assert_array_equal(r.log["iteration"], np.arange(n))


def test_an_in_process_run_writes_the_log_of_pmvs_run(pmvs, tmp_path):
    """The same scenario through `pmvs run` and through pmvs.run: the same log.csv, every cell
    the same text (the loop is deterministic: tests/gl/determinism_test.cc), except the last
    digits of tracking_error: the binary's own code (-O1) and the module's round the twist
    comparison differently (measured: 8e-13 relative at most)."""
    sets = SMALL + ["servo.max_iterations=40"]
    cli("run", "scenarios/paper_b2_6dof.yaml", "--out", tmp_path / "cli", "--quiet", "--no-frames",
        *[f"--set={s}" for s in sets], check=False)
    r = pmvs.run(f"{ROOT}/scenarios/paper_b2_6dof.yaml", out=tmp_path / "py", set=sets)
    a, b = read_csv(tmp_path / "cli" / "log.csv"), read_csv(tmp_path / "py" / "log.csv")
    assert list(a) == list(b) and len(a["iteration"]) == len(b["iteration"]) == 40
    for col in a:
        if col == "tracking_error":
            for x, y in zip(a[col], b[col]):
                assert x == y or abs(float(x) - float(y)) <= 1e-9 * abs(float(x)), (x, y)
        else:
            assert a[col] == b[col], col
    with open(tmp_path / "cli" / "summary.json") as f:
        s = json.load(f)
    for key in ("status", "iterations", "final_pose_error", "final_feature_error", "stop_rule"):
        assert r.summary[key] == s[key], key


def test_a_dict_scenario_runs(pmvs, tmp_path):
    r = pmvs.run({"camera": {"width": 160, "height": 120}, "servo": {"max_iterations": 5}},
                 out=tmp_path / "d")
    assert r.summary["scenario"]["camera"]["width"] == 160
    assert r.summary["iterations"] <= 5
    assert r.summary["status"] in ("max_iterations", "converged", "settled")


def test_render_is_the_image_pmvs_render_writes(pmvs, tmp_path):
    import matplotlib.image as mpimg
    for initial in (False, True):
        args = ["render", "--out", tmp_path / "r.png", *(["--initial"] if initial else [])]
        cli(*args, "--set=camera.width=160", "--set=camera.height=120")
        want = np.round(mpimg.imread(tmp_path / "r.png")[:, :, :3] * 255).astype(np.uint8)
        got = pmvs.render(None, initial=initial, set=["camera.width=160", "camera.height=120"])
        assert got.dtype == np.uint8 and got.shape == (120, 160, 3)
        np.testing.assert_array_equal(got, want)


def test_render_with_depth_is_the_depth_pmvs_render_writes(pmvs, tmp_path):
    """pmvs.render(depth=True) and `pmvs render --depth`: the same depth, in metres and in
    millimetres; at the desired view the fronto-parallel target reads Z* (docs/domain.md)."""
    import matplotlib.image as mpimg
    sets = ["camera.width=160", "camera.height=120"]
    cli("render", "--out", tmp_path / "r.png", "--depth", tmp_path / "d.png",
        *[f"--set={x}" for x in sets])
    mm = np.round(mpimg.imread(tmp_path / "d.png") * 65535)
    image, depth = pmvs.render(None, set=sets, depth=True)
    assert image.shape == (120, 160, 3) and depth.shape == (120, 160) and depth.dtype == np.float32
    np.testing.assert_array_equal(mm, np.round(depth * 1000))
    target = image.max(axis=2) > 10
    assert target.sum() > 2000 and np.abs(depth[target] - 0.8).max() < 1e-4


def test_on_frame_sees_every_logged_frame_and_its_raise_ends_the_run(pmvs, tmp_path):
    """pmvs.run(on_frame=f): f gets one dict per log.csv row, with the row's error and pose; with
    depth=True the frame's metric depth; what f raises ends the run (interrupted, its outputs
    written) and is raised after it."""
    sets = ["robot.model=raycast", "camera.width=160", "camera.height=120",
            "servo.max_iterations=50"]
    seen = []
    r = pmvs.run(None, out=tmp_path / "a", set=sets, on_frame=seen.append, depth=True)
    log = r.log
    assert [f["iteration"] for f in seen] == list(log["iteration"].astype(int))
    assert np.allclose([f["error_norm"] for f in seen], log["error_norm"], rtol=1e-9, atol=1e-12)
    assert np.allclose([f["translation_mm"][0] for f in seen], log["pose_tx_mm"], atol=1e-6)
    assert seen[0]["image"].shape == seen[0]["depth"].shape == (120, 160)
    assert seen[0]["depth"].max() > 0.5 and seen[0]["camera_pose"].shape == (4, 4)
    assert seen[-1]["stopping"] == (r.summary["status"] != "max_iterations")

    calls = []

    def stop_at_five(frame):
        calls.append(frame["iteration"])
        if frame["iteration"] == 5:
            raise ValueError("enough")

    with pytest.raises(ValueError, match="enough"):
        pmvs.run(None, out=tmp_path / "b", set=sets, on_frame=stop_at_five)
    summary = json.loads((tmp_path / "b" / "summary.json").read_text())
    assert summary["status"] == "interrupted"
    assert calls == list(range(6))
    with pytest.raises(TypeError, match="on_frame"):
        pmvs.run(None, out=tmp_path / "c", set=sets, on_frame=3)
