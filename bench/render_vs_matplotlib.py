#!/usr/bin/python3
"""Wall time per frame of `mmsim-headless render paper_3r` against the
matplotlib peer (bench/matplotlib_peer.py), run alternately.

    /usr/bin/python3 bench/render_vs_matplotlib.py build/mmsim-headless [--rounds 5] [--duration 4.97]

The trace the peer draws is written once first (`run paper_3r --trace`,
not timed). Each round then times the whole render process and the whole
peer process (start-up included, for both), for the same number of frames;
alternating puts a busy moment of a shared machine on both alike. Prints
each round, the medians per frame [ms] and their ratio (peer / mmsim), for
wall time and for CPU time (user + system of the process and its threads:
on a machine shared with other work the wall time mostly measures the
others).
"""
import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def children_cpu():
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def timed(cmd):
    """(wall, cpu) of one run of cmd [s]."""
    cpu0, start = children_cpu(), time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start, children_cpu() - cpu0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--duration", default="4.97")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="render_vs_matplotlib.") as tmp:
        trace = os.path.join(tmp, "t.csv")
        subprocess.run([args.binary, "run", "paper_3r", "--trace", trace], check=True, stdout=subprocess.DEVNULL)
        mm_ms, peer_ms, mm_cpu, peer_cpu = [], [], [], []
        frames = 0
        for r in range(args.rounds):
            mm_dir = os.path.join(tmp, f"mm{r}")
            wall, cpu = timed([args.binary, "render", "paper_3r", "--frames", mm_dir, "--duration", args.duration])
            frames = sum(1 for f in os.listdir(mm_dir) if f.endswith(".png"))
            mm_ms.append(1e3 * wall / frames)
            mm_cpu.append(1e3 * cpu / frames)
            peer_dir = os.path.join(tmp, f"peer{r}")
            wall, cpu = timed([sys.executable, os.path.join(HERE, "matplotlib_peer.py"), trace, peer_dir,
                               "--frames", str(frames)])
            peer_ms.append(1e3 * wall / frames)
            peer_cpu.append(1e3 * cpu / frames)
            print(f"round {r + 1}: {frames} frames, per frame: mmsim {mm_ms[-1]:.2f} ms wall, {mm_cpu[-1]:.2f} ms "
                  f"CPU; matplotlib {peer_ms[-1]:.2f} ms wall, {peer_cpu[-1]:.2f} ms CPU", flush=True)
        for what, mm_list, peer_list in (("wall", mm_ms, peer_ms), ("CPU", mm_cpu, peer_cpu)):
            mm, peer = statistics.median(mm_list), statistics.median(peer_list)
            print(f"median {what} per frame: mmsim {mm:.2f} ms, matplotlib {peer:.2f} ms, "
                  f"ratio (matplotlib / mmsim) {peer / mm:.1f}")


if __name__ == "__main__":
    main()
