#!/usr/bin/python3
"""Cost per step of the Python module against the CLI (docs/python.md, "Cost").

    PYTHONPATH=build/python /usr/bin/python3 bench/python_cost.py [build/mmsim-headless] [--repeat 7]

paper_3r for its 20 s (20000 steps), each case --repeat times; prints the
median and the spread per step [us]:
  cli run           mmsim-headless run's own stepping loop (its summary's wall_s), no trace
  cli run --trace   the same with every row written to a CSV file
  mmsim.run         the stepping loop in C++ without a trace (summary's wall_s)
  mmsim.run trace   the whole mmsim.run call, with the trace as a numpy array
  Simulation.step   Simulation.step(20000), built-in e law
  step, e_law       the same with a saturated proportional e law in Python
  e_law call        (step, e_law - Simulation.step) per call of the law
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import tempfile
import time

import mmsim

STEPS = 20000


def law(t, state, ref):
    v = 2.0 * (ref - state.ee)
    n = math.hypot(v[0], v[1])
    return v * (0.4 / n) if n > 0.4 else v


def cli_wall(binary, *args):
    r = subprocess.run([binary, "run", "paper_3r", "--summary", "json", *args], capture_output=True, text=True,
                       check=True)
    return json.loads(r.stdout)["wall_s"]


def timed(f):
    t0 = time.perf_counter()
    f()
    return time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary", nargs="?", default="build/mmsim-headless")
    ap.add_argument("--repeat", type=int, default=7)
    a = ap.parse_args()
    scenario = mmsim.load("paper_3r")
    calls = [0]

    def counted(t, state, ref):
        calls[0] += 1
        return law(t, state, ref)

    sim = mmsim.Simulation(scenario, e_law=counted)
    calls[0] = 0
    sim.step(STEPS)
    calls_per_run = calls[0]

    with tempfile.TemporaryDirectory() as tmp:
        trace = os.path.join(tmp, "t.csv")
        cases = {
            "cli run": lambda: cli_wall(a.binary),
            "cli run --trace": lambda: cli_wall(a.binary, "--trace", trace),
            "mmsim.run": lambda: mmsim.run(scenario, trace=False).summary["wall_s"],
            "mmsim.run trace": lambda: timed(lambda: mmsim.run(scenario)),
            "Simulation.step": lambda: timed(lambda: mmsim.Simulation(scenario).step(STEPS)),
            "step, e_law": lambda: timed(lambda: mmsim.Simulation(scenario, e_law=law).step(STEPS)),
        }
        samples = {name: [] for name in cases}
        for _ in range(a.repeat):  # interleaved, so that a busy moment hits every case alike
            for name, f in cases.items():
                samples[name].append(f() / STEPS * 1e6)
    for name, s in samples.items():
        print(f"{name:18s} median {statistics.median(s):8.3f} us/step  (min {min(s):.3f}, max {max(s):.3f})")
    extra = [(e - b) * STEPS / calls_per_run for e, b in zip(samples["step, e_law"], samples["Simulation.step"])]
    print(f"{'e_law call':18s} median {statistics.median(extra):8.3f} us/call  "
          f"({calls_per_run} calls in {STEPS} steps)")


if __name__ == "__main__":
    main()
