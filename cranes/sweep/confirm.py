"""Time-domain confirmation of a plan's frequency-domain screen (issue 24, item 5; ``docs/planning.md``).

The screen is linear; the time domain is the model itself (the sweep's :func:`cranes.sweep.case.run_case`, run
through :mod:`cranes.sweep.dask_engine`). Only the sea states near a limit are run: those where the largest FD
utilisation over the criteria, u = MPM / allowed, lies within 1 +- ``margin`` (near the envelope's OP_LIM;
nearest to 1 first, at most ``max_cases``), each
over ``seeds`` random seeds of the wave phases. Per confirmed sea state and criterion the TD design value is the
Gumbel MPM (:func:`cranes.sweep.design_values.seed_design_value`) of the seeds' largest excursions from the
static value (the record's first sample: a run starts from the static equilibrium) after the wave ramp, moved
from the run's length to the screen's duration: upwards, or downwards for a slack criterion, as the FD MPM.

:func:`confirmed_envelope` then replaces the envelope's OP_LIM where TD ran: per criterion the Hs at which the TD
utilisation reaches 1, linear in Hs between the confirmed sea states that bracket it (or Hs / u from the
nearest when none does: the screen's own linear scaling, applied to the TD value).
"""
from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path

try:
    import tomllib
except ImportError:          # Python 3.10
    import tomli as tomllib

import numpy as np

from ..errors import CraneInputError
from ..output.operability_envelope import Envelope, utilisation
from ..scenario._environment import wind_table
from ..scenario._paths import absolute_paths
from ..scenario.file import load_scenario_document
from .case import CaseTask
from .design_values import seed_design_value
from .file import OutputSpec, apply_overrides, to_toml

__all__ = ["ConfirmSpec", "Confirmation", "select_sea_states", "confirmation_tasks", "response_series",
           "excursion", "run_confirmations", "confirmed_envelope"]


@dataclass(frozen=True)
class ConfirmSpec:
    """``[confirm]`` of a plan file: ``margin`` (the band 1 +- margin of FD utilisation that is confirmed),
    ``seeds`` (per sea state, >= 2), ``run_seconds`` (each run's length after the ramp, at the scenario's
    scale, s), ``dt`` (s, scenario scale; None: the scenario's), ``max_cases`` (sea states), ``workers``
    (Dask processes), ``first_seed``."""

    margin: float = 0.2
    seeds: int = 4
    run_seconds: float = 120.0
    dt: float | None = None
    max_cases: int = 6
    workers: int = 2
    first_seed: int = 1


@dataclass(frozen=True)
class Confirmation:
    """One confirmed sea state (scenario scale): ``hs`` (m), ``tp`` (s), ``heading`` (rad), indices ``i``
    (heading), ``j`` (Tp), ``k`` (Hs) into the screen; per criterion name: ``fd`` (FD MPM), ``td`` (TD design
    value), ``td_error`` (its bootstrap standard error), ``allowed``; ``maxima`` {criterion: seeds' excursions};
    ``seeds`` run, ``failed`` (seeds that failed, with their errors), ``wall_seconds`` / ``cpu_seconds`` per seed;
    ``no_waves`` {criterion: the screen's utilisation at Hs = 0, the wind's alone} (None without wind)."""

    hs: float
    tp: float
    heading: float
    i: int
    j: int
    k: int
    fd: dict
    td: dict
    td_error: dict
    allowed: dict
    maxima: dict
    seeds: int
    failed: tuple
    wall_seconds: tuple
    cpu_seconds: tuple
    run_seconds: float
    no_waves: dict | None = None


def select_sea_states(screen, criteria, margin: float, max_cases: int) -> list:
    """[(i, j, k)] (heading, Tp, Hs indices) of the screen's sea states where the largest u = MPM / allowed over
    the criteria is within 1 +- ``margin``, nearest to 1 first, at most ``max_cases``. ``criteria``: :class:`Criterion` s
    at the screen's scale."""
    if not (isinstance(margin, (int, float)) and 0 < margin < 1):
        raise CraneInputError(f"confirm.margin must be in (0, 1), got {margin!r}")
    u = np.stack([utilisation(screen, c) for c in criteria])                # (c, i, j, k)
    near = np.abs(u.max(axis=0) - 1.0)              # the governing criterion's: the envelope's limit
    idx = np.argwhere(near <= margin)
    order = np.argsort(near[tuple(idx.T)], kind="stable")
    return [tuple(int(x) for x in idx[n]) for n in order[:max_cases]]


