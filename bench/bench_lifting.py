"""Benchmark: what the lift costs per step (issue 23, "Speed"), side by side with the calm-water uprighting.

Variants of the uprighting scenario (validation/data/scenarios/uprighting.toml: two moored cranes, 8 lines,
2 wires, the tower; calm water), each with the lift's items added in numbers large enough to rise above
the run-to-run scatter:

- ``baseline``: the uprighting as it is;
- ``hooks``: 8 hook blocks hanging from the 2000-ton crane's boom tip on their hoists (nothing on them);
- ``payload4``: 4 hooks, each with a box module on 4 slings (4 hooks, 4 objects, 16 slings);
- ``payload1``: 4 hooks, each with a module on 1 sling (4 hooks, 4 objects, 4 slings);
- ``contact4``: 4 modules resting on a platform on 4 contact points each (4 objects, 16 points);
- ``contact8``: the same on 8 points each (4 objects, 32 points);

so that one hook costs (hooks - baseline) / 8, one sling (payload4 - payload1) / 12, one object
(payload1 - baseline - 4 hooks - 4 slings) / 4 and one contact point (contact8 - contact4) / 16. Each run
builds its model afresh, finds the equilibrium and simulates ``--t-end`` s at dt = 0.01 s (records every
0.1 s); the variants alternate, ``--repeat`` rounds, the order turned each round. The per-step cost is the
process's CPU time of ``simulate`` over its steps (the machine is shared: wall time counts other jobs'
time too; both are reported), medians over the rounds; the ratios are paired (variant / baseline of the
same round).

``--lift`` also measures the real-time factor of a lift at dt = 0.01 s: the moored 2000-ton crane hoisting a
module off a platform (tests/_lift_case.py: 1 hook, 1 object, 4 slings, 4 contact points), against the
moored crane alone; and of example (a) (lift_module.toml, calm water; lift_module_waves.toml, its sea) at
dt = 0.01 s and at its file's dt. ``--profile`` prints the cProfile of one ``payload4`` and one ``contact4`` run.
Writes its section to bench/results_lifting.md. Run from the repository root:

    python bench/bench_lifting.py                      # 20 s per run, 5 rounds
    python bench/bench_lifting.py --t-end 5 --repeat 3 # a quick look
"""
from __future__ import annotations

import argparse
import cProfile
import datetime
import os
import platform
import pstats
import statistics
import sys
import time
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

import exudyn  # noqa: E402

import cranes  # noqa: E402
import cranes.loads.mooring_coupling as _coupling  # noqa: E402
from cranes.scenario.lifting import Box, Contact, Hook, LiftObject, Sling, Surface, member_tip  # noqa: E402

DT = 0.01
CRANE, BOOM = "crane_2000", "boom"
HOOK_LENGTH, SLING_LENGTH = 0.6, 0.5
CORNERS = ((-0.2, -0.15), (0.2, -0.15), (0.2, 0.15), (-0.2, 0.15))
MODULE = dict(mass=1.0, shape=Box(0.4, 0.3, 0.2), cog=(0.0, 0.0, 0.1))
PLATFORM = 0.5
"""m: the platform's level (clear of both hulls, away from the tower)."""

VARIANTS = {  # name: (hooks, objects, slings, contact points)
    "baseline": (0, 0, 0, 0), "hooks": (8, 0, 0, 0), "payload4": (4, 4, 16, 0), "payload1": (4, 4, 4, 0),
    "contact4": (0, 4, 0, 16), "contact8": (0, 4, 0, 32)}


def uprighting():
    return cranes.load_scenario_file(cranes.example_path("uprighting"))


def _hooks(s, n):
    return tuple(Hook(f"hook{i}", CRANE, BOOM, mass=0.1, length=HOOK_LENGTH, wire_ea=2e5, falls=4) for i in range(n))


def _payloads(s, n, legs):
    """n hooks, each with a module hanging on ``legs`` (4: to its top corners; 1: to its top centre) slings."""
    b = s.barge(CRANE)
    tip = member_tip(b, b.member(BOOM))
    hook_z = tip[2] - HOOK_LENGTH
    points = [(x, y, 0.2) for x, y in CORNERS] if legs == 4 else [(0.0, 0.0, 0.2)]
    drop = np.sqrt(SLING_LENGTH ** 2 - (0.2 ** 2 + 0.15 ** 2)) if legs == 4 else SLING_LENGTH
    objects, slings = [], []
    for i in range(n):
        # 1 mm below where the slings would be exactly taut: main's statics (2026-12-25) fail from exactly taut
        objects.append(LiftObject(f"module{i}", position=(tip[0], tip[1], hook_z - drop - 0.2 - 1e-3), **MODULE))
        slings += [Sling(f"s{i}_{j}", f"module{i}", p, SLING_LENGTH, 1e5, hook=f"hook{i}") for j, p in enumerate(points)]
    return _hooks(s, n), tuple(objects), tuple(slings)


