"""Free decay of each crane moored alone vs the model test's natural periods (paper Section 5).

For the 1200-ton crane on its four springs and the 2000-ton crane on its four catenary lines
(scenarios ``moored_1200`` and ``moored_2000`` of :mod:`cranes`), the barge is released from rest at
a small offset in each of surge, sway, heave, roll, pitch and yaw, starting from the static
equilibrium, and the Exudyn model is integrated. From each record :mod:`validation.decay` extracts
the damped period (up-crossings about the equilibrium value, and the spectral peak) and the damping
ratio (logarithmic decrement of the half-cycle extrema).

Linearised periods come two ways: Exudyn's eigen-analysis of the whole model
(``Model.natural_periods``, unlabelled, matched to DOFs by their periods) and an independent 6-DOF
linearisation (:mod:`validation.rigid_modes`: mass, added mass, hydrostatics, and the tangent of the
mooring wrench by central differences of the line solutions), which labels each mode by its
dominant DOF. The 6-DOF linearisation differentiates the FEM's discrete line forces, as a decay of a
few mm sees them; ``Model.natural_periods`` uses the lines' default closed-form touchdown tangent, the
continuum line's (``mooring.fem.touchdown_stiffness``): at the paper's 20 elements the two differed by up to
3.5 % on the 2000-ton crane while the touchdown sat on a node (issue 8), and agree within 0.1 % with the
moving touchdown (issue 26). The Exudyn-vs-6-DOF check uses an eigen-analysis of the model with the
discrete tangent (``eigen_discrete_matched``); ``eigen_matched`` is what the model reports. The latter also gives the cheap sensitivity of every period to the main unknowns
(radii of gyration, added mass, mooring stiffness: the spring constant of the 1200-ton lines, the
pretension, i.e. the anchor distance, of the 2000-ton lines; the 1200-ton line placement as Table 3
prints it) and the value of each unknown that would
reproduce the measured period (reported, never used: a period reproduced that way would not count
as validated).

Measured periods: ``validation/data/measured_periods.toml`` (paper Section 5; heave not measured).
What the model's inputs are: ``validation/data/crane_models.toml`` and ``mooring_table3.toml``
(Table 2 / Table 3 values and stated assumptions). None of those inputs was identified from a
measured period: every comparison with a measured period below is a prediction.

Checks (reasons at the constants): the model's consistency, i.e. the decay's undamped period vs
the 6-DOF linearisation within ``CONSISTENCY_TOLERANCE`` and the Exudyn eigen-analysis vs the 6-DOF
linearisation within ``EIGEN_TOLERANCE``; and the validation proper, each measured period
reproduced by the simulated decay within ``MEASURED_TOLERANCE``. The table also says whether each
measured period lies inside the band the unknowns span (each varied by +-``sensitivity_fraction``).
:func:`status` reads ``ok`` only when all of these pass; with the model consistent but measured
periods missed it reads ``not validated`` with the count (e.g. "1/10 measured periods within 10 %").
"""
from __future__ import annotations

import math
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import decay
from ._free_decay_plots import plot_decays, plot_periods, plot_sensitivity
from . import rigid_modes
from .measured_periods import Measured, load_measured, measured_period as _measured_period  # noqa: F401 (API)
from .common import (Status, StudyConfigError, Table, check_count, check_positive, count, floats, prepare_out_dir,
                     write_json)

NAME = "free_decay"
TITLE = "Free decay of each moored crane: natural periods and damping vs the model test (paper Sec. 5)"

DATA_DIR = Path(__file__).resolve().parent / "data"
DOF_NAMES = rigid_modes.DOF_NAMES
SCENARIOS = {"crane_1200": "moored_1200", "crane_2000": "moored_2000"}

