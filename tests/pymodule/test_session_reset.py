"""pmvs.Session.reset (python/py_session.cc, loop/servo_session.h ServoSession::Reset,
docs/python.md "Training"): a reset keeps the world (the MuJoCo model, GL context, ray-cast
texture) and its run is the run of a fresh Session with the same initial pose, bit for bit, checked
against a fresh Session and against pmvs.run of the same scenario; options and the seeded sampler
of initial poses (the campaign samplers, src/campaign/pose_sampler.h)."""
import math
import os

import numpy as np
import pytest

import pmvs

SMALL = ["camera.width=160", "camera.height=120", "servo.max_iterations=60"]
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
B = {"translation_m": [0.03, -0.02, 0.1], "rotation_deg": [4.0, -3.0, 12.0]}


def episode(s, **reset):
    """One run on the C++ law's twist to its end; (log, summary) from the pmvs.Session."""
    obs, info = s.reset(**reset)
    while True:
        obs, reward, terminated, truncated, info = s.step(info["command"])
        if terminated or truncated:
            return s.log, s.summary


def pose_sets(pose):
    t, r = pose["translation_m"], pose["rotation_deg"]
    return [f"initial.translation_m=[{','.join(map(repr, t))}]",
            f"initial.rotation_deg=[{','.join(map(repr, r))}]"]


def same_logs(a, b):
    assert a.keys() == b.keys()
    for k in a:
        if a[k].dtype.kind == "f":
            assert np.array_equal(a[k], b[k], equal_nan=True), k
        else:
            assert (a[k] == b[k]).all(), k


WORLDS = [
    (None, []),                                                  # the gantry, OSMesa
    (None, ["robot.model=free_camera"]),
    (None, ["robot.model=raycast"]),
    # World-side perturbations edit the model: teach lighting, a moving occluder, a texture
    # edit, a lighting ramp. The reset copies the model back as it was built.
    ("scenarios/robustness/b1_combo.yaml", ["servo.max_iterations=100"]),
    ("scenarios/robustness/static_occlusion_5pct.yaml", []),
    ("scenarios/robustness/light_ramp.yaml", []),
    ("scenarios/robustness/noise_5.yaml", []),
]


@pytest.mark.parametrize("scenario,extra", WORLDS)
def test_a_run_after_reset_is_a_fresh_sessions_run_bit_for_bit(tmp_path, scenario, extra):
    if scenario:
        scenario = os.path.join(ROOT, scenario)
    sets = SMALL + extra
    with pmvs.Session(scenario, set=sets) as s:
        episode(s)                        # the scenario's own initial pose, to its end
        s.reset()
        for _ in range(3):                # an unfinished run: closed by the next reset
            s.step([0.01, 0, 0, 0, 0, 0.02])
        log, summary = episode(s, seed=7, options={"initial": B})
    with pmvs.Session(scenario, set=sets + pose_sets(B)) as fresh:
        log_fresh, summary_fresh = episode(fresh, seed=7)
    assert len(log["iteration"]) > 10
    same_logs(log, log_fresh)
    for key in ("status", "stop_rule", "iterations", "final_pose_error", "final_feature_error"):
        assert summary[key] == summary_fresh[key], key
    # And pmvs.run's, an independent loop: the same rows.
    ran = pmvs.run(scenario, out=tmp_path / "run",
                   set=sets + pose_sets(B) + ["perturbations.sensor.seed=7"])
    same_logs(log, ran.log)


def test_the_desired_view_is_taught_again_when_it_changes():
    sets = SMALL + ["robot.model=raycast"]
    with pmvs.Session(None, set=sets) as s:
        episode(s)
        log, _ = episode(s, options={"set": ["desired.depth_m=0.7",
                                             "servo.moments.gain=0.7"],
                                     "initial": B})
        log_back, _ = episode(s, options={"initial": B})
    with pmvs.Session(None, set=sets + pose_sets(B) + ["desired.depth_m=0.7",
                                                      "servo.moments.gain=0.7"]) as f:
        fresh, _ = episode(f)
    with pmvs.Session(None, set=sets + pose_sets(B)) as f:
        fresh_back, _ = episode(f)
    same_logs(log, fresh)
    same_logs(log_back, fresh_back)   # options apply to their reset only
    assert not np.array_equal(log["sstar_an"], log_back["sstar_an"])


