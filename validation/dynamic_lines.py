"""Dynamic mooring lines (MoorDyn v2) against the Kim FEM's quasi-static lines (issue 11).

Four comparisons, each with MoorDyn (:mod:`mooring.moordyn.engine`) as the dynamic model and the
Kim FEM (:class:`mooring.CatenaryLine`) at the same fairlead positions as the quasi-static one:

1. **Initial conditions.** MoorDyn's initial-condition solve at the fairleads' static positions
   gives the FEM's fairlead tension within 0.5 % (:data:`IC_TOLERANCE`).
2. **Slow limit.** The fairlead is moved sinusoidally along the line's horizontal direction with a
   period ``slow_factor`` (10) times the line's first transverse natural period; after the first
   period (the start transient) the dynamic fairlead tension equals the quasi-static one within 1 %
   at every instant (:data:`SLOW_TOLERANCE`). The natural period is the taut-string estimate
   T1 = 2 sum(l_e / c_e), c_e = sqrt(T_e / (m + rho A Ca)) over the suspended elements of the
   FEM's static shape (the wave travel time there and back at the elements' tensions).
3. **Dynamic amplification** against period: the tension range (max - min over the last period) of
   the dynamic line over the quasi-static one's, for the paper's model-scale line (type_1 of the
   2000-ton crane: EA 4040 N, 0.304 kg/m, 9.55 m in 3.2 m of fresh water) and a full-scale chain
   (the pulling test's Case 1 line: 690 m in 300 m, anchor 600 m away, EA 500 MN, 1000 N/m submerged
   (the pulling test's assumed weight) with a studless chain's diameter and coefficients).
   Reported, not checked: it is what the dynamic model adds.
4. **Coupled free decay** of the 2000-ton crane on its four catenary lines, quasi-static and
   dynamic (:mod:`cranes.loads.dynamic_lines`), released in surge (and sway and yaw in the full form).
   The dynamic periods are longer: the quasi-static model has no line inertia. That difference is
   stated (``period_difference``), and the check is the dynamic period against the quasi-static
   model WITH the lines' inertia, within 2 % (:data:`PERIOD_TOLERANCE`): the quasi-static decay's
   period times the ratio the linearisation predicts when each line's effective mass
   (:mod:`mooring.line_inertia`: the FEM's node sensitivities dX_i/du, MoorDyn's lumped masses and
   Ca/CaAx) is added to the barge (:func:`inertia_period_ratios`, a linear eigenvalue problem,
   independent of the coupling and of MoorDyn's runs). The damping the lines add
   (zeta_dynamic - zeta_quasi-static) is reported; and the coupling's convergence: halving the step
   changes the fairlead tension history by less than 1 % of its peak, RMS
   (:data:`COUPLING_TOLERANCE`). The 1200-ton crane is moored on linear springs (massless: there is
   no line dynamics to model), so it has no dynamic form.

What it found (full form, the lines in 80 segments: :data:`DECAY_SEGMENTS`): surge, sway and yaw periods
+1.48 %, +1.29 % and +4.30 % longer with dynamic lines (10.770 / 10.930 s, 11.549 / 11.698 s, 5.089 / 5.308 s);
the lines' effective mass predicts +1.52 %, +1.33 % and +4.34 %: the dynamic periods are within 0.03-0.04 %
of the quasi-static model with the lines' inertia (yaw weighs it most: fairleads at 1.125 m on a barge of 0.56 m
yaw radius of gyration). Single lines forced alone at the mode's period (:func:`predicted_period_ratio`, an
older estimate at one amplitude, at 20 segments: :data:`PREDICT_SEGMENTS`) predict +0.7 % in surge. At the
scenario's 20 segments the periods were +1.56 %, +1.36 %, +4.44 % and within 0.1-0.25 % of the prediction while
the FEM's touchdown, like MoorDyn's, sat on a node; with the FEM's moving touchdown (issue 26) MoorDyn's node
touchdown alone adds its saw-tooth at 20 segments (surge +2.98 %), hence 80.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace

import numpy as np

import mooring
from mooring.moordyn.writer import CHAIN, DeckLine, LineHydro, write_deck

from . import decay
from .common import (Status, StudyConfigError, Table, check_positive, count, floats, prepare_out_dir, write_json)

NAME = "dynamic_lines"
TITLE = "Dynamic lines (MoorDyn v2) vs the Kim FEM: slow limit, dynamic amplification, coupled free decay"

IC_TOLERANCE = 0.005
SLOW_TOLERANCE = 0.01
DECAY_SEGMENTS = 80
"""Segments of each line (MoorDyn's and the Kim FEM's alike) in the coupled decays and their linearisation.
MoorDyn's lumped-mass line keeps its touchdown on a node, so at 20 segments (the scenario's) a decay of a few
cm meets the lift-off saw-tooth of its slope: surge 10.77 s quasi-static (the FEM's touchdown moves
continuously, issue 26) against 11.09 s dynamic, +2.98 % where the lines' inertia explains +1.49 %. At 80
both are converged: 10.768 s and 10.929 s, +1.49 %, within 0.02 % of the quasi-static model with the lines'
inertia (25 s surge decays, dt 0.01 s)."""
PERIOD_TOLERANCE = 0.02
COUPLING_TOLERANCE = 0.01


@dataclass(frozen=True)
class LineCase:
    """A single line for the forced-motion runs: the FEM line, its anchor and mean fairlead (m), MoorDyn
    coefficients, the fairlead amplitude (m) and the periods of the amplification sweep (s)."""

    name: str
    line: mooring.CatenaryLine
    anchor: tuple
    fairlead: tuple
    amplitude: float
    periods: tuple
    hydro: LineHydro = CHAIN


def model_line(periods=(0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0)) -> LineCase:
    """The 2000-ton crane's line DF01 at the scenario's nominal fairlead (moored_2000)."""
    import cranes

    sc = cranes.load_scenario("moored_2000")
    ln = sc.lines[0]
    barge = next(b for b in sc.barges if b.name == ln.barge)
    c, s = math.cos(barge.heading), math.sin(barge.heading)
    x, y, z = ln.fairlead
    fl = (barge.position[0] + c * x - s * y, barge.position[1] + s * x + c * y, z - barge.hull.draft)
    return LineCase("model-scale line (2000-ton crane, DF01)", ln.line, tuple(ln.anchor), fl, 0.02, tuple(periods))


def full_scale_chain(periods=(4.0, 6.0, 8.0, 10.0, 14.0, 20.0, 30.0)) -> LineCase:
    """The pulling test's Case 1 line as a studless chain (module docstring)."""
    w, rho, steel = 1000.0, 1025.0, 7850.0
    d = math.sqrt(4.0 * w / (math.pi * mooring.GRAVITY * (steel - rho)))
    lt = mooring.LineType(ea=500e6, mass_per_length=steel * math.pi * d * d / 4.0, diameter=d)
    line = mooring.CatenaryLine(lt, 690.0, 50, seabed=mooring.Seabed(depth=300.0), water_density=rho)
    return LineCase("full-scale chain (pulling test Case 1)", line, (-600.0, 0.0, -300.0), (0.0, 0.0, 0.0), 2.0,
                    tuple(periods))