CONSISTENCY_TOLERANCE = 0.02
"""|T_decay,undamped / T_linear - 1| allowed. The decay is nonlinear and the two models differ in
small ways: the catenary stiffens with offset (about 0.9 % at 2 cm, cranes tests), the Exudyn model
applies the added mass at the barge body's centre of mass a few cm from O (up to 0.6 %) and its
member hinges carry geometric stiffness the rigid 6-DOF body lacks (about 1 % in roll)."""
EIGEN_TOLERANCE = 0.015
"""|T_Exudyn eigen / T_linear - 1| allowed: the same model differences without the amplitude effect."""
EXPECTED_WARNINGS = (
    ("MooringWarning", r"end forces are off by about 2\.\d\d% \(against the closed-form catenary\) at n_elements=20 "
                       r"\(length=9\.55 m\)",
     "the mooring sweep's lowest pretension (0.4 x) leaves the 2000-ton lines slack, hanging nearly straight down "
     "onto the seabed (bend radius H / w 0.17 m under the 0.48 m element), where the paper's 20 elements are 2.3-3.0 % "
     "off the closed form (mooring.mesh_error; 2.0 % while the touchdown sat on a node; 0.15 % at 80 elements); the "
     "sweep shows the periods' sensitivity, not a design value"),
)
"""Warnings this study raises by design (validation.runner)."""
MEASURED_TOLERANCE = 0.10
"""|T_decay / T_measured - 1| within which a measured period counts as reproduced (validated).
The inputs the paper does not give (radii of gyration, added mass, the anchor distance or spring
constant) move the periods by up to about 10 % when each is varied by +-20 % (this study's
sensitivity table): a closer agreement could not be told from a lucky choice of them, a worse one
is a gap between the model (or its assumed data) and the basin."""


# ----------------------------------------------------------------------------------- data

def _mooring_table() -> dict:
    with open(DATA_DIR / "mooring_table3.toml", "rb") as f:
        return tomllib.load(f)


# ----------------------------------------------------------------------------------- config

@dataclass(frozen=True)
class Config:
    """Parameters of the free-decay study.

    Attributes
    ----------
    cranes : tuple of str
        ``crane_1200`` and / or ``crane_2000``.
    dofs : tuple of str
        Released DOFs (of surge, sway, heave, roll, pitch, yaw).
    translation_amplitude : float
        Initial surge and sway offset, m (small: the catenary stiffens with offset).
    heave_amplitude : float
        Initial heave offset, m.
    rotation_amplitude_deg : float
        Initial roll, pitch and yaw, deg.
    cycles : float
        Simulated length in periods of the linearised model (heave: at most 4: its assumed 30 %
        damping leaves nothing to measure after that).
    steps_per_period : int
        Time step = linearised period / steps_per_period, at most ``max_dt``.
    max_dt : float
        s.
    spectral_radius : float
        Generalized-alpha spectral radius (the scenario default 0.8: its numerical damping is
        below 1e-4 of critical at 100 steps per period).
    sensitivity_fraction : float
        Each unknown is varied by +- this fraction for the sensitivity (linearised periods).
    sweep_factors : tuple of float
        Factors on the mooring parameter for the mooring sweep figure.
    n_elements : int or None
        FEM elements per catenary line (None: the data file's).
    """

    cranes: tuple[str, ...] = ("crane_1200", "crane_2000")
    dofs: tuple[str, ...] = DOF_NAMES
    translation_amplitude: float = 0.01
    heave_amplitude: float = 0.005
    rotation_amplitude_deg: float = 0.5
    cycles: float = 6.0
    steps_per_period: int = 100
    max_dt: float = 0.05
    spectral_radius: float = 0.8
    sensitivity_fraction: float = 0.2
    sweep_factors: tuple[float, ...] = (0.4, 0.55, 0.7, 0.85, 1.0, 1.2, 1.4)
    n_elements: int | None = None

    def __post_init__(self):
        if not self.cranes or any(c not in SCENARIOS for c in self.cranes):
            raise StudyConfigError(f"cranes must be a non-empty subset of {tuple(SCENARIOS)}, got {self.cranes!r}")
        if not self.dofs or any(d not in DOF_NAMES for d in self.dofs):
            raise StudyConfigError(f"dofs must be a non-empty subset of {DOF_NAMES}, got {self.dofs!r}")
        for n in ("translation_amplitude", "heave_amplitude", "rotation_amplitude_deg", "cycles", "max_dt"):
            check_positive(n, getattr(self, n))
        if self.cycles < 2.5:
            raise StudyConfigError(f"cycles must be >= 2.5 (two up-crossings), got {self.cycles!r}")
        check_count("steps_per_period", self.steps_per_period, minimum=10)
        if not 0.0 <= self.spectral_radius <= 1.0:
            raise StudyConfigError(f"spectral_radius must be in [0, 1], got {self.spectral_radius!r}")
        if not 0.0 < self.sensitivity_fraction < 0.9:
            raise StudyConfigError(f"sensitivity_fraction must be in (0, 0.9), got {self.sensitivity_fraction!r}")
        for f in self.sweep_factors:
            check_positive("sweep_factors", f)
        if self.n_elements is not None:
            check_count("n_elements", self.n_elements, minimum=2)

    def amplitude(self, dof: str) -> float:
        """Initial offset in SI (m or rad)."""
        if dof in ("surge", "sway"):
            return self.translation_amplitude
        if dof == "heave":
            return self.heave_amplitude
        return math.radians(self.rotation_amplitude_deg)


