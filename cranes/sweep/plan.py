"""Run a plan file (issue 24, items 4-7; ``docs/planning.md``): the frequency-domain screen of the scatter, the
operability envelope (OP_LIM per Tp and heading, with its governing criterion), OP_WF = alpha x OP_LIM for the
planned operation period, and the weather windows of the reference period in a metocean series.

The scenario may be at model scale (``plan.scale``, e.g. 40 for the shipped 1:40 barges): the screen runs at the
scenario's scale, with the plan's full-scale Hs, Tp, duration and criteria brought down by Froude's laws
(lengths / scale, periods / sqrt(scale), rotations unchanged), and the envelope is scaled back up; the metocean
series and every number reported are full scale, but for the tensions and the FD-against-TD comparison, which
are at the scenario's scale (Hs, Tp full scale).

The screen's responses (:func:`cranes.hydro.screening.model_responses`): the barge's motions, named points, the
hook loads and sling tensions of what hangs from its cranes (coupled: the pendulum and rigging modes), the
mooring lines' tensions. With ``[confirm]`` the sea states within a margin of a limit are run in the time domain
(:mod:`cranes.sweep.confirm`) and the envelope takes the TD limit there.
"""
from __future__ import annotations

import fnmatch
import math
import time
import warnings
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..errors import CraneInputError, CraneWarning
from ..hydro.screening import Screen, model_responses, screen_scatter
from ..model import build
from ..output.alpha import alpha_factor, load_alpha_table, reference_period
from ..output.operability_envelope import Criterion, Envelope, operability_envelope
from ..output.weather_windows import Windows, forecast_limits, read_metocean_csv, weather_windows
from ..scenario.file import load_scenario_document
from ..scenario.lifting import hung_from
from .confirm import confirmed_envelope, run_confirmations
from .plan_file import PlanSpec

__all__ = ["PlanResult", "run_plan", "ROTATIONS"]

ROTATIONS = ("roll", "pitch", "yaw")
"""Responses whose name ends in one of these are rotations (rad: unchanged by Froude scaling)."""


@dataclass(frozen=True)
class PlanResult:
    """A plan's numbers: the ``screen`` (at the scenario's scale), the ``envelope`` (full scale), ``alpha``
    (the number, or None with a table), ``alpha_source`` (the table file's stated source, or 'given in the plan
    file'), ``reference_hours`` T_R, the metocean series' ``metocean_label`` / ``metocean_source``, the
    ``windows`` (None without a series), ``op_wf_median`` (m, over the series' samples), ``out_of_range`` (the
    samples whose Tp lies outside the envelope), ``seconds`` {step: wall s}; ``envelope_fd`` the screen's own
    envelope (full scale) and ``source`` (n_headings, n_tp) 'TD' where confirmations replaced it;
    ``confirmations`` (:class:`cranes.sweep.confirm.Confirmation`, scenario scale); ``criteria`` [(Criterion at
    the scenario's scale, down)]; ``static`` {response: its static value, scenario scale}."""

    spec: PlanSpec
    screen: Screen
    envelope: Envelope
    alpha: float | None
    alpha_source: str
    reference_hours: float
    metocean_label: str
    metocean_source: str
    windows: Windows | None
    op_wf_median: float
    out_of_range: int
    seconds: dict
    envelope_fd: Envelope | None = None
    source: np.ndarray | None = None
    confirmations: tuple = ()
    criteria: tuple = ()
    static: dict | None = None


def _model_scale_criteria(spec: PlanSpec, names, static) -> list:
    """[(Criterion at the scenario's scale, down)] of the plan's criteria, globs expanded over ``names``."""
    out = []
    for c in spec.criteria:
        hits = [n for n in names if fnmatch.fnmatchcase(n, c.response)]
        if not hits:
            raise CraneInputError(f"criteria {c.name!r}: response {c.response!r} matches no screened response (the "
                                  f"screen has {', '.join(names)})")
        for r in hits:
            name = c.name if len(hits) == 1 else f"{c.name}:{r.rsplit('.', 1)[0]}"
            s0 = float(static[r])
            if c.kind in ("daf", "slack") and not s0 > 0:
                raise CraneInputError(f"criteria {c.name!r}: {c.kind} needs a tension with a positive static value; "
                                      f"{r!r} has {s0!r}")
            if c.kind == "daf":
                allowed = (c.allowed - 1.0) * s0
            elif c.kind == "slack":
                allowed = (1.0 - c.allowed) * s0
            elif r.rsplit(".", 1)[-1] in ROTATIONS:
                allowed = c.allowed
            else:
                allowed = c.allowed / spec.scale
            sense = {"daf": "up", "slack": "down"}.get(c.kind, "abs")
            out.append((Criterion(r, allowed, name=name, sense=sense), c.kind == "slack"))
    return out


def _plan_wind(spec: PlanSpec, scenario):
    """The wind of the screen: the plan's ``[wind]`` (at the plan's scale), else the scenario's own ``[wind]`` (its
    heading fixed), else None; with a wind the model is built without it (the calm equilibrium), the screen
    linearising the wind about it (:mod:`cranes.hydro.wind_screen`)."""
    own = getattr(scenario, "wind", None)
    if spec.wind is not None and own is not None:
        raise CraneInputError(f"wind: the plan gives a [wind] and its scenario {spec.scenario} has one too: give it "
                              f"in one place (the plan's is screened with every sea state)")
    wind = spec.wind if spec.wind is not None else own
    if wind is not None and spec.metocean is not None and spec.wind_limit > wind.speed:
        warnings.warn(f"metocean.wind_limit {spec.wind_limit:g} m/s lies above the screened wind {wind.speed:g} m/s: "
                      f"the envelope holds for winds up to {wind.speed:g} m/s only", CraneWarning, stacklevel=3)
    return wind