@dataclass(frozen=True)
class Config:
    """``steps_per_period``: coupling steps per forcing period (MoorDyn sub-steps at its dtM inside);
    ``n_periods``: forcing periods per run (the first is the transient); ``slow_factor``: slow-limit
    period / the line's transverse period; ``decay_dofs``, ``decay_time`` (s), ``decay_dt`` (s),
    ``convergence_time`` (s): the coupled runs."""

    model_periods: tuple = (0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0)
    chain_periods: tuple = (4.0, 6.0, 8.0, 10.0, 14.0, 20.0, 30.0)
    steps_per_period: int = 200
    n_periods: int = 3
    slow_factor: float = 10.0
    decay_dofs: tuple = ("surge", "sway", "yaw")
    decay_time: float = 60.0
    decay_dt: float = 0.01
    convergence_time: float = 20.0
    predict_periods: bool = True
    decay_segments: int = DECAY_SEGMENTS

    def __post_init__(self):
        for name in ("slow_factor", "decay_time", "decay_dt", "convergence_time"):
            check_positive(name, getattr(self, name))
        if not isinstance(self.decay_segments, int) or self.decay_segments < 1:
            raise StudyConfigError(f"decay_segments must be a positive integer, got {self.decay_segments!r}")
        if self.steps_per_period < 20 or self.n_periods < 2:
            raise StudyConfigError(f"steps_per_period >= 20 and n_periods >= 2 needed, got "
                                   f"{self.steps_per_period!r}, {self.n_periods!r}")
        bad = set(self.decay_dofs) - {"surge", "sway", "yaw"}
        if bad or not self.decay_dofs:
            raise StudyConfigError(f"decay_dofs must be some of surge, sway, yaw, got {self.decay_dofs!r}")