def confirmation_tasks(scenario_path, cases, spec: ConfirmSpec, screen, folder, wind=None) -> list:
    """[(case number, seed, CaseTask)]: each case (i, j, k) x seed as a scenario file in ``folder`` (the
    scenario's ``[waves]`` with the sea state's hs, tp, heading_deg and seed; ``simulation.t_end`` the ramp
    plus ``run_seconds``; ``dt``); with a ``wind`` (:class:`cranes.hydro.wind.Wind`) its ``[wind]`` blowing
    towards the screen's wind heading of the case (``screen.wind.headings``) with the case's seed."""
    path = Path(scenario_path)
    raw = absolute_paths(tomllib.loads(path.read_bytes().decode("utf-8-sig")), path.parent)
    waves = raw.get("waves")
    if not isinstance(waves, dict) or waves.get("kind") != "irregular":
        raise CraneInputError(f"confirm: the scenario {path} needs an irregular [waves] section (kind = "
                              f"'irregular') for its time-domain confirmations")
    ramp = float(waves.get("ramp", 0.0))
    dt = spec.dt if spec.dt is not None else raw.get("simulation", {}).get("dt")
    if dt is None:
        raise CraneInputError(f"confirm.dt: the scenario {path} gives no simulation.dt; give one")
    n_steps = math.ceil((ramp + spec.run_seconds) / dt - 1e-9)
    t_end = n_steps * dt
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for c, (i, j, k) in enumerate(cases):
        for s in range(spec.seeds):
            seed = spec.first_seed + s
            doc = apply_overrides(raw, [("waves.hs", float(screen.hs[k])), ("waves.tp", float(screen.tp[j])),
                                        ("waves.heading_deg", float(math.degrees(screen.headings[i]))),
                                        ("waves.seed", seed), ("waves.gamma", float(screen.gamma)),
                                        ("simulation.t_end", t_end), ("simulation.dt", float(dt))])
            doc.get("waves", {}).pop("heading", None)
            if wind is not None:
                doc["wind"] = wind_table(replace(wind, heading=float(screen.wind.headings[i]), seed=seed))
            cid = f"c{c:03d}-s{seed}"
            f = folder / f"{cid}.toml"
            f.write_text(to_toml(doc, header=f"plan confirmation {cid}: Hs {screen.hs[k]:.6g} m, Tp "
                                             f"{screen.tp[j]:.6g} s, heading {math.degrees(screen.headings[i]):g} "
                                             f"deg, seed {seed} (scenario scale)\nbase scenario: {path}"),
                         encoding="utf-8")
            task = CaseTask(id=cid, document=load_scenario_document(f), t_end=t_end, dt=float(dt),
                            outputs=OutputSpec(), limits=())
            out.append((c, seed, task))
    return out


def response_series(res, name: str, model, barge: str) -> np.ndarray:
    """The time series (n_times,) of a screened response ``name`` in a run's :class:`cranes.Results`: a body's
    motion (``<body>.surge`` .. ``yaw``), a point of the barge (``<point>.x|y|z``, from the barge's six recorded
    motions with small rotations, as the screen's), a hook's load, a sling's or line's tension."""
    head, _, tail = name.rpartition(".")
    dofs = ("surge", "sway", "heave", "roll", "pitch", "yaw")
    if tail in dofs and head in res.body_names:
        return res.body_motion(head)[:, dofs.index(tail)]
    if tail == "load" and head in res.hook_names:
        return res.hook_load[list(res.hook_names).index(head)]
    if tail == "tension" and head in res.sling_names:
        return res.sling_tension[list(res.sling_names).index(head)]
    if tail == "tension" and head in res.line_names:
        return res.fairlead_tension[list(res.line_names).index(head)]
    raise CraneInputError(f"confirm: no time-domain record for the response {name!r}")


