"""Benchmark: the full two-crane uprighting (600 s model time, dt = 0.01 s, 20-element catenary lines).

Reports model seconds per wall second, split into the mooring line solves and the rest (Exudyn's
generalized-alpha steps, the coupling glue, recording), the cost of the checkpoints written while
running (as ``cranesim run`` does), Exudyn's memory-allocation count per step, whether the repeated
runs are bit-identical, and the model time a ``cranesim run`` loses when SIGKILLed 5 s into its
simulation; writes its section to bench/results_cranes.md. Run from the repository root:

    python bench/bench_cranes.py            # full 600 s
    python bench/bench_cranes.py --t-end 60 # quicker look
    python bench/bench_cranes.py --compare /tmp/old   # this code against a checkout of another commit

``--compare DIR`` measures the uprighting real-time factor of this checkout and of the one in DIR
(a ``git worktree`` of another commit) in one run: the same short simulation (``--compare-t-end``
model seconds of the uprighting, its schedules advanced by ``--advance`` s so that the tower moves),
each run in a fresh interpreter, the two codes alternating, ``--repeat`` runs each; it appends its
section to bench/results_cranes.md.
"""
from __future__ import annotations

import argparse
import datetime
import os
import platform
import re
import signal
import statistics
import subprocess
import sys
import tempfile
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