def quick_config() -> Config:
    """Short form (about 30 s, the coupled decay at 80 segments): one wave period per line, 40 steps per period
    over two periods, a 25 s surge decay, a 2 s coupling-step check."""
    return Config(model_periods=(0.7,), chain_periods=(8.0,), steps_per_period=40, n_periods=2,
                  decay_dofs=("surge",), decay_time=25.0, convergence_time=2.0, predict_periods=False)


# ------------------------------------------------------------------------------------ single line
def transverse_period(case: LineCase) -> float:
    """Taut-string estimate of the line's first transverse period at its mean fairlead, s (docstring)."""
    line = case.line
    sol = line.solve(np.array(case.anchor), np.array(case.fairlead))
    lt, rho = line.line_type, line.water_density
    m_eff = lt.mass_in_air(rho) + rho * math.pi * lt.diameter ** 2 / 4.0 * case.hydro.ca
    nodes = np.asarray(sol.nodes)
    z_bed = -line.seabed.depth if line.seabed is not None else -math.inf
    travel = 0.0
    for e, tension in enumerate(np.asarray(sol.tensions)):
        if min(nodes[e, 2], nodes[e + 1, 2]) <= z_bed + 1e-6 * line.length or tension <= 0.0:
            continue
        travel += np.linalg.norm(nodes[e + 1] - nodes[e]) / math.sqrt(tension / m_eff)
    return 2.0 * travel


@dataclass(frozen=True)
class ForcedRun:
    """Fairlead tensions (N) of one forced run: dynamic (MoorDyn) and quasi-static (FEM), at times t (s)."""

    period: float
    t: np.ndarray
    dynamic: np.ndarray
    quasi_static: np.ndarray
    ic_difference: float
    seconds: float

    def last_period(self):
        return self.t >= self.t[-1] - self.period * (1.0 - 1e-9)

    @property
    def amplification(self) -> float:
        """Tension range over the last period, dynamic / quasi-static."""
        k = self.last_period()
        return float(np.ptp(self.dynamic[k]) / np.ptp(self.quasi_static[k]))

    @property
    def peak_ratio(self) -> float:
        k = self.last_period()
        return float(np.max(self.dynamic[k]) / np.max(self.quasi_static[k]))

    @property
    def worst_after_transient(self) -> float:
        """max |T_dyn / T_qs - 1| after the first period."""
        k = self.t >= self.period
        return float(np.max(np.abs(self.dynamic[k] / self.quasi_static[k] - 1.0)))


