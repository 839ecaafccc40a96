#!/usr/bin/env python3
"""The cost of a sweep with a Python e law against the built-in law's
(docs/performance.md, "A Python e law in a sweep"): `paper_3r`, N samples
of 20 s without early stop, medians of R timings of each case.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_law_sweep.py [--samples N] [--repeat R]
"""
import argparse
import statistics
import time

import mmsim


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=20)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    scenario = mmsim.load("paper_3r")
    k_e = scenario.controller.k_e

    def law(t, state, ref):  # the built-in law of a set-point, in Python
        return k_e * (ref - state.ee)

    cases = {
        "built-in law, 1 thread": dict(threads=1),
        "built-in law, 2 threads": dict(threads=2),
        "Python law, 1 thread": dict(threads=1, e_law=law),
    }
    times = {name: [] for name in cases}
    for _ in range(args.repeat):  # interleaved, so that a busy moment hits each alike
        for name, extra in cases.items():
            start = time.perf_counter()
            mmsim.sweep(scenario, samples=args.samples, seed=1, duration=20, early_stop=False, **extra)
            times[name].append(time.perf_counter() - start)
    base = statistics.median(times["built-in law, 1 thread"])
    for name, t in times.items():
        m = statistics.median(t)
        print(f"{name:26s} {m:7.3f} s  {1e3 * m / args.samples:6.1f} ms per sample  {m / base:5.2f} x")


if __name__ == "__main__":
    main()
