#!/usr/bin/python3
"""pmvs.Session's reset and step costs (docs/python.md, "Training"), in one process:

- reset: the median wall time of RESETS calls of `reset()` on one pmvs.Session, reused, each after a short
  episode of EPISODE steps (the law's own twist), against a fresh `pmvs.Session(...)` plus its
  first `reset()` (what a reset cost when it rebuilt the world);
- step: the median wall time of one `step()` from Python over FRAMES frames, against the same
  scenario's `pmvs.run` (summary.json timing.iteration_ms, the median render + law + robot time
  of a frame), both stepped with the C++ law's twist; and pmvs.gym.ServoEnv.step() alike; REPS
  rounds of the three in turn, the median of the rounds' medians.

    PYTHONPATH=build/python /usr/bin/python3 bench/session_bench.py [--size 320x240]
        [--resets 100] [--frames 300] [--reps 5] [--set robot.model=raycast ...]
"""
import argparse
import statistics
import time

import pmvs
import pmvs.gym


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


def bench_step(sets, frames, reps):
    """REPS rounds, each of pmvs.run, a Session and a ServoEnv over the same FRAMES frames, one
    after the other so that a change of the machine's load hits all three alike; the medians of
    the rounds' medians."""
    sets = sets + [f"servo.max_iterations={frames}", "servo.stop.settle_tau=0",
                   "servo.stop.no_progress_tau=0", "servo.stop.chatter_jumps=0"]
    run_ms, step_ms, env_ms = [], [], []
    for _ in range(reps):
        run_ms.append(pmvs.run(None, set=sets, frames=False).summary["timing"]["iteration_ms"])
        times = []
        with pmvs.Session(None, set=sets) as s:
            _, info = s.reset()
            for _ in range(frames):
                t0 = time.perf_counter()
                _, _, term, trunc, info = s.step(info["command"])
                times.append(time.perf_counter() - t0)
                if term or trunc:
                    break
        step_ms.append(median_ms(times))
        times = []
        with pmvs.gym.ServoEnv(None, set=sets, stop_rules="default") as env:
            _, info = env.reset()
            for _ in range(frames):
                t0 = time.perf_counter()
                _, _, term, trunc, info = env.step(info["command"])
                times.append(time.perf_counter() - t0)
                if term or trunc:
                    break
        env_ms.append(median_ms(times))
    return tuple(statistics.median(x) for x in (run_ms, step_ms, env_ms))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--resets", type=int, default=100)
    ap.add_argument("--episode", type=int, default=5)
    ap.add_argument("--frames", type=int, default=300)
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    w, h = a.size.split("x")
    sets = [f"camera.width={w}", f"camera.height={h}"] + a.set
    r, f, nf = bench_reset(sets, a.resets, a.episode)
    print(f"{a.size} {' '.join(a.set)}")
    print(f"  reset(): median {r:.3f} ms of {a.resets} (after {a.episode}-step episodes); "
          f"a fresh Session + reset(): median {f:.3f} ms of {nf}")
    run_ms, step_ms, env_ms = bench_step(sets, a.frames, a.reps)
    print(f"  per frame, median of {a.reps} rounds of {a.frames} frames: pmvs.run "
          f"{run_ms:.3f} ms, Session.step() {step_ms:.3f} ms ({step_ms - run_ms:+.3f}), "
          f"ServoEnv.step() {env_ms:.3f} ms ({env_ms - run_ms:+.3f})")

if __name__ == "__main__":
    main()
