#!/usr/bin/env python3
"""Hexapod episodes from Python threads: the GIL is released during a simulation, so two threads
run two episodes in about the time of one. Prints the median wall time (of --repeats runs) of
--episodes episodes on 1 and on 2 threads, and their ratio.

    PYTHONPATH=build/release/python python3 bench/python/bench_hexapod_threads.py
"""
import argparse
import statistics
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import mlei


def timed(params, threads, duration):
    start = time.perf_counter()
    with ThreadPoolExecutor(max_workers=threads) as pool:
        list(pool.map(lambda p: mlei.hexapod.simulate(p, duration=duration), params))
    return time.perf_counter() - start


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--episodes", type=int, default=16)
    p.add_argument("--duration", type=float, default=20.0, help="s simulated per episode")
    p.add_argument("--repeats", type=int, default=5)
    a = p.parse_args()
    # Gaits that stand (zero amplitudes) run their whole duration: random ones mostly fall over
    # early, and the timing would then measure the calls' overhead, not the physics.
    params = np.zeros((a.episodes, 54))
    timed(params[:2], 2, 1.0)  # compile the scenario once
    medians = {}
    for threads in (1, 2):
        medians[threads] = statistics.median(timed(params, threads, a.duration) for _ in range(a.repeats))
        print(f"{threads} thread(s): {medians[threads]:.3f} s for {a.episodes} episodes of {a.duration:g} s "
              f"(median of {a.repeats})")
    print(f"2 threads / 1 thread: {medians[2] / medians[1]:.2f}")


if __name__ == "__main__":
    main()