def quick_config() -> Config:
    """Short form: both cranes, surge, heave and roll, three cycles at 40 steps per period."""
    return Config(dofs=("surge", "heave", "roll"), cycles=3.0, steps_per_period=40, sweep_factors=(0.7, 1.0, 1.3))


# ----------------------------------------------------------------------------------- linear model

@dataclass(frozen=True)
class LinearInputs:
    """What the 6-DOF linearisation of one moored barge needs (SI; hull frame: keel, midship).

    ``inertia_g``: vessel inertia about G (members included, added mass excluded); ``body_mass``:
    the barge body's share (hull and fixed crane parts), whose radii of gyration are the unknowns;
    ``origin``, ``rotation``: the hull pose at the equilibrium; ``heading``: the heading-frame
    rotation; ``lines``: rigid_modes.LineAttachment per line; ``mooring``: the data-file table of
    this crane (model, stiffness / pretension) and ``nominal_fairleads``: global fairleads at the
    nominal pose (where the data file sets the pretension).
    """

    crane: str
    mass: float
    body_mass: float
    radii: tuple
    inertia_g: tuple
    added_mass: tuple
    restoring: tuple
    kg: float
    draft: float
    origin: tuple
    rotation: tuple
    heading: tuple
    lines: tuple
    mooring_model: str
    spring_stiffness: float
    pretension: float
    nominal_fairleads: tuple
    depth: float


def linear_inputs(model, scenario) -> LinearInputs:
    """Collect the linearisation inputs of the (single) barge of a built model at its equilibrium."""
    from cranes.engine.kinematics import rot_z

    barge = scenario.barges[0]
    hs = model.hydrostatics(barge.name)
    origin, R = model.hull_pose(barge.name)
    H = rot_z(barge.heading)
    table = _mooring_table()[barge.name]
    nominal_origin = np.array([barge.position[0], barge.position[1], -barge.hull.draft])
    lines = tuple(rigid_modes.LineAttachment(ln.line, tuple(ln.anchor), tuple(ln.fairlead)) for ln in scenario.lines)
    fl_nom = tuple(tuple(nominal_origin + H @ np.array(ln.fairlead)) for ln in scenario.lines)
    return LinearInputs(
        crane=barge.name, mass=float(hs.mass), body_mass=float(hs.body_mass), radii=tuple(barge.hull.radii_of_gyration),
        inertia_g=floats(hs.vessel_inertia), added_mass=floats(hs.added_mass), restoring=floats(hs.restoring),
        kg=float(barge.hull.kg), draft=float(barge.hull.draft), origin=floats(origin),
        rotation=tuple(map(tuple, np.asarray(R))), heading=tuple(map(tuple, H)), lines=lines,
        mooring_model=table["model"], spring_stiffness=float(table.get("stiffness", {}).get("value", math.nan)),
        pretension=float(table["pretension"]["value"]), nominal_fairleads=fl_nom,
        depth=float(_mooring_table()["depth"]["value"]))


def _mooring_lines(inp: LinearInputs, factor: float):
    """The lines with the mooring parameter scaled by ``factor`` (spring constant or pretension)."""
    if factor == 1.0:
        return inp.lines
    import mooring
    from cranes.scenario.paper import anchor_for_pretension

    out = []
    for ln, fl in zip(inp.lines, inp.nominal_fairleads):
        if inp.mooring_model == "spring":
            line = mooring.SpringLine.from_pretension(inp.spring_stiffness * factor, inp.pretension, ln.anchor, fl)
            out.append(rigid_modes.LineAttachment(line, ln.anchor, ln.fairlead))
        else:
            a = np.asarray(ln.anchor)
            direction = a[:2] - np.asarray(fl)[:2]
            anchor = anchor_for_pretension(ln.line, fl, direction, depth=inp.depth, pretension=inp.pretension * factor)
            out.append(rigid_modes.LineAttachment(ln.line, tuple(anchor), ln.fairlead))
    return tuple(out)


def mooring_parameter(inp: LinearInputs) -> str:
    return ("spring constant (15.625 N/m, Section 5)" if inp.mooring_model == "spring"
            else "pretension (24.515 N, Section 5; sets the assumed anchor distance)")