def test_reset_writes_nothing_without_out_and_the_out_folder_with_it(tmp_path, monkeypatch):
    monkeypatch.setenv("TMPDIR", str(tmp_path / "tmp"))
    os.makedirs(tmp_path / "tmp")
    monkeypatch.chdir(tmp_path)
    with pmvs.Session(None, set=SMALL + ["robot.model=raycast"]) as s:
        for _ in range(3):
            episode(s)
    assert os.listdir(tmp_path / "tmp") == [] and sorted(os.listdir(tmp_path)) == ["tmp"]
    assert s.summary["status"] and len(s.log["iteration"]) > 1   # kept after close()
    with pmvs.Session(None, set=SMALL + ["robot.model=raycast"], out=tmp_path / "out") as s:
        episode(s)
        log, _ = episode(s, options={"initial": B})
    import csv
    with open(tmp_path / "out" / "log.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(log["iteration"])
    assert float(rows[0]["pose_tz_mm"]) == log["pose_tz_mm"][0]


def test_reset_options_are_checked():
    with pmvs.Session(None, set=SMALL + ["robot.model=raycast"]) as s:
        cases = [
            ({"initial": B, "bogus": 1}, ValueError,
             r"options: unknown key 'bogus'; known keys: initial, set"),
            ({"initial": {"translation": [0, 0, 0]}}, ValueError,
             r"options\['initial'\]: unknown key 'translation'; known keys: translation_m, rotation_deg"),
            ({"initial": {"translation_m": [0, 0]}}, ValueError,
             r"options\['initial'\]\['translation_m'\]: must be 3 numbers, got shape \(2,\)"),
            ({"initial": {"rotation_deg": [0, math.inf, 0]}}, ValueError,
             r"options\['initial'\]\['rotation_deg'\]: must be 3 finite numbers"),
            ({"set": ["camera.width=320"]}, ValueError,
             r"options\['set'\]: camera\.width=320: camera\.width would change the world .*"),
            ({"set": "servo.moments.gain=1"}, TypeError, r"options\['set'\]: must be a list .*"),
            ([("initial", B)], TypeError, r"options: must be a dict \(keys initial, set\) or None, got list"),
            ({"set": ["servo.moments.gain=-1"]}, ValueError,
             r"--set servo\.moments\.gain=-1: servo\.moments\.gain: must be .*"),
        ]
        for options, kind, message in cases:
            with pytest.raises(kind) as e:
                s.reset(options=options)
            assert type(e.value) is kind
            assert __import__("re").fullmatch(message, str(e.value)), str(e.value)
        obs, info = s.reset(options={"initial": B})   # and s goes on working
        assert list(info["initial"]["translation_m"]) == B["translation_m"]


SAMPLER = {"kind": "random", "shells": 2, "per_shell": 20, "seed": 3,
           "translation_m": [0.01, 0.05], "rotation_deg": [1, 5]}


def test_the_initial_sampler_draws_campaign_poses_deterministically():
    sets = SMALL + ["robot.model=raycast", "servo.max_iterations=5"]
    with pmvs.Session(None, set=sets, initial_sampler=SAMPLER) as s:
        def draws(seed, n):
            out = [s.reset(seed=seed)[1]["initial"]]
            out += [s.reset()[1]["initial"] for _ in range(n - 1)]
            return [(tuple(p["translation_m"]), tuple(p["rotation_deg"])) for p in out]
        a, b, a2 = draws(1, 8), draws(2, 8), draws(1, 8)
    assert a == a2 and a != b
    for t, r in a + b:                     # in the sampler's shells
        assert 0.01 - 1e-6 <= np.linalg.norm(t) <= 0.05 + 1e-6
        assert 1 - 1e-4 <= np.linalg.norm(r) <= 5 + 1e-4
    # Without noise, seeds 1 and 2 now give different episodes; seed 1 twice the same one.
    with pmvs.Session(None, set=sets, initial_sampler=SAMPLER) as s:
        l1, _ = episode(s, seed=1)
        l2, _ = episode(s, seed=2)
        l1b, _ = episode(s, seed=1)
    same_logs(l1, l1b)
    assert not np.array_equal(l1["pose_tx_mm"], l2["pose_tx_mm"])


def test_the_initial_sampler_is_checked_as_a_campaigns():
    with pytest.raises(ValueError) as e:
        pmvs.Session(None, initial_sampler={"shells": 0})
    assert str(e.value).startswith("<initial_sampler>: shells: must be ")
    with pytest.raises(ValueError, match=r"^<initial_sampler>: bogus: unknown key"):
        pmvs.Session(None, initial_sampler={"bogus": 1})
    with pytest.raises(TypeError, match=r"^initial_sampler: must be a dict"):
        pmvs.Session(None, initial_sampler=[1])