def point_series(res, xyz, model, barge: str) -> np.ndarray:
    """(n_times, 3) translations (heading axes) of the barge's point ``xyz`` (m from O): u_com + theta x (r - r_com)."""
    info = model._asm.barges[model._asm.barge_index(barge)]
    r_com = info.com - np.array([0.0, 0.0, model.scenario.barge(barge).hull.draft])
    q = res.body_motion(barge)
    return q[:, :3] + np.cross(q[:, 3:], np.asarray(xyz, dtype=float) - r_com)


def excursion(t, x, start: float, down: bool = False) -> float:
    """The largest excursion of ``x`` from its first sample (the static value) over t >= ``start``: upwards, or
    downwards with ``down``."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    w = t >= start - 1e-9
    if not w.any():
        raise CraneInputError(f"confirm: the run ends ({t[-1]} s) before the ramp ({start} s)")
    d = x[w] - x[0]
    return float(-d.min() if down else d.max())


def run_confirmations(plan_model, barge, scenario_path, screen, criteria, spec: ConfirmSpec, *, points, duration,
                      folder=None, progress=None, scheduler=None, wind=None) -> list:
    """Run the confirmations (module docstring); returns [:class:`Confirmation`]. ``criteria``: [(Criterion at
    the screen's scale, down)]; ``duration``: the design duration (s, scenario scale); ``progress(done, total,
    text)`` after each run; ``wind``: the screen's (:func:`confirmation_tasks`). With a wind the runs start from
    the equilibrium in the mean wind, so their excursions are the dynamic part: the TD value is the screen's
    (linear) adverse mean plus the Gumbel MPM of the excursions, taken downwards where that mean is
    (``down``, or a magnitude criterion whose mean is negative)."""
    from .dask_engine import run_tasks

    cases = select_sea_states(screen, [c for c, _ in criteria], spec.margin, spec.max_cases)
    if not cases:
        return []
    tmp = None
    if folder is None:
        tmp = tempfile.TemporaryDirectory(prefix="cranesim-confirm-")
        folder = tmp.name
    tasks = confirmation_tasks(scenario_path, cases, spec, screen, folder, wind=wind)
    ramp = float(tasks[0][2].document.scenario.waves.ramp or 0.0)
    by_id = {t.id: (c, seed) for c, seed, t in tasks}
    got = {c: {"maxima": {cr.name: [] for cr, _ in criteria}, "failed": [], "wall": [], "cpu": []}
           for c in range(len(cases))}
    done = [0]

    def on_record(task, record, results):
        c, seed = by_id[task.id]
        g = got[c]
        done[0] += 1
        if record.get("status") != "ok" or results is None:
            g["failed"].append(f"seed {seed}: {record.get('error', 'failed')}")
        else:
            g["wall"].append(float(record["wall_seconds"]))
            g["cpu"].append(float(record["cpu_seconds"]))
            i = cases[c][0]
            for cr, down in criteria:
                x = _series(results, cr.response, plan_model, barge, points)
                g["maxima"][cr.name].append(excursion(results.time, x, ramp, _downwards(screen, cr, down, i)))
        if progress is not None:
            i, j, k = cases[c]
            progress(done[0], len(tasks), f"Hs {screen.hs[k]:.4g} m, Tp {screen.tp[j]:.4g} s, heading "
                                          f"{math.degrees(screen.headings[i]):g} deg, seed {seed}: "
                                          f"{record.get('status')} in {record.get('wall_seconds', 0.0):.1f} s")

    try:
        run_tasks([t for _, _, t in tasks], on_record, scheduler=scheduler, workers=spec.workers, keep_results=True)
    finally:
        if tmp is not None:
            tmp.cleanup()
    out = []
    for c, (i, j, k) in enumerate(cases):
        g = got[c]
        fd, td, err, allowed, maxima = {}, {}, {}, {}, {}
        no_waves = {} if screen.wind is not None else None
        for cr, _ in criteria:
            fd[cr.name] = float(utilisation(screen, cr)[i, j, k] * cr.allowed)
            r = screen.names.index(cr.response)
            mean = float(cr.adverse(screen.mean[r, i]))                     # 0 without wind
            allowed[cr.name] = cr.allowed
            if no_waves is not None:
                no_waves[cr.name] = float((mean + screen.mpm_at(r, 0.0)[i, j]) / cr.allowed)
            m = np.asarray(g["maxima"][cr.name])
            maxima[cr.name] = tuple(float(v) for v in m)
            if m.size >= 2:
                est = seed_design_value(m, spec.run_seconds, duration)
                td[cr.name], err[cr.name] = mean + est.mpm, est.mpm_error
            else:
                td[cr.name], err[cr.name] = math.nan, math.nan
        out.append(Confirmation(hs=float(screen.hs[k]), tp=float(screen.tp[j]), heading=float(screen.headings[i]),
                                i=i, j=j, k=k, fd=fd, td=td, td_error=err, allowed=allowed, maxima=maxima,
                                seeds=len(g["wall"]), failed=tuple(g["failed"]), wall_seconds=tuple(g["wall"]),
                                cpu_seconds=tuple(g["cpu"]), run_seconds=spec.run_seconds, no_waves=no_waves))
    return out


def _downwards(screen, criterion, down: bool, i: int) -> bool:
    """Whether the criterion's excursions are taken downwards in heading ``i``: a slack criterion's, or a
    magnitude criterion's whose mean wind response there is negative."""
    if down or screen.wind is None or criterion.sense != "abs":
        return down
    return bool(screen.mean[screen.names.index(criterion.response), i] < 0)


def _series(res, name, model, barge, points):
    head, _, tail = name.rpartition(".")
    if head in points and tail in "xyz":
        return point_series(res, points[head], model, barge)[:, "xyz".index(tail)]
    return response_series(res, name, model, barge)


def _limit_hs(hs, u, u0: float = 0.0) -> float:
    """The Hs where u reaches 1 from confirmed (hs, u) pairs: linear between bracketing ones, else on the line
    from (0, ``u0``) (the utilisation without waves: the wind's, 0 in calm air) through the one nearest to 1."""
    order = np.argsort(hs)
    hs, u = np.asarray(hs, dtype=float)[order], np.asarray(u, dtype=float)[order]
    for a in range(hs.size - 1):
        if (u[a] - 1.0) * (u[a + 1] - 1.0) <= 0 and u[a] != u[a + 1]:
            return float(hs[a] + (1.0 - u[a]) * (hs[a + 1] - hs[a]) / (u[a + 1] - u[a]))
    n = int(np.argmin(np.abs(u - 1.0)))
    if u0 >= 1.0:
        return 0.0
    if u0 == 0.0:
        return float(hs[n] / u[n]) if u[n] > 0 else math.inf
    return float(hs[n] * (1.0 - u0) / (u[n] - u0)) if u[n] > u0 else math.inf


def confirmed_envelope(envelope: Envelope, confirmations) -> tuple:
    """(envelope, source): OP_LIM where TD ran replaced by the TD limit (module docstring); ``source``
    (n_headings, n_tp) 'TD' or 'FD'. Same scale as ``envelope``."""
    hs_limit = envelope.hs_limit.copy()
    governing = envelope.governing.copy().astype(object)
    per = {k: v.copy() for k, v in envelope.per_criterion.items()}
    source = np.full(hs_limit.shape, "FD", dtype=object)
    cells = {}
    for c in confirmations:
        if all(math.isfinite(v) for v in c.td.values()):
            cells.setdefault((c.i, c.j), []).append(c)
    for (i, j), cs in cells.items():
        for name in per:
            u0 = cs[0].no_waves[name] if cs[0].no_waves is not None else 0.0
            per[name][i, j] = _limit_hs([c.hs for c in cs], [c.td[name] / c.allowed[name] for c in cs], u0)
        names = list(per)
        vals = np.array([per[n][i, j] for n in names])
        low = float(vals.min())
        hs_limit[i, j] = min(low, envelope.hs_max)
        governing[i, j] = "none" if low > envelope.hs_max else names[int(np.argmin(vals))]
        source[i, j] = "TD"
    return replace(envelope, hs_limit=hs_limit, governing=governing.astype(str), per_criterion=per), source.astype(str)
