#!/usr/bin/python3
"""Per-frame overhead of a servo law written in Python over the same law in C++ (docs/python.md):
the paper's moments law (src/control/moments_law.cc) against examples/python/moments_law.py, on
the default scenario at 640x480, REPS runs each of FRAMES frames, alternating. A run's
summary.json timing.features_ms is the median time of the law's step over its frames (the call
through the ServoLaw seam: for the Python law, taking the GIL, the float32 image, pmvs.features,
numpy, the Command); the overhead is the difference of the medians over the runs.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_law_bench.py [--reps 5] [--frames 100]
"""
import argparse
import os
import statistics
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "examples", "python"))
import pmvs  # noqa: E402
from moments_law import MomentsLaw  # noqa: E402


class NullLaw(pmvs.ServoLaw):
    """Does nothing: the bare cost of calling Python once per frame (no image is made)."""

    def teach(self, desired, k, plane):
        pass

    def step(self, frame):
        return pmvs.Command(v=[0.0] * 6, error=[1.0] * 6)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--frames", type=int, default=100)
    ap.add_argument("--size", default="640x480")
    a = ap.parse_args()
    w, h = a.size.split("x")
    pmvs.register_law("py_moments", MomentsLaw)
    pmvs.register_law("py_null", NullLaw)
    base = [f"camera.width={w}", f"camera.height={h}", f"servo.max_iterations={a.frames}"]
    laws = ["moments", "py_moments", "py_null"]
    t = {law: [] for law in laws}
    it = {law: [] for law in laws}
    with tempfile.TemporaryDirectory() as d:
        for rep in range(a.reps):
            for law in laws:
                r = pmvs.run(None, out=os.path.join(d, f"{law}_{rep}"),
                             set=base + [f"servo.law={law}"])
                t[law].append(r.summary["timing"]["features_ms"])
                it[law].append(r.summary["timing"]["iteration_ms"])
    med = {law: statistics.median(v) for law, v in t.items()}
    print(f"{a.size}, {a.reps} runs x {a.frames} frames each (median of the runs' medians):")
    for law in laws:
        print(f"  {law:11s} law step {med[law]:.4f} ms   iteration {statistics.median(it[law]):.3f} ms"
              f"   (runs: {', '.join(f'{x:.4f}' for x in t[law])})")
    print(f"  overhead of the Python moments law over the C++ one: "
          f"{med['py_moments'] - med['moments']:.4f} ms per frame")


if __name__ == "__main__":
    main()
