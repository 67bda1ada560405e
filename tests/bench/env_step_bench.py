"""The cost of the Python binding: one edi.Env.step against the same control cycle in C++.

    PYTHONPATH=build/python python3 tests/bench/env_step_bench.py [LEVEL ...]

For each level, the same episode (seed 1, a constant action) is stepped N cycles from C++
alone (edi._control_cycle_seconds: the world's six physics steps, the sensors and the
observation's C++ half) and from Python through Env.step (the same, plus the action's
conversion, the reward, the obs and info dicts). The difference is the binding's cost; the
target is at most 10 us. Medians of 5 repetitions. Exits 1 if a level misses the target.
"""
import os
import statistics
import sys
import time

import edi

CYCLES = 2000
ACTION = (0.3, 0.2)


def python_cycle_seconds(path):
    env = edi.Env(path)
    env.reset(seed=1)
    n = 0
    t0 = time.perf_counter()
    while n < CYCLES:
        _, _, terminated, truncated, _ = env.step(ACTION)
        n += 1
        if terminated or truncated:
            break
    return (time.perf_counter() - t0) / n


def main(levels):
    ok = True
    print(f"{'level':<22} {'C++ cycle':>10} {'Env.step':>10} {'binding':>9}")
    for path in levels:
        cxx = statistics.median(edi._control_cycle_seconds(path, 1, CYCLES) for _ in range(5))
        py = statistics.median(python_cycle_seconds(path) for _ in range(5))
        cost = py - cxx
        ok = ok and cost <= 10e-6
        name = os.path.splitext(os.path.basename(path))[0]
        print(f"{name:<22} {cxx * 1e6:8.1f} us {py * 1e6:8.1f} us {cost * 1e6:6.1f} us")
    print("binding cost target: at most 10 us a step:", "met" if ok else "MISSED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:] or ["levels/room5.json", "levels/coffee_run.json"]))
