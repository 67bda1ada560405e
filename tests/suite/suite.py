#!/usr/bin/env python3
"""The suite (make suite): the mind on floors no one tuned it on.

    python3 tests/suite/suite.py [--edi build/edi] [--out build/suite] [--jobs N]
                                 [--train 1..300] [--heldout 10001..10300] [--seeds 1..40]

Three parts, each an `edi batch` whose JSON lines are kept (and resumed) in OUT:
  train      generated floors, generator seeds 1-300 (level seed 1): develop against these;
  heldout    generator seeds 10001-10300: never looked at while changing the mind, only
             reported with each change;
  invariance every shipped level as drawn, mirrored in x and y, and turned 90 and 180
             degrees, level seeds 1-40: a mind with no preferred direction passes each as
             often as the drawn one.
Writes OUT/report.md: a table per category (corridor shape x task) and per failing check
for the generated splits, the counted events that mean the mind was wrong (a door seen
closed that was open), and the invariance table. Prints it too.
"""
import argparse
import collections
import glob
import json
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
VARIANTS = [("drawn", None), ("mirror_x", ["--mirror-x"]), ("mirror_y", ["--mirror-y"]),
            ("rot90", ["--rotate", "90"]), ("rot180", ["--rotate", "180"])]


def span(text):
    a, _, b = text.partition("..")
    return range(int(a), int(b or a) + 1)


def seed_span(text):
    """An argument A..B or A of whole seeds, A <= B: checked before any episode runs."""
    a, _, b = text.partition("..")
    if not (a.isdigit() and (b.isdigit() or not b)) or int(b or a) < int(a):
        raise argparse.ArgumentTypeError(f"found '{text}', expected whole seeds A..B (A <= B) or one seed A")
    return text


def run(cmd):
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if r.returncode > 1:
        sys.exit(f"suite: {' '.join(cmd)} failed: {r.stderr.strip()}")
    return r


def generate(edi, out, seeds):
    os.makedirs(out, exist_ok=True)
    files = []
    for s in seeds:
        path = os.path.join(out, f"gen_{s}.json")
        run([edi, "generate", "--seed", str(s), "-o", path])  # afresh: the generator may have changed
        files.append(path)
    return files


def batch(edi, files, seeds, out, jobs):
    run([edi, "batch", *files, "--seeds", seeds, "--jobs", str(jobs), "--out", out, "--resume"])
    # The file keeps the lines of earlier builds too (--resume only skips what this build has
    # run already, and appends): only this build's count, the last line's, one per episode.
    docs = [json.loads(l) for l in open(out) if l.strip()]
    build = docs[-1]["batch"]["build"] if docs else None
    latest = {}
    for d in docs:
        if d["batch"]["build"] == build:
            latest[(d["batch"]["level_hash"], d.get("mind", "fuzzy"), d["seed"])] = d
    return list(latest.values())


def category(level_file):
    with open(level_file) as f:
        doc = json.load(f)
    title = doc.get("title", "")
    m = re.search(r"a (\w+) corridor", title)
    shape = m.group(1) if m else "?"
    return shape, doc["task"]["kind"], doc


def wrong_events(doc):
    """Events that mean the mind was wrong: a door seen closed that was open (counted by the
    engine, episode.json's metrics.doors_seen_closed_open)."""
    return doc["metrics"].get("doors_seen_closed_open", 0)


def rate(ok, n):
    return f"{ok}/{n} ({100.0 * ok / n:.0f}%)" if n else "-"


