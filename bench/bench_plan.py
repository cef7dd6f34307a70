"""Benchmark: the plan's screen and its time-domain confirmations (issue 24, "Speed").

1. The FD screen of a 20 x 20 x 4 scatter (target under 60 s) through the plan's path
   (:func:`cranes.hydro.screening.model_responses` then :func:`screen_scatter`), two scenarios, ``--runs`` times each
   in one process (medians): the shipped moored 1200-ton barge (nine responses: six motions, a point) and the lift
   held over the platform (validation/data/plans/lift_module_hanging.toml: 24 responses, the barge coupled to the
   hook block and the module, the hook load, four slings, four lines). 800 frequencies, 4 headings (0, 45, 90,
   135 deg), 20 Tp x 20 Hs at model scale (4..16 s, 0.2..4 m at 1:40), JONSWAP 3.3, 3 h at full scale; and the lift
   again in the example plan's wind (8 m/s NPD with the waves: the gusts' spectra over 1200 more frequencies).
2. With ``--example``: the whole lift example plan (validation/data/plans/lift_module_plan.toml: the screen, its
   6 x 4 time-domain confirmations on 2 Dask workers, the windows) once, its wall time, the CPU time of the process
   and its children (the workers), and per confirmation run its CPU seconds per hour of simulated time (the
   records' ``cpu_seconds``: the case's build, equilibrium, ramp and run, over the run's length after the ramp).

Writes bench/results_plan.md. Run from the repository root:

    python bench/bench_plan.py [--runs 5] [--example]
"""
from __future__ import annotations

import argparse
import datetime
import json
import math
import os
import platform
import resource
import statistics
import sys
import tempfile
import time
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

import cranes  # noqa: E402
from cranes.hydro.screening import model_responses, screen_scatter  # noqa: E402
from cranes.hydro.wind import Wind  # noqa: E402
from cranes.scenario.file import load_scenario_document  # noqa: E402

LIFT = ROOT / "validation" / "data" / "plans" / "lift_module_hanging.toml"
PLAN = ROOT / "validation" / "data" / "plans" / "lift_module_plan.toml"


def one(path, barge, points, hanging, omega, headings, hs, tp, duration, wind=None):
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m = cranes.build(load_scenario_document(path).scenario)
        eq = m.equilibrium()
        t1 = time.perf_counter()
        kw = {} if wind is None else dict(wind=wind, wind_omega=np.geomspace(omega[0] / 3000.0, omega[-1], 1200))
        r = model_responses(m, barge, headings, omega, eq, points=points, hanging=hanging, **kw)
        t2 = time.perf_counter()
        sc = screen_scatter(omega, r.transfer, headings, hs, tp, names=r.names, duration=duration, wind=r.wind)
    t3 = time.perf_counter()
    return t1 - t0, t2 - t1, t3 - t2, t3 - t0, sc


