"""pmvs.gym.ServoEnv (python/servo_env.py, docs/python.md "Training"): spaces that contain every
observation, actions within the robot's bounds, determinism under a seed, the "terminal" stop
rules, the documented reward and info, render(); against pmvs.run and its pmvs.Session's own log.
With gymnasium importable, gymnasium's own check_env runs too."""
import numpy as np
import pytest

import pmvs
import pmvs.gym

SMALL = ["camera.width=160", "camera.height=120", "servo.max_iterations=60"]
RAYCAST = SMALL + ["robot.model=raycast"]
SAMPLER = {"kind": "random", "shells": 3, "per_shell": 10, "translation_m": [0.02, 0.1],
           "rotation_deg": [2, 10]}


@pytest.mark.parametrize("sets", [SMALL, RAYCAST, RAYCAST + ["servo.law=luminance"],
                                  RAYCAST + ["servo.law=pgm"], RAYCAST + ["servo.law=dom"]])
def test_spaces_contain_every_observation_and_actions_stay_in_bounds(sets):
    with pmvs.gym.ServoEnv(None, set=sets, initial_sampler=SAMPLER) as env:
        env.action_space.seed(4)
        for seed in (1, 2):
            obs, info = env.reset(seed=seed)
            assert env.observation_space.contains(obs)
            while True:
                a = env.action_space.sample()
                assert env.action_space.contains(a)
                obs, reward, terminated, truncated, info = env.step(a)
                assert env.observation_space.contains(obs), {k: (v.dtype, v.shape) for k, v in obs.items()}
                assert np.all(np.abs(info["twist"]) <= env.action_space.high + 1e-12)
                if terminated or truncated:
                    break
    assert obs["image"].dtype == np.uint8 and obs["k"].dtype == np.float64
    law = next((s.split("=")[1] for s in sets if s.startswith("servo.law=")), "moments")
    keys = {"moments": {"s", "error", "L"}, "luminance": set(), "pgm": {"s", "error"},
            "dom": {"s", "error"}}[law]
    assert set(env.observation_space.keys()) == {"image", "k"} | keys


@pytest.mark.parametrize("sets", [RAYCAST, SMALL + ["servo.depth=current"]])
def test_the_depth_observation_is_in_its_space(sets):
    with pmvs.gym.ServoEnv(None, set=sets, initial_sampler=SAMPLER, depth=True) as env:
        assert env.observation_space["depth"].shape == (120, 160)
        obs, _ = env.reset(seed=3)
        for _ in range(5):
            assert env.observation_space.contains(obs)
            assert obs["depth"].dtype == np.float32 and obs["depth"].max() > 0.3
            obs, *_ = env.step(env.action_space.sample() * 0.1)
    with pytest.raises(TypeError, match="depth"):
        pmvs.gym.ServoEnv(None, set=RAYCAST, depth=1)


def test_the_same_seed_gives_the_same_episode():
    def run(seed):
        with pmvs.gym.ServoEnv(None, set=RAYCAST, initial_sampler=SAMPLER,
                               image_dtype="float32") as env:
            env.action_space.seed(seed)
            obs, info = env.reset(seed=seed)
            out = [obs["image"].copy()]
            rewards = []
            for _ in range(20):
                obs, r, term, trunc, info = env.step(env.action_space.sample())
                out.append(obs["image"].copy())
                rewards.append(r)
                if term or trunc:
                    break
            return np.stack(out), np.array(rewards)
    a, ra = run(5)
    b, rb = run(5)
    c, _ = run(6)
    assert a.dtype == np.float32
    assert np.array_equal(a, b) and np.array_equal(ra, rb)
    assert a.shape != c.shape or not np.array_equal(a, c)


def test_a_resting_agent_is_truncated_under_terminal_and_settles_under_default():
    sets = RAYCAST + ["servo.max_iterations=300"]
    ended = {}
    for rules in ("default", "terminal"):
        with pmvs.gym.ServoEnv(None, set=sets, stop_rules=rules) as env:
            env.reset()
            steps = 0
            while True:
                _, _, terminated, truncated, info = env.step(np.zeros(6))
                steps += 1
                if terminated or truncated:
                    ended[rules] = (terminated, truncated, info["status"], steps)
                    break
    assert ended["default"][:3] == (True, False, "settled_off_goal")
    assert ended["default"][3] < 300
    assert ended["terminal"] == (False, True, "max_iterations", 300)