def run_plan(spec: PlanSpec, *, out=None, progress=None, scheduler=None) -> PlanResult:
    """Screen, confirmations, envelope, OP_WF and windows of a checked plan
    (:func:`cranes.sweep.plan_file.load_plan_file`); the confirmations' case files go into ``out``/confirm
    (a temporary folder without ``out``); ``progress(done, total, text)`` after each confirmation run."""
    secs = {}
    t0 = time.perf_counter()
    doc = load_scenario_document(spec.scenario)
    wind = _plan_wind(spec, doc.scenario)
    model = build(replace(doc.scenario, wind=None) if wind is not None else doc.scenario)
    eq = model.equilibrium()
    if spec.barge not in [b.name for b in doc.scenario.barges]:
        raise CraneInputError(f"plan.barge: no barge {spec.barge!r} in {spec.scenario} (it has "
                              f"{', '.join(b.name for b in doc.scenario.barges)})")
    secs["build and equilibrium"] = time.perf_counter() - t0
    lam = spec.scale
    t0 = time.perf_counter()
    headings = np.radians(spec.headings_deg)
    omega = np.asarray(spec.omega)
    sc = doc.scenario
    hanging = set().union(*[hung_from(sc, h) for h in sc.hooks if h.barge == spec.barge]) if sc.hooks else set()
    wind_kw = {}
    if wind is not None:
        wh = headings if (spec.wind is not None and spec.wind_heading_deg is None) else \
            np.full(headings.size, math.radians(spec.wind_heading_deg) if spec.wind is not None else wind.heading)
        ww = np.asarray(spec.wind_omega) if spec.wind_omega else np.geomspace(omega[0] / 3000.0, omega[-1], 1200)
        wind_kw = dict(wind=wind, wind_headings=wh, wind_omega=ww)
    resp = model_responses(model, spec.barge, headings, omega, eq, points=spec.points, hanging=sorted(hanging),
                           **wind_kw)
    static = dict(zip(resp.names, resp.static.tolist()))
    secs["transfer functions"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    duration = spec.duration_hours * 3600.0 / math.sqrt(lam)
    screen = screen_scatter(omega, resp.transfer, headings, np.asarray(spec.hs) / lam,
                            np.asarray(spec.tp) / math.sqrt(lam), names=resp.names, gamma=spec.gamma,
                            duration=duration, wind=resp.wind)
    criteria = _model_scale_criteria(spec, screen.names, static)
    env_model = operability_envelope(screen, [c for c, _ in criteria])
    secs["screen and envelope"] = time.perf_counter() - t0
    confirmations, env_source = (), np.full(env_model.hs_limit.shape, "FD")
    env_confirmed = env_model
    if spec.confirm is not None:
        t0 = time.perf_counter()
        folder = None if out is None else Path(out) / "confirm"
        confirmations = tuple(run_confirmations(model, spec.barge, spec.scenario, screen, criteria, spec.confirm,
                                                points=spec.points, duration=duration, folder=folder,
                                                progress=progress, scheduler=scheduler, wind=wind))
        env_confirmed, env_source = confirmed_envelope(env_model, confirmations)
        secs["time-domain confirmations"] = time.perf_counter() - t0
    envelope = env_confirmed.froude_scaled(lam)
    t_r = reference_period(spec.t_pop_hours, spec.contingency_hours)
    if spec.alpha is not None:
        alpha, alpha_of, source = spec.alpha, spec.alpha, "given in the plan file"
    else:
        tables = load_alpha_table(spec.alpha_table)
        if spec.forecast_level not in tables:
            raise CraneInputError(f"operation.forecast_level: {spec.forecast_level!r} is not in {spec.alpha_table} "
                                  f"(levels {', '.join(tables)})")
        table = tables[spec.forecast_level]
        alpha = None
        source = f"{table.source} (level {table.level!r}, file {spec.alpha_table.name})"
        alpha_of = lambda x: alpha_factor(table, spec.t_pop_hours, x)          # noqa: E731
    windows, label, msource, median, outside = None, "", "", math.nan, 0
    if spec.metocean is not None:
        t0 = time.perf_counter()
        series = read_metocean_csv(spec.metocean, direction=spec.direction)
        op_lim, op_wf, in_range = forecast_limits(envelope, series, alpha_of, mirror=spec.mirror)
        operable = in_range & (series.hs <= op_wf) & (series.wind <= spec.wind_limit)
        windows = weather_windows(series, operable, t_r)
        label, msource = series.label, series.source
        median, outside = float(np.median(op_wf)), int(np.count_nonzero(~in_range))
        if outside:
            warnings.warn(f"{outside} of {series.hs.size} metocean samples have a Tp outside the screened "
                          f"{envelope.tp[0]:.3g}..{envelope.tp[-1]:.3g} s: counted as not operable",
                          CraneWarning, stacklevel=2)
        secs["weather windows"] = time.perf_counter() - t0
    return PlanResult(spec=spec, screen=screen, envelope=envelope, alpha=alpha, alpha_source=source,
                      reference_hours=t_r, metocean_label=label, metocean_source=msource, windows=windows,
                      op_wf_median=median, out_of_range=outside, seconds=secs,
                      envelope_fd=env_model.froude_scaled(lam), source=env_source, confirmations=confirmations,
                      criteria=tuple(criteria), static=static)
