"""scripts/pmvs_report: reading a run folder and drawing the Fig. 2 panels."""
import math
import os
import re

import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import numpy as np
import pytest

import struct
import zlib

from conftest import FEATURES, N, ROOT
from pmvs_report import data, figures


def registered_features():
    """The names of the C++ feature registry, src/features/feature_list.inc."""
    with open(os.path.join(ROOT, "src", "features", "feature_list.inc")) as f:
        return re.findall(r"^PMVS_FEATURE\((\w+),", f.read(), re.M)


def test_every_registered_feature_has_exactly_one_label():
    names = registered_features()
    assert len(names) >= 11  # the registry was read
    assert sorted(figures.FEATURE_LABELS) == sorted(names)


def test_feature_label_falls_back_to_the_name():
    assert figures.feature_label("alpha") == r"$\alpha$"
    assert figures.feature_label("not_a_feature") == "not_a_feature"


def test_load_run_reads_summary_log_and_frames(run_dir):
    run = data.load_run(run_dir)
    assert run.feature_names == FEATURES
    assert run.name == "synthetic<&>"
    assert len(run.log["iteration"]) == N  # the torn last row is dropped
    assert run.log["law_status"][0] == "ok"  # a text column stays text
    assert [i for i, _ in run.frames("frame")] == [0, 10, 20, 30]
    assert run.has("iteration", "e_xn") and not run.has("no_such_column")


def test_feature_errors_panel_draws_each_logged_error(run_dir):
    run = data.load_run(run_dir)
    fig, ax = plt.subplots()
    figures.plot_feature_errors(ax, run)
    lines = {l.get_label(): l for l in ax.get_lines() if not l.get_label().startswith("_")}
    assert sorted(lines) == sorted(figures.feature_label(f) for f in FEATURES)
    for k, f in enumerate(FEATURES):
        y = lines[figures.feature_label(f)].get_ydata()
        np.testing.assert_allclose(y, (k + 1) * 0.01 * np.exp(-np.arange(N) / 10.0))
    assert "rad" in ax.get_ylabel()  # alpha is an angle
    plt.close(fig)


def test_velocity_panel_puts_angular_velocities_on_the_right_axis(run_dir):
    run = data.load_run(run_dir)
    fig, ax = plt.subplots()
    ax2 = figures.plot_velocity(ax, run)
    assert len(ax.get_lines()) == 3 + 1  # vx vy vz and the zero line
    assert len(ax2.get_lines()) == 3 + 1
    np.testing.assert_allclose(ax2.get_lines()[0].get_ydata(), run.log["v_wx"])
    plt.close(fig)


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_thetau_to_matrix_is_rodrigues(axis):
    tu = np.zeros(3)
    tu[axis] = 90.0
    R = figures.thetau_to_matrix(tu)
    # A quarter turn about one axis maps the next axis onto the one after it.
    e = np.eye(3)
    np.testing.assert_allclose(R @ e[(axis + 1) % 3], e[(axis + 2) % 3], atol=1e-12)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(figures.thetau_to_matrix([0, 0, 0]), np.eye(3))


def test_trajectory_panel_draws_the_camera_path(run_dir):
    run = data.load_run(run_dir)
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    figures.plot_trajectory(ax, run)
    path = ax.get_lines()[0]
    x, y, z = path.get_data_3d()
    np.testing.assert_allclose(x, run.log["pose_tx_mm"])
    np.testing.assert_allclose(z, run.log["pose_tz_mm"])
    plt.close(fig)


def test_write_panels_and_fig2_write_readable_images(run_dir, tmp_path):
    run = data.load_run(run_dir)
    paths = figures.write_panels(run, str(tmp_path), pdf=False)
    paths += figures.write_fig2(run, str(tmp_path), pdf=True)  # one PDF: they are slow to write
    names = sorted(os.path.basename(p) for p in paths)
    assert names == sorted([f + ".png" for f in figures.PANEL_FILES.values()]
                           + ["fig2.png", "fig2.pdf"])
    for p in paths:
        if p.endswith(".png"):
            img = mpimg.imread(p)
            assert img.shape[0] > 100 and img.shape[1] > 100
            assert img[..., :3].std() > 0  # something was drawn
        else:
            with open(p, "rb") as f:
                assert f.read(5) == b"%PDF-"


def test_montage_shows_frames_and_the_final_image(run_dir, tmp_path):
    run = data.load_run(run_dir)
    (path,) = figures.write_montage(run, str(tmp_path), n=4)
    img = mpimg.imread(path)
    # 3 frames (quadratic spacing over 4) plus the final one, each 1.9 in wide at 150 dpi.
    assert math.isclose(img.shape[1], 4 * 1.9 * 150, rel_tol=0.02)


def write_png16(path, a):
    """A 16-bit gray PNG, as pmvs's depth frames are (io/png_codec.h, EncodePng16)."""
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    h, w = a.shape
    raw = b"".join(b"\x00" + a[r].astype(">u2").tobytes() for r in range(h))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 16, 0, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def test_montage_shows_the_depth_frames_as_a_third_row(run_dir, tmp_path):
    """With frames/depth_NNNNN.png (output.depth_frames: 16-bit millimetres) the montage gets a
    row of colour maps: taller by half, and coloured where the frames are gray."""
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    (plain,) = figures.write_montage(data.load_run(run_dir), str(tmp_path / "a"), n=4)
    ramp = (np.linspace(700, 900, 40)[None, :] * np.ones((30, 1))).astype(np.uint16)
    ramp[:5] = 0  # nothing seen
    for it, _ in data.load_run(run_dir).frames("frame"):
        path = os.path.join(run_dir, "frames", "depth_%05d.png" % it)
        write_png16(path, ramp)
    run = data.load_run(run_dir)
    assert len(run.frames("depth")) == len(run.frames("frame"))
    assert np.allclose(figures._depth_mm(run.frames("depth")[0][1])[10], ramp[10], atol=0.5)
    assert np.isnan(figures._depth_mm(run.frames("depth")[0][1])[0]).all()
    (path,) = figures.write_montage(run, str(tmp_path / "b"), n=4)
    a, b = mpimg.imread(plain), mpimg.imread(path)
    assert math.isclose(b.shape[0] / a.shape[0], 1.5, rel_tol=0.05)
    rgb = b[int(b.shape[0] * 0.8):, :, :3]
    assert (rgb.max(axis=2) - rgb.min(axis=2)).max() > 0.3  # a colour map, not gray


def test_montage_without_frames_writes_nothing(run_dir, tmp_path):
    for f in os.listdir(os.path.join(run_dir, "frames")):
        os.remove(os.path.join(run_dir, "frames", f))
    os.remove(os.path.join(run_dir, "final.png"))
    assert figures.write_montage(data.load_run(run_dir), str(tmp_path)) == []
