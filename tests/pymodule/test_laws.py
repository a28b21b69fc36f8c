"""Servo laws written in Python: the paper's moments law in Python against the C++ one, and the
ways a Python law can fail (each ends the run with status law_error, never a crash)."""
import json
import os
import sys

import numpy as np
import pytest

import pmvs
from conftest import BINARY, ROOT, SMALL


# The Python law of examples/python/moments_law.py: the paper's law on pmvs.features.
sys.path.insert(0, os.path.join(ROOT, "examples", "python"))
from moments_law import MomentsLaw as PyMomentsLaw  # noqa: E402


@pytest.fixture(scope="module")
def laws():
    pmvs.register_law("py_moments", PyMomentsLaw)
    yield pmvs
    pmvs.unregister_law("py_moments")


def test_the_python_moments_law_agrees_with_the_cpp_one(laws, tmp_path):
    """The paper's 6-DOF scenario at 320x240: the same status, final pose within 0.01 mm,
    iterations within 3 (docs/python.md gives the measured agreement)."""
    sets = ["camera.width=320", "camera.height=240"]
    cpp = laws.run(None, out=tmp_path / "cpp", set=sets)
    py = laws.run(None, out=tmp_path / "py", set=sets + ["servo.law=py_moments"])
    a, b = cpp.summary, py.summary
    assert b["law"] == "py_moments"
    assert a["status"] == b["status"] and a["status"] in ("converged", "settled")
    ta = np.array(a["final_pose_error"]["translation_mm"])
    tb = np.array(b["final_pose_error"]["translation_mm"])
    assert np.linalg.norm(ta - tb) < 0.01, (ta, tb)
    assert abs(a["iterations"] - b["iterations"]) <= 3, (a["iterations"], b["iterations"])
    # the Python law's features are logged under the same names
    np.testing.assert_allclose(py.log["s_xn"][:5], cpp.log["s_xn"][:5], rtol=1e-6)
    with open(tmp_path / "agreement.json", "w") as f:  # kept for docs/python.md
        json.dump({"cpp": [a["iterations"], list(ta)], "py": [b["iterations"], list(tb)]}, f)
    print("C++:", a["status"], a["iterations"], ta, " Python:", b["status"], b["iterations"], tb)


class Raises(pmvs.ServoLaw):
    at = 5

    def teach(self, desired, k, plane):
        pass

    def step(self, frame):
        if frame.iteration == self.at:
            return 1 / 0
        return pmvs.Command(v=np.zeros(6), error=np.ones(6))


def _register(laws, name, cls):
    laws.register_law(name, cls)


def test_a_law_that_raises_ends_the_run_with_law_error(laws, tmp_path):
    _register(laws, "py_raises", Raises)
    r = laws.run(None, out=tmp_path, set=SMALL + ["servo.law=py_raises"])
    assert r.summary["status"] == "law_error"
    assert r.summary["stop_rule"] == "law"
    assert r.summary["failure"]["cause_inferred"] == "law"
    assert r.summary["iterations"] == Raises.at
    assert r.summary["message"] == "step raised ZeroDivisionError: division by zero"
    with open(tmp_path / "summary.json") as f:
        assert json.load(f)["message"] == r.summary["message"]
    assert list(r.log["law_status"][-1:]) == ["error"]
    assert np.all(r.log["v_vx"] == 0)


class TeachRaises(Raises):
    def teach(self, desired, k, plane):
        raise RuntimeError("no texture")


class WrongReturn(Raises):
    def step(self, frame):
        return [0, 0, 0, 0, 0, 0]


class ShortTwist(Raises):
    def step(self, frame):
        return pmvs.Command(v=np.zeros(5), error=np.ones(6))


@pytest.mark.parametrize("cls,message", [
    (TeachRaises, "teach raised RuntimeError: no texture"),
    (WrongReturn, "step returned list, not a pmvs.Command"),
    (ShortTwist, "step returned a twist of 5 values, not 6 (vx, vy, vz, wx, wy, wz)"),
])
def test_other_failures_of_a_law(laws, tmp_path, cls, message):
    _register(laws, "py_fails", cls)
    r = laws.run(None, out=tmp_path, set=SMALL + ["servo.law=py_fails"])
    assert r.summary["status"] == "law_error"
    assert r.summary["message"] == message
    assert r.summary["iterations"] == 0


def test_register_law_checks(laws):
    with pytest.raises(ValueError, match="register_law: 'moments' is a built-in law"):
        laws.register_law("moments", type("X", (laws.ServoLaw,), {}))
    with pytest.raises(ValueError, match="must be a subclass of pmvs.ServoLaw"):
        laws.register_law("not_a_law", int)
    with pytest.raises(ValueError, match="is not a law name"):
        laws.register_law("bad name", type("X", (laws.ServoLaw,), {}))
    assert "py_moments" in laws.laws() and "moments" in laws.laws()
    with pytest.raises(ValueError, match=r"servo\.law: must be one of .*py_moments"):
        laws.run(None, set=["servo.law=unknown_law"])
    # A Python law gets no depth map (docs/domain.md, "Depth").
    with pytest.raises(ValueError, match=r"servo\.depth: must be plane for law py_moments"):
        laws.run(None, set=["servo.law=py_moments", "servo.depth=current"])


def test_python_exits_with_a_law_still_registered(tmp_path):
    """The runtime list outlives the interpreter: the module drops its laws at exit (atexit)."""
    import subprocess
    code = ("import pmvs\n"
            "class L(pmvs.ServoLaw):\n"
            "    pass\n"
            "pmvs.register_law('left_registered', L)\n")
    p = subprocess.run([sys.executable, "-c", code], timeout=60, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr


def test_law_variants_are_the_cli_list_and_their_sets_make_the_variant(tmp_path):
    """pmvs.law_variants() is `pmvs laws --json`, and a variant's sets run it: pgm_fixed's
    summary.json records the fixed spread (two frames on the ray-cast plant)."""
    import subprocess
    cli = json.loads(subprocess.run([BINARY, "laws", "--json"], check=True, capture_output=True,
                                    text=True).stdout)
    variants = pmvs.law_variants()
    assert variants == cli
    names = [v["name"] for v in variants]
    assert names[:1] == ["moments"] and "pgm_fixed" in names and "dom_krawtchouk" in names
    fixed = next(v for v in variants if v["name"] == "pgm_fixed")
    r = pmvs.run(None, out=tmp_path / "fixed", set=fixed["sets"] + [
        "robot.model=raycast", "camera.width=160", "camera.height=120", "servo.max_iterations=2"])
    assert r.summary["law"] == "pgm"
    assert r.summary["law_details"]["spread"] == "fixed"