def linear_modes(inp: LinearInputs, *, radius_factors=(1.0, 1.0, 1.0), added_mass_factor: float = 1.0,
                 mooring_factor: float = 1.0) -> rigid_modes.Modes:
    """6-DOF modes with the unknowns scaled (radii of gyration of the barge body, added mass, mooring)."""
    kr = np.asarray(inp.radii)
    inertia = np.asarray(inp.inertia_g) + inp.body_mass * kr ** 2 * (np.asarray(radius_factors) ** 2 - 1.0)
    if np.any(inertia <= 0):
        raise StudyConfigError(f"radius_factors={radius_factors!r} leave a non-positive inertia {inertia.tolist()!r}")
    M = rigid_modes.rigid_mass_matrix(inp.mass, inertia, (0.0, 0.0, inp.kg - inp.draft),
                                      np.asarray(inp.added_mass) * added_mass_factor)
    K = rigid_modes.mooring_stiffness(_mooring_lines(inp, mooring_factor), np.asarray(inp.origin),
                                      np.asarray(inp.rotation), np.asarray(inp.heading),
                                      reference=(0.0, 0.0, inp.draft))
    K = K + rigid_modes.hydrostatic_stiffness(*inp.restoring)
    return rigid_modes.modes(M, K)


# ----------------------------------------------------------------------------------- results

@dataclass(frozen=True)
class Sensitivity:
    """Linearised periods (s, surge..yaw) with one unknown scaled by ``factor``."""

    parameter: str
    factor: float
    periods: tuple[float, ...]


@dataclass(frozen=True)
class Identified:
    """The value of one unknown that would reproduce a measured period (reported, not used).

    ``factor`` is relative to the model's value (nan: no factor in [0.2, 5] reaches it).
    """

    dof: str
    parameter: str
    factor: float
    note: str


@dataclass(frozen=True)
class DofDecay:
    """One free-decay run and its comparison.

    Periods in s; ``error_percent`` = 100 (simulated - measured) / measured with the simulated
    damped zero-crossing period (a basin decay test measures the damped period too).
    """

    crane: str
    dof: str
    amplitude: float                 # m or rad
    dt: float
    t_end: float
    wall_seconds: float
    simulated_period: float          # damped, zero crossings about the equilibrium
    spectral_period: float
    undamped_period: float
    damping_ratio: float
    assumed_damping_ratio: float
    n_cycles: int
    linearised_period: float         # 6-DOF linearisation (validation.rigid_modes)
    eigen_period: float              # Exudyn eigen-analysis, matched to this DOF
    measured_period: float           # nan: not measured (heave)
    error_percent: float
    linearised_error_percent: float
    band: tuple[float, float]        # linearised period range over the sensitivity cases
    measured_within_band: bool
    identified_from_measurement: str # "" : nothing was identified from this period
    prediction: bool                 # measured, and no unknown identified from it (a fair comparison)
    within_tolerance: bool           # measured, and |error_percent| <= 100 MEASURED_TOLERANCE
    validated: bool                  # a prediction within MEASURED_TOLERANCE of the measurement
    consistent: bool                 # decay vs linearisation within CONSISTENCY_TOLERANCE
    time: tuple[float, ...]          # decimated record for the plots, s
    motion: tuple[float, ...]        # offset from the equilibrium (m or rad)


@dataclass(frozen=True)
class CraneDecay:
    crane: str
    linear_periods: tuple[float, ...]      # surge..yaw, s
    participation: tuple[float, ...]
    eigen_periods: tuple[float, ...]       # Exudyn, longest first, s
    eigen_matched: tuple[float, ...]       # matched to surge..yaw, s
    eigen_discrete_matched: tuple[float, ...]   # the same with the FEM's discrete touchdown tangent, s
    equilibrium_tension: tuple[float, ...] # N per line
    sensitivity: tuple[Sensitivity, ...]
    sweep: tuple[Sensitivity, ...]         # the mooring parameter swept
    mooring_parameter: str
    identified: tuple[Identified, ...]
    runs: tuple[DofDecay, ...]


@dataclass(frozen=True)
class Result:
    config: Config
    cranes: tuple[CraneDecay, ...]
    measured: tuple[Measured, ...]
    all_consistent: bool
    eigen_consistent: bool

    def run_of(self, crane: str, dof: str) -> DofDecay:
        for c in self.cranes:
            for r in c.runs:
                if r.crane == crane and r.dof == dof:
                    return r
        raise KeyError(f"no run for crane={crane!r}, dof={dof!r}")

    def crane(self, name: str) -> CraneDecay:
        for c in self.cranes:
            if c.crane == name:
                return c
        raise KeyError(f"no crane {name!r}")


# ----------------------------------------------------------------------------------- pieces