def _resting(s, n, points):
    """n modules resting on a platform beside the cranes on ``points`` (4: the bottom corners; 8: and the edges'
    midpoints) contact points each."""
    corners = [(x, y, 0.0) for x, y in CORNERS]
    mids = [(0.0, -0.15, 0.0), (0.2, 0.0, 0.0), (0.0, 0.15, 0.0), (-0.2, 0.0, 0.0)]
    pts = tuple(corners if points == 4 else corners + mids)
    objects = tuple(LiftObject(f"module{i}", position=(-1.0 + 0.6 * i, 3.0, PLATFORM - 2e-4), **MODULE) for i in range(n))
    contacts = tuple(Contact(f"module{i}", "platform", stiffness=1e4, damping=100.0, friction=0.3, points=pts)
                     for i in range(n))
    return objects, (Surface("platform", "platform", level=PLATFORM),), contacts


def variant(name):
    s = uprighting()
    if name == "hooks":
        return replace(s, hooks=_hooks(s, 8))
    if name in ("payload4", "payload1"):
        hooks, objects, slings = _payloads(s, 4, 4 if name == "payload4" else 1)
        return replace(s, hooks=hooks, objects=objects, slings=slings)
    if name in ("contact4", "contact8"):
        objects, surfaces, contacts = _resting(s, 4, 4 if name == "contact4" else 8)
        return replace(s, objects=objects, surfaces=surfaces, contacts=contacts)
    return s


class _CpuClock:
    """The mooring coupling's clock, made the process's CPU time: its ``line_solve_seconds`` then count the line
    solves' CPU seconds (the bench only; the shared machine's wall time counts other jobs' time too)."""

    perf_counter = staticmethod(time.process_time)


_coupling._time = _CpuClock


def one_run(sc, t_end, profile=None, dt=None):
    """dict(cpu, wall, lines: s per step (lines: the line solves' CPU), newton, jacobians: per step; res) of
    ``t_end`` s of ``sc`` at ``dt`` (default 0.01 s)."""
    dt = DT if dt is None else dt
    m = cranes.build(sc)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m.equilibrium()
        c0, w0 = time.process_time(), time.perf_counter()
        if profile is not None:
            prof = cProfile.Profile()
            res = prof.runcall(m.simulate, t_end, dt, record_interval=0.1)
            prof.dump_stats(profile)
        else:
            res = m.simulate(t_end, dt, record_interval=0.1)
        cpu, wall = time.process_time() - c0, time.perf_counter() - w0
    steps = int(round(t_end / dt))
    it = m._asm.mbs.sys["dynamicSolver"].it
    return dict(dt=dt, cpu=cpu / steps, wall=wall / steps, lines=res.line_solve_seconds / steps,
                newton=it.newtonStepsCount / steps, jacobians=it.newtonJacobiCount / steps, res=res)


def per_item(med):
    """Per-item CPU cost (s per step) of a hook, a sling, an object and a contact point from the variants' medians."""
    hook = (med["hooks"] - med["baseline"]) / 8
    sling = (med["payload4"] - med["payload1"]) / 12
    obj = (med["payload1"] - med["baseline"] - 4 * hook - 4 * sling) / 4
    point = (med["contact8"] - med["contact4"]) / 16
    return {"hook": hook, "sling": sling, "object": obj, "contact point": point}


def bench_items(t_end, repeat):
    names = list(VARIANTS)
    for n in names:                                   # warm-up: numba caches, Exudyn's first assembly
        one_run(variant(n), 0.2)
    runs = {n: [] for n in names}
    for r in range(repeat):
        order = names[r % len(names):] + names[:r % len(names)]
        for n in order:
            x = one_run(variant(n), t_end)
            x.pop("res")
            runs[n].append(x)
            print(f"round {r}: {n:10s} {x['cpu'] * 1e6:8.1f} us CPU ({x['lines'] * 1e6:6.1f} us line solves), "
                  f"{x['wall'] * 1e6:8.1f} us wall per step, {x['newton']:.2f} Newton iterations", flush=True)
    return runs


def _med(x):
    return statistics.median(x)