def forced(case: LineCase, period: float, *, amplitude=None, steps_per_period=200, n_periods=3,
           folder=None) -> ForcedRun:
    """MoorDyn and the FEM with the fairlead at x0 + a sin(2 pi t / T) e (e: horizontal, away from the
    anchor), started from MoorDyn's static solution at x0."""
    from mooring.moordyn.engine import MoorDynEngine

    a = case.amplitude if amplitude is None else amplitude
    x0 = np.array(case.fairlead, dtype=float)
    anchor = np.array(case.anchor, dtype=float)
    e = x0 - anchor
    e[2] = 0.0
    e /= np.linalg.norm(e)
    line = case.line
    bed = line.seabed
    text = write_deck([DeckLine(line.line_type, line.length, line.n_elements, tuple(anchor), tuple(x0), case.hydro)],
                      water_density=line.water_density, depth=None if bed is None else bed.depth,
                      friction=0.0 if bed is None else bed.friction, title=case.name)
    dt = period / steps_per_period
    n = steps_per_period * n_periods
    t = np.arange(n + 1) * dt
    xs = x0 + a * np.sin(2.0 * math.pi * t / period)[:, None] * e
    dyn, qs = np.zeros(n + 1), np.zeros(n + 1)
    t0 = time.perf_counter()
    with MoorDynEngine(text, folder) as eng:
        f = eng.initialise(xs[:1])[0]
        sol = line.solve(anchor, xs[0])
        dyn[0], qs[0] = np.linalg.norm(f), sol.fairlead_tension
        ic = abs(dyn[0] / qs[0] - 1.0)
        for k in range(n):
            f = eng.advance(xs[k:k + 1], xs[k + 1:k + 2], dt)[0]
            sol = line.solve(anchor, xs[k + 1], initial=sol)
            dyn[k + 1], qs[k + 1] = np.linalg.norm(f), sol.fairlead_tension
    return ForcedRun(period, t, dyn, qs, ic, time.perf_counter() - t0)


# ------------------------------------------------------------------------------------ coupled decay
OFFSETS = {"surge": 0.05, "sway": 0.05, "yaw": math.radians(2.0)}
"""The free decays' initial offsets (m, rad)."""


def line_dynamic_stiffness(line, anchor, x0, direction, period, amplitude, *, hydro=CHAIN, n_periods=6,
                           steps_per_period=100) -> float:
    """First-harmonic stiffness -F1 / a (N/m) of MoorDyn's fairlead force along ``direction`` with the
    fairlead at x0 + a sin(2 pi t / T) direction (least squares over the last two periods)."""
    from mooring.moordyn.engine import MoorDynEngine

    bed = line.seabed
    text = write_deck([DeckLine(line.line_type, line.length, line.n_elements, tuple(anchor), tuple(x0), hydro)],
                      water_density=line.water_density, depth=None if bed is None else bed.depth,
                      friction=0.0 if bed is None else bed.friction)
    w, dt = 2.0 * math.pi / period, period / steps_per_period
    t = np.arange(steps_per_period * n_periods + 1) * dt
    xs = np.asarray(x0) + amplitude * np.sin(w * t)[:, None] * np.asarray(direction)
    f = np.zeros(t.size)
    with MoorDynEngine(text) as eng:
        f[0] = eng.initialise(xs[:1])[0] @ direction
        for k in range(t.size - 1):
            f[k + 1] = eng.advance(xs[k:k + 1], xs[k + 1:k + 2], dt)[0] @ direction
    sel = t >= t[-1] - 2.0 * period - 1e-9
    basis = np.column_stack([np.ones(sel.sum()), np.sin(w * t[sel]), np.cos(w * t[sel])])
    coef = np.linalg.lstsq(basis, f[sel], rcond=None)[0]
    return float(-coef[1] / amplitude)


PREDICT_SEGMENTS = 20
"""Segments of the single lines forced alone for :func:`predicted_period_ratio` (reported, not checked): the
scenario's 20; at 80 the estimate costs 7 times as much (148 s per DOF on 2 loaded cores) and moves by 0.2 %
(surge: 1.0072 at 20, 1.0055 at 80)."""


def moored_2000(segments: int = DECAY_SEGMENTS):
    """The scenario ``moored_2000`` with each of its lines in ``segments`` elements (MoorDyn's segments too)."""
    import cranes

    sc = cranes.load_scenario("moored_2000")
    return replace(sc, lines=tuple(replace(ln, line=replace(ln.line, n_elements=segments)) for ln in sc.lines))