def match_eigen(eigen, labelled) -> np.ndarray:
    """Assign the unlabelled eigen-periods to the labelled ones (minimum total |log ratio|)."""
    from scipy.optimize import linear_sum_assignment

    e = np.asarray(eigen, dtype=float)
    lab = np.asarray(labelled, dtype=float)
    out = np.full(lab.size, math.nan)
    ok = np.isfinite(lab)
    if e.size == 0 or not np.any(ok):
        return out
    cost = np.abs(np.log(e[None, :] / lab[ok][:, None]))
    rows, cols = linear_sum_assignment(cost)
    idx = np.nonzero(ok)[0]
    out[idx[rows]] = e[cols]
    return out


def _sensitivity(inp: LinearInputs, frac: float) -> tuple[Sensitivity, ...]:
    cases = []
    for f in (1.0 - frac, 1.0 + frac):
        for i, name in enumerate(("roll radius of gyration", "pitch radius of gyration", "yaw radius of gyration")):
            rf = [1.0, 1.0, 1.0]
            rf[i] = f
            cases.append(Sensitivity(name, f, floats(linear_modes(inp, radius_factors=tuple(rf)).periods)))
        cases.append(Sensitivity("added mass (all six)", f, floats(linear_modes(inp, added_mass_factor=f).periods)))
        cases.append(Sensitivity(mooring_parameter(inp), f, floats(linear_modes(inp, mooring_factor=f).periods)))
    if inp.mooring_model == "spring":
        cases.append(Sensitivity(PRINTED_TABLE3, 1.0, floats(linear_modes(printed_table3(inp)).periods)))
    return tuple(cases)


PRINTED_TABLE3 = "line placement: Table 3 as printed (aft fairleads MF03/MF04 not swapped)"


def printed_table3(inp: LinearInputs) -> LinearInputs:
    """The spring mooring with the aft fairleads' y as Table 3 prints them (the two aft lines cross).

    mooring_table3.toml note 3 swaps MF03 and MF04 (y = +-0.6) so that no lines cross; this undoes
    the swap, each spring again at the stated pretension at the nominal pose.
    """
    import mooring
    from dataclasses import replace

    lines, fls = [], []
    R_nom = np.asarray(inp.heading)
    for ln, fl in zip(inp.lines, inp.nominal_fairleads):
        local = np.array(ln.fairlead)
        fl = np.asarray(fl)
        if local[0] < 0.0:
            flipped = local * np.array([1.0, -1.0, 1.0])
            fl = fl + R_nom @ (flipped - local)
            local = flipped
        line = mooring.SpringLine.from_pretension(inp.spring_stiffness, inp.pretension, ln.anchor, fl)
        lines.append(rigid_modes.LineAttachment(line, ln.anchor, tuple(local)))
        fls.append(tuple(fl))
    return replace(inp, lines=tuple(lines), nominal_fairleads=tuple(fls))


def _identify(inp: LinearInputs, measured, crane) -> tuple[Identified, ...]:
    """The factor on one unknown per DOF that reproduces the measured period (brentq in [0.2, 5])."""
    from scipy.optimize import brentq

    choices = {"surge": "mooring", "sway": "mooring", "yaw": 2, "roll": 0, "pitch": 1}
    out = []
    for dof, which in choices.items():
        target = _measured_period(measured, crane, dof)
        if not math.isfinite(target):
            continue
        k = DOF_NAMES.index(dof)
        if which == "mooring":
            name = mooring_parameter(inp)

            def period(f):
                return linear_modes(inp, mooring_factor=f).periods[k]
        else:
            name = ("roll", "pitch", "yaw")[which] + " radius of gyration"
            kr2 = inp.radii[which] ** 2 * inp.body_mass
            f_min = math.sqrt(max(1.0 - inp.inertia_g[which] / kr2, 0.0)) * 1.0001 + 1e-6

            def period(f, which=which):
                rf = [1.0, 1.0, 1.0]
                rf[which] = f
                return linear_modes(inp, radius_factors=tuple(rf)).periods[k]
        lo = 0.2 if which == "mooring" else max(0.2, f_min)
        hi = 5.0 if which != "mooring" or inp.mooring_model == "spring" else 1.6
        if which == "mooring" and inp.mooring_model != "spring":
            lo = _lowest_feasible_pretension_factor(inp)
        try:
            g_lo, g_hi = period(lo) - target, period(hi) - target
        except Exception as exc:       # noqa: BLE001 - e.g. no anchor distance for that pretension
            out.append(Identified(dof, name, math.nan, f"search range failed: {_reason(exc)}"))
            continue
        if g_lo * g_hi > 0:
            reach = (min(period(lo), period(hi)), max(period(lo), period(hi)))
            out.append(Identified(dof, name, math.nan, f"no factor in [{lo:.3g}, {hi:.3g}] "
                                  f"(periods {reach[0]:.3g}-{reach[1]:.3g} s)"))
            continue
        f = brentq(lambda x: period(x) - target, lo, hi, xtol=1e-4)
        out.append(Identified(dof, name, float(f), f"{f:.3g} x the model's value"))
    return tuple(out)


