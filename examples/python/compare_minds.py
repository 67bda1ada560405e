"""The paper's mind as the baseline: every shipped level, several minds, side by side.

    PYTHONPATH=build/python python3 examples/python/compare_minds.py [--seeds 1..10] [--jobs 2]

Prints a Markdown table (the README's): for each level and mind, the pass rate, the mean
time of the passed episodes, and the closest the robot came to a person (worst episode).
"""
import argparse
import glob
import os

import edi

HERE = os.path.dirname(os.path.abspath(__file__))
MINDS = ["fuzzy", "wander",
         "python:" + os.path.relpath(os.path.join(HERE, "braitenberg.py")),
         "python:" + os.path.relpath(os.path.join(HERE, "potential_field.py"))]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", default="1..10")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("levels", nargs="*")
    args = ap.parse_args()
    first, _, last = args.seeds.partition("..")
    seeds = range(int(first), int(last or first) + 1)
    levels = args.levels or sorted(p for p in glob.glob("levels/*.json") if not p.endswith(".schema.json"))
    docs = edi.batch(levels, seeds, jobs=args.jobs, mind=MINDS)
    names = {m: m.split("/")[-1].removesuffix(".py") for m in MINDS}
    print("| level | " + " | ".join(names[m] for m in MINDS) + " |")
    print("|---|" + "---|" * len(MINDS))
    rows = {}
    for d in docs:
        rows.setdefault(d["level"], {}).setdefault(d["mind"], []).append(d)
    for lvl, by_mind in rows.items():
        cells = []
        for m in MINDS:
            ds = by_mind[m]
            passed = [d for d in ds if d["passed"]]
            cell = f"{len(passed)}/{len(ds)}"
            if passed:
                cell += f", {sum(d['sim_time_s'] for d in passed) / len(passed):.0f} s"
            clear = [d["metrics"]["min_clearance_people_m"] for d in ds if "min_clearance_people_m" in d["metrics"]]
            if clear:
                cell += f", ≥{min(clear):.2f} m"
            cells.append(cell)
        print(f"| `{lvl}` | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
