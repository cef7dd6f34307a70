"""The warm line solve's cost before and after a kernel change, paired in one run (not a test).

Issue 26 item 1 (the moving touchdown, mooring/kernel/touchdown.py) adds a term to the residual and tangent
assembly of lines resting on the seabed from their anchor. This script times the 20-element warm
``CatenaryLine.solve`` along a time-stepping-like motion for two lines, in alternating child processes of
the code before (``--baseline``: a tree of the old code, e.g. ``git archive main | tar -x -C /tmp/before``)
and of this tree, and reports the medians and their ratio. Each child warms its numba cache first (one
untimed round), so compilation is not timed.

    python bench/bench_touchdown.py --baseline /tmp/before [--pairs 6] [--rounds 9]

Lines: the paper's Case 1 line of bench/bench_mooring.py (690 m, touching down near its anchor), and the
2000-ton crane's model line (9.55 m, EA 4040 N, w 2.6025 N/m, 3.2 m deep; about 2.5 m on the seabed).
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
from pathlib import Path

CHILD = r"""
import json, math, statistics, sys, time, warnings
import numpy as np
import mooring
warnings.simplefilter("ignore")
LINES = {
    "case1": (dict(ea=500e6, w=1000.0), 690.0, 300.0, np.array([-600.0, 0.0, -300.0]), np.zeros(3),
              (0.05, 0.03, 0.02)),
    "model": (dict(ea=4040.0, w=2.6025), 9.55, 3.2, np.array([0.0, 0.0, -3.2]), np.array([8.627, 0.0, -0.075]),
              (0.004, 0.002, 0.001)),
}
def one(name, rounds, motion=200):
    (lt, length, depth, anchor, base, amp) = LINES[name]
    line = mooring.CatenaryLine(mooring.LineType(ea=lt["ea"], submerged_weight=lt["w"]), length, 20,
                                mooring.Seabed(depth=depth))
    def at(k):
        return base + np.array([amp[0] * math.sin(0.05 * k), amp[1] * math.cos(0.07 * k), amp[2] * math.sin(0.11 * k)])
    out = []
    for r in range(rounds + 1):
        sol = line.solve(anchor, at(0))
        t0 = time.perf_counter()
        for k in range(1, motion + 1):
            sol = line.solve(anchor, at(k), initial=sol)
        if r:
            out.append((time.perf_counter() - t0) / motion * 1e6)
    return statistics.median(out)
rounds = int(sys.argv[1])
print(json.dumps({name: one(name, rounds) for name in LINES}))
"""


def child(tree: str, rounds: int) -> dict:
    env = dict(os.environ, PYTHONPATH=tree, PYTHONBREAKPOINT="0")
    out = subprocess.run([sys.executable, "-c", CHILD, str(rounds)], env=env, cwd=tree, capture_output=True,
                         text=True, check=False)
    if out.returncode:
        raise RuntimeError(out.stderr[-2000:])
    return json.loads(out.stdout.strip().splitlines()[-1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline", required=True, help="a tree of the code before")
    parser.add_argument("--pairs", type=int, default=6)
    parser.add_argument("--rounds", type=int, default=9)
    args = parser.parse_args()
    here = str(Path(__file__).resolve().parents[1])
    before, after = {}, {}
    for _ in range(args.pairs):
        for tree, store in ((args.baseline, before), (here, after)):
            for name, t in child(tree, args.rounds).items():
                store.setdefault(name, []).append(t)
    lines = [f"Machine: {platform.machine()}, {os.cpu_count()} cores; Python {platform.python_version()}. "
             f"{args.pairs} pairs of child processes (before, after alternating), each the median of {args.rounds} "
             "rounds of 200 warm solves; us per solve.", "",
             "| line (20 elements) | before: median of pairs | after: median of pairs | ratio after/before "
             "(median of the pairs' ratios) | pairs (before / after) |", "|---|---|---|---|---|"]
    for name in before:
        b, a = before[name], after[name]
        ratio = statistics.median(x / y for x, y in zip(a, b))
        pairs = ", ".join(f"{y:.1f} / {x:.1f}" for x, y in zip(a, b))
        lines.append(f"| {name} | {statistics.median(b):.2f} | {statistics.median(a):.2f} | {ratio:.3f} | {pairs} |")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