def _lowest_feasible_pretension_factor(inp: LinearInputs) -> float:
    """Smallest pretension factor (to 1e-3) for which an anchor distance exists (the line not slack)."""
    from cranes import CraneInputError

    def ok(f):
        try:
            _mooring_lines(inp, f)
            return True
        except CraneInputError:
            return False

    lo, hi = 0.05, 1.0
    if ok(lo):
        return lo
    while hi - lo > 1e-3:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return hi


def _reason(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0] if text else ''}"


def _decimate(t, x, n_max=1500):
    step = max(1, int(math.ceil(len(t) / n_max)))
    return floats(t[::step]), floats(x[::step])


def _simulate_dof(scenario, crane, dof, config, lin_period, assumed_zeta):
    import cranes

    k = DOF_NAMES.index(dof)
    model = cranes.build(scenario)
    eq = model.equilibrium()
    x_eq = float(eq.motion[0, k])
    amp = config.amplitude(dof)
    model.displace(crane, **{dof: amp})
    cycles = min(config.cycles, 4.0) if dof == "heave" else config.cycles
    dt = min(lin_period / config.steps_per_period, config.max_dt)
    t_end = math.ceil(cycles * lin_period / dt) * dt          # a whole number of steps (at least the cycles)
    t0 = time.perf_counter()
    res = model.simulate(t_end, dt, record_interval=0.0, spectral_radius=config.spectral_radius)
    wall = time.perf_counter() - t0
    t = np.asarray(res.time)
    x = np.asarray(res.body_motion(crane)[:, k])
    est = decay.analyse(t, x, period_guess=lin_period, mean=x_eq)
    td, tx = _decimate(t, x - x_eq)
    return est, dt, t_end, wall, td, tx


def run_crane(crane: str, config: Config, measured) -> CraneDecay:
    import cranes

    # the shipped example file (tests/test_scenario_file.py keeps it equal to the cited data)
    scenario = cranes.load_scenario_file(cranes.example_path(SCENARIOS[crane]))
    if config.n_elements is not None:
        scenario = cranes.with_elements(scenario, config.n_elements)
    model = cranes.build(scenario)
    eq = model.equilibrium()
    inp = linear_inputs(model, scenario)
    base = linear_modes(inp)
    lin = np.asarray(base.periods)
    eigen = np.asarray(model.natural_periods())
    matched = match_eigen(eigen, lin)
    # the machinery check: Exudyn's eigen-analysis of the same discrete lines the 6-DOF linearisation
    # differentiates (the default closed-form touchdown tangent is the continuum line's)
    discrete = cranes.build(cranes.with_line_options(scenario, touchdown_tangent="discrete"))
    discrete.equilibrium()
    matched_discrete = match_eigen(np.asarray(discrete.natural_periods()), lin)
    sens = _sensitivity(inp, config.sensitivity_fraction)
    sweep = tuple(Sensitivity(mooring_parameter(inp), f, floats(linear_modes(inp, mooring_factor=f).periods))
                  for f in config.sweep_factors)
    ident = _identify(inp, measured, crane)
    zeta_in = scenario.barges[0].hull.damping_ratio
    runs = []
    for dof in config.dofs:
        k = DOF_NAMES.index(dof)
        est, dt, t_end, wall, td, tx = _simulate_dof(scenario, crane, dof, config, float(lin[k]), zeta_in[k])
        meas = _measured_period(measured, crane, dof)
        band_vals = [s.periods[k] for s in sens] + [lin[k]]
        band = (float(np.nanmin(band_vals)), float(np.nanmax(band_vals)))
        within = bool(math.isfinite(meas) and abs(est.zero_crossing_period / meas - 1.0) <= MEASURED_TOLERANCE)
        runs.append(DofDecay(
            crane=crane, dof=dof, amplitude=config.amplitude(dof), dt=dt, t_end=t_end, wall_seconds=wall,
            simulated_period=est.zero_crossing_period, spectral_period=est.spectral_period,
            undamped_period=est.undamped_period, damping_ratio=est.damping_ratio,
            assumed_damping_ratio=float(zeta_in[k]), n_cycles=est.n_cycles, linearised_period=float(lin[k]),
            eigen_period=float(matched[k]), measured_period=meas,
            error_percent=100.0 * (est.zero_crossing_period / meas - 1.0) if math.isfinite(meas) else math.nan,
            linearised_error_percent=100.0 * (lin[k] / meas - 1.0) if math.isfinite(meas) else math.nan,
            band=band, measured_within_band=bool(math.isfinite(meas) and band[0] <= meas <= band[1]),
            identified_from_measurement="",      # nothing in the data files was fitted to a period
            prediction=bool(math.isfinite(meas)), within_tolerance=within,
            validated=within and math.isfinite(meas),     # and a prediction: nothing identified from it
            consistent=bool(abs(est.undamped_period / lin[k] - 1.0) <= CONSISTENCY_TOLERANCE),
            time=td, motion=tx))
    return CraneDecay(crane=crane, linear_periods=floats(lin), participation=floats(base.participation),
                      eigen_periods=floats(eigen), eigen_matched=floats(matched),
                      eigen_discrete_matched=floats(matched_discrete),
                      equilibrium_tension=floats(eq.fairlead_tension), sensitivity=sens, sweep=sweep,
                      mooring_parameter=mooring_parameter(inp), identified=ident, runs=tuple(runs))


