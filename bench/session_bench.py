#!/usr/bin/python3
"""pmvs.Session's reset and step costs (docs/python.md, "Training"), in one process:

- reset: the median wall time of RESETS calls of `reset()` on one session, each after a short
  episode of EPISODE steps (the law's own twist), against a fresh `pmvs.Session(...)` plus its
  first `reset()` (what a reset cost when it rebuilt the world);
- step: the median wall time of one `step()` from Python over FRAMES frames, against the same
  scenario's `pmvs.run` (summary.json timing.iteration_ms, the median render + law + robot time
  of a frame), both stepped with the C++ law's twist.

    PYTHONPATH=build/python /usr/bin/python3 bench/session_bench.py [--size 320x240]
        [--resets 100] [--frames 300] [--set robot.model=raycast ...]
"""
import argparse
import statistics
import time

import pmvs


def median_ms(xs):
    return 1e3 * statistics.median(xs)


def bench_reset(sets, resets, episode):
    with pmvs.Session(None, set=sets) as s:
        times = []
        _, info = s.reset()
        for _ in range(resets):
            for _ in range(episode):
                _, _, term, trunc, info = s.step(info["command"])
                if term or trunc:
                    break
            t0 = time.perf_counter()
            _, info = s.reset()
            times.append(time.perf_counter() - t0)
    fresh = []
    for _ in range(max(5, resets // 10)):
        t0 = time.perf_counter()
        s = pmvs.Session(None, set=sets)
        s.reset()
        fresh.append(time.perf_counter() - t0)
        s.close()
    return median_ms(times), median_ms(fresh), len(fresh)


def bench_step(sets, frames):
    sets = sets + [f"servo.max_iterations={frames}", "servo.stop.settle_tau=0",
                   "servo.stop.no_progress_tau=0", "servo.stop.chatter_jumps=0"]
    run = pmvs.run(None, set=sets, frames=False)
    per_frame = run.summary["timing"]["iteration_ms"]
    times = []
    with pmvs.Session(None, set=sets) as s:
        _, info = s.reset()
        for _ in range(frames):
            t0 = time.perf_counter()
            _, _, term, trunc, info = s.step(info["command"])
            times.append(time.perf_counter() - t0)
            if term or trunc:
                break
    return per_frame, median_ms(times), len(times), run.summary["iterations"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--resets", type=int, default=100)
    ap.add_argument("--episode", type=int, default=5)
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    w, h = a.size.split("x")
    sets = [f"camera.width={w}", f"camera.height={h}"] + a.set
    r, f, nf = bench_reset(sets, a.resets, a.episode)
    print(f"{a.size} {' '.join(a.set)}")
    print(f"  reset(): median {r:.3f} ms of {a.resets} (after {a.episode}-step episodes); "
          f"a fresh Session + reset(): median {f:.3f} ms of {nf}")
    run_ms, step_ms, n, it = bench_step(sets, a.frames)
    print(f"  step(): median {step_ms:.3f} ms of {n}; pmvs.run iteration_ms {run_ms:.3f} "
          f"({it} iterations); overhead {step_ms - run_ms:+.3f} ms per step")


if __name__ == "__main__":
    main()
