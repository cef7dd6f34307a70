"""Benchmark: what the BEM hydrodynamics (Cummins: A_inf + radiation memory + viscous terms) cost per step.

The two-crane uprighting (20-element catenary lines, dt = 0.01 s, records every 0.1 s, schedules
advanced by 300 s so that the tower moves) run for ``--t-end`` model seconds with the first release's
"simple" hydrodynamics and with ``hydrodynamics = "bem"`` (the shipped databases of both barges, raked
hulls, geometric hydrostatics), alternating, ``--repeat`` times each in one process. Prints the median
time per step of each and their ratio, in process CPU time (``time.process_time``: on this shared
2-core machine other processes inflate wall time by up to 2x; CPU time is the run's own work) and in
wall time, as a markdown section; ``--append`` adds it to
bench/results_cranes.md. Run from the repository root:

    python bench/bench_bem_step.py [--t-end 30] [--repeat 3] [--append]
"""
from __future__ import annotations

import argparse
import datetime
import os
import platform
import statistics
import sys
import time
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import cranes  # noqa: E402
from validation.free_decay_bem import variant  # noqa: E402

DT = 0.01


def _model(name):
    sc = cranes.load_scenario("uprighting", time_offset=300.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cranes.CraneWarning)
        m = cranes.build(variant(sc, name) if name != "simple" else sc)
    m.equilibrium()
    return m


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--t-end", type=float, default=30.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--append", action="store_true")
    args = ap.parse_args(argv)
    models = {"simple": _model("simple"), "bem_geometry": _model("bem_geometry")}
    steps = int(round(args.t_end / DT))
    for m in models.values():            # one untimed run each: first-call costs (the memory's matrix exponential)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            m.simulate(min(args.t_end, 2.0), DT, record_interval=0.1)
    times = {k: [] for k in models}
    walls = {k: [] for k in models}
    for _ in range(args.repeat):
        for k, m in models.items():
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                t0, w0 = time.process_time(), time.perf_counter()
                m.simulate(args.t_end, DT, record_interval=0.1)
                times[k].append((time.process_time() - t0) / steps * 1e6)
                walls[k].append((time.perf_counter() - w0) / steps * 1e6)
    med = {k: statistics.median(v) for k, v in times.items()}
    wmed = {k: statistics.median(v) for k, v in walls.items()}
    ratio = med["bem_geometry"] / med["simple"]
    pairs = statistics.median(b / a for a, b in zip(times["simple"], times["bem_geometry"]))
    lines = [f"## BEM hydrodynamics: cost per step of the uprighting ({datetime.date.today()}, bench/bench_bem_step.py)",
             "", f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}; "
             f"{args.t_end:g} model seconds of the uprighting (schedules advanced 300 s), dt {DT} s, records every 0.1 s, "
             f"medians of {args.repeat} alternating runs in one process after one untimed run each.", "",
             "| model | CPU us per step (median) | runs (CPU us) | wall us per step (median) | real-time factor (CPU) |",
             "|---|---|---|---|---|"]
    for k in models:
        lines.append(f"| {k} | {med[k]:.0f} | {', '.join(f'{x:.0f}' for x in times[k])} | {wmed[k]:.0f} | "
                     f"{DT * 1e6 / med[k]:.1f}x |")
    lines += ["", f"Ratio bem / simple (CPU): {ratio:.3f} of the medians, {pairs:.3f} median of the paired runs "
              f"(the radiation memory, A_inf, the viscous term and the yaw-following restoring add "
              f"{100 * (ratio - 1):+.1f} % to a step; target <= +25 %); wall-time ratio "
              f"{wmed['bem_geometry'] / wmed['simple']:.3f}.", ""]
    text = "\n".join(lines)
    print(text)
    if args.append:
        with open(ROOT / "bench" / "results_cranes.md", "a") as f:
            f.write("\n" + text)


if __name__ == "__main__":
    main()