def inertia_period_ratios(dofs=("surge", "sway", "yaw"), segments: int = DECAY_SEGMENTS) -> dict:
    """T(quasi-static + line inertia) / T(quasi-static) of the 2000-ton crane's ``dofs`` modes: the model's
    linearisation at its equilibrium (Exudyn's mass and stiffness, :meth:`cranes.Model.natural_periods`)
    with each line's effective mass (:func:`mooring.line_inertia.line_effective_mass`: the FEM's node
    sensitivities, MoorDyn's lumped masses and added-mass coefficients, without the fairlead's own node)
    added to the barge's coordinates through the fairlead's velocity, J^T M_eff J; the mode of each DOF
    matched by its mass-weighted correlation with the quasi-static one. Independent of the coupling and
    of MoorDyn's runs: a linear eigenvalue problem."""
    import cranes
    from cranes.engine import statics
    from scipy.linalg import eigh

    from mooring.line_inertia import line_effective_mass

    sc = moored_2000(segments)
    m = cranes.build(sc)
    eq = m.equilibrium()
    asm = m._asm
    Mr, Kr, N, M, q0 = statics._linearised(asm)
    added = np.zeros_like(M)
    info = asm.barges[asm.barge_index("crane_2000")]
    for i, ln in enumerate(sc.lines):
        x = np.asarray(eq.fairlead_position[i], dtype=float)
        Mi = line_effective_mass(ln.line, ln.anchor, x, ln.hydro or CHAIN)
        local = np.array(ln.fairlead) - info.com
        G = np.zeros((3, q0.size))
        for j in asm.q_index[info.body]:            # d(fairlead)/dq by central differences of the body pose
            h = 1e-7
            ends = []
            for step in (h, -h):
                q = q0.copy()
                q[j] += step
                p, R = asm.pose(info.body, q)
                ends.append(p + R @ local)
            G[:, j] = (ends[0] - ends[1]) / (2.0 * h)
        added += G.T @ Mi @ G
    Mr2 = Mr + (N @ added @ N.T if len(N) else added)
    ev, V = eigh(Kr, 0.5 * (Mr + Mr.T))
    ev2, V2 = eigh(Kr, 0.5 * (Mr2 + Mr2.T))
    by_name = {mo.dominant[1]: mo.period for mo in m.modes() if mo.dominant[0] == "crane_2000"}
    out = {}
    for dof in dofs:
        k = int(np.argmin(np.abs(2.0 * math.pi / np.sqrt(np.maximum(ev, 1e-300)) - by_name[dof])))
        mac = [(V[:, k] @ Mr2 @ V2[:, j]) ** 2 / ((V[:, k] @ Mr2 @ V[:, k]) * (V2[:, j] @ Mr2 @ V2[:, j]))
               for j in range(len(ev2))]
        out[dof] = math.sqrt(ev[k] / ev2[int(np.argmax(mac))])
    return out


def predicted_period_ratio(dof: str, period: float, segments: int = PREDICT_SEGMENTS) -> float:
    """T_dynamic / T_quasi-static that the lines' own dynamics imply for the 2000-ton crane's ``dof`` mode
    at ``period``: each line forced alone along the direction its fairlead moves in that mode (at half the
    decay's offset), its first-harmonic stiffness at ``period`` less the same at 5 x ``period`` (nearly the
    static one at that amplitude: 1/25 of the inertia term) summed with the moment arm squared (yaw)
    against the mooring's stiffness, sqrt(K / (K + dK)). Independent of the coupling: single lines,
    prescribed motion. Reported, not checked (a linear estimate at one amplitude)."""
    import cranes

    sc = moored_2000(segments)
    m = cranes.build(sc)
    eq = m.equilibrium()
    j = {"surge": 0, "sway": 1, "yaw": 5}[dof]
    k_total = float(m.mooring_stiffness("crane_2000")[j, j])
    p, R = m.hull_pose("crane_2000")
    centre = p + R @ np.array([0.0, 0.0, sc.barges[0].hull.draft])
    dk = 0.0
    for i, ln in enumerate(sc.lines):
        x0 = np.asarray(eq.fairlead_position[i], dtype=float)
        if dof == "yaw":
            arm = x0 - centre
            arm[2] = 0.0
            d = np.cross([0.0, 0.0, 1.0], arm)
            r = float(np.linalg.norm(d))
            d /= r
        else:
            d, r = R @ np.eye(3)[j], 1.0
        a = 0.5 * OFFSETS[dof] * r
        dk += r * r * (line_dynamic_stiffness(ln.line, ln.anchor, x0, d, period, a, hydro=ln.hydro or CHAIN)
                       - line_dynamic_stiffness(ln.line, ln.anchor, x0, d, 5.0 * period, a, hydro=ln.hydro or CHAIN,
                                                n_periods=3))
    return math.sqrt(k_total / (k_total + dk))