def item_table(runs, repeat):
    rest = {n: [x["cpu"] - x["lines"] for x in v] for n, v in runs.items()}       # CPU less the line solves
    cpu = {n: [x["cpu"] for x in v] for n, v in runs.items()}
    rows = ["| variant | hooks, objects, slings, contact points | CPU per step | of which line solves | CPU less the "
            "line solves | paired ratio to the baseline (CPU less line solves; quartiles) | wall per step | Newton "
            "iterations per step | each round (CPU less line solves) |", "|---|---|---|---|---|---|---|---|---|"]
    for n, counts in VARIANTS.items():
        ratios = sorted(a / b for a, b in zip(rest[n], rest["baseline"]))
        q = np.quantile(ratios, [0.25, 0.5, 0.75])
        rows.append(f"| {n} | {', '.join(map(str, counts))} | {_med(cpu[n]) * 1e6:.1f} us | "
                    f"{_med([x['lines'] for x in runs[n]]) * 1e6:.1f} us | **{_med(rest[n]) * 1e6:.1f} us** | "
                    f"{q[1]:.3f} ({q[0]:.3f} .. {q[2]:.3f}) | {_med([x['wall'] for x in runs[n]]) * 1e6:.1f} us | "
                    f"{_med([x['newton'] for x in runs[n]]):.2f} | {', '.join(f'{x * 1e6:.0f}' for x in rest[n])} |")
    items = per_item({n: _med(v) for n, v in rest.items()})
    rounds = [per_item({n: rest[n][r] for n in rest}) for r in range(repeat)]       # the same differences, paired
    whole = per_item({n: _med(v) for n, v in cpu.items()})
    rows2 = ["| item | CPU per step, less the line solves (from the medians) | round by round (min .. median .. max) "
             "| CPU per step with the line solves (medians) | target |", "|---|---|---|---|---|"]
    for k, v in items.items():
        per = sorted(x[k] for x in rounds)
        rows2.append(f"| {k} | **{v * 1e6:.1f} us** | {per[0] * 1e6:.1f} .. {_med(per) * 1e6:.1f} .. "
                     f"{per[-1] * 1e6:.1f} us | {whole[k] * 1e6:.1f} us | {'<= 5 us' if k != 'contact point' else '-'} |")
    return rows, rows2


def example_a(name="lift_module"):
    """Example (a) of issue 23: validation/data/scenarios/lift_module.toml (calm water; lift_module_waves: in its sea),
    its t_end and dt."""
    from cranes.cli.commands import resolve_scenario

    doc = cranes.load_scenario_document(resolve_scenario(name))
    return doc.scenario, doc.run.t_end, doc.run.dt


def hook_split(sc, t_end):
    """CPU seconds per step of each load provider's per-step Python hooks (prepare, update, refresh, record; the
    time loop calls them on the instance) in one run of ``sc``, and the run's CPU per step."""
    m = cranes.build(sc)
    spent = {}
    for p in m._loads:
        for hook in ("prepare", "update", "refresh", "record"):
            f = getattr(p, hook)

            def timed(*a, _f=f, _k=(type(p).__name__, hook), **kw):
                c = time.process_time()
                try:
                    return _f(*a, **kw)
                finally:
                    spent[_k] = spent.get(_k, 0.0) + time.process_time() - c
            setattr(p, hook, timed)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m.equilibrium()
        spent.clear()
        c0 = time.process_time()
        m.simulate(t_end, DT, record_interval=0.1)
        cpu = time.process_time() - c0
    steps = int(round(t_end / DT))
    return {k: v / steps for k, v in spent.items()}, cpu / steps


def lift_variants():
    """The lift of tests/_lift_case.py and its parts, on the moored 2000-ton crane."""
    from _lift_case import lift_scenario

    lift = lift_scenario()
    held = replace(lift.hooks[0], winch=None)
    return {"moored_2000 alone": replace(lift, hooks=(), objects=(), slings=(), surfaces=(), contacts=()),
            "+ hook, module, 4 slings (hanging, winch still)": replace(lift, hooks=(held,), surfaces=(), contacts=()),
            "+ 4 contact points (resting partly on the platform, winch still)": replace(lift, hooks=(held,)),
            "+ the winch hoisting 8 cm from 0.2 s (the lift-off of tests/_lift_case.py)": lift}


EXAMPLE_A = "example (a): lift_module.toml, calm water, its whole 46 s (hoist, lift-off, slew, lower, set-down)"
EXAMPLE_A_SEA = "example (a) in its sea: lift_module_waves.toml (Hs 1.25 m, Tp 7 s full scale), its whole 46 s"


def bench_lift(t_end, repeat):
    """Real-time factors (wall and CPU) and Newton iterations of the moored crane alone and with the lift's parts, and
    of example (a) in calm water and in its sea at dt = 0.01 s and at its file's dt. A run that fails (the sea at
    dt = 0.01 s) is noted with its time of failure ("failed" in the table)."""
    variants = {k: (v, t_end, DT) for k, v in lift_variants().items()}
    for name, label in (("lift_module", EXAMPLE_A), ("lift_module_waves", EXAMPLE_A_SEA)):
        sc, end, dt = example_a(name)
        variants[label] = (sc, end, DT)
        if dt != DT:
            variants[f"{label}, at its file's dt = {dt:g} s"] = (sc, end, dt)
    out = {k: [] for k in variants}
    failed = {}
    for sc, _, dt in variants.values():
        one_run(sc, 0.2, dt=dt)
    for r in range(repeat):
        for label in (list(variants) if r % 2 == 0 else list(reversed(list(variants)))):
            if label in failed:
                continue
            sc, end, dt = variants[label]
            try:
                x = one_run(sc, end, dt=dt)
            except cranes.SimulationError as exc:
                failed[label] = exc.time
                print(f"round {r}: {label}: failed at t = {exc.time:.4g} s ({exc})", flush=True)
                continue
            out[label].append(x)
            print(f"round {r}: {label}: {x['dt'] / x['wall']:.1f}x wall, {x['dt'] / x['cpu']:.1f}x CPU, {x['newton']:.2f} Newton, "
                  f"{x['jacobians']:.3f} Jacobians per step", flush=True)
    return out, failed