def run(config: Config = Config()) -> Result:
    """Every configured crane and DOF: decay, linearisations, sensitivity, identification."""
    measured = load_measured()
    cr = tuple(run_crane(c, config, measured) for c in config.cranes)
    eig_ok = all(abs(e / l - 1.0) <= EIGEN_TOLERANCE for c in cr
                 for e, l in zip(c.eigen_discrete_matched, c.linear_periods) if math.isfinite(e) and math.isfinite(l))
    return Result(config=config, cranes=cr, measured=measured,
                  all_consistent=all(r.consistent for c in cr for r in c.runs), eigen_consistent=eig_ok)


# ----------------------------------------------------------------------------------- tables, report

def measured_runs(result: Result) -> list:
    """The runs of DOFs with a measured period."""
    return [r for c in result.cranes for r in c.runs if math.isfinite(r.measured_period)]


def status(result: Result) -> Status:
    """ok only when the model is consistent and every measured period is reproduced within MEASURED_TOLERANCE.

    The consistency checks failing reads ``checks failed``; the model consistent but measured
    periods missed reads ``not validated``. The summary gives the counts either way.
    """
    runs = [r for c in result.cranes for r in c.runs]
    meas = measured_runs(result)
    tol = f"{100 * MEASURED_TOLERANCE:g} %"
    consistent = result.all_consistent and result.eigen_consistent
    summary = (f"{count(r.within_tolerance for r in meas)} measured periods within {tol} of the simulated decay "
               f"({count(r.measured_within_band for r in meas)} inside the band of the unknowns); model "
               f"consistency: decay vs 6-DOF linearisation {count(r.consistent for r in runs)} within "
               f"{100 * CONSISTENCY_TOLERANCE:g} %, Exudyn eigen vs 6-DOF "
               f"{'within' if result.eigen_consistent else 'NOT within'} {100 * EIGEN_TOLERANCE:g} %")
    if not meas:
        summary = "no measured period among the released DOFs; " + summary
    passed = consistent and bool(meas) and all(r.within_tolerance for r in meas)
    return Status(passed, summary, "checks failed" if not consistent else "not validated")