def decay_runs(dof: str, t_end: float, dt: float, segments: int = DECAY_SEGMENTS):
    """(quasi-static, dynamic) Results of the 2000-ton crane released from a small offset in ``dof``, its
    lines in ``segments`` elements."""
    import cranes
    from cranes.loads.dynamic_lines import with_dynamic_lines

    sc = moored_2000(segments)
    offset = OFFSETS[dof]
    out = []
    for s in (sc, with_dynamic_lines(sc)):
        m = cranes.build(s)
        m.equilibrium()
        m.displace("crane_2000", **{dof: offset})
        t0 = time.perf_counter()
        r = m.simulate(t_end, dt, record_interval=dt)
        out.append((r, time.perf_counter() - t0))
    return out


@dataclass(frozen=True)
class DecayComparison:
    dof: str
    period_quasi_static: float
    period_dynamic: float
    damping_quasi_static: float
    damping_dynamic: float
    seconds_quasi_static: float
    seconds_dynamic: float
    predicted_ratio: float = math.nan
    inertia_ratio: float = math.nan

    @property
    def period_difference(self) -> float:
        """T_dynamic / T_quasi-static - 1 (stated: the lines' inertia, which the quasi-static model lacks)."""
        return self.period_dynamic / self.period_quasi_static - 1.0

    @property
    def period_with_inertia(self) -> float:
        """The quasi-static decay's period times :func:`inertia_period_ratios`' ratio, s."""
        return self.period_quasi_static * self.inertia_ratio

    @property
    def inertia_difference(self) -> float:
        """T_dynamic / T(quasi-static + line inertia) - 1: the check (within PERIOD_TOLERANCE)."""
        return self.period_dynamic / self.period_with_inertia - 1.0

    @property
    def added_damping(self) -> float:
        return self.damping_dynamic - self.damping_quasi_static


def compare_decay(dof: str, t_end: float, dt: float, predict: bool = False, segments: int = DECAY_SEGMENTS):
    """(DecayComparison, (t, motion qs, motion dyn)) for one DOF; ``predict``: with
    :func:`predicted_period_ratio` at the dynamic period."""
    (rq, sq), (rd, sd) = decay_runs(dof, t_end, dt, segments)
    j = {"surge": 0, "sway": 1, "yaw": 5}[dof]
    eq = [decay.analyse(r.time, r.motion[0, :, j], mean=0.0) for r in (rq, rd)]
    pred = predicted_period_ratio(dof, eq[1].undamped_period) if predict else math.nan
    cmp = DecayComparison(dof, eq[0].undamped_period, eq[1].undamped_period, eq[0].damping_ratio, eq[1].damping_ratio,
                          sq, sd, pred, inertia_period_ratios((dof,), segments)[dof])
    return cmp, (rq.time, rq.motion[0, :, j], rd.motion[0, :, j])