def cpu_all() -> float:
    s, c = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return s.ru_utime + s.ru_stime + c.ru_utime + c.ru_stime


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--example", action="store_true")
    ap.add_argument("--out", default=None, help="the example plan's output folder (default: a temporary one)")
    args = ap.parse_args(argv)
    omega = np.linspace(0.05, 40.0, 800)
    headings = np.radians([0.0, 45.0, 90.0, 135.0])
    hs = np.linspace(0.005, 0.1, 20)
    tp = np.linspace(4.0, 16.0, 20) / math.sqrt(40.0)
    duration = 10800.0 / math.sqrt(40.0)
    wind = Wind(speed=8.0, spectrum="npd", scale=40.0)
    cases = [("moored_1200", cranes.example_path("moored_1200"), "crane_1200", {"tip": (0.5, 0.0, 1.0)}, (), None),
             ("lift held (lift_module_hanging)", LIFT, "crane_2000", {}, ("module",), None),
             ("lift held, in an 8 m/s NPD wind (1200 wind frequencies)", LIFT, "crane_2000", {}, ("module",), wind)]
    load0 = os.getloadavg()[0]
    rows = ["| scenario | responses | build + equilibrium | transfer functions (4 headings) | scatter integrals | "
            "**whole screen** (target < 60 s) | runs |", "|---|---|---|---|---|---|---|"]
    for label, path, barge, points, hanging, w in cases:
        runs = [one(path, barge, points, hanging, omega, headings, hs, tp, duration, w) for _ in range(args.runs)]
        med = [statistics.median(r[k] for r in runs) for k in range(4)]
        rows.append(f"| {label} | {len(runs[-1][4].names)} | {med[0]:.3f} s | {med[1]:.3f} s | {med[2]:.4f} s | "
                    f"**{med[3]:.3f} s** | {', '.join(f'{r[3]:.2f}' for r in runs)} |")
    load1 = os.getloadavg()[0]
    text = f"""## cranes: the plan's screen and confirmations (bench/bench_plan.py)

Run {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC on {platform.node()} ({os.cpu_count()} cores, Python {platform.python_version()}); load average {load0:.2f} before the screens, {load1:.2f} after.

FD screen of {headings.size} headings x {tp.size} Tp x {hs.size} Hs = {headings.size * tp.size * hs.size} sea states, {omega.size} frequencies, medians of {args.runs} runs in one process (the first imports and compiles):

""" + "\n".join(rows) + "\n"
    if args.example:
        from cranes.cli.commands import main as cli

        out = Path(args.out) if args.out else Path(tempfile.mkdtemp(prefix="bench-plan-"))
        load2 = os.getloadavg()[0]
        c0, t0 = cpu_all(), time.perf_counter()
        code = cli(["plan", str(PLAN), "--out", str(out)])
        wall, cpu = time.perf_counter() - t0, cpu_all() - c0
        load3 = os.getloadavg()[0]
        s = json.loads((out / "plan.json").read_text(encoding="utf-8"))
        conf = s["confirmations"]
        doc = load_scenario_document(sorted((out / "confirm").glob("*.toml"))[0])
        fails = [f"{c['heading_deg']:g} deg, Tp {c['tp_model_s'] * math.sqrt(40):.3g} s, Hs {c['hs_model_m'] * 40:.3g} m, "
                 f"{e}" for c in conf["sea_states"] for e in c["failed"]]
        failed = f" (failed: {'; '.join(fails)})" if fails else ""
        text += f"""
The whole example plan `{PLAN.relative_to(ROOT)}` (exit {code}), once: **{wall / 60:.1f} min wall, {cpu / 60:.1f} CPU min**
(the process and its Dask workers; 2 workers; load average {load2:.2f} before, {load3:.2f} after: other jobs shared the
2 cores, so the CPU time over 2 is what it takes on 2 free cores, **{cpu / 120:.1f} min**, target < 30 min).
{conf['cases']} confirmed sea states, {conf['seeds']} runs ok of {sum(1 for _ in (out / 'confirm').glob('*.toml'))}{failed}, each run {doc.run.t_end:.1f} s at the scenario's
scale ({conf['run_seconds_model']:.1f} s after the {doc.run.t_end - conf['run_seconds_model']:.1f} s ramp; dt {doc.run.dt} s).
Steps (wall s): {', '.join(f'{k} {v:.1f}' for k, v in s['seconds'].items())}.

**Cost per confirmation case**: median {conf['median_wall_seconds_per_seed']:.1f} s wall per seed at this load;
{conf['median_cpu_seconds_per_simulated_hour']:.0f} CPU s per hour of simulated time after the ramp (scenario scale; the CPU
time of the whole case: its build, equilibrium, ramp and run), i.e.
{conf['median_cpu_seconds_per_simulated_hour'] * conf['run_seconds_model'] / 3600.0:.1f} CPU s per seed of {conf['run_seconds_model']:.0f} s
(model) = {conf['run_seconds_model'] * math.sqrt(40) / 60:.0f} min full scale; a sea state of 4 seeds costs
{4 * conf['median_cpu_seconds_per_simulated_hour'] * conf['run_seconds_model'] / 3600.0:.0f} CPU s, plus the build and equilibrium of each
case (in the records' CPU time). A cluster's time: CPU s per seed x seeds x sea states / cores.
"""
    path = ROOT / "bench" / "results_plan.md"
    path.write_text(text, encoding="utf-8")
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