def profile_runs(t_end):
    for n in ("payload4", "contact4"):
        path = f"/tmp/bench_lifting_{n}.prof"
        one_run(variant(n), t_end, profile=path)
        print(f"--- {n}: cProfile of simulate ({t_end} s), by own time")
        pstats.Stats(path).sort_stats("tottime").print_stats(18)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--t-end", type=float, default=20.0)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--lift", action="store_true", help="also the real-time factor of a lift at dt = 0.01 s")
    ap.add_argument("--lift-t-end", type=float, default=20.0)
    ap.add_argument("--profile", action="store_true")
    ap.add_argument("--out", default=str(ROOT / "bench" / "results_lifting.md"))
    ap.add_argument("--label", default="", help="a note put in the section's title (e.g. the commit)")
    a = ap.parse_args(argv)
    if a.profile:
        profile_runs(a.t_end)
        return
    load0 = os.getloadavg()
    runs = bench_items(a.t_end, a.repeat)
    lift, failed = bench_lift(a.lift_t_end, a.repeat) if a.lift else (None, {})
    load1 = os.getloadavg()
    rows, rows2 = item_table(runs, a.repeat)
    lines = ["", f"## lifting: cost per step of the lift's items against the calm-water uprighting{a.label} "
             "(bench/bench_lifting.py)", "",
             f"Run {datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')} on {platform.node()} "
             f"({os.cpu_count()} cores, Python {platform.python_version()}, Exudyn {exudyn.__version__}); load average "
             f"{load0[0]:.2f} before, {load1[0]:.2f} after. Each run: a fresh model, its equilibrium, {a.t_end:g} s at "
             f"dt = {DT} s ({int(round(a.t_end / DT))} steps), records every 0.1 s; {a.repeat} rounds, the variants "
             "alternating.", "", *rows, "", *rows2, ""]
    if lift is not None:
        lines += [f"Real-time factor of a lift at dt = {DT} s ({a.lift_t_end:g} s per run, {a.repeat} runs each, "
                  "alternating): the moored 2000-ton crane hoisting a box module off a platform (tests/_lift_case.py: "
                  "1 hook, 1 object, 4 slings, 4 contact points; calm water), built up part by part.", "",
                  "Each at dt = 0.01 s except where its dt is named.", "",
                  "| run | model s per CPU s (median) | real-time factor, wall (median) | CPU per step | Newton "
                  "iterations per step | Jacobians per step | runs (CPU) |", "|---|---|---|---|---|---|---|"]
        for label, v in lift.items():
            if not v:
                lines.append(f"| {label} | **failed** at t = {failed[label]:.4g} s (the run diverges) | - | - | - | - | - |")
                continue
            dt = v[0]["dt"]
            lines.append(f"| {label} | **{dt / _med([x['cpu'] for x in v]):.1f}x** | {dt / _med([x['wall'] for x in v]):.1f}x | "
                         f"{_med([x['cpu'] for x in v]) * 1e6:.0f} us | {_med([x['newton'] for x in v]):.2f} | "
                         f"{_med([x['jacobians'] for x in v]):.3f} | {', '.join(f'{dt / c:.1f}x' for c in (x['cpu'] for x in v))} |")
        lines.append("")
        split, cpu = hook_split(*example_a()[:2])
        lines += [f"Where example (a)'s CPU goes (one run, {cpu * 1e6:.0f} us per step): the load providers' Python "
                  "hooks per step (the rest is Exudyn's Newton iterations and the time loop).", "",
                  "| provider.hook | CPU per step | share |", "|---|---|---|"]
        for (name, hook), v in sorted(split.items(), key=lambda kv: -kv[1]):
            if v * 1e6 >= 0.5:
                lines.append(f"| {name}.{hook} | {v * 1e6:.1f} us | {v / cpu:.1%} |")
        lines.append(f"| all hooks | {sum(split.values()) * 1e6:.1f} us | {sum(split.values()) / cpu:.1%} |")
        lines.append("")
    text = "\n".join(lines)
    with open(a.out, "a") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
