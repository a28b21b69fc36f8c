"""Wrong arguments raise one line naming the argument (python/py_args.h, docs/python.md "Errors"):
TypeError for a wrong type, ValueError for a wrong value, never pybind11's list of signatures;
and scenario paths resolve in the share folder from any working folder."""
import os
import subprocess

import numpy as np
import pytest

import pmvs
from conftest import BINARY, blob_image

SMALL = ["camera.width=160", "camera.height=120", "servo.max_iterations=5"]
K = pmvs.Intrinsics(100, 100, 59.5, 44.5)


class Law(pmvs.ServoLaw):
    pass


CALLS = [
    (lambda: pmvs.run(None, set="servo.moments.gain=1"), TypeError,
     r'set: must be a list of "key\.path=value" strings, got str'),
    (lambda: pmvs.run(None, set=[1]), TypeError,
     r'set: must be a list of "key\.path=value" strings, got an item of type int'),
    (lambda: pmvs.run(None, frames="yes"), TypeError, r"frames: must be True or False, got str"),
    (lambda: pmvs.run(None, out=3), TypeError,
     r"out: must be a path \(str or os\.PathLike\) or None, got int"),
    (lambda: pmvs.render(None, initial=None), TypeError,
     r"initial: must be True or False, got NoneType"),
    (lambda: pmvs.Session(None, set=None), TypeError,
     r'set: must be a list of "key\.path=value" strings, got NoneType'),
    (lambda: pmvs.moments(blob_image(), K, order="3"), TypeError,
     r"order: must be an integer, got str"),
    (lambda: pmvs.luminance(blob_image(), K, (0, 0, 1), border=-1), ValueError,
     r"border: must be an integer in \[0, \d+\], got -1"),
    (lambda: pmvs.campaign(3, "x"), TypeError,
     r"path: must be a path \(str or os\.PathLike\) or None, got int"),
    (lambda: pmvs.campaign("x.yaml", "out", jobs=1.5), TypeError,
     r"jobs: must be an integer, got float"),
    (lambda: pmvs.register_law(3, Law), TypeError, r"name: must be a str, got int"),
    (lambda: pmvs.Command(v=None, error=[]), TypeError,
     r"v: must be a camera twist \(vx vy vz wx wy wz\), got NoneType"),
]


@pytest.mark.parametrize("call,kind,message", CALLS)
def test_a_wrong_argument_is_one_line_naming_it(call, kind, message):
    with pytest.raises(kind) as e:
        call()
    assert type(e.value) is kind
    assert "\n" not in str(e.value)
    assert __import__("re").fullmatch(message, str(e.value)), str(e.value)


def test_session_arguments():
    with pytest.raises(TypeError, match=r"^frames: must be True or False, got str$"):
        pmvs.Session(None, set=SMALL, frames="yes")
    with pmvs.Session(None, set=SMALL) as s:
        with pytest.raises(ValueError, match=r"^seed: must be an integer in \[0, \d+\], got -1$"):
            s.reset(seed=-1)
        with pytest.raises(TypeError, match=r"^seed: must be an integer, got str$"):
            s.reset(seed="1")
        s.reset()
        twist = "v: must be a camera twist of 6 numbers \\(vx vy vz wx wy wz\\), got "
        for v, kind, got in [
            (None, TypeError, "NoneType"),
            ("abcdef", TypeError, "str"),
            (["a"] * 6, TypeError, "list of dtype <U1"),
            (np.zeros((2, 3)), ValueError, r"shape \(2, 3\)"),
            ([0] * 5, ValueError, r"shape \(5,\)"),
        ]:
            with pytest.raises(kind) as e:
                s.step(v)
            assert type(e.value) is kind
            assert __import__("re").fullmatch(twist + got, str(e.value)), str(e.value)
        s.step(np.zeros(6, np.float32))  # any real dtype of 6 numbers is a twist


def test_a_dict_scenario_error_names_the_key_path_only():
    with pytest.raises(ValueError) as e:
        pmvs.Session({"servo": {"moments": {"gain": -1}}})
    assert str(e.value) == "<dict>: servo.moments.gain: must be a positive finite number, got -1"


def test_scenario_paths_resolve_in_the_share_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # no scenarios/ here
    with pmvs.Session("scenarios/paper_sim_6dof.yaml", set=SMALL) as s:
        obs, info = s.reset()
        assert obs["image"].shape == (120, 160)
    with pytest.raises(ValueError, match=r"^scenarios/nope\.yaml: scenario file not found \(looked "
                                         r"in the working folder and in .+\)$"):
        pmvs.run("scenarios/nope.yaml")
    # The command line finds it alike.
    p = subprocess.run([BINARY, "run", "scenarios/paper_sim_6dof.yaml", "--out", str(tmp_path / "r"),
                        "--quiet", "--no-frames", *[f"--set={s}" for s in SMALL]],
                       capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode in (0, 1), p.stderr
    assert (tmp_path / "r" / "summary.json").exists()
    assert not os.path.exists(tmp_path / "scenarios")
