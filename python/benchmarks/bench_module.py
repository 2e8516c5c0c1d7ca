#!/usr/bin/env python3
"""Benchmarks of the Python module (issue 13 targets; docs/python.md "Benchmarks").

  1. restitution(case, v) for N velocities, wall time from Python, against the CLI's internal
     `timing.seconds` of `ludingcal sweep` over the same velocities (target: <= 1.2x).
  2. A Python loop of collide(case) calls (target: 1e4 calls <= 1 s, i.e. <= 50 us of overhead
     per call beyond the collision itself).

    PYTHONPATH=build/python python3 python/benchmarks/bench_module.py [--bin build/ludingcal] [--count 100000] [--calls 10000]

Prints the machine load (uptime) beside the numbers; best of --repeat runs.
"""
import argparse
import json
import os
import pathlib
import subprocess
import tempfile
import time

import numpy as np

import ludingcal

ROOT = pathlib.Path(__file__).resolve().parents[2]


def load(name):
    with open(ROOT / "cases" / name) as f:
        return json.load(f)


def best(repeat, fn, clock=time.perf_counter):
    times = []
    for _ in range(repeat):
        t0 = clock()
        fn()
        times.append(clock() - t0)
    return min(times)


def cli_sweep_seconds(exe, case, repeat):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "case.json")
        with open(path, "w") as f:
            json.dump(case, f)
        seconds = []
        for _ in range(repeat):
            out = subprocess.run([exe, "sweep", path, "-q"], capture_output=True, text=True, check=True).stdout
            seconds.append(json.loads(out)["timing"]["seconds"])
        return min(seconds)


def bench_restitution(exe, count, repeat):
    case = load("sweep-sticking.json")  # the exact solver (method auto)
    lo, hi = 0.05, 2.0
    case["sweep"] = {"velocities": {"from": lo, "to": hi, "count": count, "spacing": "log"}}
    v = lo * (hi / lo) ** (np.arange(count) / (count - 1.0))  # the CLI's log spacing (io/case.cpp)
    v[-1] = hi
    cli = cli_sweep_seconds(exe, case, repeat)
    del case["sweep"]
    py = best(repeat, lambda: ludingcal.restitution(case, v))
    print(f"restitution: {count} velocities  python {py:.4f} s   CLI sweep timing.seconds {cli:.4f} s   "
          f"ratio {py / cli:.2f} (target <= 1.2)")


def bench_collide(calls, repeat):
    case = load("collide-adhesive.json")
    loop = lambda: [ludingcal.collide(case) for _ in range(calls)]  # noqa: E731
    # The collision alone: the same case through restitution() on one thread, per velocity.
    v = np.full(calls, case["impact"]["velocity"], dtype=float)
    alone = lambda: ludingcal.restitution(case, v, threads=1)  # noqa: E731
    # Wall time, and CPU time of this (single-threaded) process: on a loaded machine the second
    # is the better estimate of the wall time on an idle one.
    for label, clock in (("wall", time.perf_counter), ("cpu", time.process_time)):
        per_call = best(repeat, loop, clock) / calls
        engine = best(repeat, alone, clock) / calls
        print(f"collide loop ({label}): {calls} calls  {per_call * calls:.3f} s  = {per_call * 1e6:.1f} us/call "
              f"(collision alone {engine * 1e6:.1f} us, overhead {(per_call - engine) * 1e6:.1f} us; "
              f"target: {calls} calls <= {calls / 1e4:.1f} s, overhead <= 50 us)")
    # A yardstick of the machine's Python speed: json.loads(json.dumps(result)) of the same result
    # (~2 kB), ~20 us on an idle x86-64 core; the call costs this many of them.
    result = ludingcal.collide(case)
    roundtrip = best(repeat, lambda: [json.loads(json.dumps(result)) for _ in range(1000)], time.process_time) / 1000
    per_call = best(repeat, loop, time.process_time) / calls
    print(f"yardstick: json.loads(json.dumps(result)) {roundtrip * 1e6:.1f} us (cpu); "
          f"a collide() call = {per_call / roundtrip:.2f} of them")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=str(ROOT / "build" / "ludingcal"))
    ap.add_argument("--count", type=int, default=100000)
    ap.add_argument("--calls", type=int, default=10000)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    print("load:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
    bench_restitution(a.bin, a.count, a.repeat)
    bench_collide(a.calls, a.repeat)
    print("load:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())


if __name__ == "__main__":
    main()