def coupling_convergence(t_end: float, dt: float) -> float:
    """RMS of the difference of the dynamic fairlead tension histories at dt and dt / 2, over their peak."""
    import cranes
    from cranes.loads.dynamic_lines import with_dynamic_lines

    hist = []
    for step in (dt, dt / 2.0):
        m = cranes.build(with_dynamic_lines(cranes.load_scenario("moored_2000")))
        m.equilibrium()
        m.displace("crane_2000", surge=0.05)
        r = m.simulate(t_end, step, record_interval=dt)
        hist.append(r.fairlead_tension)
    a, b = hist
    n = min(a.shape[1], b.shape[1])
    return float(np.sqrt(np.mean((a[:, :n] - b[:, :n]) ** 2)) / np.max(np.abs(b[:, :n])))


# ------------------------------------------------------------------------------------ the study
@dataclass(frozen=True)
class LineResult:
    name: str
    transverse_period: float
    slow_period: float
    slow_worst: float
    ic_difference: float
    periods: tuple
    amplification: tuple
    peak_ratio: tuple
    slow_t: tuple
    slow_dynamic: tuple
    slow_quasi_static: tuple


@dataclass(frozen=True)
class Result:
    config: Config
    lines: tuple
    decays: tuple
    coupling_difference: float
    decay_traces: tuple


def _line_result(case: LineCase, cfg: Config) -> LineResult:
    t1 = transverse_period(case)
    slow = forced(case, cfg.slow_factor * t1, steps_per_period=cfg.steps_per_period, n_periods=cfg.n_periods)
    runs = [forced(case, p, steps_per_period=cfg.steps_per_period, n_periods=cfg.n_periods) for p in case.periods]
    return LineResult(case.name, t1, slow.period, slow.worst_after_transient,
                      max([slow.ic_difference] + [r.ic_difference for r in runs]), floats(case.periods),
                      floats([r.amplification for r in runs]), floats([r.peak_ratio for r in runs]), floats(slow.t),
                      floats(slow.dynamic), floats(slow.quasi_static))


def run(config: Config = Config()) -> Result:
    lines = (_line_result(model_line(config.model_periods), config),
             _line_result(full_scale_chain(config.chain_periods), config))
    decays, traces = [], []
    for dof in config.decay_dofs:
        cmp, trace = compare_decay(dof, config.decay_time, config.decay_dt, config.predict_periods,
                                   config.decay_segments)
        decays.append(cmp)
        traces.append(tuple(floats(v) for v in trace))
    conv = coupling_convergence(config.convergence_time, config.decay_dt)
    return Result(config, lines, tuple(decays), conv, tuple(traces))


def _checks(result: Result):
    out = [(f"{ln.name}: initial tension vs FEM", ln.ic_difference <= IC_TOLERANCE) for ln in result.lines]
    out += [(f"{ln.name}: slow limit", ln.slow_worst <= SLOW_TOLERANCE) for ln in result.lines]
    out += [(f"decay {d.dof}: period vs quasi-static + line inertia", abs(d.inertia_difference) <= PERIOD_TOLERANCE)
            for d in result.decays]
    out.append(("coupling step halved", result.coupling_difference <= COUPLING_TOLERANCE))
    return out


def status(result: Result) -> Status:
    checks = _checks(result)
    failed = [name for name, ok in checks if not ok]
    return Status(not failed, f"{count(ok for _, ok in checks)} checks pass (initial tensions within 0.5 %, slow "
                  f"limit within 1 %, decay periods within 2 % of the quasi-static model with the lines' inertia, "
                  f"coupling step halved < 1 % RMS of peak)"
                  + (f"; failed: {', '.join(failed)}" if failed else ""))


