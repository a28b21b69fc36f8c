#!/usr/bin/python3
"""Frames per second of pmvs.VectorSession(n) against one pmvs.Session and against n Sessions
stepped in turn from Python (docs/python.md, "Training"), in one process, each stepped with the
C++ law's twist for STEPS calls (runs that end are reset: the vector at once, the Sessions by
reset()); ROUNDS rounds of the three in turn, the median of the rounds' figures.

    PYTHONPATH=build/python /usr/bin/python3 bench/vector_session_bench.py [--n 8] [--size 320x240]
        [--steps 200] [--rounds 3] [--threads 1] [--set robot.model=raycast ...]
"""
import argparse
import statistics
import time

import pmvs


def sessions_fps(k, sets, steps):
    ss = [pmvs.Session(None, set=sets) for _ in range(k)]
    infos = [s.reset()[1] for s in ss]
    t0 = time.perf_counter()
    for _ in range(steps):
        for i, s in enumerate(ss):
            _, _, term, trunc, infos[i] = s.step(infos[i]["command"])
            if term or trunc:
                infos[i] = s.reset()[1]
    dt = time.perf_counter() - t0
    for s in ss:
        s.close()
    return k * steps / dt


def vector_fps(n, sets, steps, threads):
    with pmvs.VectorSession(n, None, set=sets, threads=threads) as vec:
        _, infos = vec.reset()
        t0 = time.perf_counter()
        for _ in range(steps):
            _, _, _, _, infos = vec.step(infos["command"])
        return n * steps / (time.perf_counter() - t0), vec.threads


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=8)
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    w, h = a.size.split("x")
    sets = [f"camera.width={w}", f"camera.height={h}", "servo.max_iterations=300"] + a.set
    one, many, vec = [], [], []
    for _ in range(a.rounds):
        one.append(sessions_fps(1, sets, a.steps))
        many.append(sessions_fps(a.n, sets, a.steps // a.n * 2 or 1))
        fps, threads = vector_fps(a.n, sets, a.steps // a.n * 2 or 1, a.threads)
        vec.append(fps)
    one, many, vec = (statistics.median(x) for x in (one, many, vec))
    print(f"{a.size} {' '.join(a.set)}: frames per second, median of {a.rounds} rounds")
    print(f"  a single pmvs.Session {one:.0f}; {a.n} Sessions in turn {many:.0f} ({many / one:.2f}x); "
          f"VectorSession({a.n}), {threads} threads, {vec:.0f} ({vec / one:.2f}x)")


if __name__ == "__main__":
    main()
