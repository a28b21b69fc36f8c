"""pmvs.Session (python/py_session.cc, docs/python.md "Sessions"): one run a frame at a time,
checked against `pmvs.run` of the same scenario, cell for cell."""
import math
import os
import sys

import numpy as np
import pytest

import pmvs

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SMALL = ["camera.width=160", "camera.height=120", "servo.max_iterations=80"]


def follow_the_law(out, sets):
    """A session stepped with the C++ law's own twist (info["command"]) to its end."""
    with pmvs.Session(None, set=sets, out=out) as s:
        obs, info = s.reset()
        steps = 0
        while True:
            obs, reward, terminated, truncated, info = s.step(info["command"])
            steps += 1
            if terminated or truncated:
                return s.summary, info, steps


@pytest.mark.parametrize("extra", [[], ["servo.law=luminance"], ["robot.model=raycast"]])
def test_session_with_the_laws_twist_is_pmvs_run_cell_for_cell(tmp_path, extra):
    sets = SMALL + extra
    summary, info, steps = follow_the_law(tmp_path / "session", sets)
    ran = pmvs.run(None, out=tmp_path / "run", set=sets)
    a = (tmp_path / "session" / "log.csv").read_text()
    b = (tmp_path / "run" / "log.csv").read_text()
    assert a.count("\n") > 10
    assert a == b
    for key in ("status", "stop_rule", "iterations", "success", "final_pose_error", "error_jumps"):
        assert summary[key] == ran.summary[key], key
    assert info["status"] == ran.summary["status"]
    assert info["stop_rule"] == ran.summary["stop_rule"]


def test_observation_and_info(tmp_path):
    with pmvs.Session(None, set=SMALL) as s:
        obs, info = s.reset()
        assert obs["image"].shape == (120, 160) and obs["image"].dtype == np.float32
        assert 0 <= obs["image"].min() and obs["image"].max() <= 1
        assert isinstance(obs["k"], pmvs.Intrinsics)
        assert obs["s"].shape == (6,) and obs["error"].shape == (6,)
        assert obs["L"].shape == (6, 6)
        # The law's twist is -lambda pinv(L) e with the observed L and error (servo.moments.gain
        # 0.5).
        v = -0.5 * np.linalg.pinv(obs["L"]) @ obs["error"]
        assert np.allclose(v, info["command"], rtol=1e-6, atol=1e-9)
        assert info["pose_error"]["translation_norm_mm"] > 1
        assert "status" not in info
        obs2, reward, terminated, truncated, info2 = s.step(info["command"])
        assert reward == pytest.approx(-np.linalg.norm(obs2["error"]), rel=1e-9)
        assert not terminated and not truncated
        assert info2["iteration"] == 1
        assert info2["pose_error"]["translation_norm_mm"] < info["pose_error"]["translation_norm_mm"]
        rgb = s.render()
        assert rgb.shape == (120, 160, 3) and rgb.dtype == np.uint8


def test_a_non_finite_twist_stops_the_run_and_is_not_sent(tmp_path):
    with pmvs.Session(None, set=SMALL, out=tmp_path / "nan") as s:
        obs, info = s.reset()
        before = info["pose_error"]["translation_norm_mm"]
        obs, reward, terminated, truncated, info = s.step([0, 0, math.nan, 0, 0, 0])
        assert terminated and not truncated
        assert info["status"] == "non_finite"
        assert s.summary["final_pose_error"]["translation_norm_mm"] == pytest.approx(before)
        import json
        written = json.loads((tmp_path / "nan" / "summary.json").read_text())
        assert written["status"] == "non_finite" and written["iterations"] == 0
        with pytest.raises(RuntimeError, match="call reset"):
            s.step([0] * 6)
        s.reset()
        with pytest.raises(ValueError, match="6 numbers"):
            s.step([0] * 5)


def test_max_iterations_truncates_and_closing_early_interrupts(tmp_path):
    sets = ["camera.width=160", "camera.height=120", "servo.max_iterations=3"]
    with pmvs.Session(None, set=sets) as s:
        _, info = s.reset()
        flags = []
        for _ in range(3):
            _, _, terminated, truncated, info = s.step(info["command"])
            flags.append((terminated, truncated))
        assert flags == [(False, False), (False, False), (False, True)]
        assert info["status"] == "max_iterations"
    s = pmvs.Session(None, set=SMALL, out=tmp_path / "closed")
    s.reset()
    s.close()
    import json
    summary = json.loads((tmp_path / "closed" / "summary.json").read_text())
    assert summary["status"] == "interrupted" and summary["iterations"] == 0


def test_the_session_example_reproduces_the_cpp_law(tmp_path):
    sys.path.insert(0, os.path.join(ROOT, "examples", "python"))
    from session_loop import proportional_run
    sets = ["camera.width=320", "camera.height=240"]
    py = proportional_run(sets)
    cpp = pmvs.run(None, out=tmp_path / "cpp", set=sets).summary
    assert py["status"] == cpp["status"]
    assert abs(py["final_pose_error"]["translation_norm_mm"] -
               cpp["final_pose_error"]["translation_norm_mm"]) < 0.01


def test_run_log_arrays_are_typed(tmp_path):
    r = pmvs.run(None, out=tmp_path / "run", set=SMALL)
    assert r.log["error_norm"].dtype == np.float64
    assert r.log["law_status"].dtype.kind == "U" and r.log["law_status"][0] == "ok"
    assert len(r.log["iteration"]) == r.summary["iterations"] + (
        1 if r.summary["status"] != "max_iterations" else 0)


@pytest.mark.parametrize("model", ["raycast", "free_camera"])
def test_depth_observation_is_the_planes_depth(model):
    """depth=True: obs["depth"] is the frame's metric depth; at the desired pose the target plane
    is fronto-parallel at desired.depth_m, so every pixel that sees it reads Z* (docs/domain.md,
    "Depth"), 5 cm further along the optical axis Z* + 0.05 m, and the same run without depth
    observes the same image."""
    sets = SMALL + ["robot.model=" + model]
    start = {"initial": {"translation_m": [0, 0, 0], "rotation_deg": [0, 0, 0]}}
    with pmvs.Session(None, set=sets, depth=True) as s:
        obs, _ = s.reset(options=start)
        zstar = s.scenario["desired"]["depth_m"]
        back, _ = s.reset(options={"initial": {"translation_m": [0, 0, 0.05],
                                               "rotation_deg": [0, 0, 0]}})
    with pmvs.Session(None, set=sets) as plain:
        ref, _ = plain.reset(options=start)
    assert "depth" not in ref
    d = obs["depth"]
    assert d.dtype == np.float32 and d.shape == obs["image"].shape == (120, 160)
    target = obs["image"] > 0.05  # the textured target, bright on the black floor
    assert target.sum() > 2000
    assert np.abs(d[target] - zstar).max() < 1e-4 * zstar
    assert np.array_equal(obs["image"], ref["image"])
    seen = back["image"] > 0.05
    assert np.abs(back["depth"][seen] - (zstar + 0.05)).max() < 1e-4 * zstar
    with pytest.raises(TypeError, match="depth"):
        pmvs.Session(None, set=sets, depth="yes")