def tables(result: Result) -> list[Table]:
    rows = tuple((ln.name, ln.transverse_period, ln.slow_period, 100 * ln.slow_worst, 100 * ln.ic_difference)
                 for ln in result.lines)
    amp = tuple((ln.name, p, a, r) for ln in result.lines for p, a, r in zip(ln.periods, ln.amplification,
                                                                          ln.peak_ratio))
    dec = tuple((d.dof, d.period_quasi_static, d.period_dynamic, 100 * d.period_difference,
                 d.period_with_inertia, 100 * d.inertia_difference,
                 100 * (d.predicted_ratio - 1.0), d.damping_quasi_static, d.damping_dynamic, d.added_damping,
                 d.seconds_quasi_static, d.seconds_dynamic) for d in result.decays)
    return [
        Table("Slow limit and initial conditions", ("line", "T1 estimate (s)", "forcing period (s)",
                                                    "max |T_dyn/T_qs - 1| after 1st period (%)",
                                                    "initial tension vs FEM (%)"), rows,
              f"Tolerances {SLOW_TOLERANCE:.0%} (slow limit) and {IC_TOLERANCE:.1%} (initial conditions)."),
        Table("Dynamic amplification of the fairlead tension", ("line", "period (s)", "range dyn/qs",
                                                                "peak dyn/qs"), amp,
              "Fairlead moved horizontally away from the anchor, amplitude 0.02 m (model line) and 2 m (chain); "
              "range = max - min over the last period. Reported, not checked."),
        Table("Coupled free decay of the 2000-ton crane", ("DOF", "T qs (s)", "T dyn (s)", "dyn vs qs (%)",
                                                           "T qs + line inertia (s)", "dyn vs qs + inertia (%)",
                                                           "single lines predict (%)", "zeta qs", "zeta dyn",
                                                           "added by lines", "wall qs (s)", "wall dyn (s)"), dec,
              "dyn vs qs: stated, not checked (the quasi-static model has no line inertia); the check: dyn vs the "
              "quasi-static decay's period times the linearised ratio with the lines' effective mass (FEM node "
              f"sensitivities, MoorDyn's masses and Ca) within {PERIOD_TOLERANCE:.0%}; zeta from the log decrement; "
              f"coupling step halved: tension history changes by {100 * result.coupling_difference:.3g} % RMS of its "
              f"peak (limit {COUPLING_TOLERANCE:.0%})."),
    ]


def report(result: Result, out_dir) -> list:
    from matplotlib.figure import Figure

    out = prepare_out_dir(out_dir)
    files = []
    fig = Figure(figsize=(11, 3.8), layout="constrained")
    axes = fig.subplots(1, 3)
    for ln in result.lines:
        axes[0].semilogx(ln.periods, ln.amplification, "o-", label=ln.name)
        axes[0].axvline(ln.transverse_period, ls=":", lw=0.8)
    axes[0].axhline(1.0, color="k", lw=0.6)
    axes[0].set(xlabel="fairlead period (s)", ylabel="tension range, dynamic / quasi-static",
                title="dynamic amplification (dotted: T1)")
    axes[0].legend(fontsize=7)
    ln = result.lines[0]
    axes[1].plot(ln.slow_t, ln.slow_quasi_static, label="Kim FEM (quasi-static)")
    axes[1].plot(ln.slow_t, ln.slow_dynamic, "--", label="MoorDyn")
    axes[1].set(xlabel="t (s)", ylabel="fairlead tension (N)", title=f"slow limit: {ln.name}")
    axes[1].legend(fontsize=7)
    if result.decay_traces:
        t, q, d = result.decay_traces[0]
        axes[2].plot(t, q, label="quasi-static lines")
        axes[2].plot(t, d, "--", label="dynamic lines")
        axes[2].set(xlabel="t (s)", ylabel=f"{result.decays[0].dof} (m or rad)", title="2000-ton crane free decay")
        axes[2].legend(fontsize=7)
    path = out / f"{NAME}.png"
    fig.savefig(path, dpi=110)
    files.append(path)
    summary = dict(status=status(result).summary, lines=[{k: v for k, v in vars(ln).items()
                                                          if not k.startswith("slow_") or k in ("slow_period",
                                                                                                "slow_worst")}
                                                         for ln in result.lines],
                   decays=[dict(vars(d), period_difference=d.period_difference, added_damping=d.added_damping,
                                period_with_inertia=d.period_with_inertia, inertia_difference=d.inertia_difference)
                           for d in result.decays],
                   coupling_difference=result.coupling_difference, config=vars(result.config))
    files.append(write_json(summary, out / f"{NAME}.json"))
    return files
