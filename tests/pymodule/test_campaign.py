"""pmvs.campaign: C++ laws through the pmvs workers, Python laws one at a time in this process."""
import csv

import numpy as np
import pytest

import pmvs
from conftest import ROOT, cli


def small_campaign(tmp_path, laws):
    path = tmp_path / "small.yaml"
    path.write_text(
        "name: small\n"
        f"base: {ROOT}/scenarios/paper_sim_6dof.yaml\n"
        "set: [camera.width=160, camera.height=120]\n"
        "sampler: {kind: random, shells: 1, per_shell: 2, seed: 7,\n"
        "          translation_m: [0.005, 0.03], rotation_deg: [1, 5]}\n"
        f"laws: {laws}\n"
        "max_iterations: 15\n")
    return path


class Still(pmvs.ServoLaw):
    """Commands no motion; its error is |xn - xn*|, so runs end by max_iterations."""

    def teach(self, desired, k, plane):
        self.k = k
        self.s_star = pmvs.features(desired, k, plane=plane, names=["xn"])[0]

    def step(self, frame):
        e = pmvs.features(frame.image, frame.k, names=["xn"])[0] - self.s_star
        return pmvs.Command(v=np.zeros(6), error=e)


def rows(path):
    with open(path, newline="") as f:
        return sorted(csv.DictReader(f), key=lambda r: int(r["run_id"]))


def test_a_cpp_law_campaign_is_the_cli_campaign(tmp_path):
    path = small_campaign(tmp_path, "[moments]")
    r = pmvs.campaign(path, tmp_path / "py", jobs=2, plot=False)
    cli("campaign", path, "--out", tmp_path / "cli", "--jobs", 2, "--no-plot", "--quiet")
    assert r.exit_code == 0
    a, b = rows(tmp_path / "py" / "results.csv"), rows(tmp_path / "cli" / "results.csv")
    keys = ["run_id", "status", "iterations", "final_translation_mm", "final_rotation_deg"]
    assert [[x[k] for k in keys] for x in a] == [[x[k] for k in keys] for x in b]
    assert r.results["run_id"].dtype == np.float64 and r.results["status"].dtype.kind == "U"
    assert [int(x) for x in r.results["run_id"]] == [int(x["run_id"]) for x in a]
    assert list(r.results["status"]) == [x["status"] for x in a]


def test_a_python_law_campaign_runs_here_one_at_a_time(tmp_path):
    pmvs.register_law("py_still", Still)
    try:
        path = small_campaign(tmp_path, "[py_still]")
        with pytest.raises(ValueError, match="law py_still is a Python law.*one at a time \\(jobs=1\\)"):
            pmvs.campaign(path, tmp_path / "refused", jobs=2)
        r = pmvs.campaign(path, tmp_path / "out", plot=False)
        assert r.exit_code == 0
        got = rows(tmp_path / "out" / "results.csv")
        assert [x["law"] for x in got] == ["py_still", "py_still"]
        assert [x["status"] for x in got] == ["max_iterations", "max_iterations"]
        assert [x["iterations"] for x in got] == ["15", "15"]
    finally:
        pmvs.unregister_law("py_still")
