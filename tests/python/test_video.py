"""scripts/pmvs_report/video.py: run.mp4 with the depth frames as a colour map beside the camera
and overview views, decoded back with ffmpeg."""
import os
import shutil
import subprocess

import numpy as np
import pytest

from conftest import write_png
from pmvs_report import data, video
from test_figures import write_png16


def decode(path, w, h):
    raw = subprocess.run(["ffmpeg", "-loglevel", "error", "-i", path, "-f", "rawvideo",
                          "-pix_fmt", "rgb24", "-"], check=True, capture_output=True).stdout
    return np.frombuffer(raw, np.uint8).reshape(-1, h, w, 3)


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="ffmpeg is not installed")
def test_the_video_shows_the_depth_as_a_colour_map(run_dir, tmp_path):
    frames = os.path.join(run_dir, "frames")
    img = np.linspace(0, 1, 128 * 96).reshape(96, 128)
    ramp = (np.linspace(700, 900, 128)[None, :] * np.ones((96, 1))).astype(np.uint16)
    ramp[:, :16] = 0  # nothing seen on the left
    for it, _ in data.load_run(run_dir).frames("frame"):
        write_png(os.path.join(frames, "frame_%05d.png" % it), img)
        write_png(os.path.join(frames, "overview_%05d.png" % it), img)
    plain = video.write_video(data.load_run(run_dir), str(tmp_path / "plain.mp4"))
    assert decode(plain, 256, 96).shape[0] == 4  # camera and overview, one frame each
    for it, _ in data.load_run(run_dir).frames("frame"):
        write_png16(os.path.join(frames, "depth_%05d.png" % it), ramp)
    run = data.load_run(run_dir)
    lo, hi = video.depth_scale([p for _, p in run.frames("depth")])
    assert 725 <= lo < 730 and 890 < hi <= 900  # the 1st and 99th percentiles of what is seen
    out = video.write_video(run, str(tmp_path / "depth.mp4"))
    frames_rgb = decode(out, 384, 96).astype(int)
    panel = frames_rgb[-1, 30:60, 256:384]  # the depth panel, away from the labels' rows
    near, far = panel[:, 20:28].mean((0, 1)), panel[:, 116:124].mean((0, 1))
    none = panel[:, 2:12].mean((0, 1))
    # viridis: dark purple at lo (68, 1, 84), yellow at hi (253, 231, 37); black for no return.
    assert near[2] > near[1] + 20 and far[1] > 150 and far[0] > 150 and far[2] < 120, (near, far)
    assert none.max() < 40, none