def split_report(name, files, lines):
    by_file = {os.path.splitext(os.path.basename(f))[0]: f for f in files}
    cats = collections.defaultdict(lambda: [0, 0])
    checks = collections.Counter()
    wrong = 0
    wrong_eps = 0
    level_of = {}
    for f in files:
        with open(f) as fh:
            doc = json.load(fh)
        level_of[doc["name"]] = (f, doc)
    for d in lines:
        f, level = level_of[d["level"]]
        shape, task, _ = category(f)
        c = cats[(shape, task)]
        c[1] += 1
        c[0] += d["passed"]
        for ch in d["checks"]:
            if not ch["passed"]:
                checks[ch["name"]] += 1
        w = wrong_events(d)
        wrong += w
        wrong_eps += w > 0
    total = sum(c[1] for c in cats.values())
    passed = sum(c[0] for c in cats.values())
    out = [f"### {name}: {rate(passed, total)}", "", "| corridor | goto | fetch | localize |", "|---|---|---|---|"]
    for shape in ("straight", "L", "T", "crossing"):
        row = [rate(*cats[(shape, t)]) if (shape, t) in cats else "-" for t in ("goto", "fetch", "localize")]
        out.append(f"| {shape} | " + " | ".join(row) + " |")
    out += ["", "Failing checks: " + (", ".join(f"{k} {v}" for k, v in checks.most_common()) or "none"),
            f"Doors seen closed that were open: {wrong} in {wrong_eps} episodes.", ""]
    return out, passed, total


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--edi", default=os.path.join(ROOT, "build", "edi"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "suite"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--train", type=seed_span, default="1..300")
    ap.add_argument("--heldout", type=seed_span, default="10001..10300")
    ap.add_argument("--seeds", type=seed_span, default="1..40", help="level seeds of the invariance part")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    report = ["# Edi suite", "",
              f"`python3 tests/suite/suite.py` (train {args.train}, held out {args.heldout}, "
              f"invariance seeds {args.seeds}).", ""]

    for name, seeds in (("train", args.train), ("held out", args.heldout)):
        tag = name.replace(" ", "")
        files = generate(args.edi, os.path.join(args.out, tag), span(seeds))
        lines = batch(args.edi, files, "1", os.path.join(args.out, tag + ".jsonl"), args.jobs)
        part, _, _ = split_report(name, files, lines)
        report += part

    inv = os.path.join(args.out, "invariance")
    os.makedirs(inv, exist_ok=True)
    levels = sorted(p for p in glob.glob(os.path.join(ROOT, "levels", "*.json")) if not p.endswith(".schema.json"))
    for plan in glob.glob(os.path.join(ROOT, "levels", "*.plan")):
        shutil.copy(plan, inv)
    files = []
    for lv in levels:
        base = os.path.splitext(os.path.basename(lv))[0]
        for tag, flags in VARIANTS:
            path = os.path.join(inv, f"{base}_{tag}.json")
            if flags is None:
                shutil.copy(lv, path)
            else:
                run([args.edi, "transform", lv, *flags, "-o", path])
            files.append(path)
    lines = batch(args.edi, files, args.seeds, os.path.join(args.out, "invariance.jsonl"), args.jobs)
    cells = collections.defaultdict(lambda: [0, 0])
    suffix = {"_mirror_x": "mirror_x", "_mirror_y": "mirror_y", "_rot90": "rot90", "_rot180": "rot180"}
    for d in lines:
        name, variant = d["level"], "drawn"
        for s, v in suffix.items():
            if name.endswith(s):
                name, variant = name[: -len(s)], v
        c = cells[(name, variant)]
        c[1] += 1
        c[0] += d["passed"]
    report += [f"### invariance: every shipped level mirrored and turned, seeds {args.seeds}", "",
               "| level | " + " | ".join(v for v, _ in VARIANTS) + " |", "|---|" + "---|" * len(VARIANTS)]
    for lv in levels:
        base = os.path.splitext(os.path.basename(lv))[0]
        report.append(f"| `{base}` | " + " | ".join(f"{cells[(base, v)][0]}/{cells[(base, v)][1]}"
                                                   for v, _ in VARIANTS) + " |")
    text = "\n".join(report) + "\n"
    tmp = os.path.join(args.out, "report.md.tmp")
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, os.path.join(args.out, "report.md"))
    print(text)


if __name__ == "__main__":
    main()