def test_terminal_still_ends_on_truly_terminal_states():
    with pmvs.gym.ServoEnv(None, set=RAYCAST + ["servo.max_iterations=2000"]) as env:
        env.reset()
        while True:   # straight at the target: the plane is crossed
            _, _, terminated, truncated, info = env.step([0, 0, 1, 0, 0, 0])
            if terminated or truncated:
                break
        assert (terminated, info["status"]) == (True, "plane_crossed")
        env.reset()
        _, _, terminated, _, info = env.step([np.nan, 0, 0, 0, 0, 0])
        assert (terminated, info["status"]) == (True, "non_finite")


def test_reward_info_and_the_log_against_pmvs_run(tmp_path):
    # Stepped with the C++ law's twist under the default rules, the env's run is pmvs.run's.
    sets = SMALL + ["servo.max_iterations=80"]
    with pmvs.gym.ServoEnv(None, set=sets, stop_rules="default") as env:
        obs, info = env.reset()
        first = info["pose_error"]
        t0, r0 = first["translation_norm_mm"], first["rotation_norm_deg"]
        while True:
            v = info["command"]
            obs, reward, terminated, truncated, info = env.step(v)
            pe = info["pose_error"]
            assert reward == pytest.approx(-0.5 * (pe["translation_norm_mm"] / t0 +
                                                   pe["rotation_norm_deg"] / r0), rel=1e-12)
            assert np.linalg.norm(pe["translation_mm"]) == pytest.approx(pe["translation_norm_mm"])
            assert np.linalg.norm(pe["rotation_deg"]) == pytest.approx(pe["rotation_norm_deg"])
            T = info["camera_pose"]
            assert T.shape == (4, 4) and np.allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3))
            assert info["q"].shape == (6,) and info["qdot"].shape == (6,)
            assert not info["saturated"] and np.array_equal(info["twist"], v)
            if terminated or truncated:
                break
        log, summary = env.log, env.summary
    ran = pmvs.run(None, out=tmp_path / "run", set=sets)
    for k in log:
        if log[k].dtype.kind == "f":
            assert np.array_equal(log[k], ran.log[k], equal_nan=True), k
    assert summary["status"] == ran.summary["status"]
    # The info's pose error and joints are the log's last row.
    assert info["pose_error"]["translation_mm"][2] == log["pose_tz_mm"][-1]
    assert info["q"][0] == log["q_0"][-1]


def test_a_twist_outside_the_box_is_scaled_down_whole_and_flagged():
    with pmvs.gym.ServoEnv(None, set=RAYCAST + ["robot.max_linear_speed=0.1",
                                                "robot.max_angular_speed=0.2"]) as env:
        assert np.array_equal(env.action_space.high, [0.1, 0.1, 0.1, 0.2, 0.2, 0.2])
        env.reset()
        a = np.array([0.5, 0, 0, 0, 0, 0.1])
        _, _, _, _, info = env.step(a)
        assert info["saturated"]
        assert np.allclose(info["twist"], a / 5) and np.allclose(info["achieved_twist"], a / 5)
        _, _, _, _, info = env.step(a / 10)
        assert not info["saturated"] and np.array_equal(info["twist"], a / 10)


def test_render_and_arguments():
    with pmvs.gym.ServoEnv(None, set=RAYCAST, render_mode="rgb_array") as env:
        env.reset()
        rgb = env.render()
        assert rgb.shape == (120, 160, 3) and rgb.dtype == np.uint8
    with pmvs.gym.ServoEnv(None, set=RAYCAST) as env:
        assert env.render() is None
    for kwargs, kind, message in [
        ({"stop_rules": "rl"}, ValueError, "stop_rules: must be one of default, terminal, got 'rl'"),
        ({"image_dtype": "int8"}, ValueError, "image_dtype: must be uint8 or float32, got 'int8'"),
        ({"set": "servo.moments.gain=1"}, TypeError, 'set: must be a list of "key.path=value" strings, got str'),
    ]:
        with pytest.raises(kind) as e:
            pmvs.gym.ServoEnv(None, **kwargs)
        assert str(e.value) == message


@pytest.mark.skipif(not pmvs.gym.HAVE_GYMNASIUM, reason="gymnasium is not installed")
def test_gymnasiums_check_env():
    from gymnasium.utils.env_checker import check_env
    check_env(pmvs.gym.ServoEnv(None, set=RAYCAST), skip_render_check=True)
