"""pmvs.VectorSession (python/py_vector_session.cc, docs/python.md "Training"): n runs stepped
together, on threads for the ray-cast plant, equal run by run to n pmvs.Session objects given the
same seeds, sampler and twists, across the resets of runs that end."""
import numpy as np
import pytest

import pmvs

SAMPLER = {"kind": "random", "shells": 2, "per_shell": 10, "translation_m": [0.02, 0.08],
           "rotation_deg": [2, 8]}


@pytest.mark.parametrize("extra", [["robot.model=raycast"], []])
def test_n_runs_together_are_n_sessions(extra):
    n = 3
    sets = ["camera.width=160", "camera.height=120", "servo.max_iterations=25"] + extra
    rng = np.random.default_rng(0)
    with pmvs.VectorSession(n, None, set=sets, initial_sampler=SAMPLER, threads=2) as vec:
        assert vec.threads == (2 if extra else 1)   # MuJoCo runs: the calling thread only
        sessions = [pmvs.Session(None, set=sets, initial_sampler=SAMPLER) for _ in range(n)]
        obs, infos = vec.reset(seed=10)
        single = [s.reset(seed=10 + i) for i, s in enumerate(sessions)]
        ended = 0
        for step in range(60):
            for i, (o, info) in enumerate(single):
                assert np.array_equal(obs["image"][i], o["image"])
                assert np.array_equal(obs["error"][i], o["error"])
                assert infos["iteration"][i] == info["iteration"]
            # The law's twist plus noise, so that the runs differ and some end early.
            actions = infos["command"] + 0.02 * rng.standard_normal((n, 6))
            obs, reward, terminated, truncated, infos = vec.step(actions)
            for i, s in enumerate(sessions):
                o, r, term, trunc, info = s.step(actions[i])
                assert reward[i] == r and terminated[i] == term and truncated[i] == trunc
                if term or trunc:
                    assert infos["final_status"][i] == info["status"]
                    ended += 1
                    o, info = s.reset()
                else:
                    assert infos["final_status"][i] == ""
                single[i] = (o, info)
        assert ended >= n
        for s in sessions:
            s.close()


def test_arguments():
    with pytest.raises(ValueError, match=r"^n: must be an integer in \[1, 4096\], got 0$"):
        pmvs.VectorSession(0)
    with pmvs.VectorSession(2, None, set=["robot.model=raycast", "camera.width=80",
                                          "camera.height=60"]) as vec:
        vec.reset()
        with pytest.raises(ValueError, match=r"^actions: must be 2 camera twists, shape \(2, 6\), "
                                             r"got shape \(6,\)$"):
            vec.step(np.zeros(6))
