"""Benchmark: the full two-crane uprighting (600 s model time, dt = 0.01 s, 20-element catenary lines).

Reports model seconds per wall second, split into the mooring line solves and the rest (Exudyn's
generalized-alpha steps, the coupling glue, recording), and writes its section to
bench/results_cranes.md. Run from the repository root:

    python bench/bench_cranes.py            # full 600 s
    python bench/bench_cranes.py --t-end 60 # quicker look
"""
from __future__ import annotations

import argparse
import datetime
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import cranes  # noqa: E402


def warm_solve_us(line, anchor, fairlead, n=2000):
    """Mean wall time of a warm-started solve with a small fairlead motion, microseconds."""
    sol = line.solve(anchor, fairlead)
    fl = np.array(fairlead, dtype=float)
    t0 = time.perf_counter()
    for i in range(n):
        sol = line.solve(anchor, fl + 1e-4 * np.array([np.sin(0.01 * i), np.cos(0.01 * i), 0.0]), initial=sol)
    return (time.perf_counter() - t0) / n * 1e6


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--t-end", type=float, default=600.0)
    ap.add_argument("--dt", type=float, default=0.01)
    ap.add_argument("--n-elements", type=int, default=20)
    ap.add_argument("--record-interval", type=float, default=0.1)
    ap.add_argument("--repeat", type=int, default=3,
                    help="runs of the same simulation; the median run is reported (this machine is noisy)")
    ap.add_argument("--out", default=str(Path(__file__).with_name("results_cranes.md")))
    args = ap.parse_args(argv)

    sc = cranes.load_scenario("uprighting", n_elements=args.n_elements)
    t0 = time.perf_counter()
    model = cranes.build(sc)
    eq = model.equilibrium()
    t_setup = time.perf_counter() - t0
    load_before = os.getloadavg()
    runs = sorted((model.simulate(args.t_end, args.dt, record_interval=args.record_interval, progress=True)
                   for _ in range(max(1, args.repeat))), key=lambda r: r.real_time_factor)
    res = runs[len(runs) // 2]                          # the median run
    load_after = os.getloadavg()
    steps = int(round(args.t_end / args.dt))
    rest = res.wall_seconds - res.line_solve_seconds
    n_cat = sum(1 for ln in sc.lines if type(ln.line).__name__ == "CatenaryLine")
    n_spring = len(sc.lines) - n_cat
    cat = next(ln for ln in sc.lines if type(ln.line).__name__ == "CatenaryLine")
    spr = next(ln for ln in sc.lines if type(ln.line).__name__ == "SpringLine")
    fl_cat = np.array(eq.fairlead_position[list(eq.line_names).index(cat.name)])
    fl_spr = np.array(eq.fairlead_position[list(eq.line_names).index(spr.name)])
    us_cat = warm_solve_us(cat.line, cat.anchor, fl_cat)
    us_spr = warm_solve_us(spr.line, spr.anchor, fl_spr)
    tower = res.body_motion("tower")
    import exudyn
    lines = [
        "## cranes: full uprighting (bench/bench_cranes.py)",
        "",
        f"Run {datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')} on {platform.node()} "
        f"({os.cpu_count()} cores, Python {platform.python_version()}, Exudyn {exudyn.__version__}); "
        f"load average {load_before[0]:.2f} before, {load_after[0]:.2f} after (other jobs on the machine slow it).",
        "",
        f"Scenario `uprighting`: {len(sc.barges)} cranes, {len(sc.lines)} lines ({n_cat} catenary with "
        f"{args.n_elements} elements, {n_spring} springs), {len(sc.wires)} wires, tower; "
        f"t_end = {args.t_end:g} s, dt = {args.dt:g} s ({steps} steps), records every {args.record_interval:g} s.",
        "",
        "| quantity | value |",
        "|---|---|",
        f"| build + equilibrium | {t_setup:.2f} s ({eq.iterations} outer iterations) |",
        f"| wall time of simulate | {res.wall_seconds:.1f} s |",
        f"| **real-time factor** (model s / wall s), median of {len(runs)} runs | **{res.real_time_factor:.1f}x** "
        f"(target >= 20x; runs: {', '.join(f'{r.real_time_factor:.1f}x' for r in runs)}) |",
        f"| line solves | {res.line_solve_seconds:.1f} s ({100 * res.line_solve_seconds / res.wall_seconds:.0f} %), "
        f"{res.line_solve_seconds / steps * 1e6:.0f} us per step for {n_cat} catenary lines (the springs are "
        f"Exudyn connectors, solved only at the records) |",
        f"| the rest (Exudyn steps, coupling glue, recording) | {rest:.1f} s ({100 * rest / res.wall_seconds:.0f} %), "
        f"{rest / steps * 1e6:.0f} us per step |",
        f"| real-time factor if line solves were free | {args.t_end / rest:.1f}x |",
        f"| warm catenary solve (standalone, {args.n_elements} elements) | {us_cat:.0f} us |",
        f"| warm spring solve (standalone) | {us_spr:.0f} us |",
        f"| tower pitch change over the run | {np.degrees(tower[-1, 4] - tower[0, 4]):.1f} deg |",
        "| wire tensions at the end | " + ", ".join(f"{n} {t:.1f} N" for n, t in
                                                    zip(res.wire_names, res.wire_tension[:, -1])) + " |",
        "",
    ]
    text = "\n".join(lines)
    Path(args.out).write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
