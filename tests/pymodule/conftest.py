"""pytest set-up for the Python module (`import pmvs`, docs/python.md): run by ctest as
`/usr/bin/python3 -m pytest tests/pymodule` (label python) with PYTHONPATH=build/python and
PMVS_BINARY=build/pmvs, so that every test can compare the module with the command line."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.dont_write_bytecode = True
BINARY = os.environ.get("PMVS_BINARY", os.path.join(ROOT, "build", "pmvs"))
if "PMVS_PYTHON_DIR" in os.environ:
    sys.path.insert(0, os.environ["PMVS_PYTHON_DIR"])

# Small runs: the paper's scenario at 160x120 for a few frames.
SMALL = ["camera.width=160", "camera.height=120", "servo.max_iterations=20"]


def cli(*args, check=True):
    """Runs the pmvs binary; returns (returncode, stdout, stderr)."""
    p = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, cwd=ROOT)
    if check and p.returncode != 0:
        raise AssertionError(f"pmvs {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    return json.loads(cli(*args)[1])


def cli_error(*args):
    """The one-line message of a failing pmvs command, without its "pmvs: error: " prefix."""
    rc, _, err = cli(*args, check=False)
    assert rc == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("pmvs: error: "), err
    return lines[0][len("pmvs: error: "):]


def write_pgm(path, img):
    """An 8-bit binary PGM (P5): what `pmvs moments` reads, byte for byte."""
    h, w = img.shape
    with open(path, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (w, h))
        f.write(np.ascontiguousarray(img, dtype=np.uint8).tobytes())


def blob_image(h=90, w=120, seed=3):
    """A bright textured blob on a black background, off centre and tilted (all moments non-zero)."""
    rng = np.random.default_rng(seed)
    v, u = np.mgrid[0:h, 0:w]
    x, y = (u - 0.55 * w) / (0.2 * w), (v - 0.45 * h) / (0.12 * h)
    c, s = np.cos(0.5), np.sin(0.5)
    r2 = (c * x + s * y) ** 2 + (-s * x + c * y) ** 2 * 1.7
    img = 200 * np.exp(-r2) * (0.75 + 0.25 * rng.random((h, w))) + 0.3 * u
    return np.clip(np.round(img), 0, 255).astype(np.uint8)


@pytest.fixture(scope="session")
def pmvs():
    import pmvs as module
    return module