def _cranesim_until(sig, after, out):
    """Start `cranesim run uprighting` (600 s), send ``sig`` ``after`` wall seconds into its simulation."""
    p = subprocess.Popen([sys.executable, "-m", "cranes", "run", "uprighting", "--out", str(out), "--t-end", "600"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=dict(os.environ, PYTHONUNBUFFERED="1"))
    seen = ""
    while "simulating" not in seen:
        line = p.stderr.readline()
        if not line:
            raise RuntimeError(f"cranesim did not start: {seen}")
        seen += line
    time.sleep(after)
    p.send_signal(sig)
    _, err = p.communicate(timeout=120)
    return p.returncode, err


def kill_loss(after, tmp):
    """Model time reached (SIGTERM's message) and kept (SIGKILL's checkpoint) ``after`` s into a run."""
    rc, err = _cranesim_until(signal.SIGTERM, after, tmp / "term")
    m = re.search(r"interrupted by SIGTERM at t=([0-9.eE+-]+) s", err)
    reached = float(m[1]) if m and rc == 143 else float("nan")
    _cranesim_until(signal.SIGKILL, after, tmp / "kill")
    kept = cranes.Results.from_npz(tmp / "kill" / "results.npz")
    return reached, float(kept.time[-1]), kept.wall_seconds


_CHILD = """
import sys, time, warnings
import numpy as np
warnings.simplefilter("ignore")
import cranes
advance, t_end, dt = (float(a) for a in sys.argv[1:4])
m = cranes.build(cranes.advance_schedules(cranes.load_scenario("uprighting"), advance))
m.equilibrium()
c0 = time.process_time()
r = m.simulate(t_end, dt, record_interval=0.1)
cpu = time.process_time() - c0
tower = r.body_motion("tower")
print(cranes.__file__, r.real_time_factor, r.line_solve_seconds, r.wall_seconds,
      np.degrees(tower[-1, 4] - tower[0, 4]), float(np.sum(np.abs(r.motion))), t_end / cpu)
"""


def compare_codes(ref, *, advance, t_end, dt, repeat, out, label=None):
    """Real-time factor of this checkout and of ``ref``, alternating fresh interpreters; appends to ``out``."""
    here = str(Path(__file__).resolve().parents[1])
    label = label or str(ref)
    codes = {"this checkout": here, label: str(Path(ref))}
    runs = {k: [] for k in codes}
    load_before = os.getloadavg()
    for i in range(repeat):
        for label, root in (codes.items() if i % 2 == 0 else reversed(list(codes.items()))):
            r = subprocess.run([sys.executable, "-c", _CHILD, str(advance), str(t_end), str(dt)], cwd=root,
                               env=dict(os.environ, PYTHONPATH=root), capture_output=True, text=True, check=True)
            path, rtf, lines_s, wall, pitch, checksum, cpu_rtf = r.stdout.split()
            if not path.startswith(root):
                raise RuntimeError(f"{label}: imported {path}, not the code under {root}")
            runs[label].append((float(rtf), float(lines_s), float(wall), float(pitch), float(checksum), float(cpu_rtf)))
            print(label, runs[label][-1], flush=True)
    load_after = os.getloadavg()
    rows = []
    for label, rs in runs.items():
        rtfs = sorted(r[0] for r in rs)
        med = sorted(rs)[len(rs) // 2]
        cpus = sorted(r[5] for r in rs)
        rows.append(f"| {label} | **{rtfs[len(rtfs) // 2]:.2f}x** | {', '.join(f'{x:.2f}x' for x in (r[0] for r in rs))} "
                    f"| {cpus[len(cpus) // 2]:.2f}x | {med[1] / med[2] * 100:.0f} % | {med[3]:.2f} deg |")
    same = len({r[4] for rs in runs.values() for r in rs}) == 1
    a, b = (runs[k] for k in codes)
    ratios = sorted(x[0] / y[0] for x, y in zip(a, b))        # run i of each code ran next to each other
    paired = ratios[len(ratios) // 2]
    lines = ["", f"## cranes: real-time factor, this checkout against {label} (bench/bench_cranes.py --compare)", "",
             f"Run {datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')} on {platform.node()} "
             f"({os.cpu_count()} cores); load average {load_before[0]:.2f} before, {load_after[0]:.2f} after. "
             f"Uprighting with its schedules advanced by {advance:g} s, {t_end:g} s of model time, dt = {dt:g} s, "
             f"records every 0.1 s; each run a fresh interpreter, the two codes alternating, {repeat} runs each.", "",
             "| code | real-time factor (median) | runs (in order) | model s per CPU s of the process (median) "
             "| share of line solves | tower pitch change |",
             "|---|---|---|---|---|---|", *rows, "",
             f"Paired runs (run i of each code, back to back): median ratio this checkout / {label} = {paired:.3f} "
             f"(quartiles {ratios[len(ratios) // 4]:.3f} .. {ratios[(3 * len(ratios)) // 4]:.3f}).", "",
             f"Motions of all runs of both codes bit-identical (sum of |motion|): {'yes' if same else 'NO'}.", ""]
    text = "\n".join(lines)
    with open(out, "a") as f:
        f.write(text)
    print(text)


_SPEED_CHILD = """
import json, math, sys, time, warnings
from dataclasses import replace
import numpy as np
warnings.simplefilter("ignore")
import exudyn
import cranes
cfg = json.loads(sys.argv[1])


def split(sc, k):
    # each catenary line as k lines of 1/k its weight and EA: the same total force and tangent
    # (the line equations are homogeneous in w, EA and the tensions), k times the line solves
    if k == 1:
        return sc
    out = []
    for ln in sc.lines:
        if type(ln.line).__name__ != "CatenaryLine":
            out.append(ln)
            continue
        lt = ln.line.line_type
        ch = dict(ea=lt.ea / k)
        if getattr(lt, "mass_per_length", None) is not None:
            ch["mass_per_length"] = lt.mass_per_length / k
        if getattr(lt, "diameter", 0.0):
            ch["diameter"] = lt.diameter / math.sqrt(k)
        if getattr(lt, "submerged_weight", None) is not None:
            ch["submerged_weight"] = lt.submerged_weight / k
        line = replace(ln.line, line_type=replace(lt, **ch))
        out += [replace(ln, name=f"{ln.name}_{i}", line=line) for i in range(k)]
    return replace(sc, lines=tuple(out))


sc = split(cranes.advance_schedules(cranes.load_scenario("uprighting", n_elements=cfg["n_elements"]), cfg["advance"])
           if cfg["advance"] else cranes.load_scenario("uprighting", n_elements=cfg["n_elements"]), cfg["split"])
m = cranes.build(sc)
m.equilibrium()
kw = {}
if cfg["tol"] is not None:
    kw["relinearisation_tolerance"] = cfg["tol"]
a0 = np.array(exudyn.special.InfoStat(False))
c0 = time.process_time()
r = m.simulate(cfg["t_end"], cfg["dt"], record_interval=cfg["rec"], **kw)
cpu = time.process_time() - c0
a1 = np.array(exudyn.special.InfoStat(False))
steps = int(round(cfg["t_end"] / cfg["dt"]))
allocs = float(max((a1 - a0)[[0, 2, 4]])) / steps
np.savez(cfg["out"], time=r.time, motion=r.motion, fairlead_tension=r.fairlead_tension,
         anchor_tension=r.anchor_tension, wire_tension=r.wire_tension, fairlead_position=r.fairlead_position)
print(json.dumps(dict(file=cranes.__file__, rtf=r.real_time_factor, wall=r.wall_seconds, lines=r.line_solve_seconds,
                      allocs=allocs, steps=steps, cpu_rtf=cfg["t_end"] / cpu)))
"""

_CHANNELS = ("fairlead_tension", "anchor_tension", "wire_tension", "motion", "fairlead_position")


def _speed_run(root, **cfg):
    """One simulation in a fresh interpreter with the code under ``root``; its stats and results file."""
    cfg.setdefault("split", 1)
    cfg.setdefault("advance", 0.0)
    cfg.setdefault("n_elements", 20)
    cfg.setdefault("tol", None)
    fd, out = tempfile.mkstemp(suffix=".npz")
    os.close(fd)
    cfg["out"] = out
    import json
    r = subprocess.run([sys.executable, "-c", _SPEED_CHILD, json.dumps(cfg)], cwd=root,
                       env=dict(os.environ, PYTHONPATH=root), capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"child failed ({root}, {cfg}): {r.stderr[-2000:]}")
    stats = json.loads(r.stdout.strip().splitlines()[-1])
    if not stats["file"].startswith(str(root)):
        raise RuntimeError(f"imported {stats['file']}, not the code under {root}")
    stats["out"] = out
    return stats


def _deviation(a_path, b_path):
    """Largest |b - a| over the range in run a, per quantity, at the common record times: each tension
    channel's own range; for the motions (translations and rotations apart) and the fairlead positions
    the largest channel range of the quantity (a DOF that hardly moves, e.g. the hinged tower's sway,
    is measured against the motion's scale). Also the largest |b - a| itself (N, m, rad)."""
    a, b = np.load(a_path), np.load(b_path)
    ia = np.round(a["time"] * 1e6).astype(np.int64)
    ib = np.round(b["time"] * 1e6).astype(np.int64)
    common, ja, jb = np.intersect1d(ia, ib, return_indices=True)
    out, absolute = {}, {}
    for key in _CHANNELS:
        xa, xb = np.take(a[key], ja, axis=1), np.take(b[key], jb, axis=1)
        d = np.abs(xb - xa)
        if key == "motion":
            out[key] = max(float(np.max(d[..., s])) / float(np.max(np.ptp(xa[..., s], axis=1)))
                           for s in (slice(0, 3), slice(3, 6)))
        elif key == "fairlead_position":
            out[key] = float(np.max(d)) / float(np.max(np.ptp(xa, axis=1)))
        else:
            out[key] = float(np.max(d.max(axis=1) / np.ptp(xa, axis=1))) if xa.size else 0.0
        absolute[key] = float(np.max(d)) if d.size else 0.0
    return out, absolute, len(common)


def speed_report(ref, *, t_end, dt, repeat, out, advance_lines=265.0, t_lines=20.0, tol=None):
    """Issue 13's figures: this checkout against the code in ``ref`` (the present main before the
    speed work, a ``git archive`` of it), in one run; appends to ``out``."""
    here = str(Path(__file__).resolve().parents[1])
    ref = str(Path(ref).resolve())
    load_before = os.getloadavg()
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')
    # A: the 600 s uprighting, records every 0.1 s and every step, the two codes alternating
    configs = {(code, rec, t): [] for code in ("ref", "new") for rec in (0.1, 0.0)
               for t in ((None,) if code == "ref" else (tol, 0.0))}
    for i in range(repeat):
        for (code, rec, t), runs in (configs.items() if i % 2 == 0 else reversed(list(configs.items()))):
            runs.append(_speed_run(ref if code == "ref" else here, t_end=t_end, dt=dt, rec=rec, tol=t))
            print(code, rec, t, runs[-1]["rtf"], flush=True)
    rows = []
    for (code, rec, t), runs in configs.items():
        rtfs = [r["rtf"] for r in runs]
        med = sorted(runs, key=lambda r: r["rtf"])[len(runs) // 2]
        if code == "new" and t != 0.0:
            dev, absolute, n = _deviation(configs[("new", rec, 0.0)][0]["out"], med["out"])
            acc = ", ".join(f"{k} {v:.1e} ({absolute[k]:.1e})" for k, v in dev.items())
        else:
            acc = "(the reference of its records)" if code == "new" else "(other physics: see below)"
        name = ("present main (reference)" if code == "ref" else
                f"this checkout, relinearisation_tolerance = {'default' if t is None else f'{t:g} (exact)'}")
        cpus = [r["cpu_rtf"] for r in runs]
        rows.append(f"| {name} | {'0.1 s' if rec else 'every step'} | **{statistics.median(rtfs):.1f}x** | "
                    f"{', '.join(f'{x:.1f}x' for x in rtfs)} | {statistics.median(cpus):.1f}x | "
                    f"{med['lines'] / med['steps'] * 1e6:.0f} | "
                    f"{(med['wall'] - med['lines']) / med['steps'] * 1e6:.0f} | {med['allocs']:.4f} | {acc} |")
    # B: accuracy against the time step (this checkout, default settings), against dt = dt_ref
    dts = (0.005, 0.01, 0.02, 0.05)
    dt_runs = {d: _speed_run(here, t_end=t_end, dt=d, rec=0.1, tol=tol) for d in dts}
    dt_rows = []
    for d in dts:
        dev, _, n = _deviation(dt_runs[dts[0]]["out"], dt_runs[d]["out"])
        dt_rows.append(f"| {d:g} | {dt_runs[d]['rtf']:.1f}x | " + " | ".join(f"{dev[k]:.1e}" for k in _CHANNELS) + " |")
    # C: the cost per added catenary line (each line split into k lines of 1/k its weight and EA)
    splits = (1, 2, 4, 8)
    per = {code: {} for code in ("ref", "new")}
    for code in ("ref", "new"):
        for k in splits:
            rs = [_speed_run(ref if code == "ref" else here, t_end=t_lines, dt=dt, rec=0.1, split=k,
                             advance=advance_lines, tol=None if code == "ref" else tol) for _ in range(repeat)]
            per[code][k] = statistics.median(r["wall"] / r["steps"] * 1e6 for r in rs)
            per[code][f"cpu{k}"] = statistics.median(t_lines / r["cpu_rtf"] / r["steps"] * 1e6 for r in rs)
    slopes = {}
    for code in per:
        x = np.array([4 * k for k in splits], dtype=float)
        y = np.array([per[code][k] for k in splits])
        slopes[code] = float(np.polyfit(x, y, 1)[0])
        slopes[f"cpu{code}"] = float(np.polyfit(x, np.array([per[code][f"cpu{k}"] for k in splits]), 1)[0])
    load_after = os.getloadavg()
    rtf = {key: statistics.median(r["rtf"] for r in runs) for key, runs in configs.items()}
    lines = ["", "## issue 13: speed of the coupled uprighting, this checkout against the present main (bench/bench_cranes.py --speed)",
             "", f"Run {stamp} on {platform.node()} ({os.cpu_count()} cores); load average {load_before[0]:.2f} before, "
             f"{load_after[0]:.2f} after (a shared machine: compare rows of one run only). Reference: {ref} "
             f"(a `git archive` of the main before this work). The 600 s uprighting, dt = {dt:g} s, 20-element lines, "
             f"each run a fresh interpreter, the codes alternating, {repeat} runs each; accuracy: the largest "
             "difference from this checkout's exact coupling (every line solved at every step, "
             "relinearisation_tolerance = 0) with the same records, over each channel's range in that run "
             "(records at the same times). The reference code's physics differ since (issue 9: the hulls' "
             "hydrostatics from their geometry), so its runs give the speed-up only; its exact coupling is this "
             "checkout's with tolerance 0 (tests/test_speed.py).", "",
             "| code | records | real-time factor (median) | runs | model s per CPU s of the process (median) "
             "| line solves, us/step | the rest, us/step | Exudyn allocations per step "
             "| max difference / range (largest difference) |",
             "|---|---|---|---|---|---|---|---|---|", *rows, "",
             f"Speed-up (medians): records every 0.1 s {rtf[('new', 0.1, tol)] / rtf[('ref', 0.1, None)]:.2f}x, "
             f"every step {rtf[('new', 0.0, tol)] / rtf[('ref', 0.0, None)]:.2f}x.", "",
             f"Accuracy against the time step (this checkout, records every 0.1 s; differences from the dt = "
             f"{dts[0]:g} s run over each channel's range):", "",
             "| dt (s) | real-time factor | " + " | ".join(_CHANNELS) + " |", "|---" * (2 + len(_CHANNELS)) + "|",
             *dt_rows, "",
             f"Cost per catenary line: the uprighting ({t_lines:g} s from t = {advance_lines:g} s, records every "
             "0.1 s) with each catenary line split into k lines of 1/k its weight and EA (the same forces), "
             f"medians of {repeat} runs, wall us per step:", "",
             "| catenary lines | " + " | ".join(str(4 * k) for k in splits) + " | per added line (slope) "
             "| per added line, CPU time |",
             "|---" * (len(splits) + 3) + "|",
             *(f"| {'present main' if code == 'ref' else 'this checkout'} | "
               + " | ".join(f"{per[code][k]:.0f}" for k in splits) + f" | {slopes[code]:.1f} us "
               f"| {slopes['cpu' + code]:.1f} us |" for code in ("ref", "new")),
             ""]
    text = "\n".join(lines)
    with open(out, "a") as f:
        f.write(text)
    print(text)
    import json
    raw = dict(configs={repr(k): v for k, v in configs.items()}, dt={repr(k): v for k, v in dt_runs.items()},
               per_line=per)
    Path(out).with_suffix(".json").write_text(json.dumps(raw, indent=1, default=str))
    for runs in configs.values():
        for r in runs:
            os.unlink(r["out"])
    for r in dt_runs.values():
        os.unlink(r["out"])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--t-end", type=float, default=600.0)
    ap.add_argument("--dt", type=float, default=0.01)
    ap.add_argument("--n-elements", type=int, default=20)
    ap.add_argument("--record-interval", type=float, default=0.1)
    ap.add_argument("--repeat", type=int, default=3,
                    help="runs of the same simulation; the median run is reported (this machine is noisy)")
    ap.add_argument("--kill-at", type=float, default=5.0,
                    help="wall seconds into a cranesim run's simulation at which it is SIGKILLed / SIGTERMed")
    ap.add_argument("--out", default=str(Path(__file__).with_name("results_cranes.md")))
    ap.add_argument("--compare", metavar="DIR", help="compare with the checkout in DIR (see the module docstring)")
    ap.add_argument("--compare-label", help="name of the compared code in the table (default DIR)")
    ap.add_argument("--compare-t-end", type=float, default=60.0)
    ap.add_argument("--advance", type=float, default=265.0)
    ap.add_argument("--speed", metavar="REF", help="issue 13's figures against the code in REF (see speed_report)")
    args = ap.parse_args(argv)
    if args.speed:
        speed_report(args.speed, t_end=args.t_end, dt=args.dt, repeat=args.repeat, out=args.out)
        return
    if args.compare:
        compare_codes(args.compare, advance=args.advance, t_end=args.compare_t_end, dt=args.dt, repeat=args.repeat,
                      out=args.out, label=args.compare_label)
        return

    sc = cranes.load_scenario("uprighting", n_elements=args.n_elements)
    t0 = time.perf_counter()
    model = cranes.build(sc)
    eq = model.equilibrium()
    t_setup = time.perf_counter() - t0
    import exudyn

    load_before = os.getloadavg()
    tmp = Path(tempfile.mkdtemp())
    allocs = np.array(exudyn.special.InfoStat(False))
    done = [model.simulate(args.t_end, args.dt, record_interval=args.record_interval, progress=True,
                           checkpoint=tmp / f"run{i}.npz") for i in range(max(1, args.repeat))]
    allocs = (np.array(exudyn.special.InfoStat(False)) - allocs)[2] / (len(done) * round(args.t_end / args.dt))
    identical = all(np.array_equal(r.motion, done[0].motion) and np.array_equal(r.wire_tension, done[0].wire_tension)
                    and np.array_equal(r.fairlead_tension, done[0].fairlead_tension) for r in done[1:])
    runs = sorted(done, key=lambda r: r.real_time_factor)
    res = runs[len(runs) // 2]                          # the median run
    load_after = os.getloadavg()
    kill = kill_loss(args.kill_at, tmp)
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
        f"| checkpoints written during the run (first after 2 s of wall, then every 10 s, at most 2 % of the "
        f"wall time) | {res.checkpoint_seconds:.2f} s ({100 * res.checkpoint_seconds / res.wall_seconds:.2f} % of "
        f"the run) |",
        f"| Exudyn memory allocations (vectors) per step | {allocs:.3f} (was 8.2 before the coupling read the "
        f"coordinates directly) |",
        f"| the {len(done)} runs of one model bit-identical | {'yes' if identical else 'NO'} |",
        f"| `cranesim run uprighting` killed {args.kill_at:g} s into its simulation | SIGTERM: stopped at "
        f"t = {kill[0]:.1f} s (checkpoint written, exit 143); SIGKILL: the checkpoint holds t = {kill[1]:.1f} s "
        f"(written {kill[2]:.1f} s into the run): about {kill[0] - kill[1]:.0f} s of model time lost, "
        f"{args.kill_at - kill[2]:.1f} s of wall time (was: everything, the first checkpoint came after 30 s) |",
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