def tables(result: Result) -> list[Table]:
    rows = []
    for c in result.cranes:
        for r in c.runs:
            rows.append((c.crane, r.dof, r.simulated_period, r.spectral_period, r.undamped_period,
                         r.linearised_period, r.eigen_period,
                         r.measured_period if math.isfinite(r.measured_period) else "not measured",
                         r.error_percent if math.isfinite(r.error_percent) else "-",
                         r.within_tolerance if math.isfinite(r.measured_period) else "-",
                         f"{r.band[0]:.3g}-{r.band[1]:.3g}", r.measured_within_band if math.isfinite(r.measured_period)
                         else "-", r.damping_ratio, r.assumed_damping_ratio,
                         "none (prediction)" if not r.identified_from_measurement else r.identified_from_measurement,
                         r.consistent))
    cols = ("crane", "DOF", "T decay (s)", "T spectral (s)", "T undamped (s)", "T linear 6-DOF (s)",
            "T Exudyn eigen (s)", "T measured (s)", "error decay vs measured (%)",
            f"within {100 * MEASURED_TOLERANCE:g} % (validated)", "band +-unknowns (s)",
            "measured in band", "zeta extracted", "zeta assumed", "identified from this period",
            "decay vs linear within tol.")
    frac = result.config.sensitivity_fraction
    meas = measured_runs(result)
    note = (f"{count(r.within_tolerance for r in meas)} measured periods within {100 * MEASURED_TOLERANCE:g} % "
            f"(validated), {count(r.measured_within_band for r in meas)} inside the band of the unknowns. "
            f"T decay: damped period from up-crossings about the equilibrium; error = (T decay - T measured) / "
            f"T measured; within {100 * MEASURED_TOLERANCE:g} %: what the unknowns' spread can hide "
            f"(MEASURED_TOLERANCE in validation/free_decay.py). Band: linearised period over the unknowns each varied by +-{100 * frac:g} % (radii "
            f"of gyration, added mass, mooring parameter). No model input was identified from a measured "
            f"period: every measured comparison is a prediction. Consistency tolerances: decay (undamped) vs "
            f"6-DOF linearisation {100 * CONSISTENCY_TOLERANCE:g} %, Exudyn eigen vs 6-DOF "
            f"{100 * EIGEN_TOLERANCE:g} % (amplitude nonlinearity, added mass applied at the body's centre of "
            f"mass, hinge geometric stiffness). zeta assumed: crane_models.toml (not from the paper).")
    out = [Table("Natural periods: simulated free decay vs linearisation vs model test", cols, tuple(rows), note)]
    irows = tuple((c.crane, i.dof, i.parameter, i.factor, i.note) for c in result.cranes for i in c.identified)
    out.append(Table("What the unknowns would have to be to reproduce each measured period (not used)",
                     ("crane", "DOF", "unknown", "factor on the model's value", "note"), irows,
                     "One unknown at a time, 6-DOF linearisation, brentq. These values are NOT in the model: "
                     "using one would make that period an identification, not a validation."))
    srows = []
    for c in result.cranes:
        base = np.asarray(c.linear_periods)
        for s in c.sensitivity:
            srows.append((c.crane, s.parameter, s.factor) +
                         tuple(100.0 * (p / b - 1.0) for p, b in zip(s.periods, base)))
    out.append(Table(f"Sensitivity of the linearised periods to the unknowns (+-{100 * frac:g} %)",
                     ("crane", "unknown", "factor") + tuple(f"{d} change (%)" for d in DOF_NAMES), tuple(srows),
                     "Radii of gyration are those of the barge body (hull with the fixed crane parts) about its "
                     "own centre of mass; the members' inertia is kept. Mooring: the spring constant (1200-ton) "
                     "or the pretension, which places the anchors (2000-ton, mooring_table3.toml note 4). "
                     "1200-ton line placement: Table 3 as printed, i.e. without the swap of the aft fairleads "
                     "of mooring_table3.toml note 3 (factor 1: an alternative, not a scaling)."))
    return out


def report(result: Result, out_dir) -> list:
    """Decay records per crane, periods vs measured, sensitivity figures and the JSON."""
    out = prepare_out_dir(out_dir)

    files = plot_decays(result, out, NAME)
    files.append(plot_periods(result, out, NAME, measured_runs(result), MEASURED_TOLERANCE))
    files += plot_sensitivity(result, out, NAME)
    meas = measured_runs(result)
    summary = {"config": result.config, "measured_tolerance": MEASURED_TOLERANCE,
               "measured_within_tolerance": count(r.within_tolerance for r in meas),
               "measured_within_band": count(r.measured_within_band for r in meas),
               "all_consistent": result.all_consistent,
               "eigen_consistent": result.eigen_consistent, "measured": result.measured,
               "periods": {c.crane: {r.dof: {"simulated_period_s": r.simulated_period,
                                              "spectral_period_s": r.spectral_period,
                                              "undamped_period_s": r.undamped_period,
                                              "linearised_period_s": r.linearised_period,
                                              "eigen_period_s": r.eigen_period,
                                              "measured_period_s": r.measured_period,
                                              "error_percent": r.error_percent,
                                              "damping_ratio": r.damping_ratio,
                                              "assumed_damping_ratio": r.assumed_damping_ratio,
                                              "identified_from_measurement": r.identified_from_measurement,
                                              "prediction": r.prediction,
                                              "within_tolerance": r.within_tolerance,
                                              "measured_within_band": r.measured_within_band,
                                              "validated": r.validated} for r in c.runs}
                           for c in result.cranes},
               "cranes": result.cranes}
    files.append(write_json(summary, out / f"{NAME}.json"))
    return files
