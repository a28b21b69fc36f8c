"""Bad input raises ValueError with the one-line message `pmvs` prints after "pmvs: error: "."""
import numpy as np
import pytest

from conftest import ROOT, blob_image, cli_error, write_pgm


def test_bad_intrinsics_as_the_cli(pmvs, tmp_path):
    write_pgm(tmp_path / "img.pgm", blob_image())
    want = cli_error("moments", tmp_path / "img.pgm", "--fx", 0, "--fy", 100, "--cx", 1, "--cy", 1)
    with pytest.raises(ValueError) as e:
        pmvs.moments(blob_image(), fx=0, fy=100, cx=1, cy=1)
    assert str(e.value) == want
    with pytest.raises(ValueError) as e:
        pmvs.features(blob_image(), pmvs.Intrinsics(0, 100, 1, 1))
    assert str(e.value) == want


def test_zero_image_names_the_argument(pmvs):
    with pytest.raises(ValueError, match=r"^image: the image has zero intensity \(m00 = 0\)$"):
        pmvs.features(np.zeros((8, 8), np.uint8), pmvs.Intrinsics(10, 10, 3.5, 3.5))
    with pytest.raises(ValueError, match="dtype int32 is not one of uint8, float32, float64"):
        pmvs.moments(np.ones((4, 4), np.int32), fx=1, fy=1, cx=0, cy=0)
    with pytest.raises(ValueError, match=r"must be a 2-D gray image .* got shape \(4,\)"):
        pmvs.moments(np.ones(4, np.uint8), fx=1, fy=1, cx=0, cy=0)


@pytest.mark.parametrize("case", [
    ("tests/bad_inputs/unknown_key.yaml", []),
    ("tests/bad_inputs/wrong_type.yaml", []),
    ("tests/bad_inputs/negative_gain.yaml", []),
    ("scenarios/paper_sim_6dof.yaml", ["servo.moments.gain=-1"]),
    ("scenarios/paper_sim_6dof.yaml", ["servo.nope=1"]),
    ("scenarios/paper_sim_6dof.yaml", ["servo.law=no_such_law"]),
    ("tests/bad_inputs/missing_texture.yaml", []),
])
def test_bad_scenarios_as_the_cli(pmvs, tmp_path, case):
    path, sets = case
    want = cli_error("run", path, "--out", tmp_path / "cli", *[f"--set={s}" for s in sets])
    import os
    cwd = os.getcwd()
    os.chdir(ROOT)  # the CLI ran there: the same relative path in the message
    try:
        with pytest.raises(ValueError) as e:
            pmvs.run(path, out=tmp_path / "py", set=sets)
    finally:
        os.chdir(cwd)
    assert str(e.value) == want
    assert not (tmp_path / "py" / "summary.json").exists()


def test_a_dict_scenario_is_checked_like_a_file(pmvs, tmp_path):
    with pytest.raises(ValueError,
                       match=r"^<dict>: servo\.moments\.gain: must be a positive finite number, got -1$"):
        pmvs.run({"servo": {"moments": {"gain": -1}}}, out=tmp_path)
    with pytest.raises(ValueError, match=r"^<dict>: camera\.bogus: unknown key"):
        pmvs.render({"camera": {"bogus": 1}})
    with pytest.raises(ValueError, match="scenario: must be a path, a dict or None, got int"):
        pmvs.run(3)
